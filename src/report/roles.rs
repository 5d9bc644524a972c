//! The roles table of `report --studies`: every split of the file's
//! sensors into inputs and outputs with each state's class and each pair's
//! verdict, from `study::roles` (the data `study roles --format json`
//! prints), in the study's order (the splits that make every state global
//! and every pair distinguishable first), the file's own split marked.
//! Plain rows of text, rendered by `markdown.rs` and `html.rs`.

use crate::analysis::{Identifiability, Options, PairVerdict};
use crate::diagnostics::Collected;
use crate::study::{self, Outcome, PairCell, RolesStudy, Runner, StateCell, Verdicts};

/// The table of one file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RolesTable {
    pub sensors: Vec<String>,
    /// The state and pair columns (after inputs and outputs).
    pub columns: Vec<String>,
    pub rows: Vec<RolesRow>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RolesRow {
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    /// The file's own split.
    pub own: bool,
    /// Every state global and every pair distinguishable.
    pub ideal: bool,
    /// One text per column, or why the split has none.
    pub cells: Result<Vec<String>, String>,
}

/// The roles study of a file, or why it could not run.
pub type RolesSection = Result<RolesTable, String>;

/// The roles study of one checked file (`report --studies`), with
/// `options`' seed and limits, or why there is none.
pub fn section(c: &Collected, options: &Options) -> RolesSection {
    if !c.parse.errors.is_empty() || c.report.is_none() {
        return Err("the file has errors that stop its analysis".into());
    }
    let quiet = |_: usize, _: usize| {};
    let runner = Runner::new(options, &quiet);
    study::roles(&c.parse.file, &runner)
        .map(|s| table(&s))
        .map_err(|e| e.to_string())
}

pub fn table(study: &RolesStudy) -> RolesTable {
    // The columns: the states and pairs of the first analysed split (the
    // same names in every split: a split changes roles, not states).
    let base = study
        .own()
        .and_then(|s| s.outcome.verdicts())
        .or_else(|| study.splits.iter().find_map(|s| s.outcome.verdicts()));
    let (states, pairs): (Vec<String>, Vec<[String; 2]>) =
        base.map_or_else(Default::default, |v| {
            (
                v.states.iter().map(|s| s.name.clone()).collect(),
                v.pairs.iter().map(|p| p.states.clone()).collect(),
            )
        });
    let mut columns = states.clone();
    columns.extend(pairs.iter().map(|[a, b]| format!("{a} / {b}")));
    let rows = study
        .splits
        .iter()
        .map(|s| RolesRow {
            inputs: s.inputs.clone(),
            outputs: s.outputs.clone(),
            own: s.own,
            ideal: s.outcome.verdicts().is_some_and(Verdicts::ideal),
            cells: match &s.outcome {
                Outcome::Analysed(v) => Ok(states
                    .iter()
                    .map(|n| v.state(n).map_or("not analysed".into(), state_text))
                    .chain(
                        pairs
                            .iter()
                            .map(|[a, b]| v.pair(a, b).map_or("not analysed".into(), pair_text)),
                    )
                    .collect()),
                Outcome::NotAdmissible(why) => Err(format!("not admissible: {why}")),
                Outcome::Skipped(why) => Err(format!("skipped: {why}")),
            },
        })
        .collect();
    RolesTable {
        sensors: study.sensors.clone(),
        columns,
        rows,
    }
}

fn state_text(s: &StateCell) -> String {
    match (s.class, s.solutions) {
        (Some(Identifiability::Local), Some(n)) => format!("local ({n})"),
        (Some(c), _) => c.as_str().to_string(),
        (None, _) => "not analysed".into(),
    }
}

fn pair_text(p: &PairCell) -> String {
    match &p.verdict {
        Some(PairVerdict::Nested { special, .. }) => format!("nested ({special} special)"),
        Some(v) => v.as_str().to_string(),
        None => "not analysed".into(),
    }
}
