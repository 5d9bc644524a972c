//! The changed models a study analyses, as rewritten syntax trees: a study
//! never builds polynomials itself, it changes the declarations and lowers
//! the result through `model::check_within`, so every verdict it reports is
//! one that `analyze` would give for that file.

use crate::syntax::ast::{
    ConstraintDecl, Expr, ExprKind, File, Ident, Item, Member, NameList, NameListKind,
};
use crate::syntax::Span;
use std::collections::BTreeSet;

/// The names of one kind of list (`sensor`, `input`, `output`), in order,
/// each once.
pub fn declared(file: &File, kind: NameListKind) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for item in &file.items {
        if let Item::Names(n) = item {
            if n.kind == kind {
                for i in &n.names {
                    if !out.contains(&i.name) {
                        out.push(i.name.clone());
                    }
                }
            }
        }
    }
    out
}

/// `file` with its `input` and `output` statements replaced by one of each
/// listing `inputs` and `outputs` (in that order), where the first of the
/// old statements stood; the new ones keep the old statements' spans.
pub fn with_roles(file: &File, inputs: &[String], outputs: &[String]) -> File {
    let anchor = |kind| {
        file.items.iter().find_map(|i| match i {
            Item::Names(n) if n.kind == kind => Some((n.keyword, n.span)),
            _ => None,
        })
    };
    let mut items: Vec<Item> = Vec::with_capacity(file.items.len() + 2);
    let mut placed = false;
    for item in &file.items {
        let is_role = matches!(item, Item::Names(n)
            if matches!(n.kind, NameListKind::Input | NameListKind::Output));
        if !is_role {
            items.push(item.clone());
            continue;
        }
        if !placed {
            placed = true;
            for (kind, names) in [
                (NameListKind::Input, inputs),
                (NameListKind::Output, outputs),
            ] {
                let (keyword, span) = anchor(kind).unwrap_or_default();
                items.push(names_item(kind, keyword, span, names));
            }
        }
    }
    if !placed {
        for (kind, names) in [
            (NameListKind::Input, inputs),
            (NameListKind::Output, outputs),
        ] {
            items.push(names_item(kind, Span::default(), Span::default(), names));
        }
    }
    File {
        items,
        comments: file.comments.clone(),
    }
}

fn names_item(kind: NameListKind, keyword: Span, span: Span, names: &[String]) -> Item {
    Item::Names(NameList {
        kind,
        keyword,
        names: names.iter().map(|n| ident(n, span)).collect(),
        span,
    })
}

fn ident(name: &str, span: Span) -> Ident {
    Ident {
        name: name.to_string(),
        span,
    }
}

fn name(n: &str, span: Span) -> Expr {
    Expr {
        kind: ExprKind::Name(ident(n, span)),
        span,
    }
}

fn call(func: &str, arg: Expr) -> Expr {
    let span = arg.span;
    Expr {
        kind: ExprKind::Call {
            func: ident(func, span),
            arg: Box::new(arg),
        },
        span,
    }
}

/// How a measured constant enters the constraints that measure it: as
/// itself, or through its cosine and sine when the file uses it under
/// `sin`/`cos` (then the constant is an angle, known modulo 2π, and the two
/// measurements are plain outputs so that no angle output is needed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measured {
    Value,
    CosSin,
}

/// A measurement of `constant` by fresh output sensors: the sensors' names
/// and the constraints (`m = c`, or `mc = cos(c)`, `ms = sin(c)`).
pub struct Measurement {
    pub sensors: Vec<String>,
    pub constraints: Vec<Member>,
}

/// Sensors that measure the constant `constant` (a parameter of the state
/// they are added to), named after it and clashing with no name in `taken`
/// (which gains them).
pub fn measurement(
    constant: &str,
    how: Measured,
    span: Span,
    taken: &mut BTreeSet<String>,
) -> Measurement {
    let mut fresh = |stem: String| {
        let n = (0..)
            .map(|k| {
                if k == 0 {
                    stem.clone()
                } else {
                    format!("{stem}{k}")
                }
            })
            .find(|n| !taken.contains(n))
            .expect("an unbounded supply of names");
        taken.insert(n.clone());
        n
    };
    let c = name(constant, span);
    let pairs: Vec<(String, Expr)> = match how {
        Measured::Value => vec![(fresh(format!("{constant}_measured")), c)],
        Measured::CosSin => vec![
            (fresh(format!("{constant}_cos")), call("cos", c.clone())),
            (fresh(format!("{constant}_sin")), call("sin", c)),
        ],
    };
    let mut sensors = Vec::new();
    let mut constraints = Vec::new();
    for (sensor, rhs) in pairs {
        constraints.push(Member::Constraint(ConstraintDecl {
            keyword: span,
            lhs: name(&sensor, span),
            rhs,
            span,
        }));
        sensors.push(sensor);
    }
    Measurement {
        sensors,
        constraints,
    }
}

