//! Turns what the layers report (syntax errors, model issues, analysis
//! verdicts) into `Diagnostic`s at their rules' default severities.

use crate::analysis::present::note_text::joined;
use crate::analysis::{FileReport, Identifiability, PairVerdict, StateReport};
use crate::model::diagnostic::{Diagnostic, Edit, Fix, Rule};
use crate::model::{Model, StateModel};
use crate::syntax::{ast, LineIndex, Span, SyntaxError};

pub fn from_syntax_error(error: &SyntaxError) -> Diagnostic {
    let mut d = Diagnostic::new(Rule::SyntaxError, error.span, error.message.clone());
    if !error.expected.is_empty() && !error.message.contains("expected") {
        d.help = Some(format!("expected {}", error.expected.join(", ")));
    }
    d
}

/// The diagnostics of an analysis report. `text` and `file` are those the
/// model was checked from (for the spans of fixes).
pub fn from_report(
    report: &FileReport,
    model: &Model,
    file: &ast::File,
    text: &str,
) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for sr in &report.states {
        let Some(sm) = model.states.iter().find(|s| s.name == sr.name) else {
            continue;
        };
        state_diagnostics(sr, sm, file, text, &mut out);
    }
    // A pair is reported as a pair; a class of three or more once per member.
    let mut classes = indistinguishable_classes(report);
    classes.retain(|c| c.len() > 2);
    for class in &classes {
        class_diagnostics(class, report, model, &mut out);
    }
    let same_class =
        |a: &String, b: &String| classes.iter().any(|c| c.contains(a) && c.contains(b));
    for pr in &report.pairs {
        let [a, b] = &pr.states;
        let (Some(sa), Some(sb)) = (find_state(model, a), find_state(model, b)) else {
            continue;
        };
        let mut help: Vec<String> = pr.witness.iter().map(|w| format!("witness: {w}")).collect();
        // The verdict rests on finitely many Taylor orders: say so.
        help.extend(pr.order_limits.iter().map(ToString::to_string));
        let witness = (!help.is_empty()).then(|| help.join("\n"));
        if let Some(message) = &pr.internal_error {
            out.push(
                internal_error(sa.name_span, format!("pair {a}, {b}"), message)
                    .with_label(sb.name_span, format!("{b} declared here"))
                    .in_state(a.clone()),
            );
            continue;
        }
        match &pr.verdict {
            PairVerdict::Distinguishable => {}
            // A class of three or more is reported once per member above.
            PairVerdict::Indistinguishable if same_class(a, b) => {}
            PairVerdict::Indistinguishable => {
                for (this, other) in [(sa, sb), (sb, sa)] {
                    let mut d = Diagnostic::new(
                        Rule::IndistinguishableStates,
                        this.name_span,
                        format!(
                            "states {} and {} are indistinguishable: each reproduces every output of the other",
                            this.name, other.name
                        ),
                    )
                    .with_label(other.name_span, format!("{} declared here", other.name))
                    .in_state(this.name.clone());
                    d.help = witness.clone();
                    out.push(d);
                }
            }
            PairVerdict::Nested { special, general } => {
                let (Some(ss), Some(sg)) = (find_state(model, special), find_state(model, general))
                else {
                    continue;
                };
                let message = format!(
                    "state {special} is nested in {general}: every output of {special} can be produced by {general}, not conversely"
                );
                for (this, other, role) in
                    [(ss, sg, "the general state"), (sg, ss, "the special state")]
                {
                    let mut d =
                        Diagnostic::new(Rule::NestedStates, this.name_span, message.clone())
                            .with_label(other.name_span, format!("{} ({role})", other.name))
                            .in_state(this.name.clone());
                    d.help = witness.clone();
                    out.push(d);
                }
            }
            PairVerdict::Inconclusive => {
                let why = if pr.notes.is_empty() {
                    String::new()
                } else {
                    format!(": {}", joined(&pr.notes, "; "))
                };
                let mut d = Diagnostic::new(
                    Rule::AnalysisInconclusive,
                    sa.name_span,
                    format!("could not decide whether {a} and {b} are distinguishable{why}"),
                )
                .with_label(sb.name_span, format!("{b} declared here"))
                .in_state(a.clone());
                // A pair's notes without a limit (no point on a surface)
                // get no help, as before; one with a limit gets the state's.
                if pr.notes.iter().any(|n| n.limit().is_some()) {
                    d.help = inconclusive_help(&pr.notes, "the states");
                }
                out.push(d);
            }
        }
    }
    out
}

