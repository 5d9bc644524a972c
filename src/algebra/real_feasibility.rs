//! Whether a basic semi-algebraic set `{f = 0, g > 0, h != 0}` has a real
//! point, decided exactly.
//!
//! Method (critical points of a distance function):
//!
//! * The strict conditions become equations in new variables,
//!   `g_i * t_i^2 - 1 = 0` and `h_j * w_j - 1 = 0`: the real points of this
//!   variety `W` project exactly onto the set. Variables in no equation are
//!   free and dropped.
//! * Every connected component of the closed real set `W` has a point
//!   nearest to a point `a`. There either the Jacobian `J` of the `r`
//!   generators has rank `< r` (a singular point), or `W` is locally a
//!   manifold with normal space spanned by the rows of `J` and `x - a` lies
//!   in that span. In both cases all `(r+1)`-minors of `[J; x - a]` vanish.
//!   So `W` plus those minors contains a real point of every component, and
//!   all its points lie on `W`.
//! * When that critical system is zero-dimensional its real solutions are
//!   listed exactly (`solve::real_solutions`): none means `W` (so the set)
//!   is empty, one is a real point of the set. Otherwise `a` is drawn
//!   again, and after a few draws the answer is "undecided".
//!
//! Redundant generators (more than the codimension) make every point
//! "singular"; generators that vanish wherever the others do (radical
//! membership, so the real set is unchanged) are dropped first.

use super::budget::{Budget, Exceeded};
use super::field::Q;
use super::groebner::groebner_basis;
use super::ideal::{dimension, in_radical, is_unit};
use super::monomial::MonomialOrder;
use super::poly::QPoly;
use super::quotient::Quotient;
use super::real_roots::{real_roots, RealRoot};
use super::solve::{real_solutions, SolveError};
use num_traits::{Signed, Zero};
use std::collections::HashMap;

/// How many points `a` are tried before giving up.
const DRAWS: usize = 4;
/// The most minors the critical system may have.
const MAX_MINORS: usize = 400;

/// The outcome of a decision.
#[derive(Clone, Debug)]
pub enum Feasibility {
    /// Provably no real point.
    Empty,
    /// A real point of the set: one exact real number per variable (a
    /// rational or an isolating interval of a root).
    Point(Vec<RealRoot>),
}

impl Feasibility {
    pub fn is_empty(&self) -> bool {
        matches!(self, Feasibility::Empty)
    }
}

