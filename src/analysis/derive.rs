//! Pairs by classes: a file's states are sorted into classes of congruent
//! states (`verdict::classes`: an exactly verified affine isometry of
//! their parameters, both ways), and only the pairs that no congruence
//! covers are decided; the others are derived.
//!
//! 1. Candidates: states of the same shape (`signature`) are compared
//!    with the first of them still unplaced; a pair decided
//!    indistinguishable gives a candidate map from the values at which one
//!    reproduced the other, and the state joins the class only when the
//!    map is verified. Rounds repeat on the rest.
//! 2. Every pair of two classes' representatives is decided, with every
//!    state.
//! 3. Every other pair is derived: inside a class from the composed map
//!    (verified again, exactly), across classes from the representatives'
//!    decided pair (an exact, decided verdict only). A pair that cannot be
//!    derived is decided as before.

use crate::algebra::Budget;
use crate::algebra::QPoly;
use crate::analysis::note::Note;
use crate::analysis::parallel::in_parallel;
use crate::analysis::progress::{self, Event, Progress};
use crate::analysis::report::{
    Derivation, FileReport, PairExplanation, PairReport, PairVerdict, StateReport, WitnessReason,
};
use crate::analysis::verdict::classes::{congruent_with, eligible, identity, signature, ParamMap};
use crate::model::{Model, StateModel};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A class: its members with the verified map from the representative
/// (the first member, with the identity) to each.
struct Class {
    members: Vec<(usize, ParamMap)>,
}

/// What the steps share: the model, the budget, each eligible state's
/// explicit outputs.
struct Shared<'a> {
    model: &'a Model,
    budget: &'a Budget,
    outputs: &'a [Option<Vec<(QPoly, QPoly)>>],
}

impl Shared<'_> {
    /// Whether `map` makes states i and j congruent (false when either is
    /// not eligible or a limit stopped the check).
    fn congruent(&self, i: usize, j: usize, map: &ParamMap) -> bool {
        let states = &self.model.states;
        match (&self.outputs[i], &self.outputs[j]) {
            (Some(gi), Some(gj)) => congruent_with(
                (&states[i], gi),
                (&states[j], gj),
                map,
                &self.budget.restart_task(),
            )
            .unwrap_or(false),
            _ => false,
        }
    }
}

/// The index of pair (i, j), i < j, in the file's order of pairs.
fn index(n: usize, i: usize, j: usize) -> usize {
    i * n - i * (i + 1) / 2 + (j - i - 1)
}

/// Events around each task, counted over the whole file.
struct Events<'a> {
    model: &'a Model,
    progress: &'a Progress,
    done: AtomicUsize,
    total: usize,
}

impl Events<'_> {
    fn run<T>(&self, task: progress::Task<'_>, f: impl FnOnce() -> T) -> T {
        let so_far = self.done.load(Ordering::Relaxed);
        self.progress.event(Event::Started {
            task,
            done: so_far,
            total: self.total,
        });
        let r = f();
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        self.progress.event(Event::Finished {
            task,
            done,
            total: self.total,
        });
        r
    }
    fn pair<T>(&self, i: usize, j: usize, f: impl FnOnce() -> T) -> T {
        let name = |k: usize| self.model.states[k].name.as_str();
        self.run(progress::Task::Pair(name(i), name(j)), f)
    }
}

