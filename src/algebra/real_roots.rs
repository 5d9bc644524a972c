//! Exact real root isolation (Vincent–Collins–Akritas bisection with
//! Descartes' rule of signs) and exact computations with real algebraic
//! numbers given by a square-free polynomial and an isolating interval.
//!
//! Isolating intervals are open intervals `(lo, hi)` whose endpoints are not
//! roots, so the polynomial has opposite signs at the two ends; a root that
//! bisection hits exactly becomes the point interval `[r, r]`.

use super::budget::{Budget, Exceeded};
use super::field::Q;
use super::univariate::{sign_q, UPoly};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::fmt;

/// A rational interval: the open interval `(lo, hi)` if `lo < hi`, the point
/// `lo` if `lo == hi`.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Interval {
    pub lo: Q,
    pub hi: Q,
}

impl Interval {
    pub fn new(lo: Q, hi: Q) -> Self {
        debug_assert!(lo <= hi);
        Interval { lo, hi }
    }
    pub fn point(x: Q) -> Self {
        Interval {
            lo: x.clone(),
            hi: x,
        }
    }
    pub fn is_point(&self) -> bool {
        self.lo == self.hi
    }
    pub fn width(&self) -> Q {
        &self.hi - &self.lo
    }
    pub fn midpoint(&self) -> Q {
        (&self.lo + &self.hi) / Q::from_integer(2.into())
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_point() {
            write!(f, "{}", self.lo)
        } else {
            write!(f, "({}, {})", self.lo, self.hi)
        }
    }
}

/// A real root of a square-free polynomial, held exactly: the monic
/// square-free polynomial and an isolating interval.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct RealRoot {
    poly: UPoly,
    /// `poly` with integer coefficients, for fast exact sign evaluation.
    ints: Scaled,
    interval: Interval,
}

impl RealRoot {
    /// The rational number `x` as a root of `t - x`.
    pub fn rational(x: Q) -> Self {
        let poly = UPoly::from_coeffs(vec![-x.clone(), Q::one()]);
        RealRoot {
            ints: Scaled::new(&poly),
            poly,
            interval: Interval::point(x),
        }
    }

    fn new(poly: UPoly, interval: Interval) -> Self {
        RealRoot {
            ints: Scaled::new(&poly),
            poly,
            interval,
        }
    }

    /// The monic square-free polynomial this is a root of.
    pub fn poly(&self) -> &UPoly {
        &self.poly
    }

    pub fn interval(&self) -> &Interval {
        &self.interval
    }

    /// The exact value if it is known to be rational.
    pub fn as_rational(&self) -> Option<&Q> {
        self.interval.is_point().then_some(&self.interval.lo)
    }

    /// Halves the isolating interval (or finds the root exactly).
    pub fn bisect(&mut self) {
        if self.interval.is_point() {
            return;
        }
        let mid = self.interval.midpoint();
        let s = self.ints.sign_at(&mid);
        if s == 0 {
            self.interval = Interval::point(mid);
        } else if s == self.ints.sign_at(&self.interval.lo) {
            self.interval.lo = mid;
        } else {
            self.interval.hi = mid;
        }
    }

    /// Refines until the interval is narrower than `width` (or a point).
    pub fn refine_to(&mut self, width: &Q, budget: &Budget) -> Result<(), Exceeded> {
        while !self.interval.is_point() && self.interval.width() >= *width {
            budget.check()?;
            self.bisect();
        }
        Ok(())
    }

    /// Decides whether the root is rational, and if so makes the interval
    /// that point. A rational root `p/q` of a primitive integer polynomial
    /// has `q` dividing the leading coefficient `a`, so it is a multiple of
    /// `1/a`: once the interval is narrower than `1/|a|` one candidate is left.
    pub fn settle_rational(&mut self, budget: &Budget) -> Result<bool, Exceeded> {
        if self.as_rational().is_some() {
            return Ok(true);
        }
        if !self.ints.may_have_rational_root() {
            return Ok(false);
        }
        let a = self.ints.ints.last().expect("non-constant").abs();
        self.refine_to(&Q::new(BigInt::one(), a.clone()), budget)?;
        if self.as_rational().is_some() {
            return Ok(true);
        }
        let aq = Q::from_integer(a.clone());
        let k = (&self.interval.lo * &aq).floor() + Q::one();
        let candidate = k / aq;
        if candidate < self.interval.hi && self.ints.sign_at(&candidate) == 0 {
            self.interval = Interval::point(candidate);
            return Ok(true);
        }
        Ok(false)
    }

