//! Lowering of a checked state to exact polynomials: lets and consts
//! expanded, trig functions expanded, rational functions cleared.
//!
//! Every expression lowers to a fraction whose denominator is kept as a list
//! of distinct primitive factors, so that `a/p + b/p` stays `(a + b)/p`
//! without a polynomial gcd. Sizes are capped: a chain of lets such as
//! `let a = (x + 1)^64` `let b = a^64` is refused with a diagnostic instead
//! of exhausting memory.

use super::checks::{output_not_determined, StatePlan};
use super::lowered::{
    AngleOutput, Assumption, Equation, EquationKind, Param, StateModel, StateParts, Var, VarKind,
};
use super::names::{Def, Globals, Resolved, StateScope, Sym};
use super::trig::{self, AngleTerm, MAX_ANGLE_MULTIPLE};
use crate::algebra::matrix::rank;
use crate::algebra::{Budget, Exceeded, Monomial, QPoly};
use crate::model::diagnostic::{Diagnostic, Rule};
use crate::syntax::ast::{self, BinOp, ExprKind, Member, Relation};
use crate::syntax::Span;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};
use std::collections::HashMap;

pub use super::limits::{MAX_DEGREE, MAX_EXPONENT, MAX_LET_DEPTH, MAX_TERMS};

/// Coefficient multiplications allowed for one product, and for one state.
/// (One product cannot be interrupted: at about 1 to 4 µs per unit on a
/// small machine, the limit keeps it under a second.)
const MAX_PRODUCT_WORK: usize = 250_000;
const MAX_TOTAL_WORK: usize = 4_000_000;

/// `num / (f1^m1 * f2^m2 * ...)` with distinct primitive non-constant `f_i`.
#[derive(Clone, Debug)]
pub(crate) struct Frac {
    num: QPoly,
    den: Vec<(QPoly, u32)>,
}

impl Frac {
    fn poly(num: QPoly) -> Self {
        Frac {
            num,
            den: Vec::new(),
        }
    }
    /// The value if the fraction is a constant.
    fn constant(&self) -> Option<BigRational> {
        if !self.den.is_empty() || !self.num.is_constant() {
            return None;
        }
        Some(
            self.num
                .constant_term()
                .cloned()
                .unwrap_or_else(BigRational::zero),
        )
    }
}

/// The variables of a state's ring and how symbols map to them.
#[derive(Debug, Default)]
pub(crate) struct Ring {
    pub vars: Vec<Var>,
    pub sym_var: HashMap<Sym, usize>,
    /// For a symbol's variable: the variables of its cosine and sine.
    pub trig: HashMap<usize, (usize, usize)>,
}

impl Ring {
    fn nvars(&self) -> usize {
        self.vars.len()
    }
    /// Whether a variable is a sensor signal (or its cosine or sine).
    fn is_sensor_var(&self, v: usize) -> bool {
        match self.vars[v].kind {
            VarKind::Input(_) | VarKind::Output(_) | VarKind::Angle { .. } => true,
            VarKind::Param(_) => false,
            VarKind::Cos(x) | VarKind::Sin(x) => self.is_sensor_var(x),
        }
    }
}

