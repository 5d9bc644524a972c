//! Real solutions of zero-dimensional systems over Q, exactly.
//!
//! Method: the radical `J` of the ideal (Seidenberg: add the square-free
//! parts of the eliminants), a separating linear form `t` (one whose
//! minimal polynomial `m_t` in Q[X]/J has degree `dim Q[X]/J`), and the
//! rational univariate representation `x_i = g_i(t) mod m_t` read off the
//! quotient. Real solutions are the real roots `τ` of `m_t`; coordinate `i`
//! of a solution is the root of its square-free eliminant `e_i` that equals
//! `g_i(τ)`, found by exact sign computations at `τ`. Every number that is
//! reported is exact: a rational or an isolating interval of a root.

use super::budget::{Budget, Exceeded};
use super::field::Q;
use super::groebner::groebner_basis;
use super::ideal::{dimension, is_unit, IdealError};
use super::monomial::MonomialOrder;
use super::poly::QPoly;
use super::quotient::Quotient;
use super::real_roots::{real_roots, Interval, RealRoot, Scaled};
use super::univariate::UPoly;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;
use std::sync::Arc;

/// Why real solutions could not be listed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SolveError {
    /// Infinitely many complex solutions.
    NotZeroDimensional {
        dim: i64,
    },
    /// No complex solution at all (the unit ideal).
    Inconsistent,
    Exceeded(Exceeded),
}

impl From<Exceeded> for SolveError {
    fn from(e: Exceeded) -> Self {
        SolveError::Exceeded(e)
    }
}

impl From<IdealError> for SolveError {
    fn from(e: IdealError) -> Self {
        match e {
            IdealError::NotZeroDimensional { dim } => SolveError::NotZeroDimensional { dim },
            IdealError::Exceeded(e) => SolveError::Exceeded(e),
        }
    }
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::NotZeroDimensional { dim } => {
                write!(f, "infinitely many solutions (dimension {dim})")
            }
            SolveError::Inconsistent => write!(f, "the equations have no common solution"),
            SolveError::Exceeded(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SolveError {}

/// A sign condition on a coordinate or on a polynomial at a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SignCondition {
    Positive,
    Negative,
    NonZero,
    Zero,
    NonNegative,
    NonPositive,
}

impl SignCondition {
    pub fn holds(self, sign: i8) -> bool {
        match self {
            SignCondition::Positive => sign > 0,
            SignCondition::Negative => sign < 0,
            SignCondition::NonZero => sign != 0,
            SignCondition::Zero => sign == 0,
            SignCondition::NonNegative => sign >= 0,
            SignCondition::NonPositive => sign <= 0,
        }
    }
}

/// The shared representation of all solutions: `x_i = g_i(t)` modulo `m_t`.
#[derive(Debug)]
struct Shape {
    /// The minimal polynomial of the separating linear form t (square-free,
    /// degree = number of solutions).
    m_t: UPoly,
    /// `x_i = g[i](t)` on every solution.
    g: Vec<UPoly>,
    /// Q[X]/J for the radical J: a polynomial in J vanishes at every solution.
    radical: Option<Quotient>,
}

impl Shape {
    /// `f(g_1(t), ..., g_n(t)) mod m_t`.
    fn pull_back(&self, f: &QPoly, budget: &Budget) -> Result<UPoly, Exceeded> {
        let reduced;
        let f = match &self.radical {
            Some(q) => {
                reduced = q.normal_form(f);
                &reduced
            }
            None => f,
        };
        let mut powers: HashMap<(usize, u32), UPoly> = HashMap::new();
        let mut acc = UPoly::zero();
        for (m, c) in f.terms() {
            budget.check()?;
            let mut term = UPoly::constant(c.clone());
            for (v, &e) in m.0.iter().enumerate() {
                if e == 0 {
                    continue;
                }
                let p = powers
                    .entry((v, e))
                    .or_insert_with(|| pow_mod(&self.g[v], e, &self.m_t));
                term = term.mul(p).rem(&self.m_t);
            }
            acc = acc.add(&term);
        }
        Ok(acc.rem(&self.m_t))
    }
}

fn pow_mod(base: &UPoly, mut e: u32, m: &UPoly) -> UPoly {
    let mut acc = UPoly::one().rem(m);
    let mut b = base.rem(m);
    while e > 0 {
        if e & 1 == 1 {
            acc = acc.mul(&b).rem(m);
        }
        e >>= 1;
        if e > 0 {
            b = b.mul(&b).rem(m);
        }
    }
    acc
}

/// One coordinate of a real solution: a root of the coordinate's square-free
/// eliminant, with its rank among that eliminant's real roots.
#[derive(Clone, Debug)]
struct Coordinate {
    value: RealRoot,
    rank: usize,
    sign: i8,
}

/// A real solution, exactly.
#[derive(Clone, Debug)]
pub struct RealPoint {
    shape: Arc<Shape>,
    /// The value of the separating form at this point.
    t: RealRoot,
    coords: Vec<Coordinate>,
}

impl RealPoint {
    pub fn nvars(&self) -> usize {
        self.coords.len()
    }

