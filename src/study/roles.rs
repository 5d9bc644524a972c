//! `study roles`: every split of the declared sensors into inputs and
//! outputs, each lowered and analysed like the file itself.
//!
//! A split is admissible when `model::check_within` reports no
//! `output-not-determined` for it: the rule's own test (each output used by
//! every state's constraints, their Jacobian in the outputs of full rank),
//! not a second one. A sensor the file uses under `sin`/`cos` is an angle
//! input in one split and an angle output (its cosine and sine) in another,
//! both as the lowering makes them; where it is also used algebraically it
//! cannot be an output, and the lowering's `unsupported-expression` skips
//! that split with its message.
//!
//! The splits share the cache, but within one roles study it cannot hit:
//! a sensor a state does not use must be an input in every admissible
//! split (as an output that state would not determine it), so two
//! admissible splits differ in the role of a sensor each state uses, and
//! every state's lowered system differs between them. The cache answers
//! where a lowered state recurs: the excitation study's states untouched
//! by a held input, a runner used for several studies.

use super::result::{Outcome, RolesStudy, Split};
use super::rewrite;
use super::run::Runner;
use crate::syntax::ast::{File, NameListKind};

/// More sensors than this make too many splits (2^n - 2) to analyse.
pub const MAX_SENSORS: usize = 12;

/// Why a study cannot start.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StudyError {
    TooMany {
        what: &'static str,
        count: usize,
        max: usize,
    },
    Nothing(String),
}

impl std::fmt::Display for StudyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StudyError::TooMany { what, count, max } => {
                write!(f, "{count} {what}: a study takes at most {max}")
            }
            StudyError::Nothing(why) => f.write_str(why),
        }
    }
}

/// The splits of `file`'s sensors, analysed.
pub fn roles(file: &File, runner: &Runner) -> Result<RolesStudy, StudyError> {
    let sensors = rewrite::declared(file, NameListKind::Sensor);
    if sensors.len() > MAX_SENSORS {
        return Err(StudyError::TooMany {
            what: "sensors",
            count: sensors.len(),
            max: MAX_SENSORS,
        });
    }
    if sensors.len() < 2 {
        return Err(StudyError::Nothing(
            "a split needs at least two sensors (one input, one output)".into(),
        ));
    }
    let own_inputs = rewrite::declared(file, NameListKind::Input);
    let own_outputs = rewrite::declared(file, NameListKind::Output);
    let n = sensors.len();
    let total = (1usize << n) - 2;
    let done = std::sync::atomic::AtomicUsize::new(0);
    // The splits run side by side on the cores (each one's states and pairs
    // do too, `analysis::file`); the cache is shared and thread-safe.
    let mut splits: Vec<Split> = crate::analysis::file::in_parallel(total, |k| {
        let mask = k + 1;
        let is_output = |k: usize| mask & (1 << k) != 0;
        let set = |out: bool| -> Vec<String> {
            (0..n)
                .filter(|&k| is_output(k) == out)
                .map(|k| sensors[k].clone())
                .collect()
        };
        let (inputs, outputs) = (
            in_file_order(set(false), &own_inputs),
            in_file_order(set(true), &own_outputs),
        );
        let changes = (0..n)
            .filter(|&k| own_outputs.contains(&sensors[k]) != is_output(k))
            .count();
        let own = changes == 0 && own_inputs.len() + own_outputs.len() == n;
        let outcome = runner.analyse(&rewrite::with_roles(file, &inputs, &outputs));
        let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        (runner.progress)(d, total);
        Split {
            inputs,
            outputs,
            own,
            changes,
            outcome,
        }
    });
    // Ideal splits first, then the other analysed ones, then the rest.
    let rank = |s: &Split| match &s.outcome {
        Outcome::Analysed(v) if v.ideal() => 0,
        Outcome::Analysed(_) => 1,
        _ => 2,
    };
    splits.sort_by_key(|s| rank(s));
    Ok(RolesStudy {
        sensors,
        splits,
        cache: runner.stats(),
    })
}

/// `names` with those the file lists (in `order`) first, in its order, so
/// the file's own split keeps its Taylor indices.
fn in_file_order(names: Vec<String>, order: &[String]) -> Vec<String> {
    let mut out: Vec<String> = order
        .iter()
        .filter(|n| names.contains(n))
        .cloned()
        .collect();
    out.extend(names.into_iter().filter(|n| !order.contains(n)));
    out
}