/// Classes of states proven pairwise indistinguishable, each in the
/// report's state order, of two or more: built greedily in that order,
/// a state joining the first class all of whose members it was proven
/// indistinguishable from. Every pair inside a class is proven; a
/// connected chain is not enough, since "reproduces" need not be
/// transitive at the boundary of a region (`assume k != 0` against a
/// state with k = 0).
pub fn indistinguishable_classes(report: &FileReport) -> Vec<Vec<String>> {
    let proven = |a: &String, b: &String| {
        report.pairs.iter().any(|p| {
            p.verdict == PairVerdict::Indistinguishable
                && ((&p.states[0] == a && &p.states[1] == b)
                    || (&p.states[0] == b && &p.states[1] == a))
        })
    };
    let mut classes: Vec<Vec<String>> = Vec::new();
    for s in &report.states {
        match classes
            .iter_mut()
            .find(|c| c.iter().all(|m| proven(m, &s.name)))
        {
            Some(c) => c.push(s.name.clone()),
            None => classes.push(vec![s.name.clone()]),
        }
    }
    classes.retain(|c| c.len() > 1);
    classes
}

/// One `indistinguishable-states` diagnostic on each member of a class of
/// three or more, naming the class (not one per pair: a class of 32 has
/// 496 pairs), with the witnesses of the member's pairs as help.
fn class_diagnostics(
    class: &[String],
    report: &FileReport,
    model: &Model,
    out: &mut Vec<Diagnostic>,
) {
    const SHOWN: usize = 3;
    let listed = match class.split_last() {
        Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
        None => return,
    };
    for name in class {
        let Some(this) = find_state(model, name) else {
            continue;
        };
        let mut d = Diagnostic::new(
            Rule::IndistinguishableStates,
            this.name_span,
            format!(
                "states {listed} are indistinguishable: each reproduces every output of the others ({} states that no output tells apart)",
                class.len()
            ),
        )
        .in_state(name.clone());
        for other in class.iter().filter(|o| *o != name) {
            if let Some(o) = find_state(model, other) {
                d = d.with_label(o.name_span, format!("{other} declared here"));
            }
        }
        let witnesses: Vec<String> = report
            .pairs
            .iter()
            .filter(|p| {
                p.verdict == PairVerdict::Indistinguishable
                    && p.states.contains(name)
                    && p.states.iter().all(|s| class.contains(s))
            })
            .flat_map(|p| p.witness.iter().map(|w| format!("witness: {w}")))
            .collect();
        let mut help: Vec<String> = witnesses.iter().take(SHOWN).cloned().collect();
        if witnesses.len() > SHOWN {
            help.push(format!(
                "and {} more witnesses (`analyze` lists every pair)",
                witnesses.len() - SHOWN
            ));
        }
        d.help = (!help.is_empty()).then(|| help.join("\n"));
        out.push(d);
    }
}

/// A panic in the analysis of `what` (a bug, caught by `analysis::guard`).
fn internal_error(span: Span, what: String, message: &str) -> Diagnostic {
    Diagnostic::new(
        Rule::InternalError,
        span,
        format!("internal error while analysing {what}: {message}"),
    )
    .with_help("this is a bug in contact-lint; the rest of the file was still analysed. Please report it with this file")
}