pub(crate) struct Lowerer<'g, 'a> {
    g: &'g Globals<'a>,
    scope: Option<&'g StateScope<'a>>,
    ring: &'g Ring,
    /// The state's name and span (issues inside it carry its name).
    state: Option<(&'a str, Span)>,
    memo: HashMap<Def, Option<Frac>>,
    pub issues: Vec<Diagnostic>,
    /// Non-constant divisors (primitive), in order of occurrence.
    pub implicit: Vec<(QPoly, Span)>,
    work: usize,
    /// The file's time limit and cancel flag, checked before each product.
    budget: &'g Budget,
    /// Whether the budget's end was reported for this state.
    stopped: bool,
    /// How many lets are being expanded inside each other.
    depth: usize,
    /// Parameters under a trig function, with the call's span.
    pub angle_params: Vec<(usize, Span)>,
    /// Angle outputs under a trig function, with the call's span.
    pub angle_outputs: Vec<(usize, Span)>,
}

const TRIG_HELP: &str = "write e.g. `sin(2*theta + phi)`; `sin(theta/2)`, `sin(theta^2)` and `sin(1)` cannot be expanded into polynomials";

impl<'g, 'a> Lowerer<'g, 'a> {
    pub(crate) fn new(
        g: &'g Globals<'a>,
        scope: Option<&'g StateScope<'a>>,
        ring: &'g Ring,
        state: Option<(&'a str, Span)>,
        budget: &'g Budget,
    ) -> Self {
        Lowerer {
            g,
            scope,
            ring,
            state,
            memo: HashMap::new(),
            issues: Vec::new(),
            implicit: Vec::new(),
            work: 0,
            budget,
            stopped: false,
            depth: 0,
            angle_params: Vec::new(),
            angle_outputs: Vec::new(),
        }
    }

    fn report(&mut self, issue: Diagnostic) {
        let issue = match self.state {
            Some((name, span)) if span.start <= issue.span.start && issue.span.end <= span.end => {
                issue.in_state(name)
            }
            _ => issue,
        };
        self.issues.push(issue);
    }

    fn unsupported(&mut self, span: Span, message: impl Into<String>) {
        self.report(Diagnostic::new(Rule::UnsupportedExpression, span, message));
    }

    fn stopped_at(&mut self, span: Span, e: Exceeded) {
        let state = self
            .state
            .map_or(String::new(), |(name, _)| format!(" of state `{name}`"));
        self.report(
            Diagnostic::new(
                Rule::AnalysisInconclusive,
                span,
                format!("the expressions{state} were not expanded: {e}; the state is not analysed"),
            )
            .with_help(
                "raise the limit (`--file-timeout`), or expand less: use fewer and smaller powers",
            ),
        );
    }

    fn too_large(&mut self, span: Span) {
        self.report(
            Diagnostic::new(
                Rule::UnsupportedExpression,
                span,
                format!(
                    "expression too large after expansion (more than {MAX_TERMS} terms or degree above {MAX_DEGREE})"
                ),
            )
            .with_help("expand less: use fewer nested powers of lets"),
        );
    }

    fn nvars(&self) -> usize {
        self.ring.nvars()
    }

    /// A product, refused when it would grow past the caps. The work
    /// estimate weighs each coefficient product by the size of the
    /// coefficients (big binomial coefficients are what make powers slow).
    fn mul(&mut self, a: &QPoly, b: &QPoly, span: Span) -> Option<QPoly> {
        if a.is_zero() || b.is_zero() {
            return Some(QPoly::zero(self.nvars()));
        }
        let work = a
            .len()
            .saturating_mul(b.len())
            .saturating_mul(coefficient_words(a) * coefficient_words(b));
        // Only work done counts: a refused product costs nothing.
        let total = self.work.saturating_add(work);
        if work > MAX_PRODUCT_WORK
            || total > MAX_TOTAL_WORK
            || a.total_degree() + b.total_degree() > MAX_DEGREE
        {
            self.too_large(span);
            return None;
        }
        if let Err(e) = self.budget.check() {
            // Once per state: every later product stops the same way.
            if !self.stopped {
                self.stopped = true;
                self.stopped_at(span, e);
            }
            return None;
        }
        self.work = total;
        let p = a.mul(b);
        if p.len() > MAX_TERMS {
            self.too_large(span);
            return None;
        }
        Some(p)
    }

    fn pow(&mut self, p: &QPoly, mut e: u32, span: Span) -> Option<QPoly> {
        let mut acc = QPoly::from_i64(self.nvars(), 1);
        let mut base = p.clone();
        while e > 0 {
            if e & 1 == 1 {
                acc = self.mul(&acc, &base, span)?;
            }
            e >>= 1;
            if e > 0 {
                base = self.mul(&base, &base, span)?;
            }
        }
        Some(acc)
    }

    fn den_product(&mut self, factors: &[(QPoly, u32)], span: Span) -> Option<QPoly> {
        let mut acc = QPoly::from_i64(self.nvars(), 1);
        for (f, m) in factors {
            let p = self.pow(f, *m, span)?;
            acc = self.mul(&acc, &p, span)?;
        }
        Some(acc)
    }

    fn add(&mut self, a: &Frac, b: &Frac, negate: bool, span: Span) -> Option<Frac> {
        // The common denominator: each factor to its higher multiplicity.
        let mut den = a.den.clone();
        for (f, m) in &b.den {
            match den.iter_mut().find(|(g, _)| g == f) {
                Some((_, k)) => *k = (*k).max(*m),
                None => den.push((f.clone(), *m)),
            }
        }
        let missing = |own: &[(QPoly, u32)]| -> Vec<(QPoly, u32)> {
            den.iter()
                .filter_map(|(f, m)| {
                    let have = own.iter().find(|(g, _)| g == f).map_or(0, |(_, k)| *k);
                    (*m > have).then(|| (f.clone(), m - have))
                })
                .collect()
        };
        let (ma, mb) = (missing(&a.den), missing(&b.den));
        let fa = self.den_product(&ma, span)?;
        let fb = self.den_product(&mb, span)?;
        let na = self.mul(&a.num, &fa, span)?;
        let nb = self.mul(&b.num, &fb, span)?;
        let num = if negate { na.sub(&nb) } else { na.add(&nb) };
        if num.len() > MAX_TERMS {
            self.too_large(span);
            return None;
        }
        if num.is_zero() {
            den.clear();
        }
        Some(Frac { num, den })
    }

    fn times(&mut self, a: &Frac, b: &Frac, span: Span) -> Option<Frac> {
        let num = self.mul(&a.num, &b.num, span)?;
        let mut den = a.den.clone();
        if num.is_zero() {
            return Some(Frac::poly(num));
        }
        for (f, m) in &b.den {
            match den.iter_mut().find(|(g, _)| g == f) {
                Some((_, k)) => *k += m,
                None => den.push((f.clone(), *m)),
            }
        }
        Some(Frac { num, den })
    }

    fn divide(&mut self, a: &Frac, b: &Frac, divisor: &ast::Expr, span: Span) -> Option<Frac> {
        if b.num.is_zero() {
            let literal = matches!(strip_parens(divisor).kind, ExprKind::Number(_));
            self.report(Diagnostic::new(
                Rule::UnsupportedExpression,
                divisor.span,
                if literal {
                    "division by zero"
                } else {
                    "division by an expression that is identically zero"
                },
            ));
            return None;
        }
        // a / (n / D) = a * D / n: shared factors of D cancel with a's.
        let mut den = a.den.clone();
        let mut up = Vec::new();
        for (f, m) in &b.den {
            match den.iter_mut().find(|(g, _)| g == f) {
                Some((_, k)) => {
                    let c = (*k).min(*m);
                    *k -= c;
                    if *m > c {
                        up.push((f.clone(), m - c));
                    }
                }
                None => up.push((f.clone(), *m)),
            }
        }
        den.retain(|(_, k)| *k > 0);
        let content = b.num.content();
        let prim = b.num.scale(&content.recip());
        let mut num = a.num.scale(&content.recip());
        let d = self.den_product(&up, span)?;
        num = self.mul(&num, &d, span)?;
        for (f, m) in self.divisor_factors(&prim, divisor.span) {
            match den.iter_mut().find(|(g, _)| *g == f) {
                Some((_, k)) => *k += m,
                None => den.push((f, m)),
            }
        }
        if num.is_zero() {
            den.clear();
        }
        Some(Frac { num, den })
    }

    /// Splits a primitive divisor into its variables (the monomial common
    /// to all its terms) and the rest, so that `1/p^2` and `1/p` share the
    /// factor `p`; each factor is recorded as an implicit `!= 0`.
    fn divisor_factors(&mut self, prim: &QPoly, span: Span) -> Vec<(QPoly, u32)> {
        let n = self.nvars();
        let mut common: Vec<u32> = match prim.terms().first() {
            Some((m, _)) => m.0.clone(),
            None => return Vec::new(),
        };
        for (m, _) in prim.terms() {
            for (c, e) in common.iter_mut().zip(&m.0) {
                *c = (*c).min(*e);
            }
        }
        let mut factors = Vec::new();
        for (v, &e) in common.iter().enumerate() {
            if e > 0 {
                factors.push((QPoly::q_var(n, v), e));
            }
        }
        let rest = if factors.is_empty() {
            prim.clone()
        } else {
            QPoly::from_terms(
                n,
                prim.terms().iter().map(|(m, c)| {
                    let e = m.0.iter().zip(&common).map(|(a, b)| a - b).collect();
                    (Monomial(e), c.clone())
                }),
            )
        };
        if !rest.is_constant() {
            factors.push((rest, 1));
        }
        for (f, _) in &factors {
            self.implicit.push((f.clone(), span));
        }
        factors
    }

    pub(crate) fn expr(&mut self, e: &'a ast::Expr) -> Option<Frac> {
        let n = self.nvars();
        match &e.kind {
            ExprKind::Number(q) => Some(Frac::poly(QPoly::constant(n, q.clone()))),
            ExprKind::Error => None,
            ExprKind::Name(id) => match self.g.resolve(&id.name, self.scope) {
                Resolved::Sym(s) => {
                    let v = *self.ring.sym_var.get(&s)?;
                    Some(Frac::poly(QPoly::q_var(n, v)))
                }
                Resolved::Def(def) => self.def(def),
                // Reported by the checks.
                _ => None,
            },
            ExprKind::Paren(inner) => self.expr(inner),
            ExprKind::Neg(inner) => {
                let f = self.expr(inner)?;
                Some(Frac {
                    num: f.num.neg(),
                    den: f.den,
                })
            }
            ExprKind::Call { func, arg } => self.call(func, arg, e.span),
            ExprKind::Binary { op, lhs, rhs } => {
                let a = self.expr(lhs);
                if *op == BinOp::Pow {
                    let k = self.exponent(rhs);
                    let (a, k) = (a?, k?);
                    let num = self.pow(&a.num, k, e.span)?;
                    let den = if num.is_zero() {
                        Vec::new()
                    } else {
                        a.den
                            .into_iter()
                            .map(|(f, m)| (f, m * k))
                            .filter(|(_, m)| *m > 0)
                            .collect()
                    };
                    return Some(Frac { num, den });
                }
                let b = self.expr(rhs);
                let (a, b) = (a?, b?);
                match op {
                    BinOp::Add => self.add(&a, &b, false, e.span),
                    BinOp::Sub => self.add(&a, &b, true, e.span),
                    BinOp::Mul => self.times(&a, &b, e.span),
                    BinOp::Div => self.divide(&a, &b, rhs, e.span),
                    BinOp::Pow => unreachable!("handled above"),
                }
            }
        }
    }

    fn def(&mut self, def: Def) -> Option<Frac> {
        if let Some(f) = self.memo.get(&def) {
            return f.clone();
        }
        if self.depth >= MAX_LET_DEPTH {
            let name = self.g.def_name(def, self.scope);
            self.unsupported(
                name.span,
                format!("lets nested too deeply (more than {MAX_LET_DEPTH} levels)"),
            );
            return None;
        }
        // A placeholder guards against cycles (the checks reject them, so
        // this only matters for robustness).
        self.memo.insert(def, None);
        let value = self.g.def_value(def, self.scope);
        self.depth += 1;
        let f = self.expr(value);
        self.depth -= 1;
        self.memo.insert(def, f.clone());
        f
    }

    /// The exponent of `^`: a constant integer from 0 to `MAX_EXPONENT`.
    fn exponent(&mut self, rhs: &'a ast::Expr) -> Option<u32> {
        let f = self.expr(rhs)?;
        let Some(q) = f.constant() else {
            self.unsupported(
                rhs.span,
                "the exponent must be a number, not an expression in parameters or sensors",
            );
            return None;
        };
        if !q.is_integer() {
            self.unsupported(rhs.span, format!("the exponent `{q}` is not an integer"));
            return None;
        }
        if q.is_negative() {
            self.report(
                Diagnostic::new(
                    Rule::UnsupportedExpression,
                    rhs.span,
                    format!("the exponent `{q}` is negative"),
                )
                .with_help("divide instead, e.g. `1/x^2`"),
            );
            return None;
        }
        match q.to_integer().to_u32().filter(|&k| k <= MAX_EXPONENT) {
            Some(k) => Some(k),
            None => {
                self.unsupported(
                    rhs.span,
                    format!("the exponent `{q}` is too large (at most {MAX_EXPONENT})"),
                );
                None
            }
        }
    }

    fn call(&mut self, func: &'a ast::Ident, arg: &'a ast::Expr, call: Span) -> Option<Frac> {
        let f = self.expr(arg)?;
        let angle = self.angle(func, arg, &f)?;
        for v in f.num.vars() {
            match self.ring.vars[v].kind {
                VarKind::Param(_) => self.angle_params.push((v, call)),
                VarKind::Angle { .. } => self.angle_outputs.push((v, call)),
                _ => {}
            }
        }
        let n = self.nvars();
        let span = arg.span;
        let (c, s) = trig::cos_sin(n, &angle, &mut |a, b| self.mul(a, b, span))?;
        match func.name.as_str() {
            "cos" => Some(Frac::poly(c)),
            "sin" => Some(Frac::poly(s)),
            "tan" => {
                let call_span = func.span.cover(arg.span);
                self.divide_by_poly(Frac::poly(s), c, call_span)
            }
            // Reported by the checks.
            _ => None,
        }
    }

    /// `a / p` for a polynomial `p` that is not zero (a cosine).
    fn divide_by_poly(&mut self, a: Frac, p: QPoly, span: Span) -> Option<Frac> {
        if p.is_zero() {
            self.unsupported(span, "division by an expression that is identically zero");
            return None;
        }
        let content = p.content();
        let prim = p.scale(&content.recip());
        let num = a.num.scale(&content.recip());
        let mut den = a.den;
        for (f, m) in self.divisor_factors(&prim, span) {
            match den.iter_mut().find(|(g, _)| *g == f) {
                Some((_, k)) => *k += m,
                None => den.push((f, m)),
            }
        }
        Some(Frac { num, den })
    }

    /// The angle of a trig call as an integer linear combination of symbols.
    fn angle(&mut self, func: &ast::Ident, arg: &ast::Expr, f: &Frac) -> Option<Vec<AngleTerm>> {
        let not_linear = |me: &mut Self| {
            me.report(
                Diagnostic::new(
                    Rule::UnsupportedExpression,
                    arg.span,
                    format!(
                        "unsupported argument of `{}`: it must be an integer linear combination of parameters and sensors",
                        func.name
                    ),
                )
                .with_help(TRIG_HELP),
            );
        };
        if !f.den.is_empty() {
            not_linear(self);
            return None;
        }
        let mut angle = Vec::new();
        let mut total: u64 = 0;
        // Terms come in descending lex order; report in ring order.
        for (m, c) in f.num.terms().iter().rev() {
            let vars: Vec<usize> = (0..m.nvars()).filter(|&v| m.0[v] > 0).collect();
            let linear = m.degree() == 1 && c.is_integer();
            let Some(&v) = vars.first().filter(|_| linear) else {
                not_linear(self);
                return None;
            };
            // An output variable here is an angle's cosine or sine (any
            // output under `cos`/`sin` is an angle): `cos(cos(phi))`.
            if matches!(
                self.ring.vars[v].kind,
                VarKind::Cos(_) | VarKind::Sin(_) | VarKind::Output(_)
            ) {
                not_linear(self);
                return None;
            }
            let k = c.to_integer();
            let multiple = k
                .to_i64()
                .filter(|k| k.unsigned_abs() <= MAX_ANGLE_MULTIPLE);
            total = total.saturating_add(k.abs().to_u64().unwrap_or(u64::MAX));
            let (Some(multiple), true) = (multiple, total <= MAX_ANGLE_MULTIPLE) else {
                self.unsupported(
                    arg.span,
                    format!(
                        "the angle of `{}` is too large a multiple (at most {MAX_ANGLE_MULTIPLE} in total)",
                        func.name
                    ),
                );
                return None;
            };
            let Some(&(cos_var, sin_var)) = self.ring.trig.get(&v) else {
                // Every symbol under a trig function has its pair in the
                // ring (the checks collect them); anything else is a bug.
                self.unsupported(
                    arg.span,
                    format!(
                        "internal error: no trig variables for `{}`",
                        self.ring.vars[v].name
                    ),
                );
                return None;
            };
            angle.push(AngleTerm {
                cos_var,
                sin_var,
                multiple,
            });
        }
        Some(angle)
    }
}

/// Whether `dF/dy` (sensor equations by outputs) has full column rank at a
/// generic point. Evaluated exactly at a few seeded pseudo-random points
/// (trig pairs on the unit circle, so `c^2 + s^2 = 1` holds); full rank at
/// one point proves generic full rank, so a model is only rejected when
/// every point is singular.
fn jacobian_has_full_rank(ring: &Ring, equations: &[Equation]) -> bool {
    let outputs: Vec<usize> = (0..ring.nvars())
        .filter(|&v| matches!(ring.vars[v].kind, VarKind::Output(_)))
        .collect();
    if outputs.is_empty() {
        return true;
    }
    let rows: Vec<Vec<QPoly>> = equations
        .iter()
        .filter(|e| e.kind == EquationKind::Sensor)
        .map(|e| outputs.iter().map(|&y| e.poly.derivative(y)).collect())
        .collect();
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        // xorshift64: deterministic, so the same file gets the same answer.
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    for _ in 0..3 {
        let mut point = vec![BigRational::zero(); ring.nvars()];
        for v in 0..ring.nvars() {
            if let VarKind::Cos(_) = ring.vars[v].kind {
                // (c, s) = ((1 - t^2)/(1 + t^2), 2t/(1 + t^2))
                let t = BigRational::new(
                    ((next() % 89) as i64 + 1).into(),
                    ((next() % 31) as i64 + 2).into(),
                );
                let one = BigRational::from_integer(1.into());
                let d = &one + &t * &t;
                point[v] = (&one - &t * &t) / &d;
                point[v + 1] = (&t + &t) / &d;
            } else if !matches!(ring.vars[v].kind, VarKind::Sin(_)) {
                let n = (next() % 199) as i64 - 99;
                let d = (next() % 37) as i64 + 1;
                point[v] = BigRational::new(n.into(), d.into());
            }
        }
        let matrix: Vec<Vec<BigRational>> = rows
            .iter()
            .map(|r| r.iter().map(|p| p.eval(&point)).collect())
            .collect();
        if rank(matrix) == outputs.len() {
            return true;
        }
    }
    false
}

/// One more than the 64-bit words of the largest coefficient.
fn coefficient_words(p: &QPoly) -> usize {
    let bits = p
        .terms()
        .iter()
        .map(|(_, c)| c.numer().bits() + c.denom().bits())
        .max()
        .unwrap_or(0);
    1 + (bits / 64) as usize
}

fn strip_parens(e: &ast::Expr) -> &ast::Expr {
    match &e.kind {
        ExprKind::Paren(inner) => strip_parens(inner),
        _ => e,
    }
}

/// Where each output (`Globals::outputs`) goes in `Model::outputs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum OutputSlot {
    Plain(usize),
    /// An output some state uses under `cos`/`sin`: its cosine and sine.
    Angle {
        cos: usize,
        sin: usize,
    },
}

/// The outputs' slots: an output that any state uses under `cos`/`sin` is
/// an angle in every state (the states' outputs must be the same
/// functions to be compared), the rest are plain.
pub(crate) fn output_slots(g: &Globals<'_>, plans: &[StatePlan<'_>]) -> Vec<OutputSlot> {
    let mut next = 0;
    g.outputs
        .iter()
        .map(|&s| {
            let angle = plans.iter().any(|p| p.trig.contains(&Sym::Sensor(s)));
            next += 1 + usize::from(angle);
            if angle {
                OutputSlot::Angle {
                    cos: next - 2,
                    sin: next - 1,
                }
            } else {
                OutputSlot::Plain(next - 1)
            }
        })
        .collect()
}

