//! Tokens of the `.contact` language (logos).
//!
//! Tokens carry no data: their text is `&text[span.range()]`. That keeps
//! `Token` `Copy` and lets the LSP and the parser share one token type.

use super::span::Span;
use logos::Logos;

#[derive(Logos, Clone, Copy, Debug, PartialEq, Eq, Hash)]
// Whitespace (CR of CRLF included) and a byte-order mark are insignificant.
#[logos(skip r"[ \t\r\n\f\u{FEFF}]+")]
pub enum Token {
    #[token("sensor")]
    Sensor,
    #[token("input")]
    Input,
    #[token("output")]
    Output,
    #[token("const")]
    Const,
    #[token("let")]
    Let,
    #[token("state")]
    State,
    #[token("param")]
    Param,
    #[token("constraint")]
    Constraint,
    #[token("assume")]
    Assume,

    #[regex(r"[\p{XID_Start}_]\p{XID_Continue}*")]
    Ident,
    #[regex(r"[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?")]
    Number,
    /// `"..."`, quotes included, on one line.
    #[regex(r#""[^"\r\n]*""#)]
    String,
    /// A `"` whose line ends before the closing quote.
    #[regex(r#""[^"\r\n]*"#, allow_greedy = true)]
    UnterminatedString,
    /// `// ...` to the end of the line (the CR of CRLF excluded).
    #[regex(r"//[^\r\n]*", allow_greedy = true)]
    Comment,

    #[token("+")]
    Plus,
    #[token("-")]
    Minus,
    #[token("*")]
    Star,
    #[token("/")]
    Slash,
    #[token("^")]
    Caret,
    #[token("=")]
    Eq,
    #[token("!=")]
    NotEq,
    #[token(">")]
    Greater,
    #[token("<")]
    Less,
    #[token("(")]
    LParen,
    #[token(")")]
    RParen,
    #[token("{")]
    LBrace,
    #[token("}")]
    RBrace,
    #[token(",")]
    Comma,

    /// Characters that start no token; adjacent ones are merged.
    Error,
}

impl Token {
    /// Whether this token starts a statement (all keywords do).
    pub fn is_keyword(self) -> bool {
        matches!(
            self,
            Token::Sensor
                | Token::Input
                | Token::Output
                | Token::Const
                | Token::Let
                | Token::State
                | Token::Param
                | Token::Constraint
                | Token::Assume
        )
    }

    /// Whether this token can occur inside an expression.
    pub fn is_expression(self) -> bool {
        matches!(
            self,
            Token::Ident
                | Token::Number
                | Token::Plus
                | Token::Minus
                | Token::Star
                | Token::Slash
                | Token::Caret
                | Token::LParen
                | Token::RParen
        )
    }

    /// How the token reads in a message when its text is not shown.
    pub fn describe(self) -> &'static str {
        match self {
            Token::Sensor => "`sensor`",
            Token::Input => "`input`",
            Token::Output => "`output`",
            Token::Const => "`const`",
            Token::Let => "`let`",
            Token::State => "`state`",
            Token::Param => "`param`",
            Token::Constraint => "`constraint`",
            Token::Assume => "`assume`",
            Token::Ident => "an identifier",
            Token::Number => "a number",
            Token::String => "a string",
            Token::UnterminatedString => "an unterminated string",
            Token::Comment => "a comment",
            Token::Plus => "`+`",
            Token::Minus => "`-`",
            Token::Star => "`*`",
            Token::Slash => "`/`",
            Token::Caret => "`^`",
            Token::Eq => "`=`",
            Token::NotEq => "`!=`",
            Token::Greater => "`>`",
            Token::Less => "`<`",
            Token::LParen => "`(`",
            Token::RParen => "`)`",
            Token::LBrace => "`{`",
            Token::RBrace => "`}`",
            Token::Comma => "`,`",
            Token::Error => "an unexpected character",
        }
    }
}

/// Every token of `text` with its byte span, comments and error tokens
/// included, whitespace excluded. Never panics; unknown characters become
/// `Token::Error` (one token per run of adjacent unknown characters).
pub fn lex(text: &str) -> Vec<(Token, Span)> {
    let mut out: Vec<(Token, Span)> = Vec::new();
    let mut lexer = Token::lexer(text);
    while let Some(result) = lexer.next() {
        let span = Span::from(lexer.span());
        let token = result.unwrap_or(Token::Error);
        if token == Token::Error {
            if let Some((Token::Error, last)) = out.last_mut() {
                if last.end == span.start {
                    last.end = span.end;
                    continue;
                }
            }
        }
        out.push((token, span));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<Token> {
        lex(text).into_iter().map(|(t, _)| t).collect()
    }

    #[test]
    fn keywords_identifiers_and_numbers() {
        assert_eq!(
            kinds("sensor sensors θ _x 0.5 1e-3 2E+4"),
            vec![
                Token::Sensor,
                Token::Ident,
                Token::Ident,
                Token::Ident,
                Token::Number,
                Token::Number,
                Token::Number
            ]
        );
    }

    #[test]
    fn operators_strings_and_comments() {
        let text = "a != b // note\r\n\"doc\" \"open\n{}(),+-*/^=<>";
        let tokens = lex(text);
        let kinds: Vec<Token> = tokens.iter().map(|t| t.0).collect();
        assert_eq!(
            kinds,
            vec![
                Token::Ident,
                Token::NotEq,
                Token::Ident,
                Token::Comment,
                Token::String,
                Token::UnterminatedString,
                Token::LBrace,
                Token::RBrace,
                Token::LParen,
                Token::RParen,
                Token::Comma,
                Token::Plus,
                Token::Minus,
                Token::Star,
                Token::Slash,
                Token::Caret,
                Token::Eq,
                Token::Less,
                Token::Greater,
            ]
        );
        // The comment stops before the CR of CRLF.
        assert_eq!(&text[tokens[3].1.range()], "// note");
        assert_eq!(&text[tokens[5].1.range()], "\"open");
    }

    #[test]
    fn unknown_characters_merge_into_one_error_token() {
        let text = "a \0\0\0 # b ≠";
        let tokens = lex(text);
        assert_eq!(
            tokens,
            vec![
                (Token::Ident, Span::new(0, 1)),
                (Token::Error, Span::new(2, 5)),
                (Token::Error, Span::new(6, 7)),
                (Token::Ident, Span::new(8, 9)),
                (Token::Error, Span::new(10, 13)),
            ]
        );
    }
}
