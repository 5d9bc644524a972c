use super::span::Span;

/// A syntax error: where, what was expected, what was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SyntaxError {
    pub span: Span,
    /// A full sentence, e.g. "expected an expression, found `}`".
    pub message: String,
    /// What would have been accepted here ("identifier", "`=`", ...).
    pub expected: Vec<String>,
    /// What was found, if anything ("`}`", "end of file").
    pub found: Option<String>,
}