    /// The exact value of coordinate `i` if it is rational.
    pub fn rational(&self, i: usize) -> Option<&Q> {
        self.coords[i].value.as_rational()
    }

    /// Coordinate `i` as a real algebraic number: its square-free eliminant
    /// and an isolating interval (a point interval when rational).
    pub fn coordinate(&self, i: usize) -> &RealRoot {
        &self.coords[i].value
    }

    /// The isolating interval of coordinate `i` (a point when rational).
    pub fn interval(&self, i: usize) -> &Interval {
        self.coords[i].value.interval()
    }

    /// The square-free eliminant of variable `i`: the polynomial coordinate
    /// `i` is a root of (the same for every solution).
    pub fn eliminant(&self, i: usize) -> &UPoly {
        self.coords[i].value.poly()
    }

    /// The sign of coordinate `i`: -1, 0 or 1, exactly.
    pub fn sign(&self, i: usize) -> i8 {
        self.coords[i].sign
    }

    /// Whether coordinate `i` is the same number at both points.
    pub fn same_coordinate(&self, other: &RealPoint, i: usize) -> bool {
        if Arc::ptr_eq(&self.shape, &other.shape) {
            return self.coords[i].rank == other.coords[i].rank;
        }
        let mut a = self.coords[i].value.clone();
        let mut b = other.coords[i].value.clone();
        a.equals(&mut b, &Budget::unlimited())
            .expect("comparison without a budget")
    }

    /// The sign of `f` at this point, exactly (`Err` only if the budget runs
    /// out before the sign is decided).
    pub fn sign_of(&self, f: &QPoly, budget: &Budget) -> Result<i8, Exceeded> {
        let mut t = self.t.clone();
        let pulled = self.shape.pull_back(f, budget)?;
        t.sign_of(&pulled, budget)
    }
}

impl fmt::Display for RealPoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "(")?;
        for (i, c) in self.coords.iter().enumerate() {
            if i > 0 {
                write!(f, ", ")?;
            }
            write!(f, "{}", c.value)?;
        }
        write!(f, ")")
    }
}

/// The real solutions of a zero-dimensional system.
#[derive(Clone, Debug)]
pub struct RealSolutions {
    /// Distinct real solutions, ordered by the separating form.
    pub points: Vec<RealPoint>,
    /// The number of distinct complex solutions, real ones included.
    pub complex_count: u64,
}

impl RealSolutions {
    /// Distinct complex solutions that are not real.
    pub fn nonreal_count(&self) -> u64 {
        self.complex_count - self.points.len() as u64
    }

    /// The number of distinct values coordinate `i` takes over the points.
    pub fn distinct_values(&self, i: usize) -> usize {
        distinct_values(&self.points, i)
    }

    /// The points whose coordinate `i` satisfies the condition.
    pub fn filter_coordinate(&self, i: usize, cond: SignCondition) -> RealSolutions {
        RealSolutions {
            points: self
                .points
                .iter()
                .filter(|p| cond.holds(p.sign(i)))
                .cloned()
                .collect(),
            complex_count: self.complex_count,
        }
    }

    /// The points where `f` satisfies the condition, decided exactly.
    pub fn filter_poly(
        &self,
        f: &QPoly,
        cond: SignCondition,
        budget: &Budget,
    ) -> Result<RealSolutions, Exceeded> {
        let mut points = Vec::new();
        for p in &self.points {
            if cond.holds(p.sign_of(f, budget)?) {
                points.push(p.clone());
            }
        }
        Ok(RealSolutions {
            points,
            complex_count: self.complex_count,
        })
    }
}

