//! `contact-lint analyze`: the full report, as text or as the stable JSON of
//! SPEC §5 (`contact-lint/analysis/v1`).

use super::args::{AnalyzeArgs, AnalyzeFormat};
use super::lint::{lint_for_command, Linted};
use crate::analysis::{FileReport, PairVerdict, ParamReport, StateReport, TaylorTable};
use crate::diagnostics::render_json::diagnostic_json;
use crate::diagnostics::Located;
use serde_json::{json, Value};
use std::fmt::Write;
use std::io::IsTerminal;

pub const SCHEMA: &str = "contact-lint/analysis/v1";

pub fn run(a: &AnalyzeArgs) -> i32 {
    let session = lint_for_command(
        &a.paths,
        a.stdin_filename.as_deref(),
        a.config.as_deref(),
        &a.analysis.options(),
    );
    let text = match a.format {
        AnalyzeFormat::Json => crate::diagnostics::json_text::pretty(&json_report(&session.files)),
        AnalyzeFormat::Text => {
            let mut out = String::new();
            for f in &session.files {
                out.push_str(&text_report(f, a.verbose));
            }
            out.push_str(&super::check::human(
                &session.outputs(),
                &session,
                &super::check::terminal_style(super::output::use_color(
                    a.color,
                    std::io::stdout().is_terminal(),
                )),
            ));
            out
        }
    };
    super::output::print(&text);
    session.exit_code()
}

/// The SPEC §5 document for these files.
pub fn json_report(files: &[Linted]) -> Value {
    let files: Vec<Value> = files.iter().map(file_json).collect();
    json!({"schema": SCHEMA, "files": files})
}

fn file_json(f: &Linted) -> Value {
    let at = Located::new(&f.collected.text);
    let empty = FileReport::default();
    let report = f.collected.report.as_ref().unwrap_or(&empty);
    let model = &f.collected.checked.model;
    let diagnostics: Vec<Value> = f
        .collected
        .diagnostics
        .iter()
        .map(|d| diagnostic_json(d, &at))
        .collect();
    let skipped: Vec<&String> = model
        .states
        .iter()
        .map(|s| &s.name)
        .chain(&model.skipped)
        .filter(|n| !report.states.iter().any(|s| &s.name == *n))
        .collect();
    json!({
        "path": f.name,
        "analyzed": f.collected.report.is_some(),
        "inputs": model.inputs,
        "outputs": model.outputs,
        // An angle output is the pair `cos(phi)`, `sin(phi)` of `outputs`.
        "angles": model.angles.iter().map(|a| &a.name).collect::<Vec<_>>(),
        "states": report.states.iter().map(state_json).collect::<Vec<_>>(),
        "skipped_states": skipped,
        "pairs": report.pairs.iter().map(|p| {
            let mut v = json!({
                "states": p.states,
                "verdict": p.verdict.as_str(),
                "witness": p.witness,
                "exact": p.exact,
                "generic_point_verified": p.generic_point_verified,
                "notes": texts(&p.notes),
            });
            if let PairVerdict::Nested { special, general } = &p.verdict {
                v["special"] = json!(special);
                v["general"] = json!(general);
            }
            // A pair carried over between congruent states (README).
            if let Some(d) = &p.derived_from {
                v["derived_from"] = json!({"pairs": d.pairs, "maps": d.maps});
            }
            v
        }).collect::<Vec<_>>(),
        "diagnostics": diagnostics,
    })
}

fn param_json(p: &ParamReport) -> Value {
    json!({
        "name": p.name,
        "identifiability": p.identifiability.as_str(),
        "values": p.values,
        "images": p.images.iter().map(ToString::to_string).collect::<Vec<_>>(),
    })
}

fn taylor_json(t: &TaylorTable) -> Value {
    let coefficients: Vec<Value> = t
        .coefficients
        .iter()
        .map(|c| json!({"output": c.output, "index": c.index, "value": c.value, "decisive": c.decisive}))
        .collect();
    json!({
        "inputs": t.inputs,
        "outputs": t.outputs,
        "min_order": t.min_order,
        "order_used": t.order_used,
        "coefficients": coefficients,
    })
}

fn state_json(s: &StateReport) -> Value {
    json!({
        "name": s.name,
        "identifiability": s.identifiability.as_str(),
        "solutions": s.solutions,
        "params": s.params.iter().map(param_json).collect::<Vec<_>>(),
        "exact": s.exact,
        "generic_point_verified": s.generic_point_verified,
        "taylor": taylor_json(&s.taylor),
        "forms": s.forms.iter().map(|f| json!({"output": f.output, "text": f.text, "explicit": f.explicit})).collect::<Vec<_>>(),
        "solution_maps": s.solution_maps,
        "combinations": texts(&s.combinations),
        "symmetries": texts(&s.symmetries),
        "suggestion": s.suggestion.as_ref().map(|g| json!({"text": g.text(), "assumptions": g.assumptions, "fixes": g.fixes})),
        "parts": s.parts,
        "notes": texts(&s.notes),
    })
}