/// Decides whether `{x in R^nvars : equations = 0, positive > 0, nonzero != 0}`
/// is non-empty: `Some(Empty)` proved empty, `Some(Point(..))` with a real
/// point, `None` undecided (the critical systems were not zero-dimensional).
pub fn real_feasibility(
    equations: &[QPoly],
    positive: &[QPoly],
    nonzero: &[QPoly],
    nvars: usize,
    budget: &Budget,
) -> Result<Option<Feasibility>, Exceeded> {
    // Constant conditions are decided at once.
    let mut pos = Vec::new();
    for g in positive {
        match g.is_constant().then(|| constant(g)) {
            Some(c) if !c.is_positive() => return Ok(Some(Feasibility::Empty)),
            Some(_) => {}
            None => pos.push(g),
        }
    }
    let mut nz = Vec::new();
    for h in nonzero {
        match h.is_constant().then(|| constant(h)) {
            Some(c) if c.is_zero() => return Ok(Some(Feasibility::Empty)),
            Some(_) => {}
            None => nz.push(h),
        }
    }
    let mut eqs = Vec::new();
    for f in equations {
        match f.is_constant().then(|| constant(f)) {
            Some(c) if !c.is_zero() => return Ok(Some(Feasibility::Empty)),
            Some(_) => {}
            None => eqs.push(f),
        }
    }

    // W: the equations, g t^2 - 1 and h w - 1, in nvars + #g + #h variables.
    let total = nvars + pos.len() + nz.len();
    let lift: Vec<usize> = (0..nvars).collect();
    let mut w: Vec<QPoly> = eqs.iter().map(|f| f.rename_vars(&lift, total)).collect();
    let one = QPoly::from_i64(total, 1);
    for (i, g) in pos.iter().enumerate() {
        let t = QPoly::q_var(total, nvars + i);
        w.push(&g.rename_vars(&lift, total).mul(&t.mul(&t)) - &one);
    }
    for (j, h) in nz.iter().enumerate() {
        let v = QPoly::q_var(total, nvars + pos.len() + j);
        w.push(&h.rename_vars(&lift, total).mul(&v) - &one);
    }

    // Only the variables some equation uses; the others are free (value 0).
    let used: Vec<usize> = (0..total)
        .filter(|&v| w.iter().any(|f| f.uses_var(v)))
        .collect();
    let m = used.len();
    let mut compact = vec![0; total];
    for (i, &v) in used.iter().enumerate() {
        compact[v] = i;
    }
    let w: Vec<QPoly> = w.iter().map(|f| f.rename_vars(&compact, m)).collect();
    let point_of = |coords: &dyn Fn(usize) -> RealRoot| -> Feasibility {
        Feasibility::Point(
            (0..nvars)
                .map(|v| match used.iter().position(|&u| u == v) {
                    Some(i) => coords(i),
                    None => RealRoot::rational(Q::zero()),
                })
                .collect(),
        )
    };
    if w.is_empty() {
        return Ok(Some(point_of(&|_| RealRoot::rational(Q::zero()))));
    }

    let order = MonomialOrder::Grevlex;
    let gb = groebner_basis(&w, &order, budget)?;
    if is_unit(&gb) {
        return Ok(Some(Feasibility::Empty));
    }
    let (dim, _) = dimension(&gb, m, &order);
    if dim == 0 {
        if some_coordinate_never_real(&gb, m, budget)? {
            return Ok(Some(Feasibility::Empty));
        }
        return solve_finite(&w, budget)
            .map(|r| r.map(|p| p.map_or(Feasibility::Empty, |x| point_of(&|i| x[i].clone()))));
    }

    let gens = drop_redundant(w, m as i64 - dim, budget)?;
    let r = gens.len();
    if r + 1 > m {
        return Ok(None);
    }
    if binomial(m, r + 1) > MAX_MINORS {
        return Ok(None);
    }
    // The r-minors of J (columns by subset), shared by every draw of a.
    let jacobian: Vec<Vec<QPoly>> = gens
        .iter()
        .map(|f| (0..m).map(|v| f.derivative(v)).collect())
        .collect();
    let minors_j = minors(&jacobian, m, budget)?;
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    for _ in 0..DRAWS {
        budget.check()?;
        let a: Vec<Q> = (0..m).map(|_| rng.rational()).collect();
        let mut system = gens.clone();
        // Each (r+1)-minor of [J; x - a], expanded along its last row.
        for cols in subsets(m, r + 1) {
            budget.check()?;
            let mut det = QPoly::zero(m);
            for (pos, &c) in cols.iter().enumerate() {
                let rest: Vec<usize> = cols.iter().copied().filter(|&d| d != c).collect();
                let Some(sub) = minors_j.get(&rest) else {
                    continue;
                };
                if sub.is_zero() {
                    continue;
                }
                let x_a = &QPoly::q_var(m, c) - &QPoly::constant(m, a[c].clone());
                let term = x_a.mul(sub);
                // Sign of the cofactor of entry (r, pos) in an (r+1)-square matrix.
                det = if (r + pos) % 2 == 0 {
                    det.add(&term)
                } else {
                    det.sub(&term)
                };
            }
            if !det.is_zero() {
                system.push(det);
            }
        }
        let gb = groebner_basis(&system, &order, budget)?;
        if is_unit(&gb) {
            // No critical point at all: no component, so W is empty.
            return Ok(Some(Feasibility::Empty));
        }
        if dimension(&gb, m, &order).0 != 0 {
            continue;
        }
        if some_coordinate_never_real(&gb, m, budget)? {
            return Ok(Some(Feasibility::Empty));
        }
        match solve_finite(&system, budget)? {
            Some(found) => {
                return Ok(Some(
                    found.map_or(Feasibility::Empty, |x| point_of(&|i| x[i].clone())),
                ))
            }
            None => continue,
        }
    }
    Ok(None)
}