/// The number of distinct values coordinate `i` takes over `points`.
pub fn distinct_values(points: &[RealPoint], i: usize) -> usize {
    let mut reps: Vec<&RealPoint> = Vec::new();
    for p in points {
        if !reps.iter().any(|r| r.same_coordinate(p, i)) {
            reps.push(p);
        }
    }
    reps.len()
}

fn system_nvars(polys: &[QPoly]) -> usize {
    polys.first().map_or(0, |p| p.nvars())
}

/// The real solutions of a zero-dimensional system, exactly.
pub fn real_solutions(polys: &[QPoly], budget: &Budget) -> Result<RealSolutions, SolveError> {
    let n = system_nvars(polys);
    let order = MonomialOrder::Grevlex;
    let gb = groebner_basis(polys, &order, budget)?;
    if is_unit(&gb) {
        return Err(SolveError::Inconsistent);
    }
    let (dim, _) = dimension(&gb, n, &order);
    if dim != 0 {
        return Err(SolveError::NotZeroDimensional { dim });
    }
    if n == 0 {
        let shape = Arc::new(Shape {
            m_t: UPoly::x(),
            g: Vec::new(),
            radical: None,
        });
        return Ok(RealSolutions {
            points: vec![RealPoint {
                shape,
                t: RealRoot::rational(Q::zero()),
                coords: Vec::new(),
            }],
            complex_count: 1,
        });
    }
    let quotient = Quotient::new(&gb, n, &order, budget)?.expect("zero-dimensional");
    // Square-free eliminants; adding them gives the radical.
    let mut elims = Vec::with_capacity(n);
    let mut radical_already = true;
    for v in 0..n {
        let e = quotient.minimal_polynomial(&QPoly::q_var(n, v), budget)?;
        let s = e.squarefree_part();
        radical_already &= s.deg() == e.deg();
        elims.push(s);
    }
    let radical = if radical_already {
        quotient
    } else {
        let mut gens = gb.clone();
        gens.extend(elims.iter().enumerate().map(|(v, e)| e.to_qpoly(n, v)));
        let rgb = groebner_basis(&gens, &order, budget)?;
        Quotient::new(&rgb, n, &order, budget)?.expect("zero-dimensional")
    };
    let count = radical.dim();
    let shape = Arc::new(separate(&radical, &elims, budget)?);

    // The real roots of every coordinate's eliminant, rational ones exact.
    let mut coordinate_roots: Vec<Vec<RealRoot>> = Vec::with_capacity(n);
    for e in &elims {
        let mut roots = real_roots(e, budget)?;
        for r in roots.iter_mut() {
            r.settle_rational(budget)?;
        }
        coordinate_roots.push(roots);
    }

    let mut points = Vec::new();
    for tau in real_roots(&shape.m_t, budget)? {
        let mut coords = Vec::with_capacity(n);
        for (g, roots) in shape.g.iter().zip(coordinate_roots.iter_mut()) {
            let mut t = tau.clone();
            let rank = locate(&mut t, g, roots, budget)?;
            let mut value = roots[rank].clone();
            let sign = value.sign();
            coords.push(Coordinate { value, rank, sign });
        }
        points.push(RealPoint {
            shape: shape.clone(),
            t: tau,
            coords,
        });
    }
    Ok(RealSolutions {
        points,
        complex_count: count as u64,
    })
}

/// Which of the real roots `roots` (ascending, disjoint intervals) equals
/// `g(τ)`; one of them does. `g(τ)` lies in the interval enclosure of `g`
/// over τ's isolating interval, so once exactly one root's interval meets
/// that enclosure, it is that root; refining τ and the roots gets there.
fn locate(
    tau: &mut RealRoot,
    g: &UPoly,
    roots: &mut [RealRoot],
    budget: &Budget,
) -> Result<usize, Exceeded> {
    if roots.len() == 1 {
        return Ok(0);
    }
    let g = Scaled::new(g);
    loop {
        budget.check()?;
        let (a, b) = g.enclosure(tau.interval());
        let meeting: Vec<usize> = roots
            .iter()
            .enumerate()
            .filter(|(_, r)| r.interval().lo <= b && a <= r.interval().hi)
            .map(|(k, _)| k)
            .collect();
        if let [k] = meeting[..] {
            return Ok(k);
        }
        let width = &b - &a;
        for &k in &meeting {
            if roots[k].interval().width() > width {
                roots[k].bisect();
            }
        }
        tau.bisect();
    }
}

