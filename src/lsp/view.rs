//! What a request sees of one open document: its snapshot, the results and
//! diagnostics published for it, and the negotiated position encoding. The
//! prologue every request handler shares.

use super::encoding::{Encoding, PosConv};
use super::results::Results;
use super::snapshot::Snapshot;
use crate::diagnostics::Diagnostic;
use std::sync::Arc;
use tower_lsp_server::ls_types::Position;

pub struct View {
    pub snap: Arc<Snapshot>,
    pub results: Arc<Results>,
    pub diags: Arc<Vec<Diagnostic>>,
    pub encoding: Encoding,
}

impl View {
    /// Positions and ranges of this document in the client's encoding.
    pub fn conv(&self) -> PosConv<'_> {
        PosConv::new(&self.snap.text, &self.snap.index, self.encoding)
    }

    /// The byte offset of a client position.
    pub fn offset(&self, pos: Position) -> usize {
        self.conv().offset(pos)
    }
}
