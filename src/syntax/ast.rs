//! The syntax tree of a `.contact` file. Parsing never fails: where the text
//! is broken, the tree holds what could be recovered and `ExprKind::Error`
//! placeholders, and the errors are reported beside it.

use super::span::Span;
use num_rational::BigRational;

#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

/// A `// ...` comment; `text` excludes the leading `//`.
#[derive(Clone, Debug, PartialEq)]
pub struct Comment {
    pub text: String,
    pub span: Span,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct File {
    pub items: Vec<Item>,
    /// Every comment of the file in source order (for `allow(...)`
    /// suppressions, semantic tokens and a formatter).
    pub comments: Vec<Comment>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// `sensor a, b`, `input a, b` or `output a, b`.
    Names(NameList),
    Const(ConstDecl),
    Let(LetDecl),
    State(StateDecl),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NameListKind {
    Sensor,
    Input,
    Output,
    Param,
}

impl NameListKind {
    pub fn keyword(self) -> &'static str {
        match self {
            NameListKind::Sensor => "sensor",
            NameListKind::Input => "input",
            NameListKind::Output => "output",
            NameListKind::Param => "param",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct NameList {
    pub kind: NameListKind,
    pub keyword: Span,
    pub names: Vec<Ident>,
    /// From the keyword to the last name.
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ConstDecl {
    pub keyword: Span,
    pub name: Ident,
    pub value: Expr,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct LetDecl {
    pub keyword: Span,
    pub name: Ident,
    pub value: Expr,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct StateDecl {
    pub keyword: Span,
    pub name: Ident,
    /// The doc string without its quotes, and the span with them.
    pub doc: Option<(String, Span)>,
    pub members: Vec<Member>,
    /// From `state` to the closing `}` (or as far as recovery got).
    pub span: Span,
    /// The span of the closing `}`, if present.
    pub close_brace: Option<Span>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Member {
    Param(NameList),
    Let(LetDecl),
    Constraint(ConstraintDecl),
    Assume(AssumeDecl),
}

#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintDecl {
    pub keyword: Span,
    pub lhs: Expr,
    pub rhs: Expr,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Relation {
    /// `!= 0`
    NonZero,
    /// `> 0`
    Positive,
    /// `< 0`
    Negative,
}

impl Relation {
    pub fn symbol(self) -> &'static str {
        match self {
            Relation::NonZero => "!=",
            Relation::Positive => ">",
            Relation::Negative => "<",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct AssumeDecl {
    pub keyword: Span,
    pub expr: Expr,
    pub relation: Relation,
    /// The span of the right-hand side (must be the literal `0`).
    pub zero: Span,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

impl BinOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Pow => "^",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// An exact number: `0.5` is 1/2, `1e-3` is 1/1000.
    Number(BigRational),
    Name(Ident),
    /// `sin(x)`, `cos(x)`, `tan(x)` — or any other name, which the model
    /// checks reject with a diagnostic.
    Call {
        func: Ident,
        arg: Box<Expr>,
    },
    Neg(Box<Expr>),
    Binary {
        op: BinOp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
    },
    /// A parenthesised expression (kept so spans and a formatter see it).
    Paren(Box<Expr>),
    /// Where the parser could not make sense of the text.
    Error,
}
