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
pub mod genericity;
pub mod guard;
pub mod identifiability;
pub mod identity;
pub mod implicit;
pub mod implied;
pub mod maps;
pub mod proportional;
pub mod quick;
pub mod regions;
pub mod render;
pub mod symmetry;
pub mod symmetry_check;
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
            budget: Budget::analysis(DEFAULT_TIMEOUT, DEFAULT_FILE_TIMEOUT),
        }
    }
}

/// The default time limit of each state and each pair.
pub const DEFAULT_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(10);

/// The default time limit of a whole file: generous, it only stops a file
/// of very many states or pairs.
pub const DEFAULT_FILE_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(60);

/// A budget whose clock starts now: the time limit applies to each state
/// and each pair separately; the file's deadline, the limits and the
/// cancel flag are shared.
pub fn fresh_budget(b: &Budget) -> Budget {
    b.restart_task()
}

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
        |s| guard::state_report(model, s, options),
        |a, b| quick::pair_with(&prints, model, a, b, options),
    )
}

/// One task of a file's analysis.
enum Task {
    State(usize),
    Pair(usize, usize),
}

/// Every state and every pair through `state` and `pair`, which are
/// independent (each draws its own generic points from its own seed), so
/// they run on all cores; the report keeps the file's order.
pub(crate) fn analyze_with(
    model: &Model,
    state: impl Fn(&crate::model::StateModel) -> StateReport + Sync,
    pair: impl Fn(&crate::model::StateModel, &crate::model::StateModel) -> PairReport + Sync,
) -> FileReport {
    let n = model.states.len();
    let mut tasks: Vec<Task> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            tasks.push(Task::Pair(i, j));
        }
    }
    tasks.extend((0..n).map(Task::State));
    // Longest first shortens the critical path on few cores. A state's
    // size stands in for its cost; a pair costs about both its states.
    let size: Vec<usize> = model.states.iter().map(estimated_cost).collect();
    let cost = |t: &Task| match *t {
        Task::State(i) => size[i],
        Task::Pair(i, j) => size[i] + size[j],
    };
    let mut order: Vec<usize> = (0..tasks.len()).collect();
    order.sort_by_key(|&t| std::cmp::Reverse(cost(&tasks[t])));
    enum Done {
        State(StateReport),
        Pair(PairReport),
    }
    let mut results: Vec<Option<Done>> = in_parallel(tasks.len(), |k| match tasks[order[k]] {
        Task::State(i) => Done::State(state(&model.states[i])),
        Task::Pair(i, j) => Done::Pair(pair(&model.states[i], &model.states[j])),
    })
    .into_iter()
    .map(Some)
    .collect();
    // Back to the file's order: pairs, then states.
    let mut by_task: Vec<Option<Done>> = (0..tasks.len()).map(|_| None).collect();
    for (k, &t) in order.iter().enumerate() {
        by_task[t] = results[k].take();
    }
    let results = by_task.into_iter().map(|r| r.expect("every task ran"));
    let mut report = FileReport {
        states: Vec::with_capacity(n),
        pairs: Vec::new(),
    };
    for r in results {
        match r {
            Done::State(s) => report.states.push(s),
            Done::Pair(p) => report.pairs.push(p),
        }
    }
    report
}

/// A rough measure of the work a state's analysis takes: the terms of its
/// equations and assumptions, each weighted by its number of variables.
fn estimated_cost(state: &crate::model::StateModel) -> usize {
    let polys = state
        .equations
        .iter()
        .map(|e| &e.poly)
        .chain(state.assumptions.iter().map(|a| &a.poly));
    polys.map(|p| p.len() * p.vars().len().max(1)).sum()
}

/// `task(0..n)` on up to as many threads as there are cores, results in
/// task order.
fn in_parallel<T: Send>(n: usize, task: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |c| c.get())
        .min(n);
    if threads <= 1 {
        return (0..n).map(task).collect();
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut slots: Vec<Option<T>> = (0..n).map(|_| None).collect();
    let done = std::sync::Mutex::new(&mut slots);
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| loop {
                let t = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if t >= n {
                    break;
                }
                let r = task(t);
                done.lock().unwrap()[t] = Some(r);
            });
        }
    });
    slots
        .into_iter()
        .map(|r| r.expect("every task ran"))
        .collect()
}

/// As `analyze`, reusing and filling `cache`: only states whose lowered
/// form changed (and their pairs) are recomputed.
pub fn analyze_cached(model: &Model, options: &Options, cache: &cache::Cache) -> FileReport {
    cache.analyze(model, options)
}
