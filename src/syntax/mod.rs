//! The syntax layer: lexer, parser and syntax tree of `.contact` files.
//! Knows nothing of the model, the analysis, terminals or LSP.

pub mod ast;
pub mod error;
pub mod format;
pub mod lexer;
pub mod number;
pub mod parser;
pub mod span;

pub use error::SyntaxError;
pub use span::{ColumnUnit, LineCol, LineIndex, Span};

/// The result of parsing: always a tree, plus every syntax error found.
#[derive(Clone, Debug, Default)]
pub struct Parse {
    pub file: ast::File,
    pub errors: Vec<SyntaxError>,
}

/// Parses a whole file. Never panics, never fails: see `Parse`.
pub fn parse(text: &str) -> Parse {
    parser::parse(text)
}