    /// Compares the root with a rational number, exactly.
    pub fn cmp_rational(&mut self, c: &Q) -> Ordering {
        if self.interval.is_point() {
            return self.interval.lo.cmp(c);
        }
        if *c <= self.interval.lo {
            return Ordering::Greater;
        }
        if *c >= self.interval.hi {
            return Ordering::Less;
        }
        let s = self.ints.sign_at(c);
        if s == 0 {
            // The only root inside the interval.
            self.interval = Interval::point(c.clone());
            Ordering::Equal
        } else if s == self.ints.sign_at(&self.interval.lo) {
            self.interval.lo = c.clone();
            Ordering::Greater
        } else {
            self.interval.hi = c.clone();
            Ordering::Less
        }
    }

    /// The sign of the root itself.
    pub fn sign(&mut self) -> i8 {
        match self.cmp_rational(&Q::zero()) {
            Ordering::Less => -1,
            Ordering::Equal => 0,
            Ordering::Greater => 1,
        }
    }

    /// The sign of `g` at the root, exactly. Interval evaluation on the
    /// refined isolating interval decides non-zero signs quickly; a zero is
    /// detected through the gcd with the defining polynomial.
    pub fn sign_of(&mut self, g: &UPoly, budget: &Budget) -> Result<i8, Exceeded> {
        if let Some(x) = self.as_rational() {
            return Ok(g.sign_at(x));
        }
        let g = g.rem(&self.poly);
        if g.is_constant() {
            return Ok(sign_q(&g.coeff(0)));
        }
        let gs = Scaled::new(&g);
        for _ in 0..24 {
            budget.check()?;
            if let Some(s) = self.sign_by_enclosure(&gs) {
                return Ok(s);
            }
            self.bisect();
        }
        let h = self.poly.gcd(&g);
        // Roots of h are roots of poly, so neither endpoint is a root of h
        // and h has at most one root (ours) inside.
        if !h.is_constant() && h.sign_at(&self.interval.lo) != h.sign_at(&self.interval.hi) {
            return Ok(0);
        }
        // g does not vanish at the root, so the enclosure eventually
        // excludes zero.
        loop {
            budget.check()?;
            if let Some(s) = self.sign_by_enclosure(&gs) {
                return Ok(s);
            }
            self.bisect();
        }
    }

    /// The sign of `g` on the whole isolating interval, if interval
    /// evaluation shows it is constant there.
    fn sign_by_enclosure(&self, g: &Scaled) -> Option<i8> {
        if let Some(x) = self.as_rational() {
            return Some(g.sign_at(x));
        }
        let (a, b) = g.enclosure(&self.interval);
        if a.is_positive() {
            Some(1)
        } else if b.is_negative() {
            Some(-1)
        } else {
            None
        }
    }

    /// Whether two roots are equal, exactly.
    pub fn equals(&mut self, other: &mut RealRoot, budget: &Budget) -> Result<bool, Exceeded> {
        Ok(self.compare(other, budget)? == Ordering::Equal)
    }

