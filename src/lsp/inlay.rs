//! Inlay hints: each parameter's identifiability class after its name.

use super::hover::short_class;
use super::results::Results;
use super::snapshot::Snapshot;
use super::symbols::SymbolKind;

/// A hint to show at byte offset `at`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Hint {
    pub at: usize,
    pub label: String,
}

/// Hints for the parameters declared inside `range` (byte offsets).
pub fn param_hints(snap: &Snapshot, results: &Results, range: std::ops::Range<usize>) -> Vec<Hint> {
    let symbols = &snap.symbols;
    let mut out = Vec::new();
    for sym in &symbols.symbols {
        if sym.kind != SymbolKind::Param || sym.def.end < range.start || sym.def.start > range.end {
            continue;
        }
        let Some(state) = sym.state else { continue };
        let state_name = &symbols.symbols[symbols.states[state].symbol].name;
        let report = results
            .state(state_name)
            .and_then(|r| r.params.iter().find(|p| p.name == sym.name));
        if let Some(p) = report {
            out.push(Hint {
                at: sym.def.end,
                label: short_class(p),
            });
        }
    }
    out
}
