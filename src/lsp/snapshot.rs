//! What the server knows about one version of a document, computed at once
//! on every change: the tree, the names, the checked model. Immutable and
//! shared (`Arc`) by every request answered for that version.

use super::symbols::SymbolIndex;
use crate::model::{self, Checked};
use crate::syntax::{self, LineIndex, Parse};

#[derive(Debug)]
pub struct Snapshot {
    pub version: i32,
    pub text: String,
    pub index: LineIndex,
    pub parse: Parse,
    pub symbols: SymbolIndex,
    pub checked: Checked,
}

impl Snapshot {
    pub fn build(version: i32, text: String, index: LineIndex) -> Snapshot {
        let parse = syntax::parse(&text);
        let symbols = SymbolIndex::build(&parse.file);
        let checked = model::check(&parse.file);
        Snapshot {
            version,
            text,
            index,
            parse,
            symbols,
            checked,
        }
    }
}
