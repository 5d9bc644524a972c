//! The analysis steps the server runs in the background, as plain
//! functions (no LSP, no async): one state at a time, so results can be
//! published as they arrive, then the pairs. Every step goes through the
//! shared per-state cache and honours the cancel flag.

use crate::algebra::Budget;
use crate::analysis::{self, cache::Cache, Options, PairReport, StateReport};
use crate::model::Model;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

/// The time budget of each state and each pair.
pub const TIME_LIMIT: Duration = analysis::DEFAULT_TIMEOUT;

/// The time budget of a whole version of a document.
pub const FILE_TIME_LIMIT: Duration = analysis::DEFAULT_FILE_TIMEOUT;

/// Options whose budget starts now (for one version of a document) and
/// stops when `cancel` is set. The memory limit is the process's, shared
/// by every open document.
pub fn options(seed: u64, cancel: &Arc<AtomicBool>) -> Options {
    Options {
        seed,
        budget: Budget::analysis(TIME_LIMIT, FILE_TIME_LIMIT).cancelled_by(cancel.clone()),
        progress: Default::default(),
    }
}

/// The report of state `i` (from the cache when its lowered form was
/// analysed before).
pub fn state(model: &Model, i: usize, options: &Options, cache: &Cache) -> Option<StateReport> {
    let s = model.states.get(i)?;
    Some(cache.state(model, s, options))
}

/// Every pair of states, the pairs that congruent states cover derived
/// rather than decided again (`Cache::pairs`). A superseded version stops
/// early: each pair's budget is cancelled with it.
pub fn pairs(model: &Model, options: &Options, cache: &Cache) -> Vec<PairReport> {
    cache.pairs(model, options)
}

/// The Taylor coefficient table of state `i` through the minimum order of
/// eq. (14), for hovers when the analysis report carries none. `None` when
/// the state has no input-output form or the budget ran out.
pub fn table_at_min_order(
    model: &Model,
    i: usize,
    budget: &Budget,
) -> Option<analysis::TaylorTable> {
    use crate::analysis::{form::io_form, form::taylor};
    let state = model.states.get(i)?;
    let form = io_form::input_output_form_within(model, state, budget).ok()?;
    taylor::taylor_table(model, state, &form, None, budget).ok()
}
