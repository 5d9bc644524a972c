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
pub use parser::Parse;
pub use span::{ColumnUnit, LineCol, LineIndex, Span};

/// Parses a whole file. Never panics, never fails: see `Parse`.
///
/// Errors are sorted by position, one per mistake (the parser resumes at the
/// next statement keyword or `}`). Expressions deeper than
/// `parser::MAX_NESTING` or longer than `parser::MAX_OPERATORS` become
/// `ExprKind::Error` with a diagnostic, so any tree it returns is at most
/// `MAX_NESTING + MAX_OPERATORS + 1` deep.
pub fn parse(text: &str) -> Parse {
    parser::parse(text)
}