/// A separating linear form and the representation `x_i = g_i(t)`.
fn separate(radical: &Quotient, elims: &[UPoly], budget: &Budget) -> Result<Shape, Exceeded> {
    let n = radical.nvars();
    let vars: Vec<QPoly> = (0..n).map(|v| QPoly::q_var(n, v)).collect();
    let count = radical.dim();
    // A coordinate taking distinct values at all solutions is the simplest
    // separating form; otherwise t = x_0 + k x_1 + k^2 x_2 + ..., and only
    // finitely many k fail (for each pair of solutions, a root of a
    // polynomial of degree < n in k).
    let mut candidates: Vec<QPoly> = (0..n)
        .rev()
        .filter(|&v| elims[v].deg() == count)
        .map(|v| vars[v].clone())
        .collect();
    let mut k: i64 = 1;
    loop {
        let t = match candidates.pop() {
            Some(t) => t,
            None => {
                k += 1;
                let mut c = Q::one();
                let mut t = QPoly::zero(n);
                for x in &vars {
                    t = t.add(&x.scale(&c));
                    c *= Q::from_integer(k.into());
                }
                t
            }
        };
        budget.check()?;
        if let Some((m_t, g)) = radical.express_in_powers(&t, &vars, budget)? {
            return Ok(Shape {
                m_t,
                g,
                radical: Some(radical.clone()),
            });
        }
    }
}

