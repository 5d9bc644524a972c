//! The canonical formatter (used by the LSP's formatting request).
//!
//! It works on the token stream, so comments stay exactly where they were
//! relative to the code, and only whitespace changes: every statement on its
//! own line, indented four spaces per `{`, spaces around `+ - = != > <`, none
//! around `* / ^`, at most one blank line kept between statements. A line
//! break the author put inside a statement is kept, and the continuation
//! lines up after the statement's keyword.

use super::lexer::{lex, Token};

const INDENT: usize = 4;

/// The formatted text, or `None` if the file has syntax errors (formatting
/// a broken file could move text the user is still typing).
pub fn format(text: &str) -> Option<String> {
    if !super::parse(text).errors.is_empty() {
        return None;
    }
    let tokens = lex(text);
    let mut f = Formatter {
        out: String::with_capacity(text.len()),
        at_line_start: true,
        line: 0,
        line_start: 0,
        trailing: Vec::new(),
    };
    let mut depth = 0usize;
    let mut continuation = 0usize;
    // The previous code token, and whether it was a unary minus.
    let mut prev: Option<(Token, bool)> = None;
    let mut prev_end = 0usize;
    for (i, &(token, span)) in tokens.iter().enumerate() {
        let gap = &text[prev_end..span.start];
        // LF, CRLF and a lone CR each end a line (as in `LineIndex`).
        let newlines =
            gap.matches('\n').count() + gap.matches('\r').count() - gap.matches("\r\n").count();
        prev_end = span.end;
        let word = &text[span.range()];
        if token == Token::Comment {
            let comment = word.trim_end();
            if newlines == 0 && !f.at_line_start {
                let code = &f.out[f.line_start..];
                f.trailing.push(Trailing {
                    line: f.line,
                    code_bytes: code.len(),
                    code_chars: code.chars().count(),
                });
                f.out.push_str("  ");
                f.out.push_str(comment);
                f.newline();
                continue;
            }
            f.break_line(newlines >= 2);
            // An own-line comment takes the indentation of what follows it.
            let next = tokens[i + 1..]
                .iter()
                .map(|t| t.0)
                .find(|&t| t != Token::Comment);
            let indent = match next {
                Some(Token::RBrace) => depth.saturating_sub(1) * INDENT,
                Some(t) if t.is_keyword() => depth * INDENT,
                None => depth * INDENT,
                Some(_) => continuation,
            };
            f.indent(indent);
            f.out.push_str(comment);
            f.newline();
            continue;
        }
        let unary = token == Token::Minus && operand_expected(prev.map(|p| p.0));
        if token.is_keyword() || token == Token::RBrace {
            f.break_line(newlines >= 2);
            if token == Token::RBrace {
                depth = depth.saturating_sub(1);
            }
            f.indent(depth * INDENT);
            continuation = depth * INDENT + word.chars().count() + 1;
        } else if f.at_line_start {
            f.indent(continuation);
        } else if newlines > 0 && token != Token::LBrace {
            f.newline();
            f.indent(continuation);
        } else if let Some((p, p_unary)) = prev {
            if space_between(p, p_unary, token, unary) {
                f.out.push(' ');
            }
        }
        f.out.push_str(word);
        f.at_line_start = false;
        if token == Token::LBrace {
            depth += 1;
        }
        prev = Some((token, unary));
    }
    if !f.at_line_start {
        f.newline();
    }
    Some(align_trailing_comments(&f.out, &f.trailing))
}

struct Formatter {
    out: String,
    at_line_start: bool,
    /// The current output line and the byte where it starts.
    line: usize,
    line_start: usize,
    trailing: Vec<Trailing>,
}

/// A line that ends in a comment after code.
struct Trailing {
    line: usize,
    code_bytes: usize,
    code_chars: usize,
}

impl Formatter {
    fn newline(&mut self) {
        self.out.push('\n');
        self.at_line_start = true;
        self.line += 1;
        self.line_start = self.out.len();
    }

    /// Ends the current line (if any) and, when asked and not at the top of
    /// the file, leaves one blank line.
    fn break_line(&mut self, blank: bool) {
        if !self.at_line_start {
            self.newline();
        }
        if blank && !self.out.is_empty() && !self.out.ends_with("\n\n") {
            self.newline();
        }
    }

    fn indent(&mut self, width: usize) {
        self.out.extend(std::iter::repeat_n(' ', width));
        self.at_line_start = false;
    }
}

/// Lines out of a run of consecutive lines with trailing comments get their
/// comments lined up two columns after the longest code of the run.
fn align_trailing_comments(out: &str, trailing: &[Trailing]) -> String {
    let mut column = vec![None; trailing.last().map_or(0, |t| t.line + 1)];
    for run in trailing.chunk_by(|a, b| a.line + 1 == b.line) {
        let width = run.iter().map(|t| t.code_chars).max().unwrap_or(0) + 2;
        for t in run {
            column[t.line] = Some((t.code_bytes, width - t.code_chars));
        }
    }
    let mut result = String::with_capacity(out.len());
    for (i, line) in out.split_inclusive('\n').enumerate() {
        match column.get(i).copied().flatten() {
            Some((code, pad)) => {
                result.push_str(&line[..code]);
                result.extend(std::iter::repeat_n(' ', pad));
                result.push_str(line[code..].trim_start_matches(' '));
            }
            None => result.push_str(line),
        }
    }
    result
}

/// Whether a `-` after `prev` is unary.
fn operand_expected(prev: Option<Token>) -> bool {
    match prev {
        None => true,
        Some(t) => {
            t.is_keyword()
                || matches!(
                    t,
                    Token::LParen
                        | Token::Plus
                        | Token::Minus
                        | Token::Star
                        | Token::Slash
                        | Token::Caret
                        | Token::Eq
                        | Token::NotEq
                        | Token::Greater
                        | Token::Less
                        | Token::Comma
                )
        }
    }
}

fn space_between(prev: Token, prev_unary: bool, token: Token, unary: bool) -> bool {
    use Token::*;
    let tight = |t: Token| matches!(t, Star | Slash | Caret);
    let spaced =
        |t: Token, u: bool| matches!(t, Plus | Eq | NotEq | Greater | Less) || (t == Minus && !u);
    if token == Comma || token == RParen || prev == LParen {
        return false;
    }
    if prev == Comma || prev.is_keyword() || matches!(token, String | LBrace) {
        return true;
    }
    if token == LParen && prev == Ident {
        return false;
    }
    if spaced(token, unary) || spaced(prev, prev_unary) {
        return true;
    }
    if tight(token) || tight(prev) || prev_unary {
        return false;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_layout() {
        let text = "sensor a,b // s\r\n\r\n\r\nstate s \"d\"{param p\n// own\nconstraint -p^2*(a+1)/2-- a\n   +sin( a )=0 assume p-1!=0}";
        let expected = "sensor a, b  // s\n\nstate s \"d\" {\n    param p\n    // own\n    constraint -p^2*(a + 1)/2 - -a\n               + sin(a) = 0\n    assume p - 1 != 0\n}\n";
        assert_eq!(format(text).as_deref(), Some(expected));
        assert_eq!(format(expected).as_deref(), Some(expected));
    }

    #[test]
    fn broken_files_are_not_formatted() {
        assert_eq!(format("const = 1"), None);
        assert_eq!(format("").as_deref(), Some(""));
    }
}
