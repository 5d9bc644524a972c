//! Hover texts (Markdown) from the names, the tree and the analysis
//! results. Plain strings over byte spans; no LSP types.

use super::hover_input;
use super::results::Results;
use super::snapshot::Snapshot;
use super::symbols::SymbolKind;
use crate::analysis::{Identifiability, ParamReport, StateReport, TaylorTable};
use crate::diagnostics::{rules, Diagnostic, Rule};
use crate::syntax::ast::{Item, Member};
use crate::syntax::Span;
use std::fmt::Write;

/// A hover: the Markdown text and the span it is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HoverText {
    pub markdown: String,
    pub span: Span,
}

/// What to show at byte `offset`, if anything: the name or constraint
/// under the cursor, then the explanation of each diagnostic there.
pub fn hover(
    snap: &Snapshot,
    results: &Results,
    diagnostics: &[Diagnostic],
    offset: usize,
) -> Option<HoverText> {
    let subject = with_excitation(snap, results, offset, subject_hover(snap, results, offset));
    let mut explained: Vec<Rule> = Vec::new();
    let mut notes = String::new();
    let mut span = subject.as_ref().map(|h| h.span);
    for d in diagnostics {
        if !(d.span.start <= offset && offset <= d.span.end) || explained.contains(&d.rule) {
            continue;
        }
        explained.push(d.rule);
        span.get_or_insert(d.span);
        let rule = rules::info(d.rule);
        let _ = write!(
            notes,
            "\n\n---\n\n**{}** ({}): {}\n\n{}",
            rule.rule,
            d.severity,
            rule.summary,
            rule.explanation.trim_end()
        );
    }
    match (subject, span) {
        (Some(mut h), _) => {
            h.markdown.push_str(&notes);
            Some(h)
        }
        (None, Some(span)) if !notes.is_empty() => Some(HoverText {
            markdown: notes.trim_start_matches("\n\n---\n\n").to_string(),
            span,
        }),
        _ => None,
    }
}

/// `subject` with the excitation section (`hover_input`) when `offset` is
/// on the `input` line; on its keyword, the section alone.
fn with_excitation(
    snap: &Snapshot,
    results: &Results,
    offset: usize,
    subject: Option<HoverText>,
) -> Option<HoverText> {
    let Some(section) = hover_input::section(snap, results, offset) else {
        return subject;
    };
    match subject {
        Some(mut h) => {
            let _ = write!(h.markdown, "\n\n---\n\n{section}");
            Some(h)
        }
        None => hover_input::input_statement_at(snap, offset).map(|list| HoverText {
            markdown: section,
            span: list.keyword,
        }),
    }
}

fn subject_hover(snap: &Snapshot, results: &Results, offset: usize) -> Option<HoverText> {
    let symbols = &snap.symbols;
    if let Some(occ) = symbols.occurrence_at(offset) {
        if let Some(id) = occ.symbol {
            let sym = &symbols.symbols[id];
            let state_name = |i: usize| symbols.symbols[symbols.states[i].symbol].name.as_str();
            let markdown = match sym.kind {
                SymbolKind::Param => {
                    let state = sym.state.map(state_name).unwrap_or_default();
                    param_hover(&sym.name, state, results)
                }
                SymbolKind::State => state_hover(&sym.name, results),
                SymbolKind::Input | SymbolKind::Output => {
                    let only = symbols.state_at(offset).map(state_name);
                    taylor_hover(&sym.name, sym.kind, only, results)
                }
                SymbolKind::Sensor => format!(
                    "**sensor `{}`**\n\nneither an input nor an output: list it in `input` or `output`",
                    sym.name
                ),
                SymbolKind::Const | SymbolKind::Let => {
                    format!(
                        "**{} `{}`**\n\n```contact\n{}\n```",
                        sym.kind.describe(),
                        sym.name,
                        snap.text.get(sym.decl.range()).unwrap_or("").trim()
                    )
                }
            };
            return Some(HoverText {
                markdown,
                span: occ.span,
            });
        }
    }
    constraint_hover(snap, results, offset)
}

fn class_text(class: Identifiability, count: Option<u64>) -> String {
    match (class, count) {
        (Identifiability::Global, _) => "globally identifiable".into(),
        (Identifiability::Local, Some(n)) => format!("locally identifiable: {n} values"),
        (Identifiability::Local, None) => "locally identifiable".into(),
        (Identifiability::Unidentifiable, _) => "unidentifiable".into(),
        (Identifiability::Inconsistent, _) => "inconsistent".into(),
        (Identifiability::Inconclusive, _) => "inconclusive".into(),
    }
}

/// The short class shown in inlay hints and outlines: `global`,
/// `local ×2`, `unidentifiable`.
pub fn short_class(p: &ParamReport) -> String {
    match (p.identifiability, p.values) {
        (Identifiability::Local, Some(n)) => format!("local ×{n}"),
        (c, _) => c.as_str().to_string(),
    }
}

