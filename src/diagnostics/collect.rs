//! The one pipeline shared by the CLI and the language server:
//! text -> parse -> check -> analyze -> diagnostics, keeping every
//! intermediate result.

use super::config::Config;
use super::convert;
use super::suppress::Suppressions;
use crate::algebra::Budget;
use crate::analysis::{self, FileReport, Options};
use crate::model::diagnostic::{Diagnostic, Rule, Severity};
use crate::model::{self, Checked, Model};
use crate::syntax::{self, Parse, Span};

/// Everything learnt about one file.
#[derive(Clone, Debug)]
pub struct Collected {
    /// The text that was checked (bad UTF-8 replaced, see `collect_bytes`).
    pub text: String,
    pub parse: Parse,
    pub checked: Checked,
    /// The analysis of the states fit for it; `None` when a file-level
    /// error made the analysis meaningless.
    pub report: Option<FileReport>,
    pub suppressions: Suppressions,
    /// Every diagnostic, configured and suppressed, sorted by position.
    pub diagnostics: Vec<Diagnostic>,
}

impl Collected {
    /// Whether the analysis of a state or pair panicked (see
    /// `analysis::guard`): a failure of the tool, not a finding.
    pub fn has_internal_errors(&self) -> bool {
        self.report.as_ref().is_some_and(|r| {
            r.states.iter().any(|s| s.internal_error.is_some())
                || r.pairs.iter().any(|p| p.internal_error.is_some())
        })
    }
}

/// Parses and checks `text`: the front end's diagnostics (at default
/// severities, before configuration and suppression).
pub fn front_end(text: &str, budget: &Budget) -> (Parse, Checked, Vec<Diagnostic>) {
    let parse = syntax::parse(text);
    let checked = model::check_within(&parse.file, budget);
    let mut diagnostics: Vec<Diagnostic> = parse
        .errors
        .iter()
        .map(convert::from_syntax_error)
        .collect();
    diagnostics.extend(checked.issues.iter().cloned());
    drop_follow_on(&parse, text, &mut diagnostics);
    (parse, checked, diagnostics)
}

/// Drops `unused-param` and `unused-sensor` for a name that occurs in a
/// part of the file the parser could not read (the name may well be used
/// there): an identifier token that is no identifier of the tree. A
/// parameter counts only within its state.
pub fn drop_follow_on(parse: &Parse, text: &str, diagnostics: &mut Vec<Diagnostic>) {
    if parse.errors.is_empty() {
        return;
    }
    let mut parsed = std::collections::HashSet::new();
    idents_of_file(&parse.file, &mut |span| {
        parsed.insert(span);
    });
    let orphans: Vec<(Span, &str)> = syntax::lexer::lex(text)
        .into_iter()
        .filter(|(t, span)| *t == syntax::lexer::Token::Ident && !parsed.contains(span))
        .filter_map(|(_, span)| Some((span, text.get(span.range())?)))
        .collect();
    let state_span = |name: &str| {
        parse.file.items.iter().find_map(|i| match i {
            syntax::ast::Item::State(s) if s.name.name == name => Some(s.span),
            _ => None,
        })
    };
    diagnostics.retain(|d| {
        let Some(name) = text.get(d.span.range()) else {
            return true;
        };
        let within = match (d.rule, &d.state) {
            (Rule::UnusedSensor, _) => None,
            (Rule::UnusedParam, Some(state)) => match state_span(state) {
                Some(span) => Some(span),
                None => return true,
            },
            _ => return true,
        };
        !orphans.iter().any(|(span, word)| {
            *word == name && within.is_none_or(|w| w.start <= span.start && span.end <= w.end)
        })
    });
}

/// Calls `f` with the span of every identifier in the tree.
fn idents_of_file(file: &syntax::ast::File, f: &mut dyn FnMut(Span)) {
    use syntax::ast::{Item, Member};
    for item in &file.items {
        match item {
            Item::Names(n) => n.names.iter().for_each(|i| f(i.span)),
            Item::Const(c) => {
                f(c.name.span);
                idents_of_expr(&c.value, f);
            }
            Item::Let(l) => {
                f(l.name.span);
                idents_of_expr(&l.value, f);
            }
            Item::State(s) => {
                f(s.name.span);
                for m in &s.members {
                    match m {
                        Member::Param(n) => n.names.iter().for_each(|i| f(i.span)),
                        Member::Let(l) => {
                            f(l.name.span);
                            idents_of_expr(&l.value, f);
                        }
                        Member::Constraint(c) => {
                            idents_of_expr(&c.lhs, f);
                            idents_of_expr(&c.rhs, f);
                        }
                        Member::Assume(a) => idents_of_expr(&a.expr, f),
                    }
                }
            }
        }
    }
}

