//! `textDocument/formatting`: the file formatted (`syntax::format`), as one
//! edit; nothing for a file with syntax errors.

use crate::lsp::convert;
use crate::lsp::view::View;
use tower_lsp_server::ls_types::TextEdit;

pub fn handle(view: &View) -> Option<Vec<TextEdit>> {
    let text = &view.snap.text;
    let formatted = crate::syntax::format::format(text)?;
    if &formatted == text {
        return Some(Vec::new());
    }
    let whole = crate::syntax::Span::new(0, text.len());
    Some(vec![convert::text_edit(view.conv(), whole, &formatted)])
}
