//! The analysis: input-output forms, Taylor coefficients, identifiability
//! and distinguishability verdicts, and the per-state cache.
//! Depends on `model` and `algebra`; knows nothing of LSP or terminals.

pub mod report;

// The input-output form y = G(p, u) and its Taylor coefficients, with
// their helpers: the trig normal form, small polynomial matrices, and the
// printing of values as `.contact` expressions.
pub mod derivation;
pub mod expr_text;
pub mod io_form;
pub mod poly_matrix;
pub mod taylor;
pub mod trig_form;

// Deciding: generic points, the identity system, the verdicts, the cache
// and the export to other computer algebra systems.
pub mod cache;
pub mod distinguish;
pub mod export;
pub mod generic;
pub mod identifiability;
pub mod identity;
pub mod implicit;
pub mod maps;
pub mod render;
pub mod taylor_table;
pub mod witness;
pub mod zero_dim;

pub use report::*;

use crate::algebra::Budget;
use crate::model::Model;

/// Options of one analysis run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Seed of the generator of generic points (fixed by default).
    pub seed: u64,
    /// Budget for each state and each pair.
    pub budget: Budget,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            seed: 0x00C0_FFEE,
            budget: Budget::with_time(std::time::Duration::from_secs(10)),
        }
    }
}

/// A budget whose clock starts now: the time limit applies to each state
/// and each pair separately; limits and the cancel flag are shared.
pub fn fresh_budget(b: &Budget) -> Budget {
    let mut b = b.clone();
    if let Some(limit) = b.time_limit {
        b.deadline = Some(std::time::Instant::now() + limit);
    }
    b
}

/// Analyses every state and every pair of states of a model.
pub fn analyze(model: &Model, options: &Options) -> FileReport {
    let states = model
        .states
        .iter()
        .map(|s| identifiability::state_report(model, s, options))
        .collect();
    let mut pairs = Vec::new();
    for i in 0..model.states.len() {
        for j in i + 1..model.states.len() {
            pairs.push(distinguish::pair_report(
                model,
                &model.states[i],
                &model.states[j],
                options,
            ));
        }
    }
    FileReport { states, pairs }
}

/// As `analyze`, reusing and filling `cache`: only states whose lowered
/// form changed (and their pairs) are recomputed.
pub fn analyze_cached(model: &Model, options: &Options, cache: &cache::Cache) -> FileReport {
    cache.analyze(model, options)
}