fn constant(p: &QPoly) -> Q {
    p.constant_term().cloned().unwrap_or_else(Q::zero)
}

/// The real solutions of a zero-dimensional system: `Some(None)` when
/// there is none, `Some(Some(point))` with one, `None` if not
/// zero-dimensional after all.
#[allow(clippy::type_complexity)]
fn solve_finite(
    polys: &[QPoly],
    budget: &Budget,
) -> Result<Option<Option<Vec<RealRoot>>>, Exceeded> {
    match real_solutions(polys, budget) {
        Ok(sols) => {
            Ok(Some(sols.points.first().map(|p| {
                (0..p.nvars()).map(|i| p.coordinate(i).clone()).collect()
            })))
        }
        Err(SolveError::Inconsistent) => Ok(Some(None)),
        Err(SolveError::NotZeroDimensional { .. }) => Ok(None),
        Err(SolveError::Exceeded(e)) => Err(e),
    }
}

/// Whether some variable takes no real value at any solution of the
/// zero-dimensional ideal with reduced basis `gb` (its minimal polynomial
/// has no real root): then no solution is real. Much cheaper than listing
/// the real solutions, and it settles most empty critical systems.
fn some_coordinate_never_real(gb: &[QPoly], m: usize, budget: &Budget) -> Result<bool, Exceeded> {
    let Some(quotient) = Quotient::new(gb, m, &MonomialOrder::Grevlex, budget)? else {
        return Ok(false);
    };
    for v in 0..m {
        let e = quotient.minimal_polynomial(&QPoly::q_var(m, v), budget)?;
        if real_roots(&e.squarefree_part(), budget)?.is_empty() {
            return Ok(true);
        }
    }
    Ok(false)
}

/// Drops generators that vanish wherever the others do (so the complex and
/// the real zero sets stay the same) until no more than `codim` are left or
/// none can go; larger ones are tried first.
fn drop_redundant(
    mut gens: Vec<QPoly>,
    codim: i64,
    budget: &Budget,
) -> Result<Vec<QPoly>, Exceeded> {
    if gens.len() as i64 <= codim {
        return Ok(gens);
    }
    gens.sort_by_key(|f| (f.total_degree(), f.len()));
    let mut i = gens.len();
    while i > 0 && gens.len() as i64 > codim {
        i -= 1;
        budget.check()?;
        let others: Vec<QPoly> = gens
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .map(|(_, f)| f.clone())
            .collect();
        if in_radical(&others, &gens[i], budget)? {
            gens.remove(i);
        }
    }
    Ok(gens)
}

/// Every `k`-minor of the `k × m` matrix `rows`, keyed by its column set
/// (ascending), built row by row by expansion along the last row.
fn minors(
    rows: &[Vec<QPoly>],
    m: usize,
    budget: &Budget,
) -> Result<HashMap<Vec<usize>, QPoly>, Exceeded> {
    let mut level: HashMap<Vec<usize>, QPoly> = HashMap::new();
    level.insert(Vec::new(), QPoly::from_i64(m, 1));
    for (k, row) in rows.iter().enumerate() {
        let mut next = HashMap::new();
        for cols in subsets(m, k + 1) {
            budget.check()?;
            let mut det = QPoly::zero(m);
            for (pos, &c) in cols.iter().enumerate() {
                if row[c].is_zero() {
                    continue;
                }
                let rest: Vec<usize> = cols.iter().copied().filter(|&d| d != c).collect();
                let sub = &level[&rest];
                if sub.is_zero() {
                    continue;
                }
                let term = row[c].mul(sub);
                det = if (k + pos) % 2 == 0 {
                    det.add(&term)
                } else {
                    det.sub(&term)
                };
            }
            next.insert(cols, det);
        }
        level = next;
    }
    Ok(level)
}