/// `Model::outputs` and `Model::angles` from the slots.
pub(crate) fn output_names(
    g: &Globals<'_>,
    slots: &[OutputSlot],
) -> (Vec<String>, Vec<AngleOutput>) {
    let mut names = Vec::new();
    let mut angles = Vec::new();
    for (&s, slot) in g.outputs.iter().zip(slots) {
        let name = &g.sensors[s].name;
        match *slot {
            OutputSlot::Plain(_) => names.push(name.clone()),
            OutputSlot::Angle { cos, sin } => {
                names.push(format!("cos({name})"));
                names.push(format!("sin({name})"));
                angles.push(AngleOutput {
                    name: name.clone(),
                    cos,
                    sin,
                });
            }
        }
    }
    (names, angles)
}

/// The ring of a state: params, inputs, outputs (an angle output as its
/// placeholder, then its cosine and sine), then `cos`/`sin` pairs.
pub(crate) fn build_ring(g: &Globals<'_>, plan: &StatePlan<'_>, slots: &[OutputSlot]) -> Ring {
    let mut ring = Ring::default();
    for (i, p) in plan.scope.params.iter().enumerate() {
        ring.sym_var.insert(Sym::Param(i), ring.vars.len());
        ring.vars.push(Var {
            name: p.name.clone(),
            kind: VarKind::Param(i),
        });
    }
    for (k, &s) in g.inputs.iter().enumerate() {
        ring.sym_var.insert(Sym::Sensor(s), ring.vars.len());
        ring.vars.push(Var {
            name: g.sensors[s].name.clone(),
            kind: VarKind::Input(k),
        });
    }
    for (&s, slot) in g.outputs.iter().zip(slots) {
        let x = ring.vars.len();
        let name = g.sensors[s].name.clone();
        ring.sym_var.insert(Sym::Sensor(s), x);
        match *slot {
            OutputSlot::Plain(k) => ring.vars.push(Var {
                name,
                kind: VarKind::Output(k),
            }),
            OutputSlot::Angle { cos, sin } => {
                ring.vars.push(Var {
                    name,
                    kind: VarKind::Angle { cos, sin },
                });
                push_trig_pair(&mut ring, x, VarKind::Output(cos), VarKind::Output(sin));
            }
        }
    }
    for sym in &plan.trig {
        let Some(&x) = ring.sym_var.get(sym) else {
            continue;
        };
        if !ring.trig.contains_key(&x) {
            push_trig_pair(&mut ring, x, VarKind::Cos(x), VarKind::Sin(x));
        }
    }
    ring
}

