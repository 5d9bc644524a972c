//! Code actions as plain edits: "allow this rule for this state".

use super::snapshot::Snapshot;
use crate::syntax::ast::Item;
use crate::syntax::Span;

/// Replace `span` by `text` (an empty span inserts).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlainEdit {
    pub span: Span,
    pub text: String,
}

const MARKER: &str = "// contact-lint: allow(";

/// The edit that silences `rule` for `state`: a new
/// `// contact-lint: allow(rule)` line before the state, or the rule added
/// to an allow comment already on the line before it.
pub fn allow_rule(snap: &Snapshot, state: &str, rule: &str) -> Option<PlainEdit> {
    let decl = snap.parse.file.items.iter().find_map(|i| match i {
        Item::State(s) if s.name.name == state => Some(s),
        _ => None,
    })?;
    let text = &snap.text;
    let line_start = text[..decl.keyword.start].rfind('\n').map_or(0, |i| i + 1);
    let indent: String = text[line_start..decl.keyword.start]
        .chars()
        .take_while(|c| c.is_whitespace())
        .collect();
    if line_start > 0 {
        let prev_start = text[..line_start - 1].rfind('\n').map_or(0, |i| i + 1);
        let prev = &text[prev_start..line_start - 1];
        let prev = prev.strip_suffix('\r').unwrap_or(prev);
        if let Some(at) = prev.find(MARKER) {
            let list_start = at + MARKER.len();
            if let Some(close) = prev[list_start..].find(')') {
                let close = prev_start + list_start + close;
                let existing = &text[prev_start + list_start..close];
                if existing.split(',').any(|r| r.trim() == rule) {
                    return None;
                }
                let sep = if existing.trim().is_empty() { "" } else { ", " };
                return Some(PlainEdit {
                    span: Span::new(close, close),
                    text: format!("{sep}{rule}"),
                });
            }
        }
    }
    Some(PlainEdit {
        span: Span::new(line_start, line_start),
        text: format!("{indent}{MARKER}{rule})\n"),
    })
}
