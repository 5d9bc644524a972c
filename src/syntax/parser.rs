//! The parser: a hand-written statement layer with error recovery, and
//! chumsky (pratt) for expressions.
//!
//! Every statement starts with a keyword and an expression can only contain
//! identifiers, numbers, operators and parentheses, so the statement layer
//! cuts each expression's tokens out before parsing them. That gives exact
//! recovery points (the next keyword or `}`), lets the depth and size limits
//! be checked on the tokens *before* anything recurses, and keeps chumsky's
//! part (and its compile time) small.

use super::ast::*;
use super::error::SyntaxError;
use super::lexer::{lex, Token};
use super::number::parse_number;
use super::span::Span;
use chumsky::input::{Input as _, MappedInput};
use chumsky::pratt::{infix, left, prefix, right};
use chumsky::prelude::*;
use std::collections::HashSet;

/// The result of parsing: always a tree, plus every syntax error found.
#[derive(Clone, Debug, Default)]
pub struct Parse {
    pub file: File,
    pub errors: Vec<SyntaxError>,
}

/// The deepest nesting of parentheses, calls, unary `-` and `^` chains in
/// one expression. Later passes recurse over the tree, on threads with 2 MiB
/// stacks; this bounds their depth together with `MAX_OPERATORS`.
pub const MAX_NESTING: usize = 256;
/// The most operators in one expression: a left-associative chain
/// `a+a+...` is a tree as deep as it is long, so this bounds its depth.
pub const MAX_OPERATORS: usize = 5000;

type TokenInput<'a> = MappedInput<'a, Token, SimpleSpan, &'a [(Token, SimpleSpan)]>;
type Extra<'a> = extra::Err<Rich<'a, Token, SimpleSpan>>;
type ExprParser<'a> = Boxed<'a, 'a, TokenInput<'a>, Expr, Extra<'a>>;

/// Parses a whole file; see `syntax::parse`.
pub fn parse(text: &str) -> Parse {
    let all = lex(text);
    let mut errors = Vec::new();
    let mut comments = Vec::new();
    let mut toks: Vec<(Token, SimpleSpan)> = Vec::with_capacity(all.len());
    // Parser errors at the token right after a lexer error are its echo.
    let mut suppress = HashSet::new();
    let mut after_error = false;
    for &(token, span) in &all {
        match token {
            Token::Comment => {
                comments.push(Comment {
                    text: text[span.start + 2..span.end].to_string(),
                    span,
                });
                continue;
            }
            Token::Error => {
                let bad = &text[span.range()];
                let plural = if bad.chars().count() > 1 { "s" } else { "" };
                errors.push(SyntaxError {
                    span,
                    message: format!("unexpected character{plural} {}", quote(bad)),
                    expected: Vec::new(),
                    found: Some(quote(bad)),
                });
                after_error = true;
                continue;
            }
            Token::UnterminatedString => errors.push(SyntaxError {
                span: Span::new(span.end, span.end),
                message: "expected `\"` to close the string before the end of the line, \
                          found end of line"
                    .to_string(),
                expected: vec!["`\"`".to_string()],
                found: Some("end of line".to_string()),
            }),
            _ => {}
        }
        if after_error {
            suppress.insert(span.start);
            after_error = false;
        }
        // An unterminated string was reported; parse on as if it were closed.
        let token = match token {
            Token::UnterminatedString => Token::String,
            t => t,
        };
        toks.push((token, SimpleSpan::from(span.start..span.end)));
    }
    if after_error {
        suppress.insert(text.len());
    }
    let mut parser = Statements {
        text,
        toks: &toks,
        pos: 0,
        errors,
        suppress,
        last_error_start: None,
        failed: false,
        expr: expr_parser(text),
    };
    let items = parser.file();
    let mut errors = parser.errors;
    errors.sort_by_key(|e| (e.span.start, e.span.end));
    Parse {
        file: File { items, comments },
        errors,
    }
}