/// `cos(x)` and `sin(x)` of variable `x`, of the given kinds, as the
/// ring's next two variables.
fn push_trig_pair(ring: &mut Ring, x: usize, cos: VarKind, sin: VarKind) {
    let name = ring.vars[x].name.clone();
    let c = ring.vars.len();
    ring.vars.push(Var {
        name: format!("cos({name})"),
        kind: cos,
    });
    ring.vars.push(Var {
        name: format!("sin({name})"),
        kind: sin,
    });
    ring.trig.insert(x, (c, c + 1));
}

/// Lowers the consts once at file level (a ring without variables), so
/// that problems in them are reported once.
pub(crate) fn check_consts(g: &Globals<'_>, tainted: &[bool], budget: &Budget) -> Vec<Diagnostic> {
    let ring = Ring::default();
    let mut l = Lowerer::new(g, None, &ring, None, budget);
    for (i, &bad) in tainted.iter().enumerate() {
        if !bad {
            l.def(Def::Const(i));
        }
    }
    l.issues
}

/// Lowers one state that passed the checks. `None` if lowering found
/// problems (they are in the returned issues).
pub(crate) fn lower_state<'a>(
    g: &Globals<'a>,
    plan: &StatePlan<'a>,
    slots: &[OutputSlot],
    state: &'a ast::StateDecl,
    budget: &Budget,
) -> (Option<StateModel>, Vec<Diagnostic>) {
    let ring = build_ring(g, plan, slots);
    let n = ring.nvars();
    let mut l = Lowerer::new(
        g,
        Some(&plan.scope),
        &ring,
        Some((&state.name.name, state.span)),
        budget,
    );
    let mut ok = true;
    let mut equations = Vec::new();
    let mut assumptions: Vec<Assumption> = Vec::new();
    let push_implicit = |l: &mut Lowerer<'_, '_>, assumptions: &mut Vec<Assumption>| {
        for (poly, span) in std::mem::take(&mut l.implicit) {
            push_assumption(
                assumptions,
                Assumption {
                    poly,
                    relation: Relation::NonZero,
                    span,
                    implicit: true,
                },
            );
        }
    };
    for member in &state.members {
        match member {
            Member::Constraint(c) => {
                let lhs = l.expr(&c.lhs);
                let rhs = l.expr(&c.rhs);
                push_implicit(&mut l, &mut assumptions);
                let (Some(lhs), Some(rhs)) = (lhs, rhs) else {
                    ok = false;
                    continue;
                };
                let Some(diff) = l.add(&lhs, &rhs, true, c.span) else {
                    ok = false;
                    continue;
                };
                // `x = x` says nothing.
                if diff.num.is_zero() {
                    continue;
                }
                let poly = diff.num.primitive();
                let kind = if poly.vars().iter().any(|&v| ring.is_sensor_var(v)) {
                    EquationKind::Sensor
                } else {
                    EquationKind::Param
                };
                equations.push(Equation {
                    poly,
                    kind,
                    span: c.span,
                });
            }
            Member::Assume(a) => {
                let f = l.expr(&a.expr);
                push_implicit(&mut l, &mut assumptions);
                let Some(f) = f else {
                    ok = false;
                    continue;
                };
                if let Some(assumption) = lower_assume(&mut l, f, a) {
                    push_assumption(&mut assumptions, assumption);
                } else {
                    ok = false;
                }
            }
            Member::Param(_) | Member::Let(_) => {}
        }
    }
    if ok {
        if let Some(issue) = angle_output_used_algebraically(&ring, &equations, &assumptions) {
            l.issues.push(issue.in_state(&state.name.name));
            ok = false;
        }
    }
    // An angle's cosine and sine lie on the unit circle: one more sensor
    // equation, spanned by the first `cos`/`sin` of it.
    for (x, var) in ring.vars.iter().enumerate() {
        if let VarKind::Angle { .. } = var.kind {
            if let Some(&(_, call)) = l.angle_outputs.iter().find(|(v, _)| *v == x) {
                equations.push(Equation {
                    poly: trig::identity(n, x + 1, x + 2),
                    kind: EquationKind::Sensor,
                    span: call,
                });
            }
        }
    }
    if ok {
        for (k, slot) in slots.iter().enumerate() {
            let first = match *slot {
                OutputSlot::Plain(j) => j,
                OutputSlot::Angle { cos, .. } => cos,
            };
            let v = ring
                .vars
                .iter()
                .position(|var| var.kind == VarKind::Output(first));
            let determined = v.is_some_and(|v| equations.iter().any(|e| e.poly.uses_var(v)));
            if !determined {
                l.issues.push(output_not_determined(g, k, state));
                ok = false;
            }
        }
    }
    if ok {
        if let Some(issue) =
            angle_used_algebraically(&ring, &l.angle_params, &equations, &assumptions)
        {
            l.issues.push(issue.in_state(&state.name.name));
            ok = false;
        }
    }
    if ok && !jacobian_has_full_rank(&ring, &equations) {
        let names: Vec<String> = g
            .outputs
            .iter()
            .map(|&s| format!("`{}`", g.sensors[s].name))
            .collect();
        l.issues.push(
            Diagnostic::new(
                Rule::OutputNotDetermined,
                state.name.span,
                format!(
                    "the constraints of state `{}` do not determine the outputs {}: they are dependent in the outputs",
                    state.name.name,
                    names.join(", ")
                ),
            )
            .with_help("each output needs its own independent constraint")
            .in_state(&state.name.name),
        );
        ok = false;
    }
    let issues = l.issues;
    if !ok {
        return (None, issues);
    }
    let trig_identities = ring
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.kind, VarKind::Cos(_)))
        .map(|(c, _)| trig::identity(n, c, c + 1))
        .collect();
    let params = plan
        .scope
        .params
        .iter()
        .map(|p| Param {
            name: p.name.clone(),
            span: p.span,
        })
        .collect();
    let model = StateModel::new(StateParts {
        name: state.name.name.clone(),
        doc: state.doc.as_ref().map(|(d, _)| d.clone()),
        name_span: state.name.span,
        span: state.span,
        params,
        vars: ring.vars,
        equations,
        assumptions,
        trig_identities,
    });
    (Some(model), issues)
}

