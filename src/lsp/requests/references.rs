//! `textDocument/references`: every use of the name under the cursor.

use crate::lsp::view::View;
use tower_lsp_server::ls_types::{Location, Position, Uri};

pub fn handle(
    view: &View,
    uri: &Uri,
    pos: Position,
    with_declaration: bool,
) -> Option<Vec<Location>> {
    let symbols = &view.snap.symbols;
    let id = symbols.symbol_at(view.offset(pos))?;
    let sym = &symbols.symbols[id];
    let mut spans = sym.refs.clone();
    if with_declaration {
        spans.push(sym.def);
        spans.sort();
    }
    let conv = view.conv();
    Some(
        spans
            .into_iter()
            .map(|s| Location::new(uri.clone(), conv.range(s)))
            .collect(),
    )
}
