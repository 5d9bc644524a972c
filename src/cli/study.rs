//! `contact-lint study roles|excitation|calibration FILE`: the design
//! studies of `crate::study`, as tables or as the `contact-lint/study/v1`
//! JSON document (README, "Design studies").

use super::args::{AnalyzeFormat, StudyArgs, StudyKind};
use crate::analysis::cache::CacheStats;
use crate::analysis::PairVerdict;
use crate::study::{
    CalibrationStudy, ExcitationStudy, Outcome, PairCell, RolesStudy, Runner, StateCell, Verdicts,
};
use serde_json::{json, Value};
use std::fmt::Write;
use std::io::IsTerminal;

pub const SCHEMA: &str = "contact-lint/study/v1";

pub fn run(a: &StudyArgs) -> i32 {
    let path = a.file.display().to_string();
    let bytes = match std::fs::read(&a.file) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("contact-lint: cannot read {path}: {e}");
            return 2;
        }
    };
    let text = String::from_utf8_lossy(&bytes);
    let parse = crate::syntax::parse(&text);
    let checked = crate::model::check(&parse.file);
    // The roles study replaces the file's `input` and `output` statements,
    // so their own problems do not stop it.
    let about_roles = |r: crate::model::Rule| {
        a.study == StudyKind::Roles
            && matches!(
                r,
                crate::model::Rule::WrongRole | crate::model::Rule::MissingIo
            )
    };
    let file_error = checked.issues.iter().find(|d| {
        d.severity == crate::model::Severity::Error && d.state.is_none() && !about_roles(d.rule)
    });
    if let Some(e) = parse.errors.first() {
        eprintln!(
            "contact-lint: {path} has syntax errors ({}); run `contact-lint check {path}`",
            e.message
        );
        return 2;
    }
    if let Some(d) = file_error {
        eprintln!(
            "contact-lint: {path}: {}; run `contact-lint check {path}`",
            d.message
        );
        return 2;
    }
    let terminal = std::io::stderr().is_terminal();
    let progress = move |done: usize, total: usize| {
        if terminal {
            eprint!("\rstudy: {done}/{total} changed models analysed");
            if done == total {
                eprint!("\r\x1b[K");
            }
        }
    };
    let runner = Runner::new(&a.analysis.options(), &progress);
    let file = &parse.file;
    let (json, text) = match a.study {
        StudyKind::Roles => match crate::study::roles(file, &runner) {
            Ok(s) => (roles_json(&path, &s), roles_text(&path, &s, a.verbose)),
            Err(e) => return failed(&path, &e),
        },
        StudyKind::Excitation => match crate::study::excitation(file, &runner) {
            Ok(s) => (
                excitation_json(&path, &s),
                excitation_text(&path, &s, a.verbose),
            ),
            Err(e) => return failed(&path, &e),
        },
        StudyKind::Calibration => match crate::study::calibration(file, &runner) {
            Ok(s) => (
                calibration_json(&path, &s),
                calibration_text(&path, &s, a.verbose),
            ),
            Err(e) => return failed(&path, &e),
        },
    };
    match a.format {
        AnalyzeFormat::Json => super::output::print(&crate::diagnostics::json_text::pretty(&json)),
        AnalyzeFormat::Text => super::output::print(&text),
    }
    0
}

fn failed(path: &str, e: &crate::study::StudyError) -> i32 {
    eprintln!("contact-lint: cannot study {path}: {e}");
    2
}

// ------------------------------------------------------------------ JSON

fn cache_json(c: &CacheStats) -> Value {
    let total = c.hits + c.misses;
    json!({
        "hits": c.hits,
        "misses": c.misses,
        "hit_rate": if total == 0 { 0.0 } else { c.hits as f64 / total as f64 },
    })
}

fn state_cell_json(s: &StateCell) -> Value {
    json!({
        "name": s.name,
        "identifiability": s.class.map(|c| c.as_str()),
        "solutions": s.solutions,
        "reason": s.reason,
    })
}