/// A parameter under `sin`/`cos` whose plain variable also appears in the
/// lowered polynomials. The expansion makes its cosine and sine unknowns of
/// their own, tied only by `c^2 + s^2 = 1` and not to the parameter, so any
/// verdict would treat `k` and `sin(k)` as independent: refused instead.
fn angle_used_algebraically(
    ring: &Ring,
    angle_params: &[(usize, Span)],
    equations: &[Equation],
    assumptions: &[Assumption],
) -> Option<Diagnostic> {
    angle_params.iter().find_map(|&(v, call)| {
        let plain = equations
            .iter()
            .map(|e| (&e.poly, e.span))
            .chain(assumptions.iter().map(|a| (&a.poly, a.span)))
            .find(|(p, _)| p.uses_var(v))?;
        let name = &ring.vars[v].name;
        Some(
            Diagnostic::new(
                Rule::UnsupportedExpression,
                call,
                format!(
                    "parameter `{name}` is used both as an angle (under sin/cos) and algebraically; its sine and cosine would be analysed as unknowns independent of `{name}`, which gives wrong verdicts"
                ),
            )
            .with_label(plain.1, format!("`{name}` used algebraically here"))
            .with_help(
                "use a separate angle parameter (e.g. `param phi` and `sin(phi)`) if the angle is its own quantity; a parameter that is both an angle and a coefficient cannot be analysed",
            ),
        )
    })
}

