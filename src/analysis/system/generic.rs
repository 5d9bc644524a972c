//! Generic points: a real, rational parameter point q satisfying a state's
//! constraints H and its assumptions, and a generic input point u*, drawn
//! from a seeded deterministic generator.
//!
//! Rational points are found by elimination: an equation linear in some
//! variable is solved for it symbolically (its coefficient becomes a
//! non-zero side condition); an equation of degree 2 (the unit circle of a
//! normal, `c^2 + s^2 = 1` of an angle, any quadric) is parametrised by
//! stereographic projection from a small rational point on it, which for
//! the unit circle gives the familiar ((1-t^2)/(1+t^2), 2t/(1+t^2)). When
//! neither applies, or every draw violates an assumption, no point is
//! returned and the caller reports the state `inconclusive`.

use crate::algebra::{Monomial, QPoly};
use crate::model::{StateModel, VarKind};
use crate::syntax::ast::Relation;
use num_traits::{One, Signed, Zero};

use crate::algebra::Q;
pub use crate::analysis::system::rng::Rng;

/// A generic input point: a random rational for each input and a rational
/// point of the unit circle for each (cos, sin) pair of an input. Values
/// for the other variables are `None`.
pub fn input_point(state: &StateModel, rng: &mut Rng) -> Vec<Option<Q>> {
    let mut u: Vec<Option<Q>> = vec![None; state.nvars()];
    for (v, var) in state.vars.iter().enumerate() {
        if let VarKind::Input(_) = var.kind {
            u[v] = Some(rng.rational());
        }
    }
    for (v, var) in state.vars.iter().enumerate() {
        if let VarKind::Cos(j) = var.kind {
            if !state.is_input_side(v) {
                continue;
            }
            let t = rng.rational();
            let (c, s) = circle_point(&t);
            u[v] = Some(c);
            if let Some(sv) = state.var_index(&VarKind::Sin(j)) {
                u[sv] = Some(s);
            }
        }
    }
    u
}

/// ((1-t^2)/(1+t^2), 2t/(1+t^2)).
pub fn circle_point(t: &Q) -> (Q, Q) {
    let one = Q::one();
    let t2 = t * t;
    let d = &one + &t2;
    ((&one - &t2) / &d, (t * Q::from_integer(2.into())) / &d)
}

/// Sign conditions a point must satisfy.
#[derive(Clone, Debug, Default)]
pub struct Conditions {
    pub nonzero: Vec<QPoly>,
    pub positive: Vec<QPoly>,
}

impl Conditions {
    /// The state's assumptions whose polynomials only involve the given
    /// side's variables (`params` true: parameter side). Assumptions that
    /// involve inputs are checked at `u` if given.
    pub fn of_state(state: &StateModel) -> Self {
        let mut c = Conditions::default();
        for a in &state.assumptions {
            match a.relation {
                Relation::NonZero => c.nonzero.push(a.poly.clone()),
                Relation::Positive => c.positive.push(a.poly.clone()),
                Relation::Negative => c.positive.push(a.poly.neg()),
            }
        }
        c
    }

    /// Whether the full point satisfies every condition.
    pub fn hold_at(&self, point: &[Q]) -> bool {
        self.nonzero.iter().all(|p| !p.eval(point).is_zero())
            && self.positive.iter().all(|p| p.eval(point).is_positive())
    }
}

/// One elimination step: `var = num / den` in the remaining variables.
#[derive(Clone, Debug)]
struct Step {
    var: usize,
    num: QPoly,
    den: QPoly,
}

/// Finds a random rational point with `equations` = 0 and `conditions`
/// holding. `unknown[v]` marks the variables to choose; every other
/// variable that occurs must have a value in `fixed`. Returns the full
/// point (fixed values, then chosen ones; unrelated variables 0).
pub fn find_point(
    equations: &[QPoly],
    conditions: &Conditions,
    unknown: &[bool],
    fixed: &[Option<Q>],
    rng: &mut Rng,
    attempts: usize,
) -> Option<Vec<Q>> {
    let one = Q::from_integer(1.into());
    find_point_at_scale(equations, conditions, unknown, fixed, rng, attempts, &one)
}

