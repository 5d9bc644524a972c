//! The names of a file: where each is defined and every place it is used,
//! resolved with the language's scopes (params and state lets are local to
//! their state). Plain data over byte spans, for definition, references,
//! rename, semantic tokens, hover and completion.

use crate::syntax::ast::{self, Expr, ExprKind, Item, Member, NameListKind};
use crate::syntax::Span;
use std::collections::HashMap;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SymbolKind {
    /// A sensor that is neither an input nor an output (yet).
    Sensor,
    /// A sensor listed in `input`.
    Input,
    /// A sensor listed in `output`.
    Output,
    Const,
    Let,
    Param,
    State,
}

impl SymbolKind {
    pub fn describe(self) -> &'static str {
        match self {
            SymbolKind::Sensor => "sensor",
            SymbolKind::Input => "input",
            SymbolKind::Output => "output",
            SymbolKind::Const => "const",
            SymbolKind::Let => "let",
            SymbolKind::Param => "param",
            SymbolKind::State => "state",
        }
    }
}

pub type SymbolId = usize;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symbol {
    pub name: String,
    pub kind: SymbolKind,
    /// The identifier at the definition.
    pub def: Span,
    /// The whole defining statement (for document symbols).
    pub decl: Span,
    /// Index of the state (in `SymbolIndex::states`) the symbol is local to.
    pub state: Option<usize>,
    /// Every use, the definition excluded, in source order.
    pub refs: Vec<Span>,
}

/// A state and the symbols local to it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateScope {
    pub symbol: SymbolId,
    pub span: Span,
    pub params: Vec<SymbolId>,
    pub lets: Vec<SymbolId>,
}

/// One occurrence of a name, resolved (or not) to a symbol.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Occurrence {
    pub span: Span,
    pub symbol: Option<SymbolId>,
    pub is_def: bool,
}

#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SymbolIndex {
    pub symbols: Vec<Symbol>,
    pub states: Vec<StateScope>,
    /// Every identifier occurrence, sorted by start.
    pub occurrences: Vec<Occurrence>,
    /// Call names (`sin`, `cos`, ...), which are not symbols.
    pub functions: Vec<Span>,
    global: HashMap<String, SymbolId>,
}

impl SymbolIndex {
    pub fn build(file: &ast::File) -> SymbolIndex {
        let mut ix = SymbolIndex::default();
        // Definitions first, so uses before a definition still resolve
        // (the language is declarative; order does not matter).
        for item in &file.items {
            match item {
                Item::Names(list) if list.kind == NameListKind::Sensor => {
                    for n in &list.names {
                        ix.define_global(n, SymbolKind::Sensor, list.span);
                    }
                }
                Item::Const(c) => ix.define_global(&c.name, SymbolKind::Const, c.span),
                Item::Let(l) => ix.define_global(&l.name, SymbolKind::Let, l.span),
                Item::State(s) => {
                    let id = ix.push(&s.name, SymbolKind::State, s.span, None);
                    ix.states.push(StateScope {
                        symbol: id,
                        span: s.span,
                        params: Vec::new(),
                        lets: Vec::new(),
                    });
                }
                Item::Names(_) => {}
            }
        }
        let mut state_no = 0;
        for item in &file.items {
            match item {
                Item::Names(list) => {
                    let role = match list.kind {
                        NameListKind::Input => Some(SymbolKind::Input),
                        NameListKind::Output => Some(SymbolKind::Output),
                        _ => None,
                    };
                    if let Some(role) = role {
                        for n in &list.names {
                            let sym = ix.global.get(&n.name).copied();
                            if let Some(id) = sym {
                                if ix.symbols[id].kind == SymbolKind::Sensor {
                                    ix.symbols[id].kind = role;
                                }
                            }
                            ix.use_of(n.span, sym);
                        }
                    }
                }
                Item::Const(c) => ix.walk(&c.value, None),
                Item::Let(l) => ix.walk(&l.value, None),
                Item::State(s) => {
                    ix.state_body(state_no, s);
                    state_no += 1;
                }
            }
        }
        ix.occurrences.sort_by_key(|o| (o.span.start, o.span.end));
        for sym in &mut ix.symbols {
            sym.refs.sort();
        }
        ix
    }

    fn state_body(&mut self, state: usize, s: &ast::StateDecl) {
        let mut local: HashMap<String, SymbolId> = HashMap::new();
        for m in &s.members {
            match m {
                Member::Param(list) => {
                    for n in &list.names {
                        if local.contains_key(&n.name) {
                            self.use_of(n.span, local.get(&n.name).copied());
                            continue;
                        }
                        let id = self.push(n, SymbolKind::Param, list.span, Some(state));
                        local.insert(n.name.clone(), id);
                        self.states[state].params.push(id);
                    }
                }
                Member::Let(l) => {
                    if let Some(&id) = local.get(&l.name.name) {
                        self.use_of(l.name.span, Some(id));
                        continue;
                    }
                    let id = self.push(&l.name, SymbolKind::Let, l.span, Some(state));
                    local.insert(l.name.name.clone(), id);
                    self.states[state].lets.push(id);
                }
                _ => {}
            }
        }
        for m in &s.members {
            match m {
                Member::Let(l) => self.walk(&l.value, Some(&local)),
                Member::Constraint(c) => {
                    self.walk(&c.lhs, Some(&local));
                    self.walk(&c.rhs, Some(&local));
                }
                Member::Assume(a) => self.walk(&a.expr, Some(&local)),
                Member::Param(_) => {}
            }
        }
    }