/// An angle output written outside `cos`/`sin` in this state: its plain
/// value and its cosine and sine cannot both be outputs.
fn angle_output_used_algebraically(
    ring: &Ring,
    equations: &[Equation],
    assumptions: &[Assumption],
) -> Option<Diagnostic> {
    ring.vars.iter().enumerate().find_map(|(x, var)| {
        let VarKind::Angle { .. } = var.kind else {
            return None;
        };
        let span = equations
            .iter()
            .map(|e| (&e.poly, e.span))
            .chain(assumptions.iter().map(|a| (&a.poly, a.span)))
            .find(|(p, _)| p.uses_var(x))?
            .1;
        let name = &var.name;
        Some(
            Diagnostic::new(
                Rule::UnsupportedExpression,
                span,
                format!(
                    "output `{name}` is measured as an angle (the file takes its `cos` or `sin`), so it cannot also appear outside `cos`/`sin`"
                ),
            )
            .with_help(format!(
                "write this constraint with `cos({name})` and `sin({name})`; an angle's value and its cosine cannot both be outputs of polynomial constraints"
            )),
        )
    })
}

fn push_assumption(list: &mut Vec<Assumption>, a: Assumption) {
    if !list
        .iter()
        .any(|b| b.poly == a.poly && b.relation == a.relation)
    {
        list.push(a);
    }
}

