//! `study calibration`: per state that is not global, the smallest sets of
//! parameters whose calibrated (known) values make it global; per pair that
//! is not distinguishable, the role changes that separate it.
//!
//! A calibrated parameter is measured by a new output sensor (`k_measured =
//! k`, or its cosine and sine for an angle), in a copy of the file reduced
//! to that state: the identity system then gains p = q for it, which is
//! exactly "its value is known", and everything else is `analyze`'s path.
//! Knowing more never enlarges S(q), so the sets that make a state global
//! are closed upwards: they are tried by size, and supersets of a set found
//! are not tried.

use super::result::{Calibration, CalibrationStudy, Separation};
use super::rewrite;
use super::roles::{roles, StudyError};
use super::run::Runner;
use crate::analysis::{Identifiability, PairVerdict};
use crate::syntax::ast::File;

/// More sets than this per state are not tried.
pub const MAX_SETS: usize = 256;

pub fn calibration(file: &File, runner: &Runner) -> Result<CalibrationStudy, StudyError> {
    let roles = roles(file, runner)?;
    let Some(base) = roles.own().and_then(|s| s.outcome.verdicts()).cloned() else {
        return Err(StudyError::Nothing(
            "the file's own split of its sensors could not be analysed".into(),
        ));
    };
    let states = base
        .states
        .iter()
        .map(|cell| {
            let mut c = Calibration {
                state: cell.name.clone(),
                class: cell.class,
                suggestion: cell.suggestion.clone(),
                minimal: Vec::new(),
                undecided: Vec::new(),
                reason: None,
            };
            match cell.definite() {
                Some(Identifiability::Global) => {}
                Some(Identifiability::Local | Identifiability::Unidentifiable) => {
                    search(file, runner, &mut c)
                }
                _ => c.reason = cell.reason.clone().or(Some("no verdict to improve".into())),
            }
            c
        })
        .collect();
    let pairs = base
        .pairs
        .iter()
        .filter(|p| {
            p.verdict
                .as_ref()
                .is_some_and(|v| *v != PairVerdict::Distinguishable)
        })
        .map(|p| {
            let [a, b] = &p.states;
            let mut splits: Vec<usize> = (0..roles.splits.len())
                .filter(|&i| {
                    roles.splits[i]
                        .outcome
                        .verdicts()
                        .and_then(|v| v.pair(a, b))
                        .is_some_and(|c| c.verdict == Some(PairVerdict::Distinguishable))
                })
                .collect();
            splits.sort_by_key(|&i| roles.splits[i].changes);
            Separation {
                states: p.states.clone(),
                verdict: p.verdict.clone(),
                splits,
            }
        })
        .collect();
    Ok(CalibrationStudy {
        states,
        pairs,
        cache: runner.stats(),
        roles,
    })
}

/// The minimal calibrated sets of `c.state`, by size, in parallel within a
/// size.
fn search(file: &File, runner: &Runner, c: &mut Calibration) {
    let params = rewrite::params_of(file, &c.state);
    let n = params.len();
    if n > 16 {
        c.reason = Some(format!("{n} parameters: too many sets to try"));
        return;
    }
    let mut tried = 0;
    for size in 1..=n {
        let sets: Vec<Vec<String>> = subsets(n, size)
            .into_iter()
            .map(|s| s.into_iter().map(|i| params[i].clone()).collect::<Vec<_>>())
            .filter(|s| {
                !c.minimal
                    .iter()
                    .any(|m: &Vec<String>| m.iter().all(|x| s.contains(x)))
            })
            .collect();
        if sets.is_empty() {
            continue;
        }
        if tried + sets.len() > MAX_SETS {
            c.reason = Some(format!(
                "stopped after {tried} sets (at most {MAX_SETS} are tried)"
            ));
            return;
        }
        tried += sets.len();
        let cells = crate::analysis::file::in_parallel(sets.len(), |k| {
            runner.state(&rewrite::calibrated(file, &c.state, &sets[k]), &c.state)
        });
        for (set, cell) in sets.into_iter().zip(cells) {
            match cell.definite() {
                Some(Identifiability::Global) => c.minimal.push(set),
                Some(_) => {}
                None => c.undecided.push(set),
            }
        }
    }
}

/// The subsets of 0..n of `size` elements, in lexicographic order.
fn subsets(n: usize, size: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    fn go(start: usize, n: usize, size: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == size {
            out.push(cur.clone());
            return;
        }
        for i in start..n {
            cur.push(i);
            go(i + 1, n, size, cur, out);
            cur.pop();
        }
    }
    go(0, n, size, &mut cur, &mut out);
    out
}