fn count(n: Option<u64>, what: &str) -> String {
    match n {
        Some(1) => format!("1 {what}"),
        Some(n) => format!("{n} {what}s"),
        None => format!("infinitely many or unknown {what}s"),
    }
}

/// What "verified generic" means, said once per file in the brief report.
const VERIFIED_GENERIC: &str = "verified generic: the system was also solved with the point symbolic (a Gröbner basis, block order (p, z) > q); no leading coefficient vanishes at the point drawn, so by Kalkbrener's specialisation theorem every point of the region off a proper algebraic subset has the same count (or dimension) of solutions, real counts stable near it; where there is no solution, the system with the point symbolic has none for any point, or implies a polynomial in the point alone that does not vanish there, so none off its zero set either. `--verbose` gives each argument in full";

/// A note as the text report shows it: in one line where it has a short
/// form, unless `verbose`.
fn note_line(n: &crate::analysis::Note, verbose: bool) -> String {
    match n.brief() {
        Some(b) if !verbose => b,
        _ => n.to_string(),
    }
}

/// The human-readable report of one file (before its diagnostics); each
/// verification in one line unless `verbose`.
pub fn text_report(f: &Linted, verbose: bool) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{}", f.name);
    let Some(report) = &f.collected.report else {
        let _ = writeln!(out, "  not analysed: fix the errors below first\n");
        return out;
    };
    for s in &report.states {
        let _ = writeln!(
            out,
            "  state {}: {} ({}{})",
            s.name,
            s.identifiability.as_str(),
            s.parts
                .clone()
                .unwrap_or_else(|| count(s.solutions, "solution")),
            if s.order_limited() {
                ", order-limited"
            } else {
                ""
            }
        );
        for p in &s.params {
            let images: Vec<String> = p
                .distinct_images()
                .iter()
                .map(ToString::to_string)
                .collect();
            let images = if images.is_empty() {
                String::new()
            } else {
                format!("; {} -> {}", p.name, images.join(" | "))
            };
            let _ = writeln!(
                out,
                "    {}: {} ({}){images}",
                p.name,
                p.identifiability.as_str(),
                count(p.values, "value")
            );
        }
        for form in &s.forms {
            let _ = writeln!(out, "    output: {}", form.text);
        }
        for m in &s.solution_maps {
            let _ = writeln!(out, "    other solution: {m}");
        }
        for c in &s.combinations {
            let _ = writeln!(out, "    identifiable combination: {c}");
        }
        for g in &s.symmetries {
            let _ = writeln!(out, "    outputs unchanged along: {g}");
        }
        if let Some(g) = &s.suggestion {
            let _ = writeln!(out, "    suggestion: {}", g.text());
        }
        let t = &s.taylor;
        if !t.coefficients.is_empty() {
            let _ = writeln!(
                out,
                "    Taylor coefficients (minimum order {}, used {}):",
                t.min_order, t.order_used
            );
            for c in &t.coefficients {
                let index: Vec<String> = c.index.iter().map(u32::to_string).collect();
                let _ = writeln!(
                    out,
                    "      {}[{}] = {}{}",
                    c.output,
                    index.join(","),
                    c.value,
                    if c.decisive { "  (decisive)" } else { "" }
                );
            }
        }
        if let Some(e) = &s.explanation {
            let counts: Vec<(String, Option<u64>)> = s
                .params
                .iter()
                .map(|p| (p.name.clone(), p.values))
                .collect();
            let _ = writeln!(out, "    how the parameters are determined:");
            let lines = crate::report::explain::state_lines(e, &counts, t.outputs.len().max(1));
            for (i, line) in lines.iter().enumerate() {
                let _ = writeln!(
                    out,
                    "      {}. {}",
                    i + 1,
                    crate::report::explain::plain(line)
                );
            }
        }
        for n in &s.notes {
            let _ = writeln!(out, "    note: {}", note_line(n, verbose));
        }
    }
    for p in &report.pairs {
        let verdict = match &p.verdict {
            PairVerdict::Nested { special, general } => {
                format!("nested ({special} is special, {general} general)")
            }
            v => v.as_str().to_string(),
        };
        let _ = writeln!(out, "  {} / {}: {verdict}", p.states[0], p.states[1]);
        if let Some(w) = &p.witness {
            let _ = writeln!(out, "    witness: {w}");
        }
        if let Some(e) = p.explanation.as_ref().filter(|e| e.fixed.is_some()) {
            let line = crate::report::explain::pair_line(e);
            let _ = writeln!(out, "    why: {}", crate::report::explain::plain(&line));
        }
        for n in &p.notes {
            let _ = writeln!(out, "    note: {}", note_line(n, verbose));
        }
    }
    let briefed = report
        .states
        .iter()
        .flat_map(|s| &s.notes)
        .chain(report.pairs.iter().flat_map(|p| &p.notes))
        .any(|n| n.brief().is_some());
    if briefed && !verbose {
        let _ = writeln!(out, "  {VERIFIED_GENERIC}");
    }
    out.push('\n');
    out
}

/// Notes or expressions as the JSON's list of strings.
fn texts<T: ToString>(notes: &[T]) -> Vec<String> {
    notes.iter().map(ToString::to_string).collect()
}
