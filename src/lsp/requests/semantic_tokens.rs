//! `textDocument/semanticTokens/full`: each name coloured by what it is.

use crate::lsp::view::View;
use crate::lsp::{convert, semantic};
use tower_lsp_server::ls_types::{SemanticTokens, SemanticTokensResult};

pub fn handle(view: &View) -> SemanticTokensResult {
    let tokens = semantic::tokens(&view.snap.parse.file, &view.snap.symbols);
    SemanticTokensResult::Tokens(SemanticTokens {
        result_id: None,
        data: convert::semantic_tokens(view.conv(), &tokens),
    })
}