/// Every name the file declares or uses (fresh names avoid them all).
pub fn all_names(file: &File) -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let expr_names = |e: &Expr, names: &mut BTreeSet<String>| {
        walk(e, &mut |e| {
            if let ExprKind::Name(i) | ExprKind::Call { func: i, .. } = &e.kind {
                names.insert(i.name.clone());
            }
        })
    };
    for item in &file.items {
        match item {
            Item::Names(n) => names.extend(n.names.iter().map(|i| i.name.clone())),
            Item::Const(c) => {
                names.insert(c.name.name.clone());
                expr_names(&c.value, &mut names);
            }
            Item::Let(l) => {
                names.insert(l.name.name.clone());
                expr_names(&l.value, &mut names);
            }
            Item::State(s) => {
                names.insert(s.name.name.clone());
                for m in &s.members {
                    match m {
                        Member::Param(n) => names.extend(n.names.iter().map(|i| i.name.clone())),
                        Member::Let(l) => {
                            names.insert(l.name.name.clone());
                            expr_names(&l.value, &mut names);
                        }
                        Member::Constraint(c) => {
                            expr_names(&c.lhs, &mut names);
                            expr_names(&c.rhs, &mut names);
                        }
                        Member::Assume(a) => expr_names(&a.expr, &mut names),
                    }
                }
            }
        }
    }
    names
}

/// Calls `f` on every node of `e` (an explicit stack: no recursion).
pub fn walk(e: &Expr, f: &mut dyn FnMut(&Expr)) {
    let mut stack = vec![e];
    while let Some(e) = stack.pop() {
        f(e);
        match &e.kind {
            ExprKind::Call { arg, .. } => stack.push(arg),
            ExprKind::Neg(x) | ExprKind::Paren(x) => stack.push(x),
            ExprKind::Binary { lhs, rhs, .. } => {
                stack.push(lhs);
                stack.push(rhs);
            }
            ExprKind::Number(_) | ExprKind::Name(_) | ExprKind::Error => {}
        }
    }
}

/// Whether `e` names `n` under a function (`sin`, `cos`, `tan`).
pub fn under_function(e: &Expr, n: &str) -> bool {
    let mut found = false;
    walk(e, &mut |e| {
        if let ExprKind::Call { arg, .. } = &e.kind {
            walk(arg, &mut |a| {
                found |= matches!(&a.kind, ExprKind::Name(i) if i.name == n);
            });
        }
    });
    found
}

/// Whether `e` names `n` anywhere.
pub fn mentions(e: &Expr, n: &str) -> bool {
    let mut found = false;
    walk(e, &mut |e| {
        found |= matches!(&e.kind, ExprKind::Name(i) if i.name == n);
    });
    found
}

/// The expressions of a state (its lets, constraints and assumptions).
pub fn state_exprs(members: &[Member]) -> Vec<&Expr> {
    let mut out = Vec::new();
    for m in members {
        match m {
            Member::Let(l) => out.push(&l.value),
            Member::Constraint(c) => {
                out.push(&c.lhs);
                out.push(&c.rhs);
            }
            Member::Assume(a) => out.push(&a.expr),
            Member::Param(_) => {}
        }
    }
    out
}

/// The expressions at the top level (consts and lets).
pub fn top_exprs(file: &File) -> Vec<&Expr> {
    file.items
        .iter()
        .filter_map(|i| match i {
            Item::Const(c) => Some(&c.value),
            Item::Let(l) => Some(&l.value),
            _ => None,
        })
        .collect()
}

/// A `param` statement declaring `names`.
pub fn param_member(names: &[String], span: Span) -> Member {
    Member::Param(NameList {
        kind: NameListKind::Param,
        keyword: span,
        names: names.iter().map(|n| ident(n, span)).collect(),
        span,
    })
}

/// `file` with `names` taken out of every `sensor`, `input` and `output`
/// statement (a statement left empty is dropped) and `sensors` added as
/// sensors and outputs.
pub fn with_sensors_replaced(file: &File, names: &[String], outputs: &[String]) -> File {
    let mut items: Vec<Item> = Vec::new();
    let mut sensor_span = None;
    let mut output_span = None;
    for item in &file.items {
        match item {
            Item::Names(n) if n.kind != NameListKind::Param => {
                match n.kind {
                    NameListKind::Sensor => sensor_span = sensor_span.or(Some(n.span)),
                    NameListKind::Output => output_span = output_span.or(Some(n.span)),
                    _ => {}
                }
                let kept: Vec<Ident> = n
                    .names
                    .iter()
                    .filter(|i| !names.contains(&i.name))
                    .cloned()
                    .collect();
                if !kept.is_empty() {
                    items.push(Item::Names(NameList {
                        names: kept,
                        ..n.clone()
                    }));
                }
            }
            _ => items.push(item.clone()),
        }
    }
    if !outputs.is_empty() {
        let s = sensor_span.unwrap_or_default();
        let o = output_span.unwrap_or(s);
        items.insert(0, names_item(NameListKind::Output, o, o, outputs));
        items.insert(0, names_item(NameListKind::Sensor, s, s, outputs));
    }
    File {
        items,
        comments: file.comments.clone(),
    }
}

