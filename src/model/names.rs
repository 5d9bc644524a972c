//! Name resolution: the file's top-level declarations, the scope of each
//! state, and "did you mean" suggestions.
//!
//! All top-level names (sensors, consts, lets, states) share one namespace
//! and may be used before they are declared. Inside a state, parameters and
//! state-level lets come first; they may not reuse a top-level name.

use crate::model::diagnostic::{Diagnostic, Rule};
use crate::syntax::ast::{self, Ident, Item, Member, NameListKind};
use crate::syntax::Span;
use std::collections::{HashMap, HashSet};

/// A let or const, wherever it is declared. A `StateLet` index counts the
/// lets of the state being processed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Def {
    TopLet(usize),
    Const(usize),
    StateLet(usize),
}

/// A symbol that becomes a ring variable: a parameter of the current state
/// or a sensor (by declaration index).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Sym {
    Param(usize),
    Sensor(usize),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TopKind {
    Sensor,
    Const,
    Let,
    State,
}

impl TopKind {
    pub(crate) fn described(self) -> &'static str {
        match self {
            TopKind::Sensor => "a sensor",
            TopKind::Const => "a const",
            TopKind::Let => "a let",
            TopKind::State => "a state",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct TopRef {
    pub kind: TopKind,
    pub index: usize,
    pub span: Span,
}

/// What a name used in an expression refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Resolved {
    Sym(Sym),
    Def(Def),
    State(usize),
    Function,
    Undefined,
}

pub(crate) const FUNCTIONS: [&str; 3] = ["sin", "cos", "tan"];

/// The top-level declarations of a file.
#[derive(Debug, Default)]
pub(crate) struct Globals<'a> {
    pub sensors: Vec<&'a Ident>,
    pub consts: Vec<&'a ast::ConstDecl>,
    pub lets: Vec<&'a ast::LetDecl>,
    pub states: Vec<&'a ast::StateDecl>,
    /// The first declaration of each top-level name.
    pub names: HashMap<&'a str, TopRef>,
    /// Names declared more than once at top level: a state that uses one is
    /// not lowered (which declaration was meant is unclear).
    pub duplicated: HashSet<&'a str>,
    /// Sensor indices, in the order of the `input` statements.
    pub inputs: Vec<usize>,
    /// Sensor indices, in the order of the `output` statements.
    pub outputs: Vec<usize>,
    pub input_statements: Vec<Span>,
    pub output_statements: Vec<Span>,
    /// The `sensor` statements (for `missing-io` at file level).
    pub sensor_statements: Vec<Span>,
}