/// `find_point`, and when no draw of the usual size works, smaller ones:
/// a sign condition may need them (p*A^2 + q*B^2 = 1 with p, q > 0 has a
/// solved p > 0 only where q*B^2 < 1).
pub fn find_point_or_smaller(
    equations: &[QPoly],
    conditions: &Conditions,
    unknown: &[bool],
    fixed: &[Option<Q>],
    rng: &mut Rng,
    attempts: usize,
) -> Option<Vec<Q>> {
    if let Some(p) = find_point(equations, conditions, unknown, fixed, rng, attempts) {
        return Some(p);
    }
    let search = Search {
        equations,
        conditions,
        unknown,
        fixed,
    };
    [16, 256].into_iter().find_map(|scale| {
        let scale = Q::new(1.into(), scale.into());
        search.draws(rng, attempts, attempts, &scale)
    })
}

/// `find_point` with the free values drawn at `scale`. Draws that look
/// special come first to be refused; only when every one of them does
/// (the constraints force a 0, a ±1 or equal values) is a plain point
/// taken, and its checks decide whether it is special.
pub fn find_point_at_scale(
    equations: &[QPoly],
    conditions: &Conditions,
    unknown: &[bool],
    fixed: &[Option<Q>],
    rng: &mut Rng,
    attempts: usize,
    scale: &Q,
) -> Option<Vec<Q>> {
    Search {
        equations,
        conditions,
        unknown,
        fixed,
    }
    .draws(rng, attempts, attempts.div_ceil(2).max(1), scale)
}

/// What a point search looks for.
struct Search<'a> {
    equations: &'a [QPoly],
    conditions: &'a Conditions,
    unknown: &'a [bool],
    fixed: &'a [Option<Q>],
}

impl Search<'_> {
    /// Up to `attempts` draws with free values scaled by `scale`; the
    /// first `strict` must also look generic.
    fn draws(&self, rng: &mut Rng, attempts: usize, strict: usize, scale: &Q) -> Option<Vec<Q>> {
        let n = self.unknown.len();
        (0..attempts).find_map(|k| {
            let p = attempt(self.equations, self.unknown, self.fixed, rng, n, scale)?;
            (self.equations.iter().all(|e| e.eval(&p).is_zero())
                && self.conditions.hold_at(&p)
                && (k >= strict || looks_generic(&p, self.unknown)))
            .then_some(p)
        })
    }
}

/// Whether no chosen coordinate is 0 or ±1 and no two have the same
/// absolute value: the values where parametrisations end (the circle's
/// (1, 0)) and where symmetries such as p -> -p or a <-> b fix a point,
/// so that the point's count would be smaller than the generic one.
pub fn looks_generic(point: &[Q], chosen: &[bool]) -> bool {
    let mut seen: Vec<Q> = Vec::new();
    for (x, _) in point.iter().zip(chosen).filter(|(_, &c)| c) {
        let a = x.abs();
        if a.is_zero() || a.is_one() || seen.contains(&a) {
            return false;
        }
        seen.push(a);
    }
    true
}

fn substitute_step(f: &QPoly, step: &Step) -> QPoly {
    let d = f.degree_in(step.var);
    if d == 0 {
        return f.clone();
    }
    let n = f.nvars();
    // f = Σ_k f_k v^k  ->  Σ_k f_k num^k den^(d-k)
    let mut parts = vec![QPoly::zero(n); d as usize + 1];
    for (m, c) in f.terms() {
        let k = m.0[step.var] as usize;
        let mut e = m.0.clone();
        e[step.var] = 0;
        parts[k] = parts[k].add(&QPoly::monomial(Monomial(e), c.clone()));
    }
    let mut acc = QPoly::zero(n);
    for (k, fk) in parts.iter().enumerate() {
        if fk.is_zero() {
            continue;
        }
        let t = fk
            .mul(&pow0(&step.num, k as u32, n))
            .mul(&pow0(&step.den, d - k as u32, n));
        acc = acc.add(&t);
    }
    acc
}