/// `assume n/d > 0` holds iff `n*d > 0`; only the factors of `d` with an odd
/// multiplicity change the sign. The result is made primitive, flipping the
/// relation when that negates it.
fn lower_assume(l: &mut Lowerer<'_, '_>, f: Frac, a: &ast::AssumeDecl) -> Option<Assumption> {
    let (poly, relation) = match a.relation {
        Relation::NonZero => (f.num, Relation::NonZero),
        rel => {
            let odd: Vec<(QPoly, u32)> = f
                .den
                .iter()
                .filter(|(_, m)| m % 2 == 1)
                .map(|(p, _)| (p.clone(), 1))
                .collect();
            let d = l.den_product(&odd, a.span)?;
            (l.mul(&f.num, &d, a.span)?, rel)
        }
    };
    // A constant assumption is kept as it is (the analysis finds `0 != 0`
    // or `-1 > 0` inconsistent).
    let (poly, relation) = if poly.is_constant() {
        (poly, relation)
    } else if poly.content().is_negative() {
        let flipped = match relation {
            Relation::Positive => Relation::Negative,
            Relation::Negative => Relation::Positive,
            Relation::NonZero => Relation::NonZero,
        };
        (poly.primitive(), flipped)
    } else {
        (poly.primitive(), relation)
    };
    Some(Assumption {
        poly,
        relation,
        span: a.span,
        implicit: false,
    })
}
