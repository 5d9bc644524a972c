//! `textDocument/documentSymbol`: the outline (states and their names).

use crate::lsp::convert;
use crate::lsp::view::View;
use tower_lsp_server::ls_types::DocumentSymbolResponse;

pub fn handle(view: &View) -> DocumentSymbolResponse {
    DocumentSymbolResponse::Nested(convert::document_symbols(view.conv(), &view.snap.symbols))
}
