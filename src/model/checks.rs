//! The semantic checks that need no polynomials: names in expressions,
//! let cycles, unused parameters and sensors, missing inputs/outputs and
//! undetermined outputs. They also find which symbols a state uses and
//! which occur under a trig function (the ring of the lowering).

use super::names::{suggest, Def, Globals, Resolved, StateScope, Sym, FUNCTIONS};
use crate::model::diagnostic::{Diagnostic, Rule};
use crate::syntax::ast::{self, ExprKind, Member};
use std::collections::{HashMap, HashSet};

/// What an expression (with its lets expanded) uses.
#[derive(Clone, Debug, Default)]
pub(crate) struct Summary {
    /// Every symbol, in order of first occurrence.
    pub used: Vec<Sym>,
    /// The symbols under a trig function, in order of first occurrence.
    pub trig: Vec<Sym>,
    /// The expression cannot be lowered (an error was reported in it or in
    /// something it uses, or the parser left an error node).
    pub tainted: bool,
}

fn push_unique(v: &mut Vec<Sym>, s: Sym) {
    if !v.contains(&s) {
        v.push(s);
    }
}

impl Summary {
    fn merge(&mut self, other: &Summary, in_trig: bool) {
        for &s in &other.used {
            push_unique(&mut self.used, s);
        }
        let trig = if in_trig { &other.used } else { &other.trig };
        for &s in trig {
            push_unique(&mut self.trig, s);
        }
        self.tainted |= other.tainted;
    }
}

/// The summaries of every top-level let and const.
#[derive(Debug, Default)]
pub(crate) struct TopSummaries {
    pub map: HashMap<Def, Summary>,
}

/// Walks expressions, resolving names and expanding lets (memoised).
pub(crate) struct Walker<'g, 'a> {
    pub g: &'g Globals<'a>,
    pub scope: Option<&'g StateScope<'a>>,
    pub state: Option<&'a str>,
    pub issues: &'g mut Vec<Diagnostic>,
    pub top: &'g mut TopSummaries,
    pub local: HashMap<Def, Summary>,
    stack: Vec<Def>,
    reported_cycles: HashSet<Vec<Def>>,
}

impl<'g, 'a> Walker<'g, 'a> {
    pub(crate) fn new(
        g: &'g Globals<'a>,
        scope: Option<&'g StateScope<'a>>,
        state: Option<&'a str>,
        issues: &'g mut Vec<Diagnostic>,
        top: &'g mut TopSummaries,
    ) -> Self {
        Walker {
            g,
            scope,
            state,
            issues,
            top,
            local: HashMap::new(),
            stack: Vec::new(),
            reported_cycles: HashSet::new(),
        }
    }

    fn report(&mut self, issue: Diagnostic) {
        let issue = match self.state {
            Some(s) => issue.in_state(s),
            None => issue,
        };
        self.issues.push(issue);
    }

    pub(crate) fn walk(&mut self, e: &'a ast::Expr, in_trig: bool, out: &mut Summary) {
        match &e.kind {
            ExprKind::Number(_) => {}
            ExprKind::Error => out.tainted = true,
            ExprKind::Name(id) => self.name(id, in_trig, out),
            ExprKind::Call { func, arg } => {
                if FUNCTIONS.contains(&func.name.as_str()) {
                    self.walk(arg, true, out);
                } else {
                    let mut issue = Diagnostic::new(
                        Rule::UnsupportedExpression,
                        func.span,
                        match self.g.resolve(&func.name, self.scope) {
                            Resolved::Undefined => format!(
                                "unknown function `{}`: the only functions are `sin`, `cos` and `tan`",
                                func.name
                            ),
                            _ => format!(
                                "`{}` is not a function: the only functions are `sin`, `cos` and `tan`",
                                func.name
                            ),
                        },
                    );
                    if let Some(s) = suggest(&func.name, &FUNCTIONS) {
                        issue.help = Some(format!("did you mean `{s}`?"));
                    }
                    self.report(issue);
                    out.tainted = true;
                    self.walk(arg, in_trig, out);
                }
            }
            ExprKind::Neg(inner) | ExprKind::Paren(inner) => self.walk(inner, in_trig, out),
            ExprKind::Binary { lhs, rhs, .. } => {
                self.walk(lhs, in_trig, out);
                self.walk(rhs, in_trig, out);
            }
        }
    }

