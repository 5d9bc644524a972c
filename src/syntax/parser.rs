//! The parser (chumsky, pratt for expressions) with error recovery.
use super::Parse;

// TODO(issue 2): the parser.
pub fn parse(_text: &str) -> Parse {
    Parse::default()
}