    /// Compares two real algebraic numbers exactly.
    pub fn compare(&mut self, other: &mut RealRoot, budget: &Budget) -> Result<Ordering, Exceeded> {
        if let Some(x) = other.as_rational().cloned() {
            return Ok(self.cmp_rational(&x));
        }
        if let Some(x) = self.as_rational().cloned() {
            return Ok(other.cmp_rational(&x).reverse());
        }
        // Equal iff a common root of both polynomials lies in both intervals.
        let h = self.poly.gcd(&other.poly);
        if !h.is_constant() {
            let lo = self.interval.lo.clone().max(other.interval.lo.clone());
            let hi = self.interval.hi.clone().min(other.interval.hi.clone());
            if lo < hi
                && h.sign_at(&self.interval.lo) != h.sign_at(&self.interval.hi)
                && h.sign_at(&other.interval.lo) != h.sign_at(&other.interval.hi)
            {
                // Both intervals hold the one root of h that is in each; the
                // intersection is non-empty, and if they were different roots
                // of h the refinement below would separate them. Check that
                // the root of h in self's interval also lies in other's.
                let mut r = RealRoot::new(h.squarefree_part(), self.interval.clone());
                normalise(&mut r);
                let in_other = r.cmp_rational(&other.interval.lo) == Ordering::Greater
                    && r.cmp_rational(&other.interval.hi) == Ordering::Less;
                if in_other {
                    return Ok(Ordering::Equal);
                }
            }
        }
        loop {
            budget.check()?;
            if self.interval.hi <= other.interval.lo {
                return Ok(Ordering::Less);
            }
            if other.interval.hi <= self.interval.lo {
                return Ok(Ordering::Greater);
            }
            if let Some(x) = other.as_rational().cloned() {
                return Ok(self.cmp_rational(&x));
            }
            if let Some(x) = self.as_rational().cloned() {
                return Ok(other.cmp_rational(&x).reverse());
            }
            if self.interval.width() >= other.interval.width() {
                self.bisect();
            } else {
                other.bisect();
            }
        }
    }
}

impl fmt::Display for RealRoot {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.as_rational() {
            Some(x) => write!(f, "{x}"),
            None => write!(
                f,
                "root of {} in {}",
                self.poly.display_with("t"),
                self.interval
            ),
        }
    }
}

/// A closed interval `[a, b]` holding `g(x)` for every `x` in the closed
/// interval `iv` (interval Horner evaluation).
pub fn enclosure(g: &UPoly, iv: &Interval) -> (Q, Q) {
    Scaled::new(g).enclosure(iv)
}

/// A polynomial as integer coefficients over a positive rational:
/// `p = ints / scale`. Evaluating with integers (homogeneous Horner)
/// avoids a gcd per operation.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Scaled {
    ints: Vec<BigInt>,
    scale: Q,
}

impl Scaled {
    pub fn new(p: &UPoly) -> Self {
        let ints = p.integer_coeffs();
        let scale = match ints.last() {
            Some(a) => Q::from_integer(a.clone()) / p.leading_coeff(),
            None => Q::one(),
        };
        Scaled { ints, scale }
    }

    /// The sign of the polynomial at `c`.
    pub fn sign_at(&self, c: &Q) -> i8 {
        let (m, d) = (c.numer(), c.denom());
        let mut acc = BigInt::zero();
        let mut dp = BigInt::one();
        for (k, a) in self.ints.iter().rev().enumerate() {
            if k > 0 {
                dp *= d;
                acc *= m;
            }
            acc += a * &dp;
        }
        if acc.is_zero() {
            0
        } else if acc.is_negative() {
            -1
        } else {
            1
        }
    }

    /// An enclosure of the values on the closed interval `iv`.
    pub fn enclosure(&self, iv: &Interval) -> (Q, Q) {
        if iv.is_point() || self.ints.is_empty() {
            let v = if self.ints.is_empty() {
                Q::zero()
            } else {
                UPoly::from_integers(&self.ints).eval(&iv.lo) / &self.scale
            };
            return (v.clone(), v);
        }
        let d = iv.lo.denom().lcm(iv.hi.denom());
        let m1 = (&iv.lo * Q::from_integer(d.clone())).to_integer();
        let m2 = (&iv.hi * Q::from_integer(d.clone())).to_integer();
        let (mut lo, mut hi) = (BigInt::zero(), BigInt::zero());
        let mut dp = BigInt::one();
        for (k, a) in self.ints.iter().rev().enumerate() {
            if k > 0 {
                dp *= &d;
                let p = [&lo * &m1, &lo * &m2, &hi * &m1, &hi * &m2];
                lo = p.iter().min().expect("four").clone();
                hi = p.iter().max().expect("four").clone();
            }
            let t = a * &dp;
            lo += &t;
            hi += &t;
        }
        // Divide by d^n * scale > 0.
        let den = Q::from_integer(dp) * &self.scale;
        (Q::from_integer(lo) / &den, Q::from_integer(hi) / &den)
    }