    fn name(&mut self, id: &'a ast::Ident, in_trig: bool, out: &mut Summary) {
        if self.g.duplicated.contains(id.name.as_str()) {
            out.tainted = true;
        }
        match self.g.resolve(&id.name, self.scope) {
            Resolved::Sym(s) => {
                push_unique(&mut out.used, s);
                if in_trig {
                    push_unique(&mut out.trig, s);
                }
            }
            Resolved::Def(def) => {
                let s = self.def_summary(def);
                out.merge(&s, in_trig);
            }
            Resolved::State(i) => {
                let decl = self.g.states[i].name.span;
                self.report(
                    Diagnostic::new(
                        Rule::WrongRole,
                        id.span,
                        format!("`{}` is a state, not a value", id.name),
                    )
                    .with_label(decl, "declared as a state here"),
                );
                out.tainted = true;
            }
            Resolved::Function => {
                self.report(
                    Diagnostic::new(
                        Rule::WrongRole,
                        id.span,
                        format!("`{}` is a function, not a value", id.name),
                    )
                    .with_help(format!("call it: `{}(...)`", id.name)),
                );
                out.tainted = true;
            }
            Resolved::Undefined => {
                let candidates = self.g.value_names(self.scope);
                let mut issue = Diagnostic::new(
                    Rule::UndefinedName,
                    id.span,
                    format!("undefined name `{}`", id.name),
                );
                if let Some(s) = suggest(&id.name, &candidates) {
                    issue.help = Some(format!("did you mean `{s}`?"));
                }
                self.report(issue);
                out.tainted = true;
            }
        }
    }

    /// The summary of a let or const, computing it on first use.
    pub(crate) fn def_summary(&mut self, def: Def) -> Summary {
        let memo = match def {
            Def::StateLet(_) => &self.local,
            _ => &self.top.map,
        };
        if let Some(s) = memo.get(&def) {
            return s.clone();
        }
        if let Some(pos) = self.stack.iter().position(|&d| d == def) {
            let cycle: Vec<Def> = self.stack[pos..].to_vec();
            self.report_cycle(cycle);
            return Summary {
                tainted: true,
                ..Summary::default()
            };
        }
        if self.stack.len() >= super::limits::MAX_LET_DEPTH {
            let name = self.g.def_name(def, self.scope);
            self.report(Diagnostic::new(
                Rule::UnsupportedExpression,
                name.span,
                format!(
                    "lets nested too deeply (more than {} levels)",
                    super::limits::MAX_LET_DEPTH
                ),
            ));
            return Summary {
                tainted: true,
                ..Summary::default()
            };
        }
        self.stack.push(def);
        let mut s = Summary::default();
        let value = self.g.def_value(def, self.scope);
        self.walk(value, false, &mut s);
        self.stack.pop();
        if let (Def::Const(i), Some(&first)) = (def, s.used.first()) {
            let c = self.g.consts[i];
            let what = match first {
                Sym::Sensor(k) => format!("sensor `{}`", self.g.sensors[k].name),
                Sym::Param(k) => format!(
                    "parameter `{}`",
                    self.scope.map_or("?", |sc| sc.params[k].name.as_str())
                ),
            };
            self.report(
                Diagnostic::new(
                    Rule::UnsupportedExpression,
                    c.value.span,
                    format!(
                        "the value of const `{}` is not constant: it uses {what}",
                        c.name.name
                    ),
                )
                .with_help("a const is a known number; use `let` for an expression"),
            );
            s.tainted = true;
        }
        match def {
            Def::StateLet(_) => self.local.insert(def, s.clone()),
            _ => self.top.map.insert(def, s.clone()),
        };
        s
    }

    fn report_cycle(&mut self, mut cycle: Vec<Def>) {
        // Start at the declaration that comes first in the source, so the
        // report does not depend on which let was expanded first.
        let names: Vec<&ast::Ident> = cycle
            .iter()
            .map(|&d| self.g.def_name(d, self.scope))
            .collect();
        let first = (0..cycle.len())
            .min_by_key(|&i| names[i].span.start)
            .unwrap_or(0);
        cycle.rotate_left(first);
        let mut key = cycle.clone();
        key.sort_by_key(|d| format!("{d:?}"));
        if !self.reported_cycles.insert(key) {
            return;
        }
        let names: Vec<&ast::Ident> = cycle
            .iter()
            .map(|&d| self.g.def_name(d, self.scope))
            .collect();
        let all_lets = cycle.iter().all(|d| !matches!(d, Def::Const(_)));
        let quoted: Vec<String> = names.iter().map(|n| format!("`{}`", n.name)).collect();
        let message = if cycle.len() == 1 {
            format!(
                "{} {} refers to itself",
                if all_lets { "let" } else { "const" },
                quoted[0]
            )
        } else {
            let list = match quoted.split_last() {
                Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
                None => String::new(),
            };
            format!(
                "{} {list} refer to each other in a cycle",
                if all_lets { "lets" } else { "definitions" }
            )
        };
        let mut issue = Diagnostic::new(Rule::LetCycle, names[0].span, message);
        for (i, n) in names.iter().enumerate() {
            let next = names[(i + 1) % names.len()];
            issue = issue.with_label(n.span, format!("`{}` uses `{}`", n.name, next.name));
        }
        self.report(issue.with_help("a let cannot be defined in terms of itself"));
    }
}

/// What pass 1 learned about a state.
#[derive(Debug, Default)]
pub(crate) struct StatePlan<'a> {
    pub scope: StateScope<'a>,
    /// The symbols under trig functions, in order of first occurrence.
    pub trig: Vec<Sym>,
    /// The symbols the constraints use.
    pub constraint_used: Vec<Sym>,
    /// Nothing can be lowered (errors here or in what it uses).
    pub tainted: bool,
}

