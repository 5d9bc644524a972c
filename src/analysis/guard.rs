//! Panics never escape the analysis: each state and each pair runs under
//! `catch_unwind`, and a panic (a bug) becomes a report marked with
//! `internal_error`, so the rest of the file is still analysed and the
//! edge reports an `internal-error` diagnostic.

use crate::analysis::note::Note;
use crate::analysis::present::pair_report;
use crate::analysis::present::state_report;
use crate::analysis::report::{Identifiability, PairReport, ParamReport, StateReport};
use crate::analysis::{Options, TaylorTable};
use crate::model::{Model, StateModel};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// `present::state_report` with panics caught.
pub fn state_report(model: &Model, state: &StateModel, options: &Options) -> StateReport {
    // Unwind safety: a panicking task's partial results are dropped, and
    // what it shares (the model, the budget's flags) is only read.
    let run = AssertUnwindSafe(|| {
        test_hook::maybe_panic(&[state.name.as_str()]);
        state_report::state_report(model, state, options)
    });
    catch_unwind(run).unwrap_or_else(|payload| failed_state(state, panic_message(&*payload)))
}

/// `present::pair_report` with panics caught.
pub fn pair_report(model: &Model, a: &StateModel, b: &StateModel, options: &Options) -> PairReport {
    let run = AssertUnwindSafe(|| {
        test_hook::maybe_panic(&[a.name.as_str(), b.name.as_str()]);
        pair_report::pair_report(model, a, b, options)
    });
    catch_unwind(run).unwrap_or_else(|payload| failed_pair(a, b, panic_message(&*payload)))
}

/// The text of a panic's payload (`panic!` gives a `&str` or a `String`).
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    }
}

fn failed_state(state: &StateModel, message: String) -> StateReport {
    StateReport {
        name: state.name.clone(),
        identifiability: Identifiability::Inconclusive,
        solutions: None,
        params: state
            .params
            .iter()
            .map(|p| ParamReport {
                name: p.name.clone(),
                identifiability: Identifiability::Inconclusive,
                values: None,
                images: Vec::new(),
            })
            .collect(),
        exact: false,
        generic_point_verified: None,
        taylor: TaylorTable::default(),
        forms: Vec::new(),
        solution_maps: Vec::new(),
        combinations: Vec::new(),
        symmetries: Vec::new(),
        suggestion: None,
        parts: None,
        notes: vec![Note::Internal(message.clone())],
        internal_error: Some(message),
        explanation: None,
    }
}

fn failed_pair(a: &StateModel, b: &StateModel, message: String) -> PairReport {
    let notes = vec![Note::Internal(message.clone())];
    PairReport {
        order_limits: Vec::new(),
        internal_error: Some(message),
        ..PairReport::inconclusive([a.name.clone(), b.name.clone()], notes)
    }
}

/// A way for tests to reach the catch path through the real binary: in
/// debug builds only, `CONTACT_LINT_TEST_PANIC=name` makes the analysis
/// of state `name` panic, and `a,b` that of the pair (a, b).
mod test_hook {
    #[cfg(debug_assertions)]
    pub fn maybe_panic(names: &[&str]) {
        if let Ok(target) = std::env::var("CONTACT_LINT_TEST_PANIC") {
            if target.split(',').eq(names.iter().copied()) {
                panic!("forced by CONTACT_LINT_TEST_PANIC={target}");
            }
        }
    }

    #[cfg(not(debug_assertions))]
    pub fn maybe_panic(_: &[&str]) {}
}
