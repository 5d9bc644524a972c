//! `textDocument/rename`: every occurrence of a name, refused when the new
//! name is no identifier or clashes with another name in scope.

use crate::lsp::symbols;
use crate::lsp::view::View;
use std::collections::HashMap;
use tower_lsp_server::jsonrpc::{Error, Result};
use tower_lsp_server::ls_types::{Position, TextEdit, Uri, WorkspaceEdit};

pub fn handle(
    view: &View,
    uri: &Uri,
    pos: Position,
    new_name: String,
) -> Result<Option<WorkspaceEdit>> {
    let table = &view.snap.symbols;
    let Some(id) = table.symbol_at(view.offset(pos)) else {
        return Ok(None);
    };
    if !symbols::is_identifier(&new_name) {
        return Err(Error::invalid_params(format!(
            "`{new_name}` is not an identifier"
        )));
    }
    if let Some(other) = table.clashes(id, &new_name) {
        let kind = table.symbols[other].kind.describe();
        return Err(Error::invalid_params(format!(
            "`{new_name}` is already a {kind} here"
        )));
    }
    let conv = view.conv();
    let edits = table
        .all_spans(id)
        .into_iter()
        .map(|s| TextEdit::new(conv.range(s), new_name.clone()))
        .collect();
    Ok(Some(WorkspaceEdit {
        changes: Some(HashMap::from([(uri.clone(), edits)])),
        ..Default::default()
    }))
}