fn expr_parser<'a>(text: &'a str) -> ExprParser<'a> {
    recursive(|expr| {
        let ident = just(Token::Ident).map_with(move |_, e| {
            let s: SimpleSpan = e.span();
            Ident {
                name: text[s.start..s.end].to_string(),
                span: Span::new(s.start, s.end),
            }
        });
        let number = just(Token::Number).validate(move |_, e, emitter| {
            let s: SimpleSpan = e.span();
            let span = Span::new(s.start, s.end);
            match parse_number(&text[span.range()]) {
                Ok(value) => Expr {
                    kind: ExprKind::Number(value),
                    span,
                },
                Err(message) => {
                    emitter.emit(Rich::custom(s, message));
                    Expr {
                        kind: ExprKind::Error,
                        span,
                    }
                }
            }
        });
        let close = just(Token::RParen).labelled("`)`");
        let call = ident
            .then(expr.clone().delimited_by(just(Token::LParen), close))
            .map_with(|(func, arg), e| Expr {
                kind: ExprKind::Call {
                    func,
                    arg: Box::new(arg),
                },
                span: span_of(e.span()),
            });
        let paren = expr
            .delimited_by(just(Token::LParen), close)
            .map_with(|inner, e| Expr {
                kind: ExprKind::Paren(Box::new(inner)),
                span: span_of(e.span()),
            });
        let name = ident.map(|id| Expr {
            span: id.span,
            kind: ExprKind::Name(id),
        });
        let atom = choice((number, call, name, paren)).labelled("an expression");
        let op = |t: Token| just(t).labelled("an operator");
        atom.pratt((
            infix(right(4), op(Token::Caret), |l, _, r, e| {
                binary(BinOp::Pow, l, r, e.span())
            }),
            // A leading `-` is part of an operand: "expected an expression".
            prefix(
                3,
                just(Token::Minus).labelled("an expression"),
                |_, x, e| Expr {
                    kind: ExprKind::Neg(Box::new(x)),
                    span: span_of(e.span()),
                },
            ),
            infix(left(2), op(Token::Star), |l, _, r, e| {
                binary(BinOp::Mul, l, r, e.span())
            }),
            infix(left(2), op(Token::Slash), |l, _, r, e| {
                binary(BinOp::Div, l, r, e.span())
            }),
            infix(left(1), op(Token::Plus), |l, _, r, e| {
                binary(BinOp::Add, l, r, e.span())
            }),
            infix(left(1), op(Token::Minus), |l, _, r, e| {
                binary(BinOp::Sub, l, r, e.span())
            }),
        ))
        .boxed()
    })
    .then_ignore(end())
    .boxed()
}

fn span_of(s: SimpleSpan) -> Span {
    Span::new(s.start, s.end)
}

fn binary(op: BinOp, lhs: Expr, rhs: Expr, span: SimpleSpan) -> Expr {
    Expr {
        kind: ExprKind::Binary {
            op,
            lhs: Box::new(lhs),
            rhs: Box::new(rhs),
        },
        span: span_of(span),
    }
}

/// `text` in backticks for a message, shortened and with control
/// characters escaped.
fn quote(text: &str) -> String {
    const MAX: usize = 24;
    let mut out = String::from("`");
    for (i, ch) in text.chars().enumerate() {
        if i == MAX {
            out.push('…');
            break;
        }
        if ch.is_control() {
            out.extend(ch.escape_debug());
        } else {
            out.push(ch);
        }
    }
    out.push('`');
    out
}

