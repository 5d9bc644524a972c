//! Semantic tokens of a file as plain data: byte spans with a token kind,
//! sorted and non-overlapping. Built from the syntax tree and the names.

use super::symbols::{SymbolIndex, SymbolKind};
use crate::syntax::ast::{self, Expr, ExprKind, Item, Member};
use crate::syntax::Span;

/// The token kinds, in the order of the legend advertised to the client.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TokenKind {
    Keyword,
    Number,
    Comment,
    String,
    Function,
    Sensor,
    Input,
    Output,
    Param,
    Const,
    Let,
    State,
}

impl TokenKind {
    pub const ALL: [TokenKind; 12] = [
        TokenKind::Keyword,
        TokenKind::Number,
        TokenKind::Comment,
        TokenKind::String,
        TokenKind::Function,
        TokenKind::Sensor,
        TokenKind::Input,
        TokenKind::Output,
        TokenKind::Param,
        TokenKind::Const,
        TokenKind::Let,
        TokenKind::State,
    ];

    /// The legend name (standard LSP names where one fits).
    pub fn name(self) -> &'static str {
        match self {
            TokenKind::Keyword => "keyword",
            TokenKind::Number => "number",
            TokenKind::Comment => "comment",
            TokenKind::String => "string",
            TokenKind::Function => "function",
            TokenKind::Sensor => "sensor",
            TokenKind::Input => "input",
            TokenKind::Output => "output",
            TokenKind::Param => "param",
            TokenKind::Const => "const",
            TokenKind::Let => "let",
            TokenKind::State => "state",
        }
    }

    pub fn legend_index(self) -> u32 {
        TokenKind::ALL.iter().position(|&k| k == self).unwrap_or(0) as u32
    }

    fn of_symbol(kind: SymbolKind) -> TokenKind {
        match kind {
            SymbolKind::Sensor => TokenKind::Sensor,
            SymbolKind::Input => TokenKind::Input,
            SymbolKind::Output => TokenKind::Output,
            SymbolKind::Const => TokenKind::Const,
            SymbolKind::Let => TokenKind::Let,
            SymbolKind::Param => TokenKind::Param,
            SymbolKind::State => TokenKind::State,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SemanticToken {
    pub span: Span,
    pub kind: TokenKind,
    /// True at a symbol's definition (the `declaration` modifier).
    pub declaration: bool,
}

/// Every token of the file, sorted by start, without overlaps or empty spans.
pub fn tokens(file: &ast::File, symbols: &SymbolIndex) -> Vec<SemanticToken> {
    let mut out = Vec::new();
    let mut push = |span: Span, kind: TokenKind, declaration: bool| {
        if !span.is_empty() {
            out.push(SemanticToken {
                span,
                kind,
                declaration,
            });
        }
    };
    for c in &file.comments {
        push(c.span, TokenKind::Comment, false);
    }
    for o in &symbols.occurrences {
        if let Some(id) = o.symbol {
            push(
                o.span,
                TokenKind::of_symbol(symbols.symbols[id].kind),
                o.is_def,
            );
        }
    }
    for &f in &symbols.functions {
        push(f, TokenKind::Function, false);
    }
    let mut exprs: Vec<&Expr> = Vec::new();
    for item in &file.items {
        match item {
            Item::Names(l) => push(l.keyword, TokenKind::Keyword, false),
            Item::Const(c) => {
                push(c.keyword, TokenKind::Keyword, false);
                exprs.push(&c.value);
            }
            Item::Let(l) => {
                push(l.keyword, TokenKind::Keyword, false);
                exprs.push(&l.value);
            }
            Item::State(s) => {
                push(s.keyword, TokenKind::Keyword, false);
                if let Some((_, span)) = &s.doc {
                    push(*span, TokenKind::String, false);
                }
                for m in &s.members {
                    match m {
                        Member::Param(l) => push(l.keyword, TokenKind::Keyword, false),
                        Member::Let(l) => {
                            push(l.keyword, TokenKind::Keyword, false);
                            exprs.push(&l.value);
                        }
                        Member::Constraint(c) => {
                            push(c.keyword, TokenKind::Keyword, false);
                            exprs.push(&c.lhs);
                            exprs.push(&c.rhs);
                        }
                        Member::Assume(a) => {
                            push(a.keyword, TokenKind::Keyword, false);
                            push(a.zero, TokenKind::Number, false);
                            exprs.push(&a.expr);
                        }
                    }
                }
            }
        }
    }
    while let Some(e) = exprs.pop() {
        match &e.kind {
            ExprKind::Number(_) => push(e.span, TokenKind::Number, false),
            ExprKind::Call { arg, .. } => exprs.push(arg),
            ExprKind::Neg(a) | ExprKind::Paren(a) => exprs.push(a),
            ExprKind::Binary { lhs, rhs, .. } => {
                exprs.push(lhs);
                exprs.push(rhs);
            }
            ExprKind::Name(_) | ExprKind::Error => {}
        }
    }
    out.sort_by_key(|t| (t.span.start, std::cmp::Reverse(t.span.end)));
    // Recovery can leave overlapping spans; keep the first of each overlap.
    let mut end = 0;
    out.retain(|t| {
        let keep = t.span.start >= end;
        if keep {
            end = t.span.end;
        }
        keep
    });
    out
}
