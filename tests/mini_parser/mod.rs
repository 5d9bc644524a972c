//! A small recursive-descent parser for the model tests, used until the
//! real parser lands; it accepts only well-formed files.

use contact_lint::syntax::ast::*;
use contact_lint::syntax::Span;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Ident(String),
    Num(BigRational),
    Str(String),
    Punct(&'static str),
}

const PUNCT: [&str; 14] = [
    "!=", "+", "-", "*", "/", "^", "(", ")", ",", "=", "{", "}", ">", "<",
];

fn lex(text: &str) -> (Vec<(Tok, Span)>, Vec<Comment>) {
    let mut toks = Vec::new();
    let mut comments = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    while i < text.len() {
        let rest = &text[i..];
        let c = rest.chars().next().unwrap();
        if c.is_whitespace() {
            i += c.len_utf8();
        } else if rest.starts_with("//") {
            let end = rest.find('\n').map_or(text.len(), |e| i + e);
            comments.push(Comment {
                text: text[i + 2..end].trim_end_matches('\r').to_string(),
                span: Span::new(i, end),
            });
            i = end;
        } else if c.is_alphabetic() || c == '_' {
            let len = rest
                .char_indices()
                .find(|(_, ch)| !(ch.is_alphanumeric() || *ch == '_'))
                .map_or(rest.len(), |(k, _)| k);
            toks.push((Tok::Ident(rest[..len].to_string()), Span::new(i, i + len)));
            i += len;
        } else if c.is_ascii_digit() {
            let start = i;
            let mut j = i;
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            let int_end = j;
            let mut frac = "";
            if j + 1 < b.len() && b[j] == b'.' && b[j + 1].is_ascii_digit() {
                let fs = j + 1;
                j += 1;
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
                frac = &text[fs..j];
            }
            let mut exp: i64 = 0;
            if j < b.len() && (b[j] == b'e' || b[j] == b'E') {
                let mut k = j + 1;
                let neg = k < b.len() && b[k] == b'-';
                if k < b.len() && (b[k] == b'-' || b[k] == b'+') {
                    k += 1;
                }
                let es = k;
                while k < b.len() && b[k].is_ascii_digit() {
                    k += 1;
                }
                if k > es {
                    exp = text[es..k].parse::<i64>().unwrap();
                    if neg {
                        exp = -exp;
                    }
                    j = k;
                }
            }
            let digits: BigInt = format!("{}{}", &text[start..int_end], frac)
                .parse()
                .unwrap();
            let mut q = BigRational::from_integer(digits);
            let ten = BigRational::from_integer(10.into());
            let shift = exp - frac.len() as i64;
            for _ in 0..shift.unsigned_abs() {
                q = if shift > 0 { q * &ten } else { q / &ten };
            }
            toks.push((Tok::Num(q), Span::new(start, j)));
            i = j;
        } else if c == '"' {
            let end = rest[1..].find('"').unwrap() + i + 1;
            toks.push((
                Tok::Str(text[i + 1..end].to_string()),
                Span::new(i, end + 1),
            ));
            i = end + 1;
        } else {
            let p = PUNCT
                .iter()
                .find(|p| rest.starts_with(**p))
                .unwrap_or_else(|| panic!("unexpected {c:?}"));
            toks.push((Tok::Punct(p), Span::new(i, i + p.len())));
            i += p.len();
        }
    }
    (toks, comments)
}

struct P {
    toks: Vec<(Tok, Span)>,
    pos: usize,
}