/// The `k`-subsets of `0..m`, each ascending.
fn subsets(m: usize, k: usize) -> Vec<Vec<usize>> {
    fn go(start: usize, m: usize, k: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == k {
            out.push(cur.clone());
            return;
        }
        for c in start..m {
            if m - c < k - cur.len() {
                break;
            }
            cur.push(c);
            go(c + 1, m, k, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    go(0, m, k, &mut Vec::new(), &mut out);
    out
}

fn binomial(n: usize, k: usize) -> usize {
    if k > n {
        return 0;
    }
    let mut acc: usize = 1;
    for i in 0..k.min(n - k) {
        acc = acc.saturating_mul(n - i) / (i + 1);
    }
    acc
}

/// A fixed-seed generator of points `a`: the decision is exact whatever the
/// point, so the seed only affects speed, never the answer.
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// A rational with numerator in [-40, 40] and denominator in 1..=7;
    /// irregular enough that `a` lies on no symmetry of small models.
    fn rational(&mut self) -> Q {
        let n = (self.next() % 81) as i64 - 40;
        let d = (self.next() % 7) as i64 + 1;
        Q::new(n.into(), d.into()) + Q::new(1.into(), 97.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::{q, qq};
    use std::cmp::Ordering;

    /// Compares a coordinate with a rational, exactly.
    fn cmp(x: &RealRoot, c: &Q) -> Ordering {
        x.clone().cmp_rational(c)
    }

    fn v(n: usize, i: usize) -> QPoly {
        QPoly::q_var(n, i)
    }
    fn c(n: usize, k: Q) -> QPoly {
        QPoly::constant(n, k)
    }
    fn decide(eqs: &[QPoly], pos: &[QPoly], nz: &[QPoly], n: usize) -> Option<Feasibility> {
        real_feasibility(eqs, pos, nz, n, &Budget::unlimited()).unwrap()
    }
    fn empty(f: Option<Feasibility>) -> bool {
        f.expect("decided").is_empty()
    }
    /// The point of a non-empty answer.
    fn point(f: Option<Feasibility>) -> Vec<RealRoot> {
        match f.expect("decided") {
            Feasibility::Point(p) => p,
            Feasibility::Empty => panic!("expected a point"),
        }
    }

    #[test]
    fn circle_cut_beyond_its_radius_is_empty() {
        let (x, y) = (v(2, 0), v(2, 1));
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, q(1));
        assert!(empty(decide(
            std::slice::from_ref(&circle),
            &[&x - &c(2, qq(3, 2))],
            &[],
            2
        )));
        // x > 1 touches nothing either (x = 1 only on the boundary).
        assert!(empty(decide(&[circle], &[&x - &c(2, q(1))], &[], 2)));
    }

    #[test]
    fn circle_cut_inside_has_a_point() {
        let (x, y) = (v(2, 0), v(2, 1));
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, q(1));
        let p = point(decide(&[circle], &[&x - &c(2, qq(1, 2))], &[], 2));
        assert_eq!(p.len(), 2);
        assert_eq!(cmp(&p[0], &qq(1, 2)), Ordering::Greater);
    }

    #[test]
    fn sum_of_squares_plus_one_is_empty() {
        let (x, y) = (v(2, 0), v(2, 1));
        let f = &(&x.pow(2) + &y.pow(2)) + &c(2, q(1));
        assert!(empty(decide(&[f], &[], &[], 2)));
    }

    #[test]
    fn hyperbola_branch_with_negative_x() {
        let (x, y) = (v(2, 0), v(2, 1));
        let f = &x.mul(&y) - &c(2, q(1));
        let p = point(decide(std::slice::from_ref(&f), &[x.neg()], &[], 2));
        assert_eq!(cmp(&p[0], &q(0)), Ordering::Less);
        // Both branches excluded: x < 0 and y > 0 cannot hold with xy = 1.
        assert!(empty(decide(&[f], &[x.neg(), y], &[], 2)));
    }

    #[test]
    fn cone_upper_half_has_a_point() {
        let (x, y, z) = (v(3, 0), v(3, 1), v(3, 2));
        let cone = &(&x.pow(2) + &y.pow(2)) - &z.pow(2);
        let p = point(decide(
            std::slice::from_ref(&cone),
            std::slice::from_ref(&z),
            &[],
            3,
        ));
        assert_eq!(cmp(&p[2], &q(0)), Ordering::Greater);
        // Unconditioned, the singular apex alone would do; still a point.
        point(decide(std::slice::from_ref(&cone), &[], &[], 3));
        // z > 0 and x^2 + y^2 < 0 (i.e. z^2 < 0): empty.
        let neg = (&x.pow(2) + &y.pow(2)).neg();
        assert!(empty(decide(&[cone], &[z, neg], &[], 3)));
    }

    #[test]
    fn sphere_and_two_planes() {
        let (x, y, z) = (v(3, 0), v(3, 1), v(3, 2));
        let sphere = &(&(&x.pow(2) + &y.pow(2)) + &z.pow(2)) - &c(3, q(1));
        // x = 1/2, y = 1/2: z^2 = 1/2, two real points.
        let planes = [&x - &c(3, qq(1, 2)), &y - &c(3, qq(1, 2))];
        let p = point(decide(
            &[sphere.clone(), planes[0].clone(), planes[1].clone()],
            &[],
            &[],
            3,
        ));
        assert_eq!(p[0].as_rational(), Some(&qq(1, 2)));
        // x = 4/5, y = 4/5: z^2 = -7/25, none.
        let far = [&x - &c(3, qq(4, 5)), &y - &c(3, qq(4, 5))];
        assert!(empty(decide(
            &[sphere.clone(), far[0].clone(), far[1].clone()],
            &[],
            &[],
            3
        )));
        // On the plane x + y = 1, x^2 + y^2 >= 1/2, so z^2 <= 1/2 (z < 0.7072).
        let diag = &(&x + &y) - &c(3, q(1));
        assert!(empty(decide(
            &[sphere.clone(), diag.clone()],
            &[&z - &c(3, qq(9, 10))],
            &[],
            3
        )));
        point(decide(&[sphere, diag], &[&z - &c(3, qq(7, 10))], &[], 3));
    }

    #[test]
    fn nonzero_conditions_and_free_variables() {
        let (x, y, z) = (v(3, 0), v(3, 1), v(3, 2));
        // x^2 = 0 with x != 0: empty; z is free throughout.
        assert!(empty(decide(&[x.pow(2)], &[], std::slice::from_ref(&x), 3)));
        let p = point(decide(
            &[&x.pow(2) - &y.pow(2)],
            &[],
            std::slice::from_ref(&x),
            3,
        ));
        assert_eq!(p[2].as_rational(), Some(&q(0)));
        // No equations at all: x > 0 alone.
        point(decide(&[], std::slice::from_ref(&x), &[], 3));
        // Constant conditions.
        assert!(empty(decide(&[], &[c(3, q(-1))], &[], 3)));
        assert!(empty(decide(&[], &[], &[QPoly::zero(3)], 3)));
        let _ = z;
    }

    #[test]
    fn redundant_generators_are_dropped() {
        // The circle given twice (and scaled): the rank of the Jacobian is 1
        // everywhere, so the copies must go before the minors mean anything.
        let (x, y) = (v(2, 0), v(2, 1));
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, q(1));
        let gens = [circle.clone(), circle.scale(&q(3)), circle.mul(&x)];
        assert!(empty(decide(&gens, &[&x - &c(2, qq(3, 2))], &[], 2)));
        point(decide(&gens, &[&x - &c(2, qq(1, 2))], &[], 2));
    }

    #[test]
    fn budget_is_respected() {
        let (x, y) = (v(2, 0), v(2, 1));
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, q(1));
        let b = Budget::with_time(std::time::Duration::ZERO);
        assert!(real_feasibility(&[circle], &[x], &[], 2, &b).is_err());
    }
}
