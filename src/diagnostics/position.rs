//! 1-based line/column positions for the machine-readable outputs; columns
//! count Unicode scalar values (SPEC §5).

use crate::syntax::{ColumnUnit, LineIndex, Span};

/// A 1-based line and column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Position {
    pub line: u32,
    pub column: u32,
}

/// A file's text with its line index.
pub struct Located<'a> {
    pub text: &'a str,
    pub index: LineIndex,
}

impl<'a> Located<'a> {
    pub fn new(text: &'a str) -> Self {
        Located {
            text,
            index: LineIndex::new(text),
        }
    }
    pub fn position(&self, offset: usize) -> Position {
        let lc = self.index.line_col(self.text, offset, ColumnUnit::Char);
        Position {
            line: lc.line + 1,
            column: lc.col + 1,
        }
    }
    /// Start and end (exclusive end, as in SARIF and LSP).
    pub fn range(&self, span: Span) -> (Position, Position) {
        (
            self.position(span.start),
            self.position(span.end.max(span.start)),
        )
    }
}

/// One file's diagnostics, as the renderers take them.
pub struct FileDiagnostics<'a> {
    /// As the user named it (or `-` / `<stdin>`).
    pub path: &'a str,
    pub text: &'a str,
    pub diagnostics: &'a [super::Diagnostic],
}
