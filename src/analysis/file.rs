//! The analysis of a whole file: every state and every pair, in parallel,
//! the file's time limit shared.

use crate::analysis::options::Options;
use crate::analysis::progress::Progress;
use crate::analysis::report::{FileReport, PairReport, StateReport};
use crate::model::Model;
use {crate::analysis::guard, crate::analysis::verdict::quick};

/// Analyses every state and every pair of states of a model (a file: the
/// file's time limit starts now).
pub fn analyze(model: &Model, options: &Options) -> FileReport {
    let options = &Options {
        budget: options.budget.restart_file(),
        ..options.clone()
    };
    let prints = quick::Prints::of(model, &options.budget);
    analyze_with(
        model,
        &options.progress,
        &options.budget,
        |s| guard::state_report(model, s, options),
        |a, b| {
            quick::pair_report_with(&prints, model, a, b)
                .unwrap_or_else(|| guard::pair_report(model, a, b, options))
        },
    )
}

/// Every state and every pair through `state` and `pair`, which are
/// independent (each draws its own generic points from its own seed), so
/// they run on all cores; pairs that congruent states cover are derived
/// (`derive`). The report keeps the file's order; `progress` hears of each
/// task as it starts and finishes.
pub(crate) fn analyze_with(
    model: &Model,
    progress: &Progress,
    budget: &crate::algebra::Budget,
    state: impl Fn(&crate::model::StateModel) -> StateReport + Sync,
    pair: impl Fn(&crate::model::StateModel, &crate::model::StateModel) -> PairReport + Sync,
) -> FileReport {
    crate::analysis::derive::analyze_by_classes(model, progress, budget, state, pair)
}

pub use crate::analysis::parallel::in_parallel;