    /// `false` proves there is no rational root: some prime not dividing
    /// the leading coefficient gives an image without roots (a rational
    /// root's denominator divides the leading coefficient, so it reduces).
    pub fn may_have_rational_root(&self) -> bool {
        const PRIMES: [u64; 10] = [1009, 1013, 1019, 1021, 1031, 1033, 1039, 1049, 1051, 1061];
        let Some(lead) = self.ints.last() else {
            return true;
        };
        for p in PRIMES {
            let pb = BigInt::from(p);
            let coeffs: Vec<u64> = self
                .ints
                .iter()
                .map(|c| {
                    let r = c.mod_floor(&pb);
                    r.to_u64_digits().1.first().copied().unwrap_or(0)
                })
                .collect();
            if lead.mod_floor(&pb).is_zero() {
                continue;
            }
            let has_root =
                (0..p).any(|x| coeffs.iter().rev().fold(0u64, |acc, &c| (acc * x + c) % p) == 0);
            if !has_root {
                return false;
            }
        }
        true
    }
}

/// Moves the endpoints of an interval holding one root of `r.poly` off the
/// roots of `r.poly`, keeping the one root inside (used when the interval came
/// from elsewhere).
fn normalise(r: &mut RealRoot) {
    let p = r.ints.clone();
    let dp = r.poly.derivative();
    let four = Q::from_integer(4.into());
    if r.interval.is_point() {
        return;
    }
    if p.sign_at(&r.interval.lo) == 0 {
        // Just right of a simple root the sign is that of the derivative.
        let right = dp.sign_at(&r.interval.lo);
        loop {
            let c = &r.interval.lo + r.interval.width() / &four;
            match p.sign_at(&c) {
                0 => {
                    r.interval = Interval::point(c);
                    return;
                }
                s if s == right => {
                    r.interval.lo = c;
                    break;
                }
                _ => r.interval.hi = c,
            }
        }
    }
    if p.sign_at(&r.interval.hi) == 0 {
        let left = -dp.sign_at(&r.interval.hi);
        loop {
            let c = &r.interval.hi - r.interval.width() / &four;
            match p.sign_at(&c) {
                0 => {
                    r.interval = Interval::point(c);
                    return;
                }
                s if s == left => {
                    r.interval.hi = c;
                    break;
                }
                _ => r.interval.lo = c,
            }
        }
    }
}

/// The real roots of `p` (distinct, ascending), without a budget.
/// The zero polynomial and constants have none here.
pub fn isolate_real_roots(p: &UPoly) -> Vec<Interval> {
    real_roots(p, &Budget::unlimited())
        .expect("unlimited budget")
        .into_iter()
        .map(|r| r.interval)
        .collect()
}

/// The number of distinct real roots of `p`.
pub fn count_real_roots(p: &UPoly) -> usize {
    isolate_real_roots(p).len()
}

/// The number of distinct roots of `p` in the closed interval `[lo, hi]`.
pub fn count_roots_in(p: &UPoly, lo: &Q, hi: &Q, budget: &Budget) -> Result<usize, Exceeded> {
    let mut n = 0;
    for mut r in real_roots(p, budget)? {
        if r.cmp_rational(lo) != Ordering::Less && r.cmp_rational(hi) != Ordering::Greater {
            n += 1;
        }
    }
    Ok(n)
}

/// Refines an isolating interval of a root of `p` (as returned by
/// `isolate_real_roots`) until it is narrower than `width`.
pub fn refine(p: &UPoly, interval: &Interval, width: &Q) -> Interval {
    let mut r = RealRoot::new(p.squarefree_part(), interval.clone());
    normalise(&mut r);
    r.refine_to(width, &Budget::unlimited())
        .expect("unlimited budget");
    r.interval
}