/// Whether the system has a real solution: `Some(true)` with a real point
/// found, `Some(false)` when proved empty (no complex solution, a
/// zero-dimensional system without real solutions, or a polynomial in the
/// ideal that is positive everywhere), `None` when unknown.
pub fn has_real_point(polys: &[QPoly], budget: &Budget) -> Result<Option<bool>, SolveError> {
    let n = system_nvars(polys);
    let order = MonomialOrder::Grevlex;
    let gb = groebner_basis(polys, &order, budget)?;
    if is_unit(&gb) {
        return Ok(Some(false));
    }
    if gb.iter().chain(polys).any(positive_everywhere) {
        return Ok(Some(false));
    }
    for g in &gb {
        if let Some(v) = g.vars().first().copied().filter(|_| g.vars().len() == 1) {
            let u = UPoly::from_qpoly(g, v).expect("univariate");
            if real_roots(&u, budget)?.is_empty() {
                return Ok(Some(false));
            }
        }
    }
    let (dim, indep) = dimension(&gb, n, &order);
    if dim == 0 {
        return Ok(Some(!real_solutions(polys, budget)?.points.is_empty()));
    }
    // Slice with x_s = c_s on an independent set: generically zero-dimensional;
    // a real point of a slice is a real point of the system.
    let indep = indep.unwrap_or_default();
    let mut seed: u64 = 0x2545_F491_4F6C_DD1D;
    for _attempt in 0..8 {
        budget.check()?;
        let mut slice = polys.to_vec();
        for &v in &indep {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let c = Q::new(
                ((seed % 13) as i64 - 6).into(),
                ((seed >> 8) % 3 + 1).into(),
            );
            slice.push(QPoly::q_var(n, v).sub(&QPoly::constant(n, c)));
        }
        match real_solutions(&slice, budget) {
            Ok(sols) if !sols.points.is_empty() => return Ok(Some(true)),
            Ok(_) | Err(SolveError::Inconsistent) | Err(SolveError::NotZeroDimensional { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    Ok(None)
}

/// A polynomial with a positive constant term and only positive terms that
/// are squares of monomials (even exponents) is positive on R^n; likewise
/// with all signs negative.
fn positive_everywhere(f: &QPoly) -> bool {
    let Some(c0) = f.constant_term() else {
        return false;
    };
    let positive = c0.is_positive();
    f.terms()
        .iter()
        .all(|(m, c)| m.0.iter().all(|e| e % 2 == 0) && c.is_positive() == positive && !c.is_zero())
}

impl PartialEq for RealPoint {
    /// Same point of the same solution set, or the same coordinates.
    fn eq(&self, other: &Self) -> bool {
        self.nvars() == other.nvars() && (0..self.nvars()).all(|i| self.same_coordinate(other, i))
    }
}

impl RealPoint {
    /// Compares coordinate `i` of two points (exactly).
    pub fn cmp_coordinate(&self, other: &RealPoint, i: usize) -> Ordering {
        if Arc::ptr_eq(&self.shape, &other.shape) {
            return self.coords[i].rank.cmp(&other.coords[i].rank);
        }
        let mut a = self.coords[i].value.clone();
        let mut b = other.coords[i].value.clone();
        a.compare(&mut b, &Budget::unlimited())
            .expect("comparison without a budget")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::{q, qq};

    fn v(n: usize, i: usize) -> QPoly {
        QPoly::q_var(n, i)
    }
    fn c(n: usize, k: i64) -> QPoly {
        QPoly::from_i64(n, k)
    }

    #[test]
    fn circle_and_line() {
        let (x, y) = (v(2, 0), v(2, 1));
        let b = Budget::unlimited();
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, 1);
        let s = real_solutions(&[circle.clone(), &x - &y], &b).unwrap();
        assert_eq!(s.points.len(), 2);
        assert_eq!(s.complex_count, 2);
        assert_eq!(s.distinct_values(0), 2);
        let signs: Vec<(i8, i8)> = s.points.iter().map(|p| (p.sign(0), p.sign(1))).collect();
        assert_eq!(signs, vec![(-1, -1), (1, 1)]);
        assert!(s.points[0].rational(0).is_none());
        assert_eq!(
            s.points[0].eliminant(0),
            &UPoly::from_coeffs(vec![qq(-1, 2), q(0), q(1)])
        );
        // A rational line: x = 3/5 gives y = ±4/5.
        let s = real_solutions(&[circle.clone(), &x.scale(&q(5)) - &c(2, 3)], &b).unwrap();
        let ys: Vec<Q> = s
            .points
            .iter()
            .map(|p| p.rational(1).unwrap().clone())
            .collect();
        assert_eq!(ys, vec![qq(-4, 5), qq(4, 5)]);
        assert_eq!(s.distinct_values(0), 1);
        // Far away: no real point, two complex ones.
        let s = real_solutions(&[circle, &x - &c(2, 2)], &b).unwrap();
        assert_eq!((s.points.len(), s.complex_count), (0, 2));
    }

    #[test]
    fn sign_conditions_at_points() {
        // x^2 = 2, y = x^3: y - 2x = 0 at both points; x*y = 4 > 0.
        let (x, y) = (v(2, 0), v(2, 1));
        let b = Budget::unlimited();
        let s = real_solutions(&[&x.pow(2) - &c(2, 2), &y - &x.pow(3)], &b).unwrap();
        assert_eq!(s.points.len(), 2);
        for p in &s.points {
            assert_eq!(p.sign_of(&(&y - &x.scale(&q(2))), &b).unwrap(), 0);
            assert_eq!(p.sign_of(&(&x.mul(&y) - &c(2, 4)), &b).unwrap(), 0);
            assert_eq!(p.sign_of(&(&x.mul(&y) - &c(2, 3)), &b).unwrap(), 1);
        }
        let pos = s.filter_coordinate(0, SignCondition::Positive);
        assert_eq!(pos.points.len(), 1);
        assert_eq!(pos.points[0].sign(1), 1);
        let neg = s
            .filter_poly(&(&y + &c(2, 1)), SignCondition::Negative, &b)
            .unwrap();
        assert_eq!(neg.points.len(), 1);
        assert_eq!(neg.points[0].sign(0), -1);
        assert!(!s.points[0].same_coordinate(&s.points[1], 0));
        assert_eq!(s.points[0].cmp_coordinate(&s.points[1], 0), Ordering::Less);
    }

    #[test]
    fn errors_and_existence() {
        let (x, y) = (v(2, 0), v(2, 1));
        let b = Budget::unlimited();
        assert_eq!(
            real_solutions(&[x.clone(), &x - &c(2, 1)], &b).unwrap_err(),
            SolveError::Inconsistent
        );
        assert_eq!(
            real_solutions(&[x.mul(&y)], &b).unwrap_err(),
            SolveError::NotZeroDimensional { dim: 1 }
        );
        let sos = &(&x.pow(2) + &y.pow(2)) + &c(2, 1);
        assert_eq!(has_real_point(&[sos], &b).unwrap(), Some(false));
        assert_eq!(has_real_point(&[x.mul(&y)], &b).unwrap(), Some(true));
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, 1);
        assert_eq!(has_real_point(&[circle], &b).unwrap(), Some(true));
        assert_eq!(
            has_real_point(&[&x.pow(2) + &c(2, 1)], &b).unwrap(),
            Some(false)
        );
        assert_eq!(
            has_real_point(&[&x.pow(2) - &c(2, 2), &y.pow(2) + &c(2, 1)], &b).unwrap(),
            Some(false)
        );
    }
}
