//! `textDocument/definition`: where the name under the cursor is declared.

use crate::lsp::view::View;
use tower_lsp_server::ls_types::{GotoDefinitionResponse, Location, Position, Uri};

pub fn handle(view: &View, uri: &Uri, pos: Position) -> Option<GotoDefinitionResponse> {
    let symbols = &view.snap.symbols;
    let id = symbols.symbol_at(view.offset(pos))?;
    let def = symbols.symbols[id].def;
    Some(GotoDefinitionResponse::Scalar(Location::new(
        uri.clone(),
        view.conv().range(def),
    )))
}