/// "a", "a or b", "a, b or c".
fn one_of(items: &[String]) -> String {
    match items {
        [] => "something else".to_string(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

const STATEMENTS: &str = "a statement (`sensor`, `input`, `output`, `const`, `let` or `state`)";

struct Statements<'a> {
    text: &'a str,
    /// The tokens to parse: no comments, no error tokens.
    toks: &'a [(Token, SimpleSpan)],
    pos: usize,
    errors: Vec<SyntaxError>,
    /// Byte offsets where a parser error would echo a lexer error.
    suppress: HashSet<usize>,
    /// Where the last parser error was, so one mistake is reported once.
    last_error_start: Option<usize>,
    /// Set when the current statement reported an error (triggers recovery).
    failed: bool,
    expr: ExprParser<'a>,
}

impl<'a> Statements<'a> {
    fn peek(&self) -> Option<Token> {
        self.toks.get(self.pos).map(|t| t.0)
    }

    fn span_at(&self, i: usize) -> Span {
        match self.toks.get(i) {
            Some((_, s)) => span_of(*s),
            None => Span::new(self.text.len(), self.text.len()),
        }
    }

    fn found_at(&self, i: usize) -> String {
        match self.toks.get(i) {
            None => "end of file".to_string(),
            Some((Token::String, s)) => format!("a string {}", quote(&self.text[s.into_range()])),
            Some((_, s)) => quote(&self.text[s.into_range()]),
        }
    }

    fn error(&mut self, span: Span, message: String, expected: Vec<String>, found: Option<String>) {
        self.failed = true;
        if self.suppress.contains(&span.start) || self.last_error_start == Some(span.start) {
            return;
        }
        self.last_error_start = Some(span.start);
        self.errors.push(SyntaxError {
            span,
            message,
            expected,
            found,
        });
    }

    /// "expected X[ context], found <token at pos>".
    fn expected(&mut self, what: &str, context: &str) {
        let found = self.found_at(self.pos);
        let message = format!("expected {what}{context}, found {found}");
        self.error(
            self.span_at(self.pos),
            message,
            vec![what.to_string()],
            Some(found),
        );
    }

    /// Skips to the next statement keyword or `}` (never past one).
    fn recover(&mut self) {
        while let Some(t) = self.peek() {
            if t.is_keyword() || t == Token::RBrace {
                break;
            }
            self.pos += 1;
        }
        self.failed = false;
    }

    fn eat(&mut self, token: Token) -> Option<Span> {
        if self.peek() == Some(token) {
            self.pos += 1;
            Some(self.span_at(self.pos - 1))
        } else {
            None
        }
    }

    /// The span from `start` to the end of the last consumed token.
    fn since(&self, start: Span) -> Span {
        let end = if self.pos == 0 {
            start.end
        } else {
            self.span_at(self.pos - 1).end
        };
        Span::new(start.start, end.max(start.end))
    }

    fn ident(&mut self, what: &str, context: &str) -> Option<Ident> {
        match self.eat(Token::Ident) {
            Some(span) => Some(Ident {
                name: self.text[span.range()].to_string(),
                span,
            }),
            None => {
                self.expected(what, context);
                None
            }
        }
    }

    fn file(&mut self) -> Vec<Item> {
        let mut items = Vec::new();
        while let Some(token) = self.peek() {
            let item = match token {
                Token::Sensor => self.names(NameListKind::Sensor).map(Item::Names),
                Token::Input => self.names(NameListKind::Input).map(Item::Names),
                Token::Output => self.names(NameListKind::Output).map(Item::Names),
                Token::Const => self.const_decl().map(Item::Const),
                Token::Let => self.let_decl().map(Item::Let),
                Token::State => self.state().map(Item::State),
                Token::Param | Token::Constraint | Token::Assume => {
                    let found = self.found_at(self.pos);
                    self.error(
                        self.span_at(self.pos),
                        format!(
                            "expected {STATEMENTS}, found {found}, which belongs inside a `state {{ ... }}`"
                        ),
                        vec![STATEMENTS.to_string()],
                        Some(found),
                    );
                    // Parse it anyway so the errors inside it are reported too.
                    self.failed = false;
                    self.member();
                    None
                }
                Token::RBrace => {
                    let span = self.span_at(self.pos);
                    self.error(
                        span,
                        format!("expected {STATEMENTS}, found `}}` with no state open"),
                        vec![STATEMENTS.to_string()],
                        Some("`}`".to_string()),
                    );
                    self.pos += 1;
                    None
                }
                _ => {
                    self.expected(STATEMENTS, "");
                    None
                }
            };
            items.extend(item);
            if self.failed {
                self.recover();
            }
        }
        items
    }

    fn names(&mut self, kind: NameListKind) -> Option<NameList> {
        let keyword = self.eat(self.peek()?)?;
        let mut names = Vec::new();
        let mut context = format!(" after `{}`", kind.keyword());
        while let Some(id) = self.ident("a name", &context) {
            names.push(id);
            if self.eat(Token::Comma).is_none() {
                break;
            }
            context = " after `,`".to_string();
        }
        if names.is_empty() {
            return None;
        }
        Some(NameList {
            kind,
            keyword,
            names,
            span: self.since(keyword),
        })
    }

    /// `NAME = expr` after `const` or `let`.
    fn binding(&mut self, what: &str) -> Option<(Span, Ident, Expr)> {
        let keyword = self.eat(self.peek()?)?;
        let keyword_text = &self.text[keyword.range()];
        let name = self.ident(
            &format!("the {what}'s name"),
            &format!(" after `{keyword_text}`"),
        )?;
        if self.eat(Token::Eq).is_none() {
            self.expected("`=`", &format!(" after the {what}'s name"));
            return None;
        }
        let (value, _) = self.expression(&[]);
        Some((keyword, name, value))
    }

    fn const_decl(&mut self) -> Option<ConstDecl> {
        let (keyword, name, value) = self.binding("constant")?;
        Some(ConstDecl {
            keyword,
            name,
            value,
            span: self.since(keyword),
        })
    }

    fn let_decl(&mut self) -> Option<LetDecl> {
        let (keyword, name, value) = self.binding("definition")?;
        Some(LetDecl {
            keyword,
            name,
            value,
            span: self.since(keyword),
        })
    }

    fn state(&mut self) -> Option<StateDecl> {
        let keyword = self.eat(Token::State)?;
        let name = self.ident("the state's name", " after `state`");
        if name.is_none() && !matches!(self.peek(), Some(Token::String | Token::LBrace)) {
            return None;
        }
        let doc = self.eat(Token::String).map(|span| {
            let quoted = &self.text[span.range()];
            let inner = quoted.strip_prefix('"').unwrap_or(quoted);
            let inner = inner.strip_suffix('"').unwrap_or(inner);
            (inner.to_string(), span)
        });
        if self.eat(Token::LBrace).is_none() {
            self.expected("`{`", " to open the state's body");
            // Parse the members anyway: they would otherwise cascade into
            // "members belong inside a state" errors.
            self.recover();
        }
        let label = match &name {
            Some(id) => format!(" to close state `{}`", id.name),
            None => " to close the state".to_string(),
        };
        let mut members = Vec::new();
        let mut close_brace = None;
        loop {
            match self.peek() {
                None => {
                    self.expected("`}`", &label);
                    break;
                }
                Some(Token::RBrace) => {
                    close_brace = self.eat(Token::RBrace);
                    break;
                }
                Some(
                    Token::Sensor | Token::Input | Token::Output | Token::Const | Token::State,
                ) => {
                    self.expected("`}`", &label);
                    break;
                }
                Some(Token::Param | Token::Let | Token::Constraint | Token::Assume) => {
                    members.extend(self.member());
                }
                Some(_) => self.expected(
                    "a member (`param`, `let`, `constraint` or `assume`) or `}`",
                    "",
                ),
            }
            if self.failed {
                self.recover();
            }
        }
        self.failed = false;
        let name = name?;
        Some(StateDecl {
            keyword,
            name,
            doc,
            members,
            span: self.since(keyword),
            close_brace,
        })
    }

    fn member(&mut self) -> Option<Member> {
        match self.peek()? {
            Token::Param => self.names(NameListKind::Param).map(Member::Param),
            Token::Let => self.let_decl().map(Member::Let),
            Token::Constraint => self.constraint().map(Member::Constraint),
            Token::Assume => self.assume().map(Member::Assume),
            _ => None,
        }
    }

    fn constraint(&mut self) -> Option<ConstraintDecl> {
        let keyword = self.eat(Token::Constraint)?;
        let (lhs, lhs_ok) = self.expression(&["`=`"]);
        if self.eat(Token::Eq).is_none() {
            if lhs_ok {
                self.expected("`=`", " after the constraint's left-hand side");
            }
            self.failed = true;
            return None;
        }
        let (rhs, _) = self.expression(&[]);
        Some(ConstraintDecl {
            keyword,
            lhs,
            rhs,
            span: self.since(keyword),
        })
    }

    fn assume(&mut self) -> Option<AssumeDecl> {
        let keyword = self.eat(Token::Assume)?;
        let (expr, expr_ok) = self.expression(&["`!=`", "`>`", "`<`"]);
        let relation = match self.peek() {
            Some(Token::NotEq) => Relation::NonZero,
            Some(Token::Greater) => Relation::Positive,
            Some(Token::Less) => Relation::Negative,
            _ => {
                if expr_ok {
                    self.expected("`!=`, `>` or `<`", " after the assumption's expression");
                }
                self.failed = true;
                return None;
            }
        };
        self.pos += 1;
        // The right-hand side must be the literal 0; take the whole
        // expression there so the error covers all of it.
        let start = self.pos;
        while self.peek().is_some_and(Token::is_expression) {
            self.pos += 1;
        }
        let rhs = &self.toks[start..self.pos];
        let context = format!(
            " after `{}` (assumptions compare with zero)",
            relation.symbol()
        );
        match rhs {
            [(Token::Number, s)] if is_zero(&self.text[s.into_range()]) => Some(AssumeDecl {
                keyword,
                expr,
                relation,
                zero: span_of(*s),
                span: self.since(keyword),
            }),
            [] => {
                self.expected("`0`", &context);
                None
            }
            [first, .., last] | [first @ last] => {
                let span = Span::new(first.1.start, last.1.end);
                let found = quote(&self.text[span.range()]);
                self.error(
                    span,
                    format!("expected `0`{context}, found {found}"),
                    vec!["`0`".to_string()],
                    Some(found),
                );
                None
            }
        }
    }

    /// Parses the expression starting at the current token; returns it
    /// (`ExprKind::Error` if broken) and whether it parsed cleanly.
    /// `follow` names what the statement accepts after the expression.
    fn expression(&mut self, follow: &[&str]) -> (Expr, bool) {
        let start = self.pos;
        while self.peek().is_some_and(Token::is_expression) {
            self.pos += 1;
        }
        let slice = &self.toks[start..self.pos];
        let whole = match (slice.first(), slice.last()) {
            (Some(f), Some(l)) => Span::new(f.1.start, l.1.end),
            _ => {
                let at = self.span_at(self.pos).start;
                Span::new(at, at)
            }
        };
        let broken = Expr {
            kind: ExprKind::Error,
            span: whole,
        };
        if slice.is_empty() {
            self.expected("an expression", "");
            return (broken, false);
        }
        if let Some((i, message)) = check_limits(slice) {
            let span = span_of(slice[i].1);
            self.error(span, message, Vec::new(), None);
            return (broken, false);
        }
        let eoi = self.span_at(self.pos);
        let input = slice.split_token_span(SimpleSpan::from(eoi.start..eoi.start));
        let (output, errors) = self.expr.parse(input).into_output_errors();
        let ok = errors.is_empty();
        for e in errors {
            self.report_rich(&e, follow);
        }
        // With only bad numbers the tree is complete, with placeholders.
        match output {
            Some(expr) => (expr, ok),
            None => (broken, false),
        }
    }

    fn report_rich(&mut self, e: &Rich<'_, Token, SimpleSpan>, follow: &[&str]) {
        let span = span_of(*e.span());
        if let chumsky::error::RichReason::Custom(message) = e.reason() {
            self.error(span, message.clone(), Vec::new(), None);
            return;
        }
        let mut expected: Vec<String> = Vec::new();
        let mut push = |s: &str| {
            if !expected.iter().any(|x| x == s) {
                expected.push(s.to_string());
            }
        };
        let mut any_operator = false;
        let mut end = false;
        if e.expected()
            .any(|p| matches!(p, chumsky::error::RichPattern::Label(l) if l == "an operator"))
        {
            push("an operator");
        }
        let mut tokens = Vec::new();
        for pattern in e.expected() {
            use chumsky::error::RichPattern as P;
            match pattern {
                P::Label(l) if l == "an operator" => any_operator = true,
                P::Label(l) => push(l),
                P::Token(t) => tokens.push(**t),
                P::EndOfInput => end = true,
                P::Identifier(s) => push(s),
                _ => {}
            }
        }
        for t in tokens {
            // After a name, `(` would make a call; "an operator" says enough.
            if !(any_operator && t == Token::LParen) {
                push(t.describe());
            }
        }
        if end {
            for f in follow {
                push(f);
            }
        }
        let found = match e.found() {
            Some(_) => quote(&self.text[span.range()]),
            // The slice ended: what stopped it is what was found.
            None => self.found_at(self.pos),
        };
        let span = if e.found().is_some() {
            span
        } else {
            self.span_at(self.pos)
        };
        let message = format!("expected {}, found {found}", one_of(&expected));
        self.error(span, message, expected, Some(found));
    }
}

fn is_zero(number: &str) -> bool {
    number
        .split(['e', 'E'])
        .next()
        .is_some_and(|m| m.chars().all(|c| c == '0' || c == '.'))
}

/// Checks an expression's tokens against `MAX_NESTING` and `MAX_OPERATORS`
/// without recursing; returns the index of the first token over a limit.
///
/// Nesting counts what the parser recurses on: each open parenthesis, plus
/// per parenthesis level the unary `-` and `^` since the last `+ - * /`
/// there (`-a^-b^c` nests; `a*-b*-c` does not).
fn check_limits(slice: &[(Token, SimpleSpan)]) -> Option<(usize, String)> {
    let mut levels: Vec<usize> = vec![0];
    let mut depth = 0usize;
    let mut operators = 0usize;
    let mut prev: Option<Token> = None;
    for (i, &(token, _)) in slice.iter().enumerate() {
        let operand_expected = matches!(
            prev,
            None | Some(
                Token::LParen
                    | Token::Plus
                    | Token::Minus
                    | Token::Star
                    | Token::Slash
                    | Token::Caret
            )
        );
        match token {
            Token::LParen => {
                levels.push(0);
                depth += 1;
            }
            Token::RParen if levels.len() > 1 => {
                depth -= levels.pop().unwrap_or(0) + 1;
            }
            Token::Caret => {
                operators += 1;
                *levels.last_mut().unwrap_or(&mut 0) += 1;
                depth += 1;
            }
            Token::Minus if operand_expected => {
                operators += 1;
                *levels.last_mut().unwrap_or(&mut 0) += 1;
                depth += 1;
            }
            Token::Plus | Token::Minus | Token::Star | Token::Slash => {
                operators += 1;
                if let Some(top) = levels.last_mut() {
                    depth -= *top;
                    *top = 0;
                }
            }
            _ => {}
        }
        if depth > MAX_NESTING {
            return Some((
                i,
                format!("expression nested too deeply (limit {MAX_NESTING})"),
            ));
        }
        if operators > MAX_OPERATORS {
            return Some((
                i,
                format!("expression too long (limit {MAX_OPERATORS} operators)"),
            ));
        }
        prev = Some(token);
    }
    None
}