/// The distinct real roots of `p`, ascending, as exact real algebraic numbers.
pub fn real_roots(p: &UPoly, budget: &Budget) -> Result<Vec<RealRoot>, Exceeded> {
    if p.is_constant() {
        return Ok(Vec::new());
    }
    let s = p.squarefree_part();
    let ints = s.integer_coeffs();
    let n = ints.len() - 1;
    // Cauchy's bound: every root has |x| < 1 + max |a_i / a_n| < 2^k.
    let lead_bits = ints[n].bits() as i64;
    let max_bits = ints[..n].iter().map(|c| c.bits() as i64).max().unwrap_or(0);
    let k = (max_bits - lead_bits + 1).max(0) + 1;
    let bound = Q::from_integer(BigInt::one() << k as usize);
    // t in (0, 1) maps to x = bound * (2t - 1) in (-bound, bound).
    let map = UPoly::from_coeffs(vec![-bound.clone(), &bound + &bound]);
    let p01 = primitive(s.compose(&map).integer_coeffs());
    let to_x = |c: &BigInt, depth: u32| -> Q {
        let t = Q::new(c.clone(), BigInt::one() << depth as usize);
        &bound * (&t + &t - Q::one())
    };

    let mut points: Vec<Q> = Vec::new();
    let mut open: Vec<(Q, Q)> = Vec::new();
    let mut stack: Vec<(Vec<BigInt>, BigInt, u32)> = vec![(p01, BigInt::zero(), 0)];
    while let Some((poly, c, depth)) = stack.pop() {
        budget.check()?;
        match variations_01(&poly) {
            0 => {}
            1 => open.push((to_x(&c, depth), to_x(&(&c + 1), depth))),
            _ => {
                // Left half: 2^n P(t/2); right half: that shifted by one.
                let left: Vec<BigInt> =
                    poly.iter().enumerate().map(|(i, a)| a << (n - i)).collect();
                let left = primitive(left);
                let mid_value: BigInt = left.iter().sum();
                let c2: BigInt = &c << 1usize;
                if mid_value.is_zero() {
                    points.push(to_x(&(&c2 + 1), depth + 1));
                }
                let mut right = left.clone();
                taylor_shift_one(&mut right);
                stack.push((left, c2.clone(), depth + 1));
                stack.push((primitive(right), c2 + 1, depth + 1));
            }
        }
    }
    let mut roots: Vec<RealRoot> = points
        .into_iter()
        .map(|x| RealRoot::new(s.clone(), Interval::point(x)))
        .collect();
    for (lo, hi) in open {
        let mut r = RealRoot::new(s.clone(), Interval::new(lo, hi));
        normalise(&mut r);
        roots.push(r);
    }
    roots.sort_by(|a, b| a.interval.lo.cmp(&b.interval.lo));
    Ok(roots)
}

/// Divides out the content of an integer coefficient vector.
fn primitive(mut v: Vec<BigInt>) -> Vec<BigInt> {
    let mut g = BigInt::zero();
    for c in &v {
        g = g.gcd(c);
    }
    if !g.is_zero() && !g.is_one() {
        for c in v.iter_mut() {
            *c /= &g;
        }
    }
    v
}

/// `p(x + 1)` in place.
fn taylor_shift_one(a: &mut [BigInt]) {
    let n = a.len();
    for i in 0..n.saturating_sub(1) {
        for j in (i..n - 1).rev() {
            let next = a[j + 1].clone();
            a[j] += next;
        }
    }
}

fn sign_variations<'a>(coeffs: impl Iterator<Item = &'a BigInt>) -> usize {
    let mut last = 0i8;
    let mut count = 0;
    for c in coeffs {
        let s = if c.is_zero() {
            continue;
        } else if c.is_negative() {
            -1
        } else {
            1
        };
        if last != 0 && s != last {
            count += 1;
        }
        last = s;
    }
    count
}

