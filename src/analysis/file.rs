//! The analysis of a whole file: every state and every pair, in parallel,
//! the file's time limit shared.

use crate::analysis::options::Options;
use crate::analysis::progress::{self, Event, Progress};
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
        |s| guard::state_report(model, s, options),
        |a, b| {
            quick::pair_report_with(&prints, model, a, b)
                .unwrap_or_else(|| guard::pair_report(model, a, b, options))
        },
    )
}

/// One task of a file's analysis.
#[derive(Clone, Copy)]
enum Task {
    State(usize),
    Pair(usize, usize),
}

/// Every state and every pair through `state` and `pair`, which are
/// independent (each draws its own generic points from its own seed), so
/// they run on all cores; the report keeps the file's order. `progress`
/// hears of each task as it starts and finishes.
pub(crate) fn analyze_with(
    model: &Model,
    progress: &Progress,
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
    let total = tasks.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let name = |i: usize| model.states[i].name.as_str();
    let mut results: Vec<Option<Done>> = in_parallel(total, |k| {
        let t = tasks[order[k]];
        let task = match t {
            Task::State(i) => progress::Task::State(name(i)),
            Task::Pair(i, j) => progress::Task::Pair(name(i), name(j)),
        };
        let so_far = done.load(std::sync::atomic::Ordering::Relaxed);
        progress.event(Event::Started {
            task,
            done: so_far,
            total,
        });
        let r = match t {
            Task::State(i) => Done::State(state(&model.states[i])),
            Task::Pair(i, j) => Done::Pair(pair(&model.states[i], &model.states[j])),
        };
        let done = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress.event(Event::Finished { task, done, total });
        r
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
/// task order (also the studies' way to run their changed models).
pub fn in_parallel<T: Send>(n: usize, task: impl Fn(usize) -> T + Sync) -> Vec<T> {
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
