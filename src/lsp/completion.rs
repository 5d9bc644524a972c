//! Completion candidates at a cursor: the keywords that may start a
//! statement there, and the names in scope.

use super::symbols::{SymbolIndex, SymbolKind, FUNCTIONS};

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CandidateKind {
    Keyword,
    Function,
    Symbol(SymbolKind),
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Candidate {
    pub label: String,
    pub kind: CandidateKind,
    pub detail: String,
}

const TOP_KEYWORDS: &[&str] = &["sensor", "input", "output", "const", "let", "state"];
const STATE_KEYWORDS: &[&str] = &["param", "let", "constraint", "assume"];

/// The candidates at byte `offset` of `text`.
pub fn complete(text: &str, symbols: &SymbolIndex, offset: usize) -> Vec<Candidate> {
    let mut out = Vec::new();
    let in_state = symbols
        .state_at(offset)
        .filter(|&s| offset > state_open_brace(text, symbols, s));
    let keywords = if in_state.is_some() {
        STATE_KEYWORDS
    } else {
        TOP_KEYWORDS
    };
    for k in keywords {
        out.push(Candidate {
            label: (*k).to_string(),
            kind: CandidateKind::Keyword,
            detail: "keyword".into(),
        });
    }
    let mut seen = std::collections::HashSet::new();
    for id in symbols.in_scope(offset) {
        let sym = &symbols.symbols[id];
        if seen.insert(sym.name.clone()) {
            out.push(Candidate {
                label: sym.name.clone(),
                kind: CandidateKind::Symbol(sym.kind),
                detail: sym.kind.describe().into(),
            });
        }
    }
    for f in FUNCTIONS {
        out.push(Candidate {
            label: (*f).to_string(),
            kind: CandidateKind::Function,
            detail: "function".into(),
        });
    }
    out
}

/// Byte offset of the `{` of a state (its name line is not its body).
fn state_open_brace(text: &str, symbols: &SymbolIndex, state: usize) -> usize {
    let scope = &symbols.states[state];
    let from = symbols.symbols[scope.symbol].def.end.min(text.len());
    let end = scope.span.end.clamp(from, text.len());
    let mut in_string = false;
    for (i, c) in text.get(from..end).unwrap_or("").char_indices() {
        match c {
            '"' => in_string = !in_string,
            '{' if !in_string => return from + i,
            _ => {}
        }
    }
    scope.span.end
}