/// How `name` is measured when it becomes a constant: through its cosine
/// and sine if `exprs` use it under a function, else as itself.
fn how_measured<'e>(mut exprs: impl Iterator<Item = &'e Expr>, name: &str) -> Measured {
    if exprs.any(|e| under_function(e, name)) {
        Measured::CosSin
    } else {
        Measured::Value
    }
}

/// `file` with the inputs `held` held constant: each becomes a parameter
/// of every state (same name, so the constraints are unchanged) that a new
/// output sensor measures. See `excitation` for why this is the held
/// input's meaning. `Err` says why it cannot be held.
pub fn held(file: &File, held: &[String]) -> Result<File, String> {
    if held.is_empty() {
        return Ok(file.clone());
    }
    for u in held {
        if top_exprs(file).iter().any(|e| mentions(e, u)) {
            return Err(format!(
                "a top-level `let` or `const` uses `{u}`, so it cannot become a constant of each state"
            ));
        }
    }
    let mut taken = all_names(file);
    let mut sensors = Vec::new();
    let mut constraints = Vec::new();
    for u in held {
        let exprs = file.items.iter().flat_map(|i| match i {
            Item::State(s) => state_exprs(&s.members),
            _ => Vec::new(),
        });
        let span = declaration_span(file, u);
        let m = measurement(u, how_measured(exprs, u), span, &mut taken);
        sensors.extend(m.sensors);
        constraints.extend(m.constraints);
    }
    let mut out = with_sensors_replaced(file, held, &sensors);
    for item in &mut out.items {
        if let Item::State(s) = item {
            s.members.insert(0, param_member(held, s.keyword));
            s.members.extend(constraints.iter().cloned());
        }
    }
    Ok(out)
}

/// `file` reduced to the state `state`, with the parameters `known`
/// measured by new output sensors: their values known (calibrated).
pub fn calibrated(file: &File, state: &str, known: &[String]) -> File {
    let mut taken = all_names(file);
    let mut sensors = Vec::new();
    let mut constraints = Vec::new();
    let decl = file.items.iter().find_map(|i| match i {
        Item::State(s) if s.name.name == state => Some(s),
        _ => None,
    });
    for p in known {
        let (how, span) = match decl {
            Some(s) => (
                how_measured(state_exprs(&s.members).into_iter(), p),
                s.name.span,
            ),
            None => (Measured::Value, Span::default()),
        };
        let m = measurement(p, how, span, &mut taken);
        sensors.extend(m.sensors);
        constraints.extend(m.constraints);
    }
    let mut out = with_sensors_replaced(file, &[], &sensors);
    out.items
        .retain(|i| !matches!(i, Item::State(s) if s.name.name != state));
    for item in &mut out.items {
        if let Item::State(s) = item {
            s.members.extend(constraints.iter().cloned());
        }
    }
    out
}

/// The parameters a state declares, in order.
pub fn params_of(file: &File, state: &str) -> Vec<String> {
    let mut out = Vec::new();
    for item in &file.items {
        if let Item::State(s) = item {
            if s.name.name == state {
                for m in &s.members {
                    if let Member::Param(n) = m {
                        out.extend(n.names.iter().map(|i| i.name.clone()));
                    }
                }
            }
        }
    }
    out
}

/// Where `name` is declared as a sensor (for the spans of what replaces it).
fn declaration_span(file: &File, name: &str) -> Span {
    file.items
        .iter()
        .find_map(|i| match i {
            Item::Names(n) => n.names.iter().find(|i| i.name == name).map(|i| i.span),
            _ => None,
        })
        .unwrap_or_default()
}

/// `file` with only the states named in `keep`.
pub fn reduced(file: &File, keep: &[&str]) -> File {
    let mut out = file.clone();
    out.items
        .retain(|i| !matches!(i, Item::State(s) if !keep.contains(&s.name.name.as_str())));
    out
}

/// Whether state `state` names `name` (in its lets, constraints or
/// assumptions).
pub fn state_uses(file: &File, state: &str, name: &str) -> bool {
    file.items.iter().any(|i| match i {
        Item::State(s) if s.name.name == state => {
            state_exprs(&s.members).iter().any(|e| mentions(e, name))
        }
        _ => false,
    })
}