fn pow0(p: &QPoly, e: u32, n: usize) -> QPoly {
    if e == 0 {
        QPoly::from_i64(n, 1)
    } else {
        p.pow(e)
    }
}

fn attempt(
    equations: &[QPoly],
    unknown: &[bool],
    fixed: &[Option<Q>],
    rng: &mut Rng,
    n: usize,
    scale: &Q,
) -> Option<Vec<Q>> {
    let mut steps: Vec<Step> = Vec::new();
    let mut dens: Vec<QPoly> = Vec::new();
    // Substitute the fixed values first.
    let mut eqs: Vec<QPoly> = equations.to_vec();
    for (v, val) in fixed.iter().enumerate() {
        if let Some(val) = val {
            if unknown[v] {
                continue;
            }
            let s = Step {
                var: v,
                num: QPoly::constant(n, val.clone()),
                den: QPoly::from_i64(n, 1),
            };
            eqs = eqs.iter().map(|e| substitute_step(e, &s)).collect();
        }
    }
    let mut solved = vec![false; n];
    for _round in 0..4 * n + 8 {
        eqs.retain(|e| !e.is_zero());
        if eqs.iter().any(|e| e.is_constant()) {
            return None;
        }
        if eqs.is_empty() {
            break;
        }
        eqs.sort_by_key(|e| (e.vars().len(), e.len()));
        let choice = linear_choice(&eqs);
        let step = if let Some((i, v, a, b)) = choice {
            eqs.remove(i);
            if !a.is_constant() {
                dens.push(a.clone());
            }
            Step {
                var: v,
                num: b.neg(),
                den: a,
            }
        } else {
            // No linear variable (see `nonlinear_point`).
            let pts = nonlinear_point(&eqs, rng)?;
            let mut first = None;
            for (v, val) in pts {
                let s = Step {
                    var: v,
                    num: QPoly::constant(n, val),
                    den: QPoly::from_i64(n, 1),
                };
                eqs = eqs.iter().map(|e| substitute_step(e, &s)).collect();
                dens = dens.iter().map(|e| substitute_step(e, &s)).collect();
                for st in steps.iter_mut() {
                    st.num = substitute_step(&st.num, &s);
                    st.den = substitute_step(&st.den, &s);
                }
                solved[v] = true;
                if first.is_none() {
                    first = Some(s.clone());
                }
                steps.push(s);
            }
            continue;
        };
        eqs = eqs
            .iter()
            .map(|e| substitute_step(e, &step).primitive())
            .collect();
        solved[step.var] = true;
        steps.push(step);
    }
    if !eqs.iter().all(|e| e.is_zero()) {
        return None;
    }
    // Free unknowns: random values; then back-substitute.
    let mut point: Vec<Q> = (0..n)
        .map(|v| fixed[v].clone().unwrap_or_else(Q::zero))
        .collect();
    for v in 0..n {
        if unknown[v] && !solved[v] {
            point[v] = rng.rational() * scale;
        }
    }
    for s in steps.iter().rev() {
        let den = s.den.eval(&point);
        if den.is_zero() {
            return None;
        }
        point[s.var] = s.num.eval(&point) / den;
    }
    Some(point)
}