fn idents_of_expr(e: &syntax::ast::Expr, f: &mut dyn FnMut(Span)) {
    use syntax::ast::ExprKind;
    // An explicit stack: trees are at most a few hundred deep (see
    // `syntax::parse`), but no recursion is needed to walk them.
    let mut stack = vec![e];
    while let Some(e) = stack.pop() {
        match &e.kind {
            ExprKind::Name(i) => f(i.span),
            ExprKind::Call { func, arg } => {
                f(func.span);
                stack.push(arg);
            }
            ExprKind::Neg(x) | ExprKind::Paren(x) => stack.push(x),
            ExprKind::Binary { lhs, rhs, .. } => {
                stack.push(lhs);
                stack.push(rhs);
            }
            ExprKind::Number(_) | ExprKind::Error => {}
        }
    }
}

/// The part of the model fit for analysis: `None` if an error outside every
/// state (a syntax error between states, missing inputs/outputs) makes the
/// whole file unfit, otherwise the model without the states that contain an
/// error.
pub fn analyzable(parse: &Parse, checked: &Checked, front: &[Diagnostic]) -> Option<Model> {
    let state_spans: Vec<(String, Span)> = parse
        .file
        .items
        .iter()
        .filter_map(|i| match i {
            syntax::ast::Item::State(s) => Some((s.name.name.clone(), s.span)),
            _ => None,
        })
        .collect();
    let mut bad_states = std::collections::BTreeSet::new();
    for d in front
        .iter()
        .filter(|d| d.rule.default_severity() == Severity::Error)
    {
        let owner = d.state.clone().or_else(|| {
            state_spans
                .iter()
                .find(|(_, span)| {
                    span.start <= d.span.start && d.span.start < span.end.max(span.start + 1)
                })
                .map(|(name, _)| name.clone())
        });
        match owner {
            Some(name) => {
                bad_states.insert(name);
            }
            None => return None,
        }
    }
    let mut model = checked.model.clone();
    let (keep, drop): (Vec<_>, Vec<_>) = model
        .states
        .into_iter()
        .partition(|s| !bad_states.contains(&s.name));
    model.states = keep;
    model.skipped.extend(drop.into_iter().map(|s| s.name));
    Some(model)
}

/// Applies suppressions and configuration, and sorts by position.
pub fn finish(
    mut diagnostics: Vec<Diagnostic>,
    suppressions: &Suppressions,
    config: &Config,
) -> Vec<Diagnostic> {
    diagnostics.extend(suppressions.problems.iter().cloned());
    let mut diagnostics = config.apply(suppressions.apply(diagnostics));
    diagnostics.sort_by(|a, b| {
        (a.span.start, a.span.end, a.rule.name()).cmp(&(b.span.start, b.span.end, b.rule.name()))
    });
    diagnostics
}

/// The whole pipeline for one file's text.
pub fn collect(text: &str, config: &Config, options: &Options) -> Collected {
    collect_with(text.to_string(), Vec::new(), config, options)
}

/// The pipeline for raw bytes: invalid UTF-8 becomes a `syntax-error` at the
/// first bad byte, and the rest is checked with bad bytes replaced by U+FFFD.
pub fn collect_bytes(bytes: &[u8], config: &Config, options: &Options) -> Collected {
    match std::str::from_utf8(bytes) {
        Ok(text) => collect(text, config, options),
        Err(e) => {
            let at = e.valid_up_to();
            let text = String::from_utf8_lossy(bytes).into_owned();
            let end = text[at..].chars().next().map_or(at, |c| at + c.len_utf8());
            let d = Diagnostic::new(
                Rule::SyntaxError,
                Span::new(at, end),
                format!("invalid UTF-8 at byte {at}"),
            )
            .with_help("files must be UTF-8; the rest was checked with each bad byte sequence replaced by U+FFFD");
            collect_with(text, vec![d], config, options)
        }
    }
}

fn collect_with(
    text: String,
    mut diagnostics: Vec<Diagnostic>,
    config: &Config,
    options: &Options,
) -> Collected {
    // The lowering runs under the file's time limit too.
    let (parse, checked, front) = front_end(&text, &fresh(options).budget);
    diagnostics.extend(front);
    let report = analyzable(&parse, &checked, &diagnostics).map(|model| {
        let report = analysis::analyze(&model, &fresh(options));
        let unused: Vec<Span> = diagnostics
            .iter()
            .filter(|d| d.rule == Rule::UnusedParam)
            .map(|d| d.span)
            .collect();
        // An unused parameter is trivially unidentifiable: say it once.
        diagnostics.extend(
            convert::from_report(&report, &model, &parse.file, &text)
                .into_iter()
                .filter(|d| !(d.rule == Rule::UnidentifiableParam && unused.contains(&d.span))),
        );
        report
    });
    let suppressions = Suppressions::of(&parse.file, &text);
    let diagnostics = finish(diagnostics, &suppressions, config);
    Collected {
        text,
        parse,
        checked,
        report,
        suppressions,
        diagnostics,
    }
}

/// The options with the time budget restarted now (a `Budget`'s deadlines
/// are absolute, and each file gets the whole limits).
pub fn fresh(options: &Options) -> Options {
    let mut options = options.clone();
    options.budget = options.budget.restart_file();
    options
}
