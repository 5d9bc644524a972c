//! `study excitation`: which inputs must move.
//!
//! Holding an input constant does not make it unknown: it is still a
//! sensor, so its value is known, only it no longer varies. What a state's
//! outputs then reveal is the identity G(p, c, v) = G(q, c, v) in the
//! varied inputs v alone, at the held value c, for a generic c.
//!
//! Three ways to put that to the analysis, and why the third is taken:
//! - an unknown constant of each state (a parameter, unmeasured) loses the
//!   knowledge of c, so it can only overstate S(q); worse, in a pair each
//!   state would get its own c, and B could reproduce A with another value
//!   of the same measured signal: false indistinguishability;
//! - a rational c drawn at random and substituted is the right model at
//!   that c, but nothing checks that c is generic: the verification
//!   (`analysis::verify::genericity`) covers the parameter point q, not a
//!   number written into the constraints, so a special c (where a
//!   coefficient of G vanishes) would give a verdict that holds at c only;
//! - a parameter `u` of every state, measured by a new output `u_measured =
//!   u` (or `u_cos = cos(u)`, `u_sin = sin(u)` when the file takes its sine
//!   or cosine, an angle known modulo 2π as the input was), is known exactly
//!   because it is measured, shared by the two states of a pair because
//!   both must reproduce the same measurement, and part of q: its value is
//!   drawn and verified generic with the rest of q, so the verdict holds for
//!   every held value off a proper algebraic subset (SPEC §3), and `--seed`
//!   cannot change it. The parameter is global by its measurement, so the
//!   state's class is that of its own parameters.
//!
//! Varying more inputs can only shrink S(q) (the identity must then hold on
//! a larger set), so the sets that keep a state's class are closed upwards
//! and their minimal ones describe them all.

use super::result::{
    Excitation, ExcitationStudy, Outcome, PairCell, PairNeeds, StateCell, StateNeeds, Verdicts,
};
use super::rewrite;
use super::roles::StudyError;
use super::run::Runner;
use crate::analysis::PairVerdict;
use crate::syntax::ast::{File, NameListKind};

/// More inputs than this make too many sets (2^n - 1) to analyse.
pub const MAX_INPUTS: usize = 8;

