//! `textDocument/inlayHint`: each parameter's class beside its declaration.

use crate::lsp::view::View;
use crate::lsp::{convert, inlay};
use tower_lsp_server::ls_types::{InlayHint, Range};

pub fn handle(view: &View, range: Range) -> Vec<InlayHint> {
    let conv = view.conv();
    let span = conv.span(range);
    inlay::param_hints(&view.snap, &view.results, span.range())
        .iter()
        .map(|h| convert::inlay_hint(conv, h))
        .collect()
}