/// A variable some equation is linear in, with the simplest coefficient:
/// (equation, variable, coefficient, rest). First one that no other
/// equation has squared: solving `s = k*x*c` for an angle's sine would
/// turn its circle into a conic with few rational points, solving it for
/// k leaves the circle.
fn linear_choice(eqs: &[QPoly]) -> Option<(usize, usize, QPoly, QPoly)> {
    let squared_elsewhere = |i: usize, v: usize| {
        eqs.iter()
            .enumerate()
            .any(|(j, f)| j != i && f.degree_in(v) >= 2)
    };
    let mut choice: Option<(usize, usize, QPoly, QPoly)> = None;
    let mut choice_squared = true;
    for (i, e) in eqs.iter().enumerate() {
        for v in e.vars() {
            if e.degree_in(v) != 1 {
                continue;
            }
            let (a, b) = split_linear(e, v);
            let squared = squared_elsewhere(i, v);
            let better = match &choice {
                None => true,
                Some(_) if squared != choice_squared => !squared,
                Some((_, _, ca, _)) => (a.is_constant() && !ca.is_constant()) || a.len() < ca.len(),
            };
            if better {
                choice_squared = squared;
                choice = Some((i, v, a, b));
            }
        }
        if !choice_squared && choice.as_ref().is_some_and(|c| c.2.is_constant()) {
            break;
        }
    }
    choice
}

/// `e = a * v + b` with `v` absent from `a` and `b`.
fn split_linear(e: &QPoly, v: usize) -> (QPoly, QPoly) {
    let n = e.nvars();
    let mut a = Vec::new();
    let mut b = Vec::new();
    for (m, c) in e.terms() {
        if m.0[v] == 1 {
            let mut x = m.0.clone();
            x[v] = 0;
            a.push((Monomial(x), c.clone()));
        } else {
            b.push((m.clone(), c.clone()));
        }
    }
    (QPoly::from_terms(n, a), QPoly::from_terms(n, b))
}

fn rational_sqrt(x: &Q) -> Option<Q> {
    if x.is_negative() {
        return None;
    }
    let n = x.numer().sqrt();
    let d = x.denom().sqrt();
    if &(&n * &n) == x.numer() && &(&d * &d) == x.denom() {
        Some(Q::new(n, d))
    } else {
        None
    }
}

/// Values for the variables of one equation none of them enters linearly:
/// a quadric's from a rational point of it, else a variable of degree 2
/// whose discriminant is made a square (see `square_root_point`).
fn nonlinear_point(eqs: &[QPoly], rng: &mut Rng) -> Option<Vec<(usize, Q)>> {
    eqs.iter()
        .find(|e| e.total_degree() == 2)
        .and_then(|e| quadric_point(e, rng))
        .or_else(|| {
            // The simplest equations only (they come sorted by size): a
            // system with no rational point should not cost every pair.
            eqs.iter()
                .take(2)
                .find_map(|e| crate::analysis::system::square_root_point::square_root_point(e, rng))
        })
}

/// A random rational point of the quadric `e = 0` (all its variables
/// unknown): a small rational point found by search, then the second
/// intersection with a random line through it.
fn quadric_point(e: &QPoly, rng: &mut Rng) -> Option<Vec<(usize, Q)>> {
    let vars = e.vars();
    let n = e.nvars();
    let small: Vec<Q> = [0i64, 1, -1, 2, -2, 3, -3]
        .iter()
        .map(|&k| Q::from_integer(k.into()))
        .chain([Q::new(1.into(), 2.into()), Q::new((-1).into(), 2.into())])
        .collect();
    // Search: all but one variable from `small`, solve the last.
    let k = vars.len();
    let mut base: Option<Vec<Q>> = None;
    'search: for (li, &last) in vars.iter().enumerate() {
        let others: Vec<usize> = vars.iter().copied().filter(|&v| v != last).collect();
        let combos = small.len().pow(others.len().min(4) as u32).min(400);
        for c in 0..combos {
            let mut point = vec![Q::zero(); n];
            let mut r = c;
            for &o in &others {
                point[o] = small[r % small.len()].clone();
                r /= small.len();
            }
            // e restricted to the line through `point` along `last`.
            let (a2, a1, a0) = univariate_coeffs(e, last, &point);
            let root = if a2.is_zero() {
                if a1.is_zero() {
                    continue;
                }
                -&a0 / &a1
            } else {
                let disc = &a1 * &a1 - Q::from_integer(4.into()) * &a2 * &a0;
                match rational_sqrt(&disc) {
                    Some(s) => (-&a1 + s) / (Q::from_integer(2.into()) * &a2),
                    None => continue,
                }
            };
            point[last] = root;
            let _ = li;
            // A singular point (the vertex of a cone) gives no parametrisation.
            if vars.iter().all(|&v| e.derivative(v).eval(&point).is_zero()) {
                continue;
            }
            base = Some(point);
            break 'search;
        }
    }
    let base = base?;
    if k == 1 {
        return Some(vec![(vars[0], base[vars[0]].clone())]);
    }
    for _ in 0..20 {
        let mut dir = vec![Q::zero(); n];
        for &v in &vars {
            dir[v] = rng.rational();
        }
        // e(base + t dir) = t * lin + t^2 * quad (e(base) = 0).
        let (quad, lin) = line_coeffs(e, &base, &dir);
        if quad.is_zero() || lin.is_zero() {
            continue;
        }
        let t = -lin / quad;
        let out: Vec<(usize, Q)> = vars.iter().map(|&v| (v, &base[v] + &t * &dir[v])).collect();
        return Some(out);
    }
    None
}