pub fn excitation(file: &File, runner: &Runner) -> Result<ExcitationStudy, StudyError> {
    let inputs = rewrite::declared(file, NameListKind::Input);
    if inputs.is_empty() {
        return Err(StudyError::Nothing("the file declares no input".into()));
    }
    if inputs.len() > MAX_INPUTS {
        return Err(StudyError::TooMany {
            what: "inputs",
            count: inputs.len(),
            max: MAX_INPUTS,
        });
    }
    let n = inputs.len();
    let full = (1usize << n) - 1;
    // All inputs varied first (the file itself), then fewer.
    let masks: Vec<usize> = (1..=full).rev().collect();
    let pick = |mask: usize, varied: bool| -> Vec<String> {
        (0..n)
            .filter(|&i| (mask & (1 << i) != 0) == varied)
            .map(|i| inputs[i].clone())
            .collect()
    };
    let names: Vec<String> = crate::model::check(file)
        .model
        .states
        .iter()
        .map(|s| s.name.clone())
        .collect();
    // Each state and each pair in a copy of the file reduced to it, holding
    // only the held inputs it uses: a state that uses none of them is then
    // the same lowered state as with every input varied, and the cache
    // answers for it instead of analysing it again.
    let mut tasks: Vec<(usize, Vec<usize>)> = Vec::new();
    for k in 0..masks.len() {
        tasks.extend((0..names.len()).map(|i| (k, vec![i])));
        for i in 0..names.len() {
            tasks.extend((i + 1..names.len()).map(|j| (k, vec![i, j])));
        }
    }
    let done = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<Cell> = crate::analysis::file::in_parallel(tasks.len(), |t| {
        let (k, states) = &tasks[t];
        let these: Vec<&str> = states.iter().map(|&i| names[i].as_str()).collect();
        let held: Vec<String> = pick(masks[*k], false)
            .into_iter()
            .filter(|u| these.iter().any(|s| rewrite::state_uses(file, s, u)))
            .collect();
        let changed = rewrite::held(&rewrite::reduced(file, &these), &held);
        let r = match (&changed, &these[..]) {
            (Ok(f), [a]) => Cell::State(runner.state(f, a)),
            (Err(why), [a]) => Cell::State(StateCell::not_analysed(a, why.clone())),
            (Ok(f), [a, b]) => Cell::Pair(runner.pair(f, a, b)),
            (Err(why), [a, b]) => Cell::Pair(PairCell::not_analysed(
                [a.to_string(), b.to_string()],
                why.clone(),
            )),
            _ => unreachable!("a task is a state or a pair"),
        };
        let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        (runner.progress)(d, tasks.len());
        r
    });
    let mut verdicts: Vec<Verdicts> = masks.iter().map(|_| Verdicts::default()).collect();
    for ((k, _), r) in tasks.iter().zip(results) {
        match r {
            Cell::State(s) => verdicts[*k].states.push(s),
            Cell::Pair(p) => verdicts[*k].pairs.push(p),
        }
    }
    let cells: Vec<Excitation> = masks
        .iter()
        .zip(verdicts)
        .map(|(&mask, v)| Excitation {
            varied: pick(mask, true),
            held: pick(mask, false),
            outcome: Outcome::Analysed(v),
        })
        .collect();
    let base = cells[0].outcome.verdicts().cloned().unwrap_or_default();
    let states = base
        .states
        .iter()
        .map(|s| {
            let class = s.definite();
            let keeps = |c: &Excitation| {
                c.outcome
                    .verdicts()
                    .and_then(|v| v.state(&s.name))
                    .map(|cell| cell.definite())
            };
            let (minimal, undecided) = minimal_sets(&cells, |c| match (class, keeps(c)) {
                (None, _) => None,
                (Some(k), Some(Some(got))) => Some(got == k),
                _ => None,
            });
            StateNeeds {
                state: s.name.clone(),
                class: s.class,
                minimal,
                undecided,
            }
        })
        .collect();
    let pairs = base
        .pairs
        .iter()
        .map(|p| {
            let [a, b] = &p.states;
            let distinguishable = p.verdict == Some(PairVerdict::Distinguishable);
            let verdict_in = |c: &Excitation| {
                c.outcome
                    .verdicts()
                    .and_then(|v| v.pair(a, b))
                    .and_then(|cell| cell.definite().cloned())
            };
            let (sets, undecided) = minimal_sets(&cells, |c| {
                if !distinguishable {
                    return Some(false);
                }
                verdict_in(c).map(|v| v == PairVerdict::Distinguishable)
            });
            let minimal = sets
                .into_iter()
                .map(|set| {
                    let witness = cells
                        .iter()
                        .find(|c| c.varied == set)
                        .and_then(|c| c.outcome.verdicts())
                        .and_then(|v| v.pair(a, b))
                        .and_then(|cell| cell.witness.clone());
                    (set, witness)
                })
                .collect();
            PairNeeds {
                states: p.states.clone(),
                verdict: p.verdict.clone(),
                minimal,
                undecided,
            }
        })
        .collect();
    Ok(ExcitationStudy {
        inputs,
        cells,
        states,
        pairs,
        cache: runner.stats(),
    })
}

/// The verdict of one task: a state's or a pair's.
enum Cell {
    State(StateCell),
    Pair(PairCell),
}

/// The minimal varied sets among those where `keeps` is `Some(true)`, and
/// the sets where it is `None` (undecided: a smaller set may hide there).
fn minimal_sets(
    cells: &[Excitation],
    keeps: impl Fn(&Excitation) -> Option<bool>,
) -> (Vec<Vec<String>>, Vec<Vec<String>>) {
    let kept: Vec<&Vec<String>> = cells
        .iter()
        .filter(|c| keeps(c) == Some(true))
        .map(|c| &c.varied)
        .collect();
    let subset =
        |a: &Vec<String>, b: &Vec<String>| a.len() < b.len() && a.iter().all(|x| b.contains(x));
    let mut minimal: Vec<Vec<String>> = kept
        .iter()
        .filter(|set| !kept.iter().any(|other| subset(other, set)))
        .map(|s| (*s).clone())
        .collect();
    minimal.sort_by_key(|s| s.len());
    let undecided = cells
        .iter()
        .filter(|c| keeps(c).is_none())
        .map(|c| c.varied.clone())
        .collect();
    (minimal, undecided)
}