fn find_state<'m>(model: &'m Model, name: &str) -> Option<&'m StateModel> {
    model.states.iter().find(|s| s.name == name)
}

fn state_diagnostics(
    sr: &StateReport,
    sm: &StateModel,
    file: &ast::File,
    text: &str,
    out: &mut Vec<Diagnostic>,
) {
    let name = &sr.name;
    if let Some(message) = &sr.internal_error {
        out.push(
            internal_error(sm.name_span, format!("state {name}"), message).in_state(name.clone()),
        );
        return;
    }
    match sr.identifiability {
        Identifiability::Inconsistent => {
            let mut d = Diagnostic::new(
                Rule::InconsistentConstraints,
                sm.name_span,
                format!("state {name} is inconsistent: no real parameter values satisfy its constraints and assumptions"),
            )
            .in_state(name.clone());
            for a in sm.assumptions.iter().filter(|a| !a.implicit) {
                d = d.with_label(a.span, "assumption");
            }
            for e in &sm.equations {
                if e.kind == crate::model::EquationKind::Param {
                    d = d.with_label(e.span, "parameter constraint");
                }
            }
            out.push(d);
            return;
        }
        Identifiability::Inconclusive => {
            let why = if sr.notes.is_empty() {
                "a limit was hit".to_string()
            } else {
                joined(&sr.notes, "; ")
            };
            let mut d = Diagnostic::new(
                Rule::AnalysisInconclusive,
                sm.name_span,
                format!("identifiability of state {name} is inconclusive: {why}"),
            )
            .in_state(name.clone());
            d.help = inconclusive_help(&sr.notes, "the state");
            out.push(d);
        }
        _ => {}
    }
    let fix = sr
        .suggestion
        .as_ref()
        .and_then(|s| assume_fix(&s.assumptions, sm, file, text));
    for pr in &sr.params {
        let Some(param) = sm.params.iter().find(|p| p.name == pr.name) else {
            continue;
        };
        match pr.identifiability {
            Identifiability::Local => {
                let mut message = format!("parameter {} only locally identifiable", pr.name);
                if let Some(n) = pr.values {
                    message.push_str(&format!(": {n} values"));
                }
                let maps: Vec<String> = pr
                    .distinct_images()
                    .iter()
                    .map(|im| format!("{} -> {im}", pr.name))
                    .collect();
                if !maps.is_empty() {
                    message.push_str(", ");
                    message.push_str(&maps.join(", "));
                }
                let mut d = Diagnostic::new(Rule::LocalIdentifiability, param.span, message)
                    .in_state(name.clone());
                match sr.maps_moving(pr).as_slice() {
                    [] => {}
                    [map] => d.help = Some(format!("the other solution: {map}")),
                    maps => d.help = Some(format!("the other solutions: {}", maps.join("; "))),
                }
                let fixes_this = sr
                    .suggestion
                    .as_ref()
                    .is_some_and(|s| s.fixes.is_empty() || s.fixes.contains(&pr.name));
                if fixes_this {
                    d.fix = fix.clone();
                }
                out.push(d);
            }
            Identifiability::Unidentifiable => {
                let mut d = Diagnostic::new(
                    Rule::UnidentifiableParam,
                    param.span,
                    format!("parameter {} is not identifiable from the sensors", pr.name),
                )
                .in_state(name.clone());
                let combos: Vec<&crate::analysis::Expression> = sr
                    .combinations
                    .iter()
                    .filter(|c| c.involves(&pr.name))
                    .collect();
                let mut help: Vec<String> = Vec::new();
                match combos.len() {
                    0 => {}
                    1 => help.push(format!("identifiable combination: {}", combos[0])),
                    _ => help.push(format!(
                        "identifiable combinations: {}",
                        combos
                            .iter()
                            .map(|c| c.text.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    )),
                }
                // The symmetries that move this parameter say why.
                for g in sr.symmetries.iter().filter(|g| g.involves(&pr.name)) {
                    help.push(format!("the outputs do not change along {g}"));
                }
                d.help = (!help.is_empty()).then(|| help.join("\n"));
                out.push(d);
            }
            _ => {}
        }
    }
}

/// The edit that inserts `lines` (e.g. `assume p1 > 0`) as the last
/// members of the state, indented like the members above them.
pub fn assume_fix(lines: &[String], sm: &StateModel, file: &ast::File, text: &str) -> Option<Fix> {
    if lines.is_empty() {
        return None;
    }
    let decl = file.items.iter().find_map(|item| match item {
        ast::Item::State(s) if s.name.span == sm.name_span => Some(s),
        _ => None,
    })?;
    let close = decl.close_brace?;
    let index = LineIndex::new(text);
    let close_lc = index.line_col(text, close.start, crate::syntax::ColumnUnit::Byte);
    let line_range = index.line_range(text, close_lc.line as usize)?;
    let before_close = &text[line_range.start..close.start];
    // The file's own line ending (LF, CRLF or a lone CR, see `LineIndex`).
    let newline = match text.find(['\r', '\n']).map(|i| &text[i..]) {
        Some(rest) if rest.starts_with("\r\n") => "\r\n",
        Some(rest) if rest.starts_with('\r') => "\r",
        _ => "\n",
    };
    let edit = if before_close.trim().is_empty() {
        // `}` starts its line: insert whole lines before it.
        let indent = member_indent(decl, text, &index).unwrap_or_else(|| "    ".to_string());
        Edit {
            span: Span::new(line_range.start, line_range.start),
            new_text: lines
                .iter()
                .map(|l| format!("{indent}{l}{newline}"))
                .collect(),
        }
    } else {
        Edit {
            span: Span::new(close.start, close.start),
            new_text: lines.iter().map(|l| format!("{l} ")).collect(),
        }
    };
    let quoted: Vec<String> = lines.iter().map(|l| format!("`{l}`")).collect();
    Some(Fix {
        title: format!("add {}", quoted.join(" and ")),
        edits: vec![edit],
    })
}

/// The indentation of the line of the state's last member.
fn member_indent(decl: &ast::StateDecl, text: &str, index: &LineIndex) -> Option<String> {
    let last = decl.members.last()?;
    let start = match last {
        ast::Member::Param(n) => n.span.start,
        ast::Member::Let(l) => l.span.start,
        ast::Member::Constraint(c) => c.span.start,
        ast::Member::Assume(a) => a.span.start,
    };
    let lc = index.line_col(text, start, crate::syntax::ColumnUnit::Byte);
    let range = index.line_range(text, lc.line as usize)?;
    let line = &text[range];
    let indent: String = line
        .chars()
        .take_while(|c| *c == ' ' || *c == '\t')
        .collect();
    Some(indent)
}

/// What helps an inconclusive state: raising a limit helps only where one
/// the user can raise stopped it (time, memory); the checks' size limits
/// (critical pairs, terms, degree) are fixed, so only a simpler state does.
fn inconclusive_help(notes: &[crate::analysis::Note], what: &str) -> Option<String> {
    use crate::algebra::Limit;
    let limits: Vec<&Limit> = notes
        .iter()
        .filter_map(|n| n.limit())
        .map(|e| &e.limit)
        .collect();
    let raisable = |l: &&Limit| matches!(l, Limit::Time(_) | Limit::FileTime(_) | Limit::Memory(_));
    if notes.is_empty() || limits.iter().any(raisable) {
        return Some(format!(
            "raise the limit (`--timeout`, `--file-timeout`, `--max-memory`) or simplify {what}"
        ));
    }
    (!limits.is_empty()).then(|| {
        format!("simplify {what} (fewer parameters): the checks' size limits are fixed, so a higher `--timeout` does not help")
    })
}