/// Coefficients (t^2, t, 1) of e(point with `var` = t).
fn univariate_coeffs(e: &QPoly, var: usize, point: &[Q]) -> (Q, Q, Q) {
    let mut c = [Q::zero(), Q::zero(), Q::zero()];
    for (m, coef) in e.terms() {
        let mut t = coef.clone();
        for (v, &k) in m.0.iter().enumerate() {
            if v != var && k > 0 {
                t *= num_traits::pow(point[v].clone(), k as usize);
            }
        }
        let d = m.0[var] as usize;
        if d <= 2 {
            c[d] += t;
        }
    }
    let [c0, c1, c2] = c;
    (c2, c1, c0)
}

/// For a quadric e with e(base) = 0: (coefficient of t^2, of t) of
/// e(base + t dir).
fn line_coeffs(e: &QPoly, base: &[Q], dir: &[Q]) -> (Q, Q) {
    // Evaluate at t = 1 and t = -1: e(1) = lin + quad, e(-1) = -lin + quad.
    let at = |t: &Q| {
        let p: Vec<Q> = base.iter().zip(dir).map(|(b, d)| b + t * d).collect();
        e.eval(&p)
    };
    let one = Q::one();
    let e1 = at(&one);
    let em = at(&(-one));
    let two = Q::from_integer(2.into());
    ((&e1 + &em) / &two, (&e1 - &em) / &two)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::q;

    #[test]
    fn points_on_circle_and_lines() {
        let n = 3;
        let x = |i| QPoly::q_var(n, i);
        let one = QPoly::from_i64(n, 1);
        // x0^2 + x1^2 = 1, x2 = x0 + x1, x1 > 0
        let eqs = vec![
            &(&x(0).pow(2) + &x(1).pow(2)) - &one,
            &x(2) - &(&x(0) + &x(1)),
        ];
        let conds = Conditions {
            nonzero: vec![],
            positive: vec![x(1)],
        };
        let mut rng = Rng::new(7);
        let p = find_point(&eqs, &conds, &[true; 3], &[None, None, None], &mut rng, 30).unwrap();
        assert!(eqs.iter().all(|e| e.eval(&p).is_zero()));
        assert!(p[1] > q(0));
        // A different seed gives a different point, the same seed the same.
        let p2 = find_point(
            &eqs,
            &conds,
            &[true; 3],
            &[None, None, None],
            &mut Rng::new(7),
            30,
        );
        assert_eq!(Some(p.clone()), p2);
        // x0^2 + x1^2 = 3 has no rational point.
        let three = QPoly::from_i64(n, 3);
        let none = find_point(
            &[&(&x(0).pow(2) + &x(1).pow(2)) - &three],
            &Conditions::default(),
            &[true; 3],
            &[None, None, None],
            &mut rng,
            5,
        );
        assert!(none.is_none());
        let (c, s) = circle_point(&q(2));
        assert_eq!(&c * &c + &s * &s, q(1));
    }
}
