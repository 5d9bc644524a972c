//! Per-state suppressions: `// contact-lint: allow(rule-name, other-rule)`
//! on the line before a `state` (other comment-only lines may sit between)
//! silences those rules for that state's diagnostics.

use super::{config, rules};
use crate::model::diagnostic::{Diagnostic, Rule};
use crate::syntax::{ast, ColumnUnit, LineIndex, Span};
use std::collections::{BTreeMap, BTreeSet};

const MARKER: &str = "contact-lint:";

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Suppressions {
    /// State name -> the rules allowed in it.
    pub allowed: BTreeMap<String, BTreeSet<Rule>>,
    /// `unknown-rule` diagnostics for names that are not rules.
    pub problems: Vec<Diagnostic>,
}

impl Suppressions {
    /// Finds the allow comments of a parsed file.
    pub fn of(file: &ast::File, text: &str) -> Suppressions {
        let index = LineIndex::new(text);
        let line_of = |offset: usize| index.line_col(text, offset, ColumnUnit::Byte).line as usize;
        let states: Vec<(usize, &ast::StateDecl)> = file
            .items
            .iter()
            .filter_map(|i| match i {
                ast::Item::State(s) => Some((line_of(s.keyword.start), s)),
                _ => None,
            })
            .collect();
        let mut out = Suppressions::default();
        for comment in &file.comments {
            let Some(source) = text.get(comment.span.range()) else {
                continue;
            };
            let Some(names) = allow_list(source) else {
                continue;
            };
            let line = line_of(comment.span.start);
            let Some((_, state)) = states.iter().find(|(state_line, _)| {
                *state_line > line && only_comments_between(text, &index, line, *state_line)
            }) else {
                continue;
            };
            let entry = out.allowed.entry(state.name.name.clone()).or_default();
            for (start, end) in names {
                let name = &source[start..end];
                let span = Span::new(comment.span.start + start, comment.span.start + end);
                match rules::rule(name) {
                    Some(rule) => {
                        entry.insert(rule.rule);
                    }
                    None => out.problems.push(
                        Diagnostic::new(
                            Rule::UnknownRule,
                            span,
                            format!("unknown rule `{name}` in allow comment"),
                        )
                        .with_help(config::did_you_mean(name))
                        .in_state(state.name.name.clone()),
                    ),
                }
            }
        }
        out
    }

    /// Drops the diagnostics of allowed rules in their states.
    pub fn apply(&self, diagnostics: Vec<Diagnostic>) -> Vec<Diagnostic> {
        diagnostics
            .into_iter()
            .filter(|d| {
                !d.state
                    .as_ref()
                    .and_then(|s| self.allowed.get(s))
                    .is_some_and(|rules| rules.contains(&d.rule))
            })
            .collect()
    }
}

/// The byte ranges (within `comment`, which starts with `//`) of the names
/// in `contact-lint: allow(a, b)`, or `None` if it is no allow comment.
fn allow_list(comment: &str) -> Option<Vec<(usize, usize)>> {
    let body = comment.strip_prefix("//")?;
    let trimmed = body.trim_start();
    let rest = trimmed.strip_prefix(MARKER)?.trim_start();
    let rest = rest.strip_prefix("allow")?.trim_start();
    let inner = rest.strip_prefix('(')?;
    let close = inner.find(')')?;
    let inner_start = comment.len() - inner.len();
    let mut names = Vec::new();
    let mut pos = 0;
    for part in inner[..close].split(',') {
        let lead = part.len() - part.trim_start().len();
        let name = part.trim();
        if !name.is_empty() {
            let start = inner_start + pos + lead;
            names.push((start, start + name.len()));
        }
        pos += part.len() + 1;
    }
    Some(names)
}

/// Whether every line strictly between `from` and `to` holds only a comment.
fn only_comments_between(text: &str, index: &LineIndex, from: usize, to: usize) -> bool {
    (from + 1..to).all(|l| {
        index
            .line_range(text, l)
            .is_some_and(|r| text[r].trim_start().starts_with("//"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allow_list_finds_names() {
        let c = "// contact-lint: allow(unused-param,  nested-states )";
        let got: Vec<&str> = allow_list(c)
            .unwrap()
            .into_iter()
            .map(|(s, e)| &c[s..e])
            .collect();
        assert_eq!(got, vec!["unused-param", "nested-states"]);
        assert_eq!(allow_list("// just a comment"), None);
        assert_eq!(allow_list("// contact-lint: allow()"), Some(vec![]));
    }
}