fn not_analysed(state: &str, results: &Results) -> String {
    if results.skipped.iter().any(|s| s == state) {
        "not analysed: the state has errors".into()
    } else if results.done {
        "no analysis result".into()
    } else {
        "analysis running…".into()
    }
}

fn param_hover(name: &str, state: &str, results: &Results) -> String {
    let mut s = format!("**param `{name}`** of state `{state}`\n\n");
    let Some(report) = results.state(state) else {
        s += &not_analysed(state, results);
        return s;
    };
    let Some(p) = report.params.iter().find(|p| p.name == name) else {
        let _ = write!(
            s,
            "state: {}",
            class_text(report.identifiability, report.solutions)
        );
        return s;
    };
    s += &class_text(p.identifiability, p.values);
    let distinct = p.distinct_images();
    if !distinct.is_empty() {
        let images: Vec<String> = distinct.iter().map(|i| format!("`{i}`")).collect();
        let _ = write!(s, "\n\nother values: {}", images.join(", "));
    }
    if !report.solution_maps.is_empty() {
        s += "\n\nsolution map";
        if report.solution_maps.len() > 1 {
            s += "s";
        }
        s += ":";
        for m in &report.solution_maps {
            let _ = write!(s, "\n- `{m}`");
        }
    }
    if p.identifiability == Identifiability::Unidentifiable && !report.combinations.is_empty() {
        let c: Vec<String> = report
            .combinations
            .iter()
            .map(|c| format!("`{c}`"))
            .collect();
        let _ = write!(s, "\n\nidentifiable combinations: {}", c.join(", "));
    }
    param_explanation(&mut s, report, &p.name);
    // The translations that move this parameter.
    let moving: Vec<_> = report
        .symmetries
        .iter()
        .filter(|g| g.involves(&p.name))
        .collect();
    if !moving.is_empty() {
        s += "\n\noutputs unchanged along:";
        for g in moving {
            let _ = write!(s, "\n- `{g}`");
        }
    }
    s
}

fn state_hover(name: &str, results: &Results) -> String {
    let mut s = format!("**state `{name}`**");
    let Some(r) = results.state(name) else {
        let _ = write!(s, "\n\n{}", not_analysed(name, results));
        return s;
    };
    state_summary(&mut s, r);
    let pairs: Vec<String> = results
        .pairs
        .iter()
        .filter(|p| p.states.iter().any(|n| n == name))
        .map(|p| {
            let other = if p.states[0] == name {
                &p.states[1]
            } else {
                &p.states[0]
            };
            let mut line = format!("- `{other}`: {}", p.verdict.as_str());
            if let crate::analysis::PairVerdict::Nested { special, general } = &p.verdict {
                let _ = write!(line, " (special: `{special}`, general: `{general}`)");
            }
            if let Some(w) = &p.witness {
                let _ = write!(line, " — {w}");
            }
            pair_explanation(&mut line, p);
            line
        })
        .collect();
    if !pairs.is_empty() {
        let _ = write!(s, "\n\npairs:\n{}", pairs.join("\n"));
    }
    s
}

fn state_summary(s: &mut String, r: &StateReport) {
    let class = match (r.identifiability, r.solutions) {
        (Identifiability::Local, Some(n)) => format!("locally identifiable ({n} solutions)"),
        (c, n) => class_text(c, n),
    };
    let _ = write!(s, "\n\n{class}");
    if let Some(parts) = &r.parts {
        let _ = write!(s, ": {parts}");
    }
    if r.order_limited() {
        s.push_str(" — order-limited");
    }
    if !r.params.is_empty() {
        s.push_str("\n\n| param | class |\n|---|---|");
        for p in &r.params {
            let _ = write!(s, "\n| `{}` | {} |", p.name, short_class(p));
        }
    }
    for m in &r.solution_maps {
        let _ = write!(s, "\n\nsolution: `{m}`");
    }
    if !r.combinations.is_empty() {
        let c: Vec<String> = r.combinations.iter().map(|c| format!("`{c}`")).collect();
        let _ = write!(s, "\n\nidentifiable combinations: {}", c.join(", "));
    }
    for g in &r.symmetries {
        let _ = write!(s, "\n\noutputs unchanged along: `{g}`");
    }
    if let Some(sugg) = &r.suggestion {
        let lines: Vec<String> = sugg.assumptions.iter().map(|a| format!("`{a}`")).collect();
        let _ = write!(
            s,
            "\n\nsuggestion: {} {} global",
            lines.join(" and "),
            if lines.len() == 1 {
                "makes it"
            } else {
                "make it"
            }
        );
    }
    for n in &r.notes {
        let _ = write!(s, "\n\nnote: {n}");
    }
}