/// Computes the summaries of all top-level lets and consts, reporting the
/// problems in them once.
pub(crate) fn check_top<'a>(g: &Globals<'a>, issues: &mut Vec<Diagnostic>) -> TopSummaries {
    let mut top = TopSummaries::default();
    let mut w = Walker::new(g, None, None, issues, &mut top);
    for i in 0..g.consts.len() {
        w.def_summary(Def::Const(i));
    }
    for i in 0..g.lets.len() {
        w.def_summary(Def::TopLet(i));
    }
    top
}

/// Pass 1 over one state.
pub(crate) fn check_state<'a>(
    g: &Globals<'a>,
    top: &mut TopSummaries,
    state: &'a ast::StateDecl,
    issues: &mut Vec<Diagnostic>,
) -> StatePlan<'a> {
    let before = issues.len();
    let scope = super::names::collect_scope(g, state, issues);
    let name = state.name.name.as_str();
    let mut all = Summary::default();
    let mut constraints = Summary::default();
    {
        let mut w = Walker::new(g, Some(&scope), Some(name), issues, top);
        for i in 0..scope.lets.len() {
            let s = w.def_summary(Def::StateLet(i));
            // An unused let with an error still makes the state unsound.
            all.tainted |= s.tainted;
        }
        for member in &state.members {
            match member {
                Member::Constraint(c) => {
                    let mut s = Summary::default();
                    w.walk(&c.lhs, false, &mut s);
                    w.walk(&c.rhs, false, &mut s);
                    constraints.merge(&s, false);
                    all.merge(&s, false);
                }
                Member::Assume(a) => {
                    let mut s = Summary::default();
                    w.walk(&a.expr, false, &mut s);
                    all.merge(&s, false);
                }
                Member::Param(_) | Member::Let(_) => {}
            }
        }
    }
    for (i, p) in scope.params.iter().enumerate() {
        if !constraints.used.contains(&Sym::Param(i)) {
            issues.push(
                Diagnostic::new(
                    Rule::UnusedParam,
                    p.span,
                    format!("parameter `{}` is not used in any constraint", p.name),
                )
                .with_help("remove it, or use it in a constraint")
                .in_state(name),
            );
        }
    }
    for (k, &sensor) in g.outputs.iter().enumerate() {
        if !constraints.used.contains(&Sym::Sensor(sensor)) {
            issues.push(output_not_determined(g, k, state));
        }
    }
    let mut tainted = all.tainted;
    for s in &all.used {
        if let Sym::Sensor(k) = s {
            // Reported at file level (`missing-io`); the ring has no
            // variable for such a sensor.
            if g.input_index(*k).is_none() && g.output_index(*k).is_none() {
                tainted = true;
            }
        }
    }
    if issues[before..]
        .iter()
        .any(|i| i.state.as_deref() == Some(name) && is_error(i.rule))
    {
        tainted = true;
    }
    StatePlan {
        scope,
        trig: all.trig,
        constraint_used: constraints.used,
        tainted,
    }
}

pub(crate) fn output_not_determined(
    g: &Globals<'_>,
    output: usize,
    state: &ast::StateDecl,
) -> Diagnostic {
    let y = &g.sensors[g.outputs[output]].name;
    Diagnostic::new(
        Rule::OutputNotDetermined,
        state.name.span,
        format!(
            "output `{y}` is not determined by the constraints of state `{}`",
            state.name.name
        ),
    )
    .with_help(format!("add a constraint that involves `{y}`"))
    .in_state(&state.name.name)
}

/// The rules whose problems stop a state from being lowered.
pub(crate) fn is_error(rule: Rule) -> bool {
    !matches!(rule, Rule::UnusedParam | Rule::UnusedSensor)
}

/// File-level checks: every sensor used and given a role, and at least one
/// input and one output.
pub(crate) fn check_io(
    g: &Globals<'_>,
    used_sensors: &HashSet<usize>,
    issues: &mut Vec<Diagnostic>,
) {
    let anchor = g.sensor_statements.first().copied().unwrap_or_default();
    if g.input_statements.is_empty() {
        issues.push(
            Diagnostic::new(
                Rule::MissingIo,
                anchor,
                "no `input` statement: the inputs of the model are not declared",
            )
            .with_help("add e.g. `input theta, rx` (the order fixes the Taylor indices)"),
        );
    }
    if g.output_statements.is_empty() {
        issues.push(
            Diagnostic::new(
                Rule::MissingIo,
                anchor,
                "no `output` statement: the outputs of the model are not declared",
            )
            .with_help("add e.g. `output ry`"),
        );
    }
    for (k, s) in g.sensors.iter().enumerate() {
        if g.duplicated.contains(s.name.as_str()) {
            continue;
        }
        if g.input_index(k).is_none() && g.output_index(k).is_none() {
            issues.push(
                Diagnostic::new(
                    Rule::MissingIo,
                    s.span,
                    format!("sensor `{}` is neither an input nor an output", s.name),
                )
                .with_help("list it in an `input` or an `output` statement"),
            );
        }
        if !used_sensors.contains(&k) {
            issues.push(Diagnostic::new(
                Rule::UnusedSensor,
                s.span,
                format!("sensor `{}` is not used in any constraint", s.name),
            ));
        }
    }
}