/// Every state and every pair through `state` and `pair` (independent
/// tasks, run on all cores), the pairs that congruences cover derived.
pub(crate) fn analyze_by_classes(
    model: &Model,
    progress: &Progress,
    budget: &Budget,
    state: impl Fn(&StateModel) -> StateReport + Sync,
    pair: impl Fn(&StateModel, &StateModel) -> PairReport + Sync,
) -> FileReport {
    let states = &model.states;
    let n = states.len();
    let npairs = n * n.saturating_sub(1) / 2;
    let events = Events {
        model,
        progress,
        done: AtomicUsize::new(0),
        total: n + npairs,
    };
    let mut decided: Vec<Option<PairReport>> = (0..npairs).map(|_| None).collect();
    let outputs: Vec<Option<Vec<(QPoly, QPoly)>>> =
        in_parallel(n, |i| eligible(model, &states[i], &budget.restart_task()));
    let signatures: Vec<Option<String>> = (0..n)
        .map(|i| outputs[i].as_ref().map(|g| signature(&states[i], g)))
        .collect();
    let shared = Shared {
        model,
        budget,
        outputs: &outputs,
    };
    let (classes, class_of) = sort_into_classes(&shared, &signatures, &events, &pair, &mut decided);
    // 2. The representatives' pairs and every state, longest first.
    let reps: Vec<usize> = classes.iter().map(|c| c.members[0].0).collect();
    let mut tasks: Vec<(usize, usize)> = Vec::new();
    for (a, &i) in reps.iter().enumerate() {
        for &j in &reps[a + 1..] {
            let (i, j) = (i.min(j), i.max(j));
            if decided[index(n, i, j)].is_none() {
                tasks.push((i, j));
            }
        }
    }
    let size: Vec<usize> = states.iter().map(estimated_cost).collect();
    let mut all: Vec<Option<(usize, usize)>> = tasks.into_iter().map(Some).collect();
    all.extend((0..n).map(|_| None));
    let cost = |t: usize| match all[t] {
        Some((i, j)) => size[i] + size[j],
        None => size[t - (all.len() - n)],
    };
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.sort_by_key(|&t| std::cmp::Reverse(cost(t)));
    enum Done {
        State(StateReport),
        Pair(PairReport),
    }
    let results = in_parallel(order.len(), |k| {
        let t = order[k];
        match all[t] {
            Some((i, j)) => Done::Pair(events.pair(i, j, || pair(&states[i], &states[j]))),
            None => {
                let s = &states[t - (all.len() - n)];
                Done::State(events.run(progress::Task::State(&s.name), || state(s)))
            }
        }
    });
    let mut state_reports: Vec<Option<StateReport>> = (0..n).map(|_| None).collect();
    for (k, r) in results.into_iter().enumerate() {
        let t = order[k];
        match (r, all[t]) {
            (Done::Pair(p), Some((i, j))) => decided[index(n, i, j)] = Some(p),
            (Done::State(s), None) => state_reports[t - (all.len() - n)] = Some(s),
            _ => unreachable!("a task's result is of its kind"),
        }
    }
    // 3. Every other pair, derived where a congruence covers it.
    let open: Vec<(usize, usize)> = (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .filter(|&(i, j)| decided[index(n, i, j)].is_none())
        .collect();
    let source = |i: usize, j: usize| decided[index(n, i.min(j), i.max(j))].as_ref();
    let derived = in_parallel(open.len(), |k| {
        let (i, j) = open[k];
        let d = derive(&shared, &classes, &class_of, i, j, &source)?;
        Some(events.pair(i, j, || d))
    });
    let undecided: Vec<(usize, usize)> = open
        .iter()
        .zip(&derived)
        .filter(|(_, d)| d.is_none())
        .map(|(&t, _)| t)
        .collect();
    for (&(i, j), d) in open.iter().zip(derived) {
        decided[index(n, i, j)] = d;
    }
    let late = in_parallel(undecided.len(), |k| {
        let (i, j) = undecided[k];
        events.pair(i, j, || pair(&states[i], &states[j]))
    });
    for (&(i, j), r) in undecided.iter().zip(late) {
        decided[index(n, i, j)] = Some(r);
    }
    FileReport {
        states: state_reports
            .into_iter()
            .map(|s| s.expect("every state ran"))
            .collect(),
        pairs: decided
            .into_iter()
            .map(|p| p.expect("every pair ran"))
            .collect(),
    }
}

/// Step 1: the classes, each state in one (a state that is not eligible,
/// or joins none, is the representative of its own), with the pairs
/// decided on the way.
fn sort_into_classes(
    shared: &Shared,
    signatures: &[Option<String>],
    events: &Events,
    pair: &(impl Fn(&StateModel, &StateModel) -> PairReport + Sync),
    decided: &mut [Option<PairReport>],
) -> (Vec<Class>, Vec<usize>) {
    let states = &shared.model.states;
    let n = states.len();
    let mut classes: Vec<Class> = Vec::new();
    let mut class_of = vec![usize::MAX; n];
    let mut groups: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (i, s) in signatures.iter().enumerate() {
        match s {
            Some(sig) => groups.entry(sig.as_str()).or_default().push(i),
            None => {
                class_of[i] = classes.len();
                classes.push(Class {
                    members: vec![(i, identity(&states[i]))],
                });
            }
        }
    }
    let mut pending: Vec<Vec<usize>> = groups.into_values().collect();
    while pending.iter().any(|g| !g.is_empty()) {
        // One round: the first of each group against the rest of it.
        let mut tasks: Vec<(usize, usize, usize)> = Vec::new();
        for g in pending.iter_mut().filter(|g| !g.is_empty()) {
            let first = g.remove(0);
            class_of[first] = classes.len();
            classes.push(Class {
                members: vec![(first, identity(&states[first]))],
            });
            tasks.extend(g.iter().map(|&i| (class_of[first], first, i)));
        }
        let results = in_parallel(tasks.len(), |k| {
            let (_, r, i) = tasks[k];
            let report = events.pair(r, i, || pair(&states[r], &states[i]));
            let map = (report.verdict == PairVerdict::Indistinguishable)
                .then_some(report.correspondence.as_ref())
                .flatten()
                .and_then(|c| ParamMap::candidate(&states[r], &states[i], c))
                .filter(|m| shared.congruent(r, i, m));
            (report, map)
        });
        for (&(c, r, i), (report, map)) in tasks.iter().zip(results) {
            decided[index(n, r, i)] = Some(report);
            if let Some(map) = map {
                class_of[i] = c;
                classes[c].members.push((i, map));
                for g in pending.iter_mut() {
                    g.retain(|&k| k != i);
                }
            }
        }
    }
    (classes, class_of)
}

/// The report of pair (i, j) derived from the classes, or `None` where no
/// verified congruence covers it.
fn derive<'a>(
    shared: &Shared,
    classes: &[Class],
    class_of: &[usize],
    i: usize,
    j: usize,
    source: &impl Fn(usize, usize) -> Option<&'a PairReport>,
) -> Option<PairReport> {
    let states = &shared.model.states;
    let (si, sj) = (&states[i], &states[j]);
    let map_of = |k: usize| {
        classes[class_of[k]]
            .members
            .iter()
            .find(|(m, _)| *m == k)
            .map(|(_, map)| map)
    };
    let (ci, cj) = (class_of[i], class_of[j]);
    let (ri, rj) = (classes[ci].members[0].0, classes[cj].members[0].0);
    if ci == cj {
        // Inside a class: rep → i inverted, then rep → j, verified again.
        let map = map_of(i)?.inverse().then(map_of(j)?)?;
        if !shared.congruent(i, j, &map) {
            return None;
        }
        let text = map.text(si, sj);
        let rep = &states[ri].name;
        return Some(PairReport {
            states: [si.name.clone(), sj.name.clone()],
            verdict: PairVerdict::Indistinguishable,
            witness: Some(format!("{} reproduces {} with {text}", sj.name, si.name)),
            exact: true,
            generic_point_verified: None,
            order_limits: Vec::new(),
            notes: vec![Note::text(format!(
                "{} and {} are congruent (both are congruent to {rep}): {text}, verified exactly over both regions, so each reproduces the other at every point",
                si.name, sj.name
            ))],
            internal_error: None,
            explanation: None,
            correspondence: None,
            derived_from: Some(Derivation {
                pairs: vec![[rep.clone(), si.name.clone()], [rep.clone(), sj.name.clone()]],
                maps: vec![format!("{}: {text}", sj.name)],
            }),
        });
    }
    let src = source(ri, rj)?;
    if src.verdict == PairVerdict::Inconclusive || !src.exact || src.internal_error.is_some() {
        return None;
    }
    let rename = |name: &str| {
        if name == states[ri].name {
            si.name.clone()
        } else if name == states[rj].name {
            sj.name.clone()
        } else {
            name.to_string()
        }
    };
    let verdict = match &src.verdict {
        PairVerdict::Nested { special, general } => PairVerdict::Nested {
            special: rename(special),
            general: rename(general),
        },
        v => v.clone(),
    };
    let mut maps = Vec::new();
    for (k, r) in [(i, ri), (j, rj)] {
        if k != r {
            maps.push(format!(
                "{} is congruent to {}: {}",
                states[k].name,
                states[r].name,
                map_of(k)?.text(&states[r], &states[k])
            ));
        }
    }
    let [a, b] = &src.states;
    let witness = src
        .witness
        .as_ref()
        .map(|w| format!("as for {a} and {b}: {w}"));
    // The derivation of the source's witness names the source's states;
    // the derived pair states only the witness it rests on.
    let explanation = match (&verdict, &witness) {
        (PairVerdict::Distinguishable, Some(w)) => Some(PairExplanation {
            witness: w.clone(),
            fixed: None,
            unknown: None,
            reason: WitnessReason::Known,
        }),
        _ => None,
    };
    Some(PairReport {
        states: [si.name.clone(), sj.name.clone()],
        verdict,
        witness,
        explanation,
        exact: true,
        generic_point_verified: src.generic_point_verified,
        order_limits: Vec::new(),
        notes: vec![Note::text(format!(
            "derived from the pair {a}, {b}: {}; a verdict carries over between congruent states",
            maps.join("; ")
        ))],
        internal_error: None,
        correspondence: None,
        derived_from: Some(Derivation {
            pairs: vec![src.states.clone()],
            maps,
        }),
    })
}

/// A rough measure of the work a state's analysis takes: the terms of its
/// equations and assumptions, each weighted by its number of variables.
fn estimated_cost(state: &StateModel) -> usize {
    let polys = state
        .equations
        .iter()
        .map(|e| &e.poly)
        .chain(state.assumptions.iter().map(|a| &a.poly));
    polys.map(|p| p.len() * p.vars().len().max(1)).sum()
}