    fn define_global(&mut self, name: &ast::Ident, kind: SymbolKind, decl: Span) {
        if let Some(&id) = self.global.get(&name.name) {
            // A duplicate: the first definition wins; this is a use of it.
            self.use_of(name.span, Some(id));
            return;
        }
        let id = self.push(name, kind, decl, None);
        self.global.insert(name.name.clone(), id);
    }

    fn push(
        &mut self,
        name: &ast::Ident,
        kind: SymbolKind,
        decl: Span,
        state: Option<usize>,
    ) -> SymbolId {
        let id = self.symbols.len();
        self.symbols.push(Symbol {
            name: name.name.clone(),
            kind,
            def: name.span,
            decl,
            state,
            refs: Vec::new(),
        });
        self.occurrences.push(Occurrence {
            span: name.span,
            symbol: Some(id),
            is_def: true,
        });
        id
    }

    fn use_of(&mut self, span: Span, symbol: Option<SymbolId>) {
        if let Some(id) = symbol {
            self.symbols[id].refs.push(span);
        }
        self.occurrences.push(Occurrence {
            span,
            symbol,
            is_def: false,
        });
    }

    fn walk(&mut self, e: &Expr, local: Option<&HashMap<String, SymbolId>>) {
        // An explicit stack: deeply nested input must not overflow ours.
        let mut stack = vec![e];
        while let Some(e) = stack.pop() {
            match &e.kind {
                ExprKind::Name(n) => {
                    let sym = local
                        .and_then(|l| l.get(&n.name))
                        .or_else(|| self.global.get(&n.name))
                        .copied()
                        .filter(|&id| self.symbols[id].kind != SymbolKind::State);
                    self.use_of(n.span, sym);
                }
                ExprKind::Call { func, arg } => {
                    self.functions.push(func.span);
                    stack.push(arg);
                }
                ExprKind::Neg(a) | ExprKind::Paren(a) => stack.push(a),
                ExprKind::Binary { lhs, rhs, .. } => {
                    stack.push(rhs);
                    stack.push(lhs);
                }
                ExprKind::Number(_) | ExprKind::Error => {}
            }
        }
    }

    /// The occurrence under the cursor: one whose span contains `offset`,
    /// or ends at it (the cursor just after a name).
    pub fn occurrence_at(&self, offset: usize) -> Option<Occurrence> {
        let i = self.occurrences.partition_point(|o| o.span.start <= offset);
        let before = self.occurrences[..i].iter().rev().take(2);
        let mut best = None;
        for o in before {
            if offset < o.span.end {
                return Some(*o);
            }
            if offset == o.span.end && best.is_none() {
                best = Some(*o);
            }
        }
        best
    }

    pub fn symbol_at(&self, offset: usize) -> Option<SymbolId> {
        self.occurrence_at(offset).and_then(|o| o.symbol)
    }

    /// The definition and every use of a symbol, in source order.
    pub fn all_spans(&self, id: SymbolId) -> Vec<Span> {
        let sym = &self.symbols[id];
        let mut v = vec![sym.def];
        v.extend(sym.refs.iter().copied());
        v.sort();
        v
    }

    /// The state whose body contains `offset`, if any.
    pub fn state_at(&self, offset: usize) -> Option<usize> {
        self.states
            .iter()
            .position(|s| s.span.start <= offset && offset <= s.span.end)
    }

    /// The global symbols (sensors, consts, top-level lets), in source order.
    pub fn globals(&self) -> impl Iterator<Item = SymbolId> + '_ {
        (0..self.symbols.len()).filter(|&id| {
            self.symbols[id].state.is_none() && self.symbols[id].kind != SymbolKind::State
        })
    }

    /// The symbols visible at `offset`: the state's params and lets, then
    /// the globals.
    pub fn in_scope(&self, offset: usize) -> Vec<SymbolId> {
        let mut v = Vec::new();
        if let Some(s) = self.state_at(offset) {
            v.extend(&self.states[s].params);
            v.extend(&self.states[s].lets);
        }
        v.extend(self.globals());
        v
    }

    /// Whether `name` would clash with another symbol visible where `id`
    /// is visible (so renaming `id` to it would change the meaning).
    pub fn clashes(&self, id: SymbolId, name: &str) -> Option<SymbolId> {
        let sym = &self.symbols[id];
        let same = |other: SymbolId| other != id && self.symbols[other].name == name;
        match (sym.kind, sym.state) {
            (SymbolKind::State, _) => (0..self.symbols.len())
                .find(|&o| same(o) && self.symbols[o].kind == SymbolKind::State),
            // A local: clashes with its state's locals and with any global.
            (_, Some(state)) => {
                let scope = &self.states[state];
                scope
                    .params
                    .iter()
                    .chain(&scope.lets)
                    .copied()
                    .chain(self.globals())
                    .find(|&o| same(o))
            }
            // A global: clashes with globals and with every state's locals.
            (_, None) => (0..self.symbols.len())
                .find(|&o| same(o) && self.symbols[o].kind != SymbolKind::State),
        }
    }
}

/// The language's keywords (reserved words).
pub const KEYWORDS: &[&str] = &[
    "sensor",
    "input",
    "output",
    "const",
    "let",
    "state",
    "param",
    "constraint",
    "assume",
];

/// The functions the language knows.
pub const FUNCTIONS: &[&str] = &["sin", "cos", "tan"];

/// Whether `name` is a valid identifier that is not a keyword.
pub fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    let Some(first) = chars.next() else {
        return false;
    };
    (first.is_alphabetic() || first == '_')
        && chars.all(|c| c.is_alphanumeric() || c == '_')
        && !KEYWORDS.contains(&name)
}