/// Descartes' bound for the number of roots of `P` in the open interval
/// (0, 1): the sign variations of `(1 + x)^n P(1 / (1 + x))`. Exact when 0 or 1.
fn variations_01(p: &[BigInt]) -> usize {
    let mut r: Vec<BigInt> = p.iter().rev().cloned().collect();
    taylor_shift_one(&mut r);
    sign_variations(r.iter())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::{q, qq};

    fn roots_of(v: &[i64]) -> UPoly {
        UPoly::from_roots(&v.iter().map(|&x| q(x)).collect::<Vec<_>>())
    }

    #[test]
    fn isolates_integer_roots() {
        let p = roots_of(&[-3, 0, 1, 2, 7]);
        let iv = isolate_real_roots(&p);
        assert_eq!(iv.len(), 5);
        for (i, r) in [-3, 0, 1, 2, 7].iter().enumerate() {
            let x = q(*r);
            assert!(iv[i].is_point() && iv[i].lo == x || iv[i].lo < x && x < iv[i].hi);
            if !iv[i].is_point() {
                assert_ne!(p.sign_at(&iv[i].lo), 0);
                assert_ne!(p.sign_at(&iv[i].hi), 0);
            }
        }
    }

    #[test]
    fn sqrt_two_and_no_roots() {
        let p = UPoly::from_i64s(&[-2, 0, 1]);
        let iv = isolate_real_roots(&p);
        assert_eq!(iv.len(), 2);
        let r = refine(&p, &iv[1], &qq(1, 1000));
        assert!(r.lo < qq(14143, 10000) && qq(14142, 10000) < r.hi);
        assert!(r.width() < qq(1, 1000));
        assert_eq!(count_real_roots(&UPoly::from_i64s(&[1, 0, 0, 0, 1])), 0);
        assert_eq!(count_real_roots(&UPoly::from_i64s(&[5])), 0);
        let b = Budget::unlimited();
        assert_eq!(count_roots_in(&p, &q(0), &q(2), &b).unwrap(), 1);
        assert_eq!(count_roots_in(&p, &q(-2), &q(2), &b).unwrap(), 2);
    }

    #[test]
    fn sign_at_roots() {
        // x^4 - 5x^2 + 6 = (x^2 - 2)(x^2 - 3): x^2 - 2 vanishes at two roots.
        let p = UPoly::from_i64s(&[6, 0, -5, 0, 1]);
        let g = UPoly::from_i64s(&[-2, 0, 1]);
        let b = Budget::unlimited();
        let signs: Vec<i8> = real_roots(&p, &b)
            .unwrap()
            .iter_mut()
            .map(|r| r.sign_of(&g, &b).unwrap())
            .collect();
        assert_eq!(signs, vec![1, 0, 0, 1]);
        let h = UPoly::from_i64s(&[0, 1]); // x
        let signs: Vec<i8> = real_roots(&p, &b)
            .unwrap()
            .iter_mut()
            .map(|r| r.sign_of(&h, &b).unwrap())
            .collect();
        assert_eq!(signs, vec![-1, -1, 1, 1]);
    }

    #[test]
    fn compares_algebraic_numbers() {
        let b = Budget::unlimited();
        let mut r2 = real_roots(&UPoly::from_i64s(&[-2, 0, 1]), &b).unwrap();
        // x^4 - 4x^2 + 2... has sqrt(2 + sqrt 2) etc; use 2x^2 - 4: same roots
        let mut s2 = real_roots(&UPoly::from_i64s(&[-4, 0, 2, 0]), &b).unwrap();
        assert!(r2[1].equals(&mut s2[1], &b).unwrap());
        assert!(!r2[0].equals(&mut s2[1], &b).unwrap());
        let mut r3 = real_roots(&UPoly::from_i64s(&[-3, 0, 1]), &b).unwrap();
        assert_eq!(r2[1].compare(&mut r3[1], &b).unwrap(), Ordering::Less);
        assert_eq!(r3[0].compare(&mut r2[0], &b).unwrap(), Ordering::Less);
        assert_eq!(r2[1].sign(), 1);
        assert_eq!(RealRoot::rational(q(0)).sign(), 0);
    }
}