impl P {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.0)
    }
    fn span(&self) -> Span {
        self.toks[self.pos].1
    }
    fn prev_end(&self) -> usize {
        self.toks[self.pos - 1].1.end
    }
    fn is_punct(&self, p: &str) -> bool {
        matches!(self.peek(), Some(Tok::Punct(q)) if *q == p)
    }
    fn is_kw(&self, k: &str) -> bool {
        matches!(self.peek(), Some(Tok::Ident(q)) if q == k)
    }
    fn expect(&mut self, p: &str) -> Span {
        assert!(self.is_punct(p), "expected {p} at {:?}", self.peek());
        self.pos += 1;
        self.toks[self.pos - 1].1
    }
    fn ident(&mut self) -> Ident {
        let (Tok::Ident(name), span) = self.toks[self.pos].clone() else {
            panic!("expected identifier")
        };
        self.pos += 1;
        Ident { name, span }
    }
    fn names(&mut self, kind: NameListKind) -> NameList {
        let keyword = self.span();
        self.pos += 1;
        let mut names = vec![self.ident()];
        while self.is_punct(",") {
            self.pos += 1;
            names.push(self.ident());
        }
        NameList {
            kind,
            keyword,
            span: Span::new(keyword.start, self.prev_end()),
            names,
        }
    }
    fn let_decl(&mut self) -> LetDecl {
        let keyword = self.span();
        self.pos += 1;
        let name = self.ident();
        self.expect("=");
        let value = self.expr();
        LetDecl {
            keyword,
            name,
            span: Span::new(keyword.start, value.span.end),
            value,
        }
    }
    fn expr(&mut self) -> Expr {
        let mut lhs = self.term();
        while self.is_punct("+") || self.is_punct("-") {
            let op = if self.is_punct("+") {
                BinOp::Add
            } else {
                BinOp::Sub
            };
            self.pos += 1;
            let rhs = self.term();
            lhs = bin(op, lhs, rhs);
        }
        lhs
    }
    fn term(&mut self) -> Expr {
        let mut lhs = self.unary();
        while self.is_punct("*") || self.is_punct("/") {
            let op = if self.is_punct("*") {
                BinOp::Mul
            } else {
                BinOp::Div
            };
            self.pos += 1;
            let rhs = self.unary();
            lhs = bin(op, lhs, rhs);
        }
        lhs
    }
    fn unary(&mut self) -> Expr {
        if self.is_punct("-") {
            let start = self.span().start;
            self.pos += 1;
            let inner = self.unary();
            return Expr {
                span: Span::new(start, inner.span.end),
                kind: ExprKind::Neg(Box::new(inner)),
            };
        }
        let base = self.atom();
        if self.is_punct("^") {
            self.pos += 1;
            let exp = self.unary();
            return bin(BinOp::Pow, base, exp);
        }
        base
    }
    fn atom(&mut self) -> Expr {
        let span = self.span();
        match self.peek().cloned() {
            Some(Tok::Num(q)) => {
                self.pos += 1;
                Expr {
                    kind: ExprKind::Number(q),
                    span,
                }
            }
            Some(Tok::Ident(_)) => {
                let id = self.ident();
                if self.is_punct("(") {
                    self.pos += 1;
                    let arg = self.expr();
                    let close = self.expect(")");
                    Expr {
                        span: Span::new(id.span.start, close.end),
                        kind: ExprKind::Call {
                            func: id,
                            arg: Box::new(arg),
                        },
                    }
                } else {
                    Expr {
                        span: id.span,
                        kind: ExprKind::Name(id),
                    }
                }
            }
            Some(Tok::Punct("(")) => {
                self.pos += 1;
                let inner = self.expr();
                let close = self.expect(")");
                Expr {
                    span: Span::new(span.start, close.end),
                    kind: ExprKind::Paren(Box::new(inner)),
                }
            }
            t => panic!("unexpected {t:?}"),
        }
    }
}

fn bin(op: BinOp, lhs: Expr, rhs: Expr) -> Expr {
    Expr {
        span: lhs.span.cover(rhs.span),
        kind: ExprKind::Binary {
            op,
            lhs: Box::new(lhs),
            rhs: Box::new(rhs),
        },
    }
}

pub fn parse(text: &str) -> File {
    let (toks, comments) = lex(text);
    let mut p = P { toks, pos: 0 };
    let mut items = Vec::new();
    while p.pos < p.toks.len() {
        let kw = match p.peek() {
            Some(Tok::Ident(k)) => k.clone(),
            t => panic!("unexpected {t:?}"),
        };
        match kw.as_str() {
            "sensor" => items.push(Item::Names(p.names(NameListKind::Sensor))),
            "input" => items.push(Item::Names(p.names(NameListKind::Input))),
            "output" => items.push(Item::Names(p.names(NameListKind::Output))),
            "let" => items.push(Item::Let(p.let_decl())),
            "const" => {
                let LetDecl {
                    keyword,
                    name,
                    value,
                    span,
                } = p.let_decl();
                items.push(Item::Const(ConstDecl {
                    keyword,
                    name,
                    value,
                    span,
                }));
            }
            "state" => {
                let keyword = p.span();
                p.pos += 1;
                let name = p.ident();
                let doc = match p.peek().cloned() {
                    Some(Tok::Str(s)) => {
                        let sp = p.span();
                        p.pos += 1;
                        Some((s, sp))
                    }
                    _ => None,
                };
                p.expect("{");
                let mut members = Vec::new();
                while !p.is_punct("}") {
                    if p.is_kw("param") {
                        members.push(Member::Param(p.names(NameListKind::Param)));
                    } else if p.is_kw("let") {
                        members.push(Member::Let(p.let_decl()));
                    } else if p.is_kw("constraint") {
                        let keyword = p.span();
                        p.pos += 1;
                        let lhs = p.expr();
                        p.expect("=");
                        let rhs = p.expr();
                        members.push(Member::Constraint(ConstraintDecl {
                            keyword,
                            span: Span::new(keyword.start, rhs.span.end),
                            lhs,
                            rhs,
                        }));
                    } else if p.is_kw("assume") {
                        let keyword = p.span();
                        p.pos += 1;
                        let expr = p.expr();
                        let relation = if p.is_punct("!=") {
                            Relation::NonZero
                        } else if p.is_punct(">") {
                            Relation::Positive
                        } else {
                            Relation::Negative
                        };
                        p.pos += 1;
                        let zero = p.span();
                        assert_eq!(p.peek(), Some(&Tok::Num(BigRational::zero())));
                        p.pos += 1;
                        members.push(Member::Assume(AssumeDecl {
                            keyword,
                            expr,
                            relation,
                            zero,
                            span: Span::new(keyword.start, zero.end),
                        }));
                    } else {
                        panic!("unexpected member {:?}", p.peek());
                    }
                }
                let close = p.expect("}");
                items.push(Item::State(StateDecl {
                    keyword,
                    name,
                    doc,
                    members,
                    span: Span::new(keyword.start, close.end),
                    close_brace: Some(close),
                }));
            }
            k => panic!("unexpected keyword {k}"),
        }
    }
    File { items, comments }
}