impl<'a> Globals<'a> {
    pub(crate) fn input_index(&self, sensor: usize) -> Option<usize> {
        self.inputs.iter().position(|&s| s == sensor)
    }
    pub(crate) fn output_index(&self, sensor: usize) -> Option<usize> {
        self.outputs.iter().position(|&s| s == sensor)
    }
    pub(crate) fn def_name(&self, def: Def, scope: Option<&StateScope<'a>>) -> &'a Ident {
        match def {
            Def::TopLet(i) => &self.lets[i].name,
            Def::Const(i) => &self.consts[i].name,
            Def::StateLet(i) => &scope.expect("state let outside a state").lets[i].name,
        }
    }
    pub(crate) fn def_value(&self, def: Def, scope: Option<&StateScope<'a>>) -> &'a ast::Expr {
        match def {
            Def::TopLet(i) => &self.lets[i].value,
            Def::Const(i) => &self.consts[i].value,
            Def::StateLet(i) => &scope.expect("state let outside a state").lets[i].value,
        }
    }

    /// Resolves a name at top level (`scope == None`) or inside a state.
    pub(crate) fn resolve(&self, name: &str, scope: Option<&StateScope<'a>>) -> Resolved {
        if let Some(scope) = scope {
            if let Some(local) = scope.names.get(name) {
                return match local.0 {
                    LocalKind::Param => Resolved::Sym(Sym::Param(local.1)),
                    LocalKind::Let => Resolved::Def(Def::StateLet(local.1)),
                };
            }
        }
        match self.names.get(name) {
            Some(r) => match r.kind {
                TopKind::Sensor => Resolved::Sym(Sym::Sensor(r.index)),
                TopKind::Const => Resolved::Def(Def::Const(r.index)),
                TopKind::Let => Resolved::Def(Def::TopLet(r.index)),
                TopKind::State => Resolved::State(r.index),
            },
            None if FUNCTIONS.contains(&name) => Resolved::Function,
            None => Resolved::Undefined,
        }
    }

    /// Every name a value reference could have meant, for suggestions.
    pub(crate) fn value_names(&self, scope: Option<&StateScope<'a>>) -> Vec<&'a str> {
        let mut v: Vec<&'a str> = Vec::new();
        if let Some(scope) = scope {
            v.extend(scope.params.iter().map(|p| p.name.as_str()));
            v.extend(scope.lets.iter().map(|l| l.name.name.as_str()));
        }
        v.extend(self.sensors.iter().map(|s| s.name.as_str()));
        v.extend(self.consts.iter().map(|c| c.name.name.as_str()));
        v.extend(self.lets.iter().map(|l| l.name.name.as_str()));
        v
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LocalKind {
    Param,
    Let,
}

/// The parameters and lets of one state.
#[derive(Debug, Default)]
pub(crate) struct StateScope<'a> {
    pub params: Vec<&'a Ident>,
    pub lets: Vec<&'a ast::LetDecl>,
    /// The first declaration of each local name.
    pub names: HashMap<&'a str, (LocalKind, usize)>,
}

fn duplicate(name: &Ident, first: Span, what: &str) -> Diagnostic {
    Diagnostic::new(
        Rule::DuplicateName,
        name.span,
        format!("`{}` is already declared as {what}", name.name),
    )
    .with_label(first, "first declared here")
}

/// Collects the top-level declarations, reporting duplicates and misused
/// `input`/`output` names.
pub(crate) fn collect_globals<'a>(
    file: &'a ast::File,
    issues: &mut Vec<Diagnostic>,
) -> Globals<'a> {
    let mut g = Globals::default();
    let mut declare = |g: &mut Globals<'a>, id: &'a Ident, kind: TopKind, index: usize| {
        if let Some(first) = g.names.get(id.name.as_str()) {
            issues.push(duplicate(id, first.span, first.kind.described()));
            g.duplicated.insert(id.name.as_str());
        } else {
            g.names.insert(
                id.name.as_str(),
                TopRef {
                    kind,
                    index,
                    span: id.span,
                },
            );
        }
    };
    for item in &file.items {
        match item {
            Item::Names(list) => match list.kind {
                NameListKind::Sensor => {
                    g.sensor_statements.push(list.span);
                    for id in &list.names {
                        let index = g.sensors.len();
                        g.sensors.push(id);
                        declare(&mut g, id, TopKind::Sensor, index);
                    }
                }
                NameListKind::Input => g.input_statements.push(list.span),
                NameListKind::Output => g.output_statements.push(list.span),
                // The parser only produces `param` inside states.
                NameListKind::Param => {}
            },
            Item::Const(c) => {
                let index = g.consts.len();
                g.consts.push(c);
                declare(&mut g, &c.name, TopKind::Const, index);
            }
            Item::Let(l) => {
                let index = g.lets.len();
                g.lets.push(l);
                declare(&mut g, &l.name, TopKind::Let, index);
            }
            Item::State(s) => {
                let index = g.states.len();
                g.states.push(s);
                declare(&mut g, &s.name, TopKind::State, index);
            }
        }
    }
    collect_io(file, &mut g, issues);
    g
}

/// Resolves the `input` and `output` lists to sensors.
fn collect_io<'a>(file: &'a ast::File, g: &mut Globals<'a>, issues: &mut Vec<Diagnostic>) {
    // Where each sensor was first listed, and as what.
    let mut listed: HashMap<usize, (NameListKind, Span)> = HashMap::new();
    for item in &file.items {
        let Item::Names(list) = item else { continue };
        let role = match list.kind {
            NameListKind::Input => "input",
            NameListKind::Output => "output",
            _ => continue,
        };
        for id in &list.names {
            let sensor = match g.names.get(id.name.as_str()) {
                Some(r) if r.kind == TopKind::Sensor => r.index,
                Some(r) => {
                    issues.push(
                        Diagnostic::new(
                            Rule::WrongRole,
                            id.span,
                            format!(
                                "`{}` is {}, not a sensor: only sensors can be {role}s",
                                id.name,
                                r.kind.described()
                            ),
                        )
                        .with_label(r.span, format!("declared as {} here", r.kind.described())),
                    );
                    continue;
                }
                None => {
                    let mut issue = Diagnostic::new(
                        Rule::UndefinedName,
                        id.span,
                        format!("undefined name `{}`", id.name),
                    );
                    let sensors: Vec<&str> = g.sensors.iter().map(|s| s.name.as_str()).collect();
                    issue.help = Some(match suggest(&id.name, &sensors) {
                        Some(s) => format!("did you mean `{s}`?"),
                        None => format!("declare it first: `sensor {}`", id.name),
                    });
                    issues.push(issue);
                    continue;
                }
            };
            match listed.get(&sensor) {
                Some(&(kind, first)) if kind == list.kind => {
                    issues.push(
                        Diagnostic::new(
                            Rule::DuplicateName,
                            id.span,
                            format!("`{}` is already listed as an {role}", id.name),
                        )
                        .with_label(first, "first listed here"),
                    );
                }
                Some(&(kind, first)) => {
                    issues.push(
                        Diagnostic::new(
                            Rule::WrongRole,
                            id.span,
                            format!("`{}` is both an input and an output", id.name),
                        )
                        .with_label(first, format!("listed as an {} here", kind.keyword()))
                        .with_help("a sensor is either an input or an output"),
                    );
                }
                None => {
                    listed.insert(sensor, (list.kind, id.span));
                    match list.kind {
                        NameListKind::Input => g.inputs.push(sensor),
                        _ => g.outputs.push(sensor),
                    }
                }
            }
        }
    }
}

/// Builds the scope of a state, reporting duplicate local names.
pub(crate) fn collect_scope<'a>(
    g: &Globals<'a>,
    state: &'a ast::StateDecl,
    issues: &mut Vec<Diagnostic>,
) -> StateScope<'a> {
    let mut scope = StateScope::default();
    for member in &state.members {
        let (ids, kind): (Vec<&'a Ident>, LocalKind) = match member {
            Member::Param(list) => (list.names.iter().collect(), LocalKind::Param),
            Member::Let(l) => (vec![&l.name], LocalKind::Let),
            _ => continue,
        };
        for (k, id) in ids.into_iter().enumerate() {
            if let Some(&(first_kind, first)) = scope.names.get(id.name.as_str()) {
                let (what, span) = match first_kind {
                    LocalKind::Param => ("a parameter of this state", scope.params[first].span),
                    LocalKind::Let => ("a let of this state", scope.lets[first].name.span),
                };
                issues.push(duplicate(id, span, what).in_state(&state.name.name));
                continue;
            }
            if let Some(top) = g.names.get(id.name.as_str()) {
                issues
                    .push(duplicate(id, top.span, top.kind.described()).in_state(&state.name.name));
                continue;
            }
            let index = match kind {
                LocalKind::Param => {
                    scope.params.push(id);
                    scope.params.len() - 1
                }
                LocalKind::Let => {
                    let Member::Let(l) = member else {
                        unreachable!()
                    };
                    debug_assert_eq!(k, 0);
                    scope.lets.push(l);
                    scope.lets.len() - 1
                }
            };
            scope.names.insert(id.name.as_str(), (kind, index));
        }
    }
    scope
}

/// Levenshtein distance in Unicode scalar values.
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The closest candidate within a third of the name's length (at least 1
/// edit); ties go to the earliest candidate. One-letter names get no
/// suggestion (every other one-letter name would be "close").
pub(crate) fn suggest<'c>(name: &str, candidates: &[&'c str]) -> Option<&'c str> {
    let len = name.chars().count();
    if len < 2 {
        return None;
    }
    let limit = (len / 3).max(1);
    let mut best: Option<(usize, &'c str)> = None;
    for &c in candidates {
        if c == name {
            continue;
        }
        let d = edit_distance(name, c);
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distances_and_suggestions() {
        assert_eq!(edit_distance("theta", "theta"), 0);
        assert_eq!(edit_distance("thta", "theta"), 1);
        assert_eq!(edit_distance("θ", "θ1"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(suggest("thta", &["rx", "theta"]), Some("theta"));
        assert_eq!(suggest("p", &["q", "pp"]), None);
        assert_eq!(suggest("p2", &["p1", "q"]), Some("p1"));
        assert_eq!(suggest("zzz", &["rx", "theta"]), None);
    }
}