fn pair_cell_json(p: &PairCell) -> Value {
    let mut v = json!({
        "states": p.states,
        "verdict": p.verdict.as_ref().map(PairVerdict::as_str),
        "witness": p.witness,
        "reason": p.reason,
    });
    if let Some(PairVerdict::Nested { special, general }) = &p.verdict {
        v["special"] = json!(special);
        v["general"] = json!(general);
    }
    v
}

/// The fields every changed model has: its status, why it was not
/// analysed, and its verdicts.
fn outcome_json(o: &Outcome, v: &mut Value) {
    let (status, reason, verdicts) = match o {
        Outcome::Analysed(x) => ("analysed", None, Some(x)),
        Outcome::NotAdmissible(r) => ("not-admissible", Some(r), None),
        Outcome::Skipped(r) => ("skipped", Some(r), None),
    };
    let empty = Verdicts::default();
    let verdicts = verdicts.unwrap_or(&empty);
    v["status"] = json!(status);
    v["reason"] = json!(reason);
    v["states"] = json!(verdicts
        .states
        .iter()
        .map(state_cell_json)
        .collect::<Vec<_>>());
    v["pairs"] = json!(verdicts
        .pairs
        .iter()
        .map(pair_cell_json)
        .collect::<Vec<_>>());
}

pub fn roles_json(path: &str, s: &RolesStudy) -> Value {
    let splits: Vec<Value> = s
        .splits
        .iter()
        .map(|sp| {
            let mut v = json!({
                "inputs": sp.inputs,
                "outputs": sp.outputs,
                "own": sp.own,
                "ideal": sp.outcome.verdicts().is_some_and(Verdicts::ideal),
                "role_changes": sp.changes,
            });
            outcome_json(&sp.outcome, &mut v);
            v
        })
        .collect();
    json!({
        "schema": SCHEMA,
        "study": "roles",
        "path": path,
        "sensors": s.sensors,
        "splits": splits,
        "cache": cache_json(&s.cache),
    })
}

pub fn excitation_json(path: &str, s: &ExcitationStudy) -> Value {
    let cells: Vec<Value> = s
        .cells
        .iter()
        .map(|c| {
            let mut v = json!({"varied": c.varied, "held": c.held});
            outcome_json(&c.outcome, &mut v);
            v
        })
        .collect();
    let states: Vec<Value> = s
        .states
        .iter()
        .map(|n| {
            json!({
                "name": n.state,
                "identifiability": n.class.map(|c| c.as_str()),
                "minimal_varied": n.minimal,
                "undecided": n.undecided,
            })
        })
        .collect();
    let pairs: Vec<Value> = s
        .pairs
        .iter()
        .map(|p| {
            let minimal: Vec<Value> = p
                .minimal
                .iter()
                .map(|(set, w)| json!({"inputs": set, "witness": w}))
                .collect();
            json!({
                "states": p.states,
                "verdict": p.verdict.as_ref().map(PairVerdict::as_str),
                "minimal_varied": minimal,
                "undecided": p.undecided,
            })
        })
        .collect();
    json!({
        "schema": SCHEMA,
        "study": "excitation",
        "path": path,
        "inputs": s.inputs,
        "cells": cells,
        "states": states,
        "pairs": pairs,
        "cache": cache_json(&s.cache),
    })
}

pub fn calibration_json(path: &str, s: &CalibrationStudy) -> Value {
    let states: Vec<Value> = s
        .states
        .iter()
        .map(|c| {
            json!({
                "name": c.state,
                "identifiability": c.class.map(|k| k.as_str()),
                "suggestion": c.suggestion,
                "minimal_calibrated": c.minimal,
                "undecided": c.undecided,
                "reason": c.reason,
            })
        })
        .collect();
    let pairs: Vec<Value> = s
        .pairs
        .iter()
        .map(|p| {
            let by: Vec<Value> = p
                .splits
                .iter()
                .map(|&i| {
                    let sp = &s.roles.splits[i];
                    json!({"inputs": sp.inputs, "outputs": sp.outputs, "role_changes": sp.changes})
                })
                .collect();
            json!({
                "states": p.states,
                "verdict": p.verdict.as_ref().map(PairVerdict::as_str),
                "separated_by": by,
            })
        })
        .collect();
    json!({
        "schema": SCHEMA,
        "study": "calibration",
        "path": path,
        "states": states,
        "pairs": pairs,
        "cache": cache_json(&s.cache),
    })
}

