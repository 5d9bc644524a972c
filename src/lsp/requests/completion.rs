//! `textDocument/completion`: keywords and the names in scope.

use crate::lsp::view::View;
use crate::lsp::{completion, convert};
use tower_lsp_server::ls_types::{CompletionResponse, Position};

pub fn handle(view: &View, pos: Position) -> CompletionResponse {
    let items = completion::complete(&view.snap.text, &view.snap.symbols, view.offset(pos))
        .iter()
        .map(convert::completion_item)
        .collect();
    CompletionResponse::Array(items)
}
