//! `textDocument/prepareRename`: the range of a renamable name.

use crate::lsp::view::View;
use tower_lsp_server::ls_types::{Position, PrepareRenameResponse};

pub fn handle(view: &View, pos: Position) -> Option<PrepareRenameResponse> {
    let occ = view.snap.symbols.occurrence_at(view.offset(pos));
    occ.filter(|o| o.symbol.is_some())
        .map(|o| PrepareRenameResponse::Range(view.conv().range(o.span)))
}