// ------------------------------------------------------------------ text

fn state_text(s: &StateCell) -> String {
    match (s.class, s.solutions) {
        (None, _) => "-".into(),
        (Some(c), Some(n)) if n > 1 => format!("{} ({n})", c.as_str()),
        (Some(c), _) => c.as_str().into(),
    }
}

fn verdict_text(v: &Option<PairVerdict>) -> String {
    match v {
        None => "-".into(),
        Some(PairVerdict::Nested { special, .. }) => format!("nested ({special} special)"),
        Some(v) => v.as_str().into(),
    }
}

fn pair_text(p: &PairCell) -> String {
    let v = verdict_text(&p.verdict);
    match (&p.verdict, &p.witness) {
        (Some(PairVerdict::Distinguishable), Some(w)) if w.chars().count() <= 40 => {
            format!("{v} ({w})")
        }
        _ => v,
    }
}

/// Rows of cells as a left-aligned table, two spaces between columns.
fn table(rows: &[Vec<String>], indent: &str) -> String {
    // A short row's last cell (a reason) spans the columns after it and
    // sets no width.
    let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..columns)
        .map(|c| {
            rows.iter()
                .filter(|r| r.len() == columns)
                .filter_map(|r| r.get(c))
                .map(|t| t.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for r in rows {
        let mut line = indent.to_string();
        for (c, cell) in r.iter().enumerate() {
            if c + 1 < r.len() {
                let _ = write!(line, "{cell:<w$}  ", w = widths[c]);
            } else {
                line.push_str(cell);
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// More verdict columns than this are shown as one block per row.
const WIDE: usize = 6;

/// `rows` (a header, then rows of `lead` cells and one cell per state and
/// pair, `states` of them states) as a table, or, with many states and
/// pairs, as a block per row: its lead cells, each state's class, and the
/// pairs grouped by verdict.
fn layout(rows: &[Vec<String>], lead: usize, states: usize) -> String {
    let Some((head, body)) = rows.split_first() else {
        return String::new();
    };
    if head.len() <= lead + WIDE {
        return table(rows, "  ");
    }
    let mut out = String::new();
    for r in body {
        let _ = writeln!(out, "  {}", r[..lead.min(r.len())].join("  ").trim_start());
        if r.len() <= lead + 1 && r.len() < head.len() {
            if let Some(reason) = r.get(lead) {
                let _ = writeln!(out, "      {reason}");
            }
            continue;
        }
        let cells = &r[lead..];
        let names = &head[lead..];
        let classes: Vec<String> = names
            .iter()
            .zip(cells)
            .take(states)
            .map(|(n, c)| format!("{n}: {c}"))
            .collect();
        let _ = writeln!(out, "      {}", classes.join("; "));
        let mut groups: Vec<(String, Vec<&str>)> = Vec::new();
        for (n, c) in names.iter().zip(cells).skip(states) {
            let verdict = c.split(" (").next().unwrap_or(c).to_string();
            match groups.iter_mut().find(|(v, _)| *v == verdict) {
                Some((_, members)) => members.push(n),
                None => groups.push((verdict, vec![n])),
            }
        }
        for (verdict, members) in groups {
            let _ = writeln!(
                out,
                "      {verdict} ({}): {}",
                members.len(),
                members.join(", ")
            );
        }
    }
    out
}

/// The column heads for a model's states and pairs.
fn heads(v: &Verdicts) -> Vec<String> {
    v.states
        .iter()
        .map(|s| s.name.clone())
        .chain(
            v.pairs
                .iter()
                .map(|p| format!("{} / {}", p.states[0], p.states[1])),
        )
        .collect()
}

/// One changed model's cells under `heads` (in the base model's order),
/// or its reason; the reasons of inconclusive cells go to `notes`.
fn outcome_cells(o: &Outcome, base: &Verdicts, notes: &mut Vec<String>) -> Vec<String> {
    match o {
        Outcome::Analysed(v) => {
            let mut cells = Vec::new();
            for s in &base.states {
                let c = v.state(&s.name);
                cells.push(c.map_or("-".into(), state_text));
                if let Some(r) = c.and_then(|c| c.reason.as_ref()) {
                    notes.push(format!("{}: {r}", s.name));
                }
            }
            for p in &base.pairs {
                let c = v.pair(&p.states[0], &p.states[1]);
                cells.push(c.map_or("-".into(), pair_text));
                if let Some(r) = c.and_then(|c| c.reason.as_ref()) {
                    notes.push(format!("{} / {}: {r}", p.states[0], p.states[1]));
                }
            }
            cells
        }
        Outcome::NotAdmissible(r) => vec![format!("not admissible: {r}")],
        Outcome::Skipped(r) => vec![format!("skipped: {r}")],
    }
}

fn cache_text(c: &CacheStats) -> String {
    let total = c.hits + c.misses;
    let rate = (c.hits * 100).checked_div(total).unwrap_or(0);
    format!(
        "  cache: {} hits, {} misses ({rate}% of the states and pairs analysed were found in it)\n",
        c.hits, c.misses
    )
}

fn short(text: &str, verbose: bool) -> String {
    if verbose || text.chars().count() <= 100 {
        text.to_string()
    } else {
        format!("{}...", text.chars().take(97).collect::<String>())
    }
}

pub fn roles_text(path: &str, s: &RolesStudy, verbose: bool) -> String {
    let admissible = s
        .splits
        .iter()
        .filter(|sp| !matches!(sp.outcome, Outcome::NotAdmissible(_)))
        .count();
    let mut out = format!(
        "{path}: roles of the sensors {} ({} splits, {admissible} admissible)\n",
        s.sensors.join(", "),
        s.splits.len()
    );
    let base = s
        .splits
        .iter()
        .find_map(|sp| sp.outcome.verdicts())
        .cloned()
        .unwrap_or_default();
    let mut rows = vec![[
        vec!["".into(), "inputs".into(), "outputs".into()],
        heads(&base),
    ]
    .concat()];
    let mut notes = Vec::new();
    for sp in &s.splits {
        let mark = match (sp.own, sp.outcome.verdicts().is_some_and(Verdicts::ideal)) {
            (true, true) => "*+",
            (true, false) => "*",
            (false, true) => "+",
            _ => "",
        };
        let mut cell_notes = Vec::new();
        let mut cells = outcome_cells(&sp.outcome, &base, &mut cell_notes);
        if let [only] = &mut cells[..] {
            *only = short(only, verbose);
        }
        let split = format!("{} -> {}", sp.inputs.join(", "), sp.outputs.join(", "));
        notes.extend(cell_notes.into_iter().map(|n| format!("{split}: {n}")));
        rows.push(
            [
                vec![mark.into(), sp.inputs.join(", "), sp.outputs.join(", ")],
                cells,
            ]
            .concat(),
        );
    }
    out.push_str(&layout(&rows, 3, base.states.len()));
    out.push_str(
        "  *: the file's own split; +: every state global and every pair distinguishable\n",
    );
    for n in notes {
        let _ = writeln!(out, "  note: {}", short(&n, verbose));
    }
    if verbose {
        out.push_str(&cache_text(&s.cache));
    }
    out
}

pub fn excitation_text(path: &str, s: &ExcitationStudy, verbose: bool) -> String {
    let mut out = format!(
        "{path}: excitation of the inputs {} (held inputs are constants, measured)\n",
        s.inputs.join(", ")
    );
    let base = s
        .cells
        .first()
        .and_then(|c| c.outcome.verdicts())
        .cloned()
        .unwrap_or_default();
    let mut rows = vec![[vec!["varied".into(), "held".into()], heads(&base)].concat()];
    let mut notes = Vec::new();
    for c in &s.cells {
        let mut cell_notes = Vec::new();
        let mut cells = outcome_cells(&c.outcome, &base, &mut cell_notes);
        if let [only] = &mut cells[..] {
            *only = short(only, verbose);
        }
        let held = if c.held.is_empty() {
            "-".to_string()
        } else {
            c.held.join(", ")
        };
        notes.extend(
            cell_notes
                .into_iter()
                .map(|n| format!("varying {}: {n}", c.varied.join(", "))),
        );
        rows.push([vec![c.varied.join(", "), held], cells].concat());
    }
    out.push_str(&layout(&rows, 2, base.states.len()));
    out.push_str("  must vary (the smallest sets of inputs that keep the verdict):\n");
    let sets = |sets: &[Vec<String>]| -> String {
        if sets.is_empty() {
            return "none found".into();
        }
        sets.iter()
            .map(|s| format!("{{{}}}", s.join(", ")))
            .collect::<Vec<_>>()
            .join(" or ")
    };
    for n in &s.states {
        let class = n.class.map_or("-", |c| c.as_str());
        let _ = write!(out, "    {} ({class}): {}", n.state, sets(&n.minimal));
        if !n.undecided.is_empty() {
            let _ = write!(out, "; undecided: {}", sets(&n.undecided));
        }
        out.push('\n');
    }
    for p in &s.pairs {
        let head = format!(
            "    {} / {} ({})",
            p.states[0],
            p.states[1],
            verdict_text(&p.verdict)
        );
        if p.verdict != Some(PairVerdict::Distinguishable) {
            let _ = writeln!(
                out,
                "{head}: not distinguishable even with every input varied"
            );
            continue;
        }
        let found: Vec<String> = p
            .minimal
            .iter()
            .map(|(set, w)| match w {
                Some(w) => format!("{{{}}} by {w}", set.join(", ")),
                None => format!("{{{}}}", set.join(", ")),
            })
            .collect();
        let found = if found.is_empty() {
            "none found".to_string()
        } else {
            found.join(" or ")
        };
        let _ = write!(out, "{head}: {found}");
        if !p.undecided.is_empty() {
            let _ = write!(out, "; undecided: {}", sets(&p.undecided));
        }
        out.push('\n');
    }
    for n in notes {
        let _ = writeln!(out, "  note: {}", short(&n, verbose));
    }
    if verbose {
        out.push_str(&cache_text(&s.cache));
    }
    out
}

pub fn calibration_text(path: &str, s: &CalibrationStudy, verbose: bool) -> String {
    let mut out = format!("{path}: calibration\n");
    let sets = |sets: &[Vec<String>]| -> String {
        sets.iter()
            .map(|s| format!("{{{}}}", s.join(", ")))
            .collect::<Vec<_>>()
            .join(" or ")
    };
    for c in &s.states {
        let class = c.class.map_or("-", |k| k.as_str());
        let _ = write!(out, "  {} ({class}): ", c.state);
        if c.class == Some(crate::analysis::Identifiability::Global) {
            out.push_str("global already\n");
            continue;
        }
        if c.class.is_none() {
            let _ = writeln!(
                out,
                "not analysed ({})",
                short(c.reason.as_deref().unwrap_or(""), verbose)
            );
            continue;
        }
        if c.minimal.is_empty() {
            out.push_str("no calibrated set found");
        } else {
            let _ = write!(out, "calibrate {}", sets(&c.minimal));
        }
        if let Some(sg) = &c.suggestion {
            let _ = write!(out, "; or `{sg}`");
        }
        if !c.undecided.is_empty() {
            let _ = write!(out, "; undecided: {}", sets(&c.undecided));
        }
        if let Some(r) = &c.reason {
            let _ = write!(out, " ({})", short(r, verbose));
        }
        out.push('\n');
    }
    for p in &s.pairs {
        let _ = write!(
            out,
            "  {} / {} ({}): ",
            p.states[0],
            p.states[1],
            verdict_text(&p.verdict)
        );
        if p.splits.is_empty() {
            out.push_str("no split of the sensors separates them\n");
            continue;
        }
        let by: Vec<String> = p
            .splits
            .iter()
            .map(|&i| {
                let sp = &s.roles.splits[i];
                let n = sp.changes;
                format!(
                    "inputs {} -> outputs {} ({n} role change{})",
                    sp.inputs.join(", "),
                    sp.outputs.join(", "),
                    if n == 1 { "" } else { "s" }
                )
            })
            .collect();
        let _ = writeln!(out, "distinguishable with {}", by.join("; or "));
    }
    if verbose {
        out.push_str(&cache_text(&s.cache));
    }
    out
}
