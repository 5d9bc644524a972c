//! The design studies the editor shows (issue 20), as plain functions for
//! blocking threads (no LSP, no async): the excitation study behind the
//! hover on the `input` line, and the role changes offered as code actions
//! on an indistinguishable pair, each checked like the sign fixes (applied
//! to the text in memory and analysed again). A study is many analyses: it
//! runs under the document's cancel flag and a time budget of its own, and
//! a cell stopped by either is inconclusive, never guessed.

use super::results::{Excitation, Results, RoleFix};
use super::run;
use super::snapshot::Snapshot;
use crate::analysis::cache::Cache;
use crate::analysis::{Options, PairVerdict};
use crate::diagnostics::{Config, Diagnostic, Edit};
use crate::model::Severity;
use crate::study::{self, Runner, Split};
use crate::syntax::ast::{Item, NameList, NameListKind};
use crate::syntax::{LineIndex, Span};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// The time budget of one study of one version (each of its cells also
/// has the analysis's own per-state and per-file limits).
pub const STUDY_LIMIT: Duration = Duration::from_secs(120);

/// A stop flag set when `cancel` is (the document changed) or when `limit`
/// has passed; the watching thread ends when this is dropped.
struct Watch {
    stop: Arc<AtomicBool>,
    fired: Arc<AtomicBool>,
    done: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Watch {
    fn start(cancel: &Arc<AtomicBool>, limit: Duration) -> Watch {
        let stop = Arc::new(AtomicBool::new(false));
        let fired = Arc::new(AtomicBool::new(false));
        let done = Arc::new(AtomicBool::new(false));
        let (c, s, f, d) = (cancel.clone(), stop.clone(), fired.clone(), done.clone());
        let thread = std::thread::spawn(move || {
            let start = Instant::now();
            while !d.load(Ordering::Relaxed) {
                if c.load(Ordering::Relaxed) {
                    s.store(true, Ordering::Relaxed);
                    return;
                }
                if start.elapsed() >= limit {
                    f.store(true, Ordering::Relaxed);
                    s.store(true, Ordering::Relaxed);
                    return;
                }
                std::thread::sleep(Duration::from_millis(20));
            }
        });
        Watch {
            stop,
            fired,
            done,
            thread: Some(thread),
        }
    }

    fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

impl Drop for Watch {
    fn drop(&mut self) {
        self.done.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The excitation study of `snap`'s file under `limit`, through `cache`
/// (the server's: the budgets are the server analysis's, so its entries
/// are the same verdicts).
pub fn excitation(
    snap: &Snapshot,
    seed: u64,
    cancel: &Arc<AtomicBool>,
    cache: Arc<Cache>,
    limit: Duration,
) -> Excitation {
    if snap.model.is_none() {
        return Excitation {
            study: Err("the file has errors that stop its analysis".into()),
            stopped: None,
        };
    }
    let watch = Watch::start(cancel, limit);
    let options = run::options(seed, &watch.stop);
    let quiet = |_: usize, _: usize| {};
    let runner = Runner::sharing(&options, cache, &quiet);
    let study = study::excitation(&snap.parse.file, &runner).map_err(|e| e.to_string());
    let stopped = watch.fired.load(Ordering::Relaxed).then_some(limit);
    Excitation { study, stopped }
}

/// How many separating splits are checked per pair, fewest changes first.
const TRIES: usize = 3;

/// The role changes that separate each indistinguishable pair of
/// `results`: from the roles study, each applied to the text and analysed
/// again, kept only when the pair is then distinguishable and no error
/// appears that `before` (this version's diagnostics) did not have.
#[allow(clippy::too_many_arguments)]
pub fn role_fixes(
    snap: &Snapshot,
    results: &Results,
    before: &[Diagnostic],
    config: &Config,
    seed: u64,
    cancel: &Arc<AtomicBool>,
    cache: Arc<Cache>,
    limit: Duration,
) -> Vec<RoleFix> {
    let pairs: Vec<&[String; 2]> = results
        .pairs
        .iter()
        .filter(|p| p.verdict == PairVerdict::Indistinguishable)
        .map(|p| &p.states)
        .collect();
    let Some((input, output)) = role_lines(snap) else {
        return Vec::new();
    };
    if pairs.is_empty() {
        return Vec::new();
    }
    let watch = Watch::start(cancel, limit);
    let options = run::options(seed, &watch.stop);
    let quiet = |_: usize, _: usize| {};
    let runner = Runner::sharing(&options, cache.clone(), &quiet);
    let Ok(roles) = study::roles(&snap.parse.file, &runner) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for [a, b] in pairs {
        let separates = |s: &&Split| {
            !s.own
                && s.outcome
                    .verdicts()
                    .and_then(|v| v.pair(a, b))
                    .is_some_and(|c| c.verdict == Some(PairVerdict::Distinguishable))
        };
        // Stable: within a number of changes, the splits that make the
        // whole file ideal come first (the roles study's order).
        let mut candidates: Vec<&Split> = roles.splits.iter().filter(separates).collect();
        candidates.sort_by_key(|s| s.changes);
        for split in candidates.into_iter().take(TRIES) {
            if watch.stopped() {
                return out;
            }
            let edits = vec![
                list_edit(input, &split.inputs),
                list_edit(output, &split.outputs),
            ];
            let check = Check {
                before,
                config,
                options: &options,
                cache: &cache,
            };
            if check.separates(snap, &edits, a, b) {
                out.push(RoleFix {
                    states: [a.clone(), b.clone()],
                    title: title(input, output, split, a, b),
                    edits,
                });
                break;
            }
        }
    }
    out
}

/// The file's one `input` and one `output` statement (a role change is
/// offered only then: it rewrites exactly those two lists).
fn role_lines(snap: &Snapshot) -> Option<(&NameList, &NameList)> {
    let lists = |kind: NameListKind| -> Vec<&NameList> {
        snap.parse
            .file
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Names(n) if n.kind == kind && !n.names.is_empty() => Some(n),
                _ => None,
            })
            .collect()
    };
    match (
        &lists(NameListKind::Input)[..],
        &lists(NameListKind::Output)[..],
    ) {
        ([i], [o]) => Some((i, o)),
        _ => None,
    }
}

/// The edit that replaces the names of `list` by `names`.
fn list_edit(list: &NameList, names: &[String]) -> Edit {
    let start = list.names.first().map_or(list.span.end, |n| n.span.start);
    let end = list.names.last().map_or(list.span.end, |n| n.span.end);
    Edit {
        span: Span::new(start, end),
        new_text: names.join(", "),
    }
}

/// "Make `z` an input and `y` an output (separates A and B)".
fn title(input: &NameList, output: &NameList, split: &Split, a: &str, b: &str) -> String {
    let has = |l: &NameList, n: &String| l.names.iter().any(|i| &i.name == n);
    let moved = |names: &[String], list: &NameList, one: &str, many: &str| -> Option<String> {
        let m: Vec<String> = names
            .iter()
            .filter(|n| !has(list, n))
            .map(|n| format!("`{n}`"))
            .collect();
        match m.len() {
            0 => None,
            1 => Some(format!("{} {one}", m[0])),
            _ => Some(format!("{} {many}", m.join(", "))),
        }
    };
    let parts: Vec<String> = [
        moved(&split.inputs, input, "an input", "inputs"),
        moved(&split.outputs, output, "an output", "outputs"),
    ]
    .into_iter()
    .flatten()
    .collect();
    format!("Make {} (separates {a} and {b})", parts.join(" and "))
}

/// `text` with `edits` (disjoint) applied.
pub fn apply(text: &str, edits: &[Edit]) -> String {
    let mut sorted: Vec<&Edit> = edits.iter().collect();
    sorted.sort_by_key(|e| std::cmp::Reverse(e.span.start));
    let mut out = text.to_string();
    for e in sorted {
        out.replace_range(e.span.range(), &e.new_text);
    }
    out
}

/// The check of a role change: the edited text analysed as the server
/// would analyse it.
struct Check<'a> {
    before: &'a [Diagnostic],
    config: &'a Config,
    options: &'a Options,
    cache: &'a Cache,
}

impl Check<'_> {
    fn separates(&self, snap: &Snapshot, edits: &[Edit], a: &str, b: &str) -> bool {
        let text = apply(&snap.text, edits);
        let index = LineIndex::new(&text);
        let new = Snapshot::build(snap.version, text, index);
        let Some(model) = &new.model else {
            return false;
        };
        let options = Options {
            budget: self.options.budget.restart_file(),
            ..self.options.clone()
        };
        let mut results = Results::new(new.version);
        results.skipped = model.skipped.clone();
        results.states = (0..model.states.len())
            .filter_map(|i| run::state(model, i, &options, self.cache))
            .collect();
        results.pairs = run::pairs(model, &options, self.cache);
        results.done = true;
        let separated = results.pairs.iter().any(|p| {
            let same =
                (p.states[0] == a && p.states[1] == b) || (p.states[0] == b && p.states[1] == a);
            same && p.verdict == PairVerdict::Distinguishable
        });
        let was_error = |d: &Diagnostic| {
            self.before
                .iter()
                .any(|e| e.severity == Severity::Error && e.rule == d.rule && e.state == d.state)
        };
        let new_error = new
            .diagnostics(&results, self.config)
            .iter()
            .any(|d| d.severity == Severity::Error && !was_error(d));
        separated && !new_error
    }
}