fn taylor_hover(name: &str, kind: SymbolKind, only: Option<&str>, results: &Results) -> String {
    let mut s = format!("**{} `{name}`**", kind.describe());
    let states: Vec<&StateReport> = match only {
        Some(state) => results.state(state).into_iter().collect(),
        None => results.states.iter().collect(),
    };
    if states.is_empty() {
        let _ = write!(
            s,
            "\n\n{}",
            only.map_or_else(|| not_analysed("", results), |st| not_analysed(st, results))
        );
        return s;
    }
    for r in states {
        let _ = write!(s, "\n\n*state `{}`*", r.name);
        write_taylor_table(
            &mut s,
            &r.taylor,
            (kind == SymbolKind::Output).then_some(name),
        );
    }
    s
}

/// The coefficient label: `a_nk` (the paper's notation) for two inputs,
/// the multi-index otherwise.
fn coefficient_label(index: &[u32]) -> String {
    if index.len() == 2 {
        let n = index[0] + index[1];
        format!("a_{n}{}", index[1])
    } else {
        let parts: Vec<String> = index.iter().map(u32::to_string).collect();
        format!("α = ({})", parts.join(", "))
    }
}

fn write_taylor_table(s: &mut String, t: &TaylorTable, output: Option<&str>) {
    let _ = write!(
        s,
        "\n\ninputs ({}), minimum order m = {} (eq. 14), order used {}",
        t.inputs.join(", "),
        t.min_order,
        t.order_used
    );
    let rows: Vec<_> = t
        .coefficients
        .iter()
        .filter(|c| output.is_none_or(|o| c.output == o))
        .collect();
    if rows.is_empty() {
        s.push_str("\n\nno coefficients");
        return;
    }
    s.push_str("\n\n| coefficient | output | value | decisive |\n|---|---|---|---|");
    for c in rows {
        let _ = write!(
            s,
            "\n| `{}` | `{}` | `{}` | {} |",
            coefficient_label(&c.index),
            c.output,
            c.value,
            if c.decisive { "✓" } else { "" }
        );
    }
}

fn constraint_hover(snap: &Snapshot, results: &Results, offset: usize) -> Option<HoverText> {
    for item in &snap.parse.file.items {
        let Item::State(state) = item else { continue };
        if !(state.span.start <= offset && offset < state.span.end) {
            continue;
        }
        for m in &state.members {
            let Member::Constraint(c) = m else { continue };
            if !(c.span.start <= offset && offset < c.span.end) {
                continue;
            }
            let mut s = String::from("**constraint**");
            let sensor_eq = snap
                .checked
                .model
                .states
                .iter()
                .find(|st| st.name == state.name.name)
                .and_then(|st| {
                    st.equations
                        .iter()
                        .find(|e| e.span == c.span)
                        .map(|e| e.kind == crate::model::EquationKind::Sensor)
                });
            match sensor_eq {
                Some(false) => s.push_str(" on the parameters only (part of H(p) = 0)"),
                Some(true) => s.push_str(" with sensors (part of F(p, s) = 0)"),
                None => {}
            }
            match results.state(&state.name.name) {
                Some(r) if !r.forms.is_empty() => {
                    s.push_str("\n\ninput-output form:");
                    for f in &r.forms {
                        let kind = if f.explicit { "" } else { " (implicit)" };
                        let _ = write!(s, "\n```contact\n{}\n```{kind}", f.text);
                    }
                }
                Some(_) => s.push_str("\n\nno input-output form"),
                None => {
                    let _ = write!(s, "\n\n{}", not_analysed(&state.name.name, results));
                }
            }
            return Some(HoverText {
                markdown: s,
                span: c.keyword,
            });
        }
    }
    None
}

/// The derivation of the state's parameters, the step that fixes `name`
/// in bold (the paper's "a_11 = -p1/p2 gives p1/p2; with ...").
fn param_explanation(s: &mut String, report: &StateReport, name: &str) {
    let Some(e) = &report.explanation else {
        return;
    };
    let counts: Vec<(String, Option<u64>)> = report
        .params
        .iter()
        .map(|p| (p.name.clone(), p.values))
        .collect();
    let lines = crate::report::explain::state_lines(e, &counts, report.taylor.outputs.len().max(1));
    let mine = e.step_of(name);
    s.push_str("\n\nhow the parameters are determined (decisive coefficients):");
    for (i, line) in lines.iter().enumerate() {
        let text = crate::report::explain::markdown(line);
        if Some(i) == mine {
            let _ = write!(s, "\n{}. **{text}** ← `{name}`", i + 1);
        } else {
            let _ = write!(s, "\n{}. {text}", i + 1);
        }
    }
}

/// Why a distinguishable pair's witness cannot hold, after the pair's line
/// of a state's hover.
fn pair_explanation(line: &mut String, p: &crate::analysis::PairReport) {
    if let Some(e) = p.explanation.as_ref().filter(|e| e.fixed.is_some()) {
        let _ = write!(
            line,
            "\n  - {}",
            crate::report::explain::markdown(&crate::report::explain::pair_line(e))
        );
    }
}
