//! The report's one typed value, built from the same `Collected` that
//! `analyze --format json` prints, so every rendering (HTML, SVG, DOT,
//! Markdown) shows the same verdicts as the JSON.

use super::roles::RolesSection;
use crate::analysis::{
    Identifiability, PairExplanation, PairReport, PairVerdict, StateExplanation, StateReport,
    TaylorTable,
};
use crate::diagnostics::convert::indistinguishable_classes;
use crate::diagnostics::{Collected, Located, Severity};
use crate::model::{EquationKind, StateModel};
use std::time::Duration;

/// Every file of one report.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The seed of the generic points (SPEC §3).
    pub seed: u64,
    pub files: Vec<FileData>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct FileData {
    /// As the user named it.
    pub path: String,
    /// False when a file-level error kept the analysis from running.
    pub analyzed: bool,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    /// The analysed states, in source order: the matrix's rows and columns.
    pub states: Vec<StateCard>,
    /// States left out of the analysis because of errors in them.
    pub skipped: Vec<String>,
    /// One cell per ordered pair of distinct states, row by row.
    pub cells: Vec<Cell>,
    /// Groups of two or more mutually indistinguishable states (indices
    /// into `states`).
    pub classes: Vec<Vec<usize>>,
    pub diagnostics: Vec<DiagnosticLine>,
    /// Wall-clock time of the file's whole pipeline, when measured.
    pub elapsed: Option<Duration>,
    /// The roles study (`report --studies`), when asked for.
    pub roles: Option<RolesSection>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct DiagnosticLine {
    pub severity: Severity,
    pub rule: &'static str,
    pub message: String,
    pub line: u32,
}

/// Everything the report says about one state.
#[derive(Clone, Debug, PartialEq)]
pub struct StateCard {
    pub name: String,
    pub doc: Option<String>,
    /// The 1-based line of its name.
    pub line: Option<u32>,
    pub identifiability: Identifiability,
    pub solutions: Option<u64>,
    /// The counts by part of the region, where they differ.
    pub parts: Option<String>,
    pub exact: bool,
    pub generic_point_verified: Option<bool>,
    pub params: Vec<ParamRow>,
    /// Input-output forms: `(output, text, explicit)`.
    pub forms: Vec<FormRow>,
    pub solution_maps: Vec<String>,
    pub combinations: Vec<String>,
    pub symmetries: Vec<String>,
    /// A verified fix: the lines to add and the parameters they make global.
    pub suggestion: Option<(Vec<String>, Vec<String>)>,
    pub taylor: TaylorTable,
    /// The parameter-only constraints (H), as written in the file.
    pub param_constraints: Vec<String>,
    pub notes: Vec<NoteLine>,
    pub internal_error: Option<String>,
    /// How the decisive coefficients determine the parameters.
    pub explanation: Option<StateExplanation>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ParamRow {
    pub name: String,
    pub identifiability: Identifiability,
    pub values: Option<u64>,
    /// Its other values, each once (`-p1`).
    pub images: Vec<String>,
    /// The solution maps that move it.
    pub maps: Vec<String>,
    pub line: Option<u32>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct FormRow {
    pub output: String,
    pub text: String,
    pub explicit: bool,
}

/// A note with its one-line form where it has one.
#[derive(Clone, Debug, PartialEq)]
pub struct NoteLine {
    pub brief: Option<String>,
    pub text: String,
}

/// The verdict of an ordered pair as seen from the row's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CellVerdict {
    Distinguishable,
    Indistinguishable,
    /// Nested, the row's state the special one: the column reproduces it.
    Special,
    /// Nested, the row's state the general one.
    General,
    Inconclusive,
    /// The analysis has no verdict for the pair (it should always have one).
    Missing,
}

impl CellVerdict {
    /// The pair verdict as `analysis/v1` spells it.
    pub fn as_str(self) -> &'static str {
        match self {
            CellVerdict::Distinguishable => "distinguishable",
            CellVerdict::Indistinguishable => "indistinguishable",
            CellVerdict::Special | CellVerdict::General => "nested",
            CellVerdict::Inconclusive => "inconclusive",
            CellVerdict::Missing => "missing",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    pub row: usize,
    pub col: usize,
    pub verdict: CellVerdict,
    /// The witness coefficient or the parameter map.
    pub witness: Option<String>,
    /// A coefficient witness written out from the Taylor tables.
    pub witness_equation: Option<super::witness::WitnessEquation>,
    pub exact: bool,
    pub generic_point_verified: Option<bool>,
    pub notes: Vec<NoteLine>,
    /// Why the witness of a distinguishable pair cannot hold.
    pub explanation: Option<PairExplanation>,
}

impl FileData {
    pub fn cell(&self, row: usize, col: usize) -> Option<&Cell> {
        self.cells.iter().find(|c| c.row == row && c.col == col)
    }
}

/// The report of these files: `(name, collected, time taken)`.
pub fn build(files: &[(&str, &Collected, Option<Duration>)], seed: u64) -> Report {
    Report {
        seed,
        files: files
            .iter()
            .map(|(name, c, elapsed)| file_data(name, c, *elapsed))
            .collect(),
    }
}

fn file_data(path: &str, c: &Collected, elapsed: Option<Duration>) -> FileData {
    let at = Located::new(&c.text);
    let model = &c.checked.model;
    let empty = Default::default();
    let report = c.report.as_ref().unwrap_or(&empty);
    let states: Vec<StateCard> = report
        .states
        .iter()
        .map(|s| card(s, model.states.iter().find(|m| m.name == s.name), &at))
        .collect();
    let index = |name: &str| states.iter().position(|s| s.name == name);
    let mut cells = Vec::new();
    for row in 0..states.len() {
        for col in 0..states.len() {
            if row != col {
                cells.push(cell(row, col, &states, &report.pairs));
            }
        }
    }
    let classes = indistinguishable_classes(report)
        .iter()
        .map(|c| c.iter().filter_map(|n| index(n)).collect())
        .collect();
    let skipped = model
        .states
        .iter()
        .map(|s| &s.name)
        .chain(&model.skipped)
        .filter(|n| index(n).is_none())
        .cloned()
        .collect();
    FileData {
        path: path.to_string(),
        analyzed: c.report.is_some(),
        inputs: model.inputs.clone(),
        outputs: model.outputs.clone(),
        states,
        skipped,
        cells,
        classes,
        diagnostics: c
            .diagnostics
            .iter()
            .map(|d| DiagnosticLine {
                severity: d.severity,
                rule: d.rule.name(),
                message: d.message.clone(),
                line: at.position(d.span.start).line,
            })
            .collect(),
        elapsed,
        roles: None,
    }
}

fn notes(notes: &[crate::analysis::Note]) -> Vec<NoteLine> {
    notes
        .iter()
        .map(|n| NoteLine {
            brief: n.brief(),
            text: n.to_string(),
        })
        .collect()
}

fn card(s: &StateReport, m: Option<&StateModel>, at: &Located<'_>) -> StateCard {
    let line_of = |span: crate::syntax::Span| at.position(span.start).line;
    let params = s
        .params
        .iter()
        .map(|p| ParamRow {
            name: p.name.clone(),
            identifiability: p.identifiability,
            values: p.values,
            images: p
                .distinct_images()
                .iter()
                .map(ToString::to_string)
                .collect(),
            maps: s.maps_moving(p).into_iter().map(str::to_string).collect(),
            line: m
                .and_then(|m| m.params.iter().find(|q| q.name == p.name))
                .map(|q| line_of(q.span)),
        })
        .collect();
    StateCard {
        name: s.name.clone(),
        doc: m.and_then(|m| m.doc.clone()),
        line: m.map(|m| line_of(m.name_span)),
        identifiability: s.identifiability,
        solutions: s.solutions,
        parts: s.parts.clone(),
        exact: s.exact,
        generic_point_verified: s.generic_point_verified,
        params,
        forms: s
            .forms
            .iter()
            .map(|f| FormRow {
                output: f.output.clone(),
                text: f.text.clone(),
                explicit: f.explicit,
            })
            .collect(),
        solution_maps: s.solution_maps.clone(),
        combinations: s.combinations.iter().map(ToString::to_string).collect(),
        symmetries: s.symmetries.iter().map(ToString::to_string).collect(),
        suggestion: s
            .suggestion
            .as_ref()
            .map(|g| (g.assumptions.clone(), g.fixes.clone())),
        taylor: s.taylor.clone(),
        param_constraints: m.map(|m| param_constraints(m, at.text)).unwrap_or_default(),
        notes: notes(&s.notes),
        internal_error: s.internal_error.clone(),
        explanation: s.explanation.clone(),
    }
}

/// The text of each `constraint` statement that gave an equation of H.
fn param_constraints(m: &StateModel, text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for e in m.equations.iter().filter(|e| e.kind == EquationKind::Param) {
        let Some(t) = text.get(e.span.range()) else {
            continue;
        };
        let t = t
            .trim_start_matches("constraint")
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        if !out.contains(&t) {
            out.push(t);
        }
    }
    out
}

fn cell(row: usize, col: usize, states: &[StateCard], pairs: &[PairReport]) -> Cell {
    let (a, b) = (&states[row].name, &states[col].name);
    let pair = pairs.iter().find(|p| {
        (&p.states[0] == a && &p.states[1] == b) || (&p.states[0] == b && &p.states[1] == a)
    });
    let Some(p) = pair else {
        return Cell {
            row,
            col,
            verdict: CellVerdict::Missing,
            witness: None,
            witness_equation: None,
            exact: false,
            generic_point_verified: None,
            notes: Vec::new(),
            explanation: None,
        };
    };
    let verdict = match &p.verdict {
        PairVerdict::Distinguishable => CellVerdict::Distinguishable,
        PairVerdict::Indistinguishable => CellVerdict::Indistinguishable,
        PairVerdict::Nested { special, .. } if special == a => CellVerdict::Special,
        PairVerdict::Nested { .. } => CellVerdict::General,
        PairVerdict::Inconclusive => CellVerdict::Inconclusive,
    };
    Cell {
        row,
        col,
        verdict,
        witness: p.witness.clone(),
        witness_equation: p.witness.as_deref().and_then(|w| {
            let first = states.iter().position(|s| s.name == p.states[0])?;
            let second = states.iter().position(|s| s.name == p.states[1])?;
            super::witness::equation(
                w,
                (first, &states[first].taylor),
                (second, &states[second].taylor),
            )
        }),
        exact: p.exact,
        generic_point_verified: p.generic_point_verified,
        notes: notes(&p.notes),
        explanation: p.explanation.clone(),
    }
}

/// `1 solution`, `2 values`, `infinitely many or unknown values`.
pub fn count(n: Option<u64>, what: &str) -> String {
    match n {
        Some(1) => format!("1 {what}"),
        Some(n) => format!("{n} {what}s"),
        None => format!("infinitely many or unknown {what}s"),
    }
}
