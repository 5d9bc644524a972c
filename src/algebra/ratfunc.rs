//! Rational functions over Q: a numerator and a denominator polynomial.
//! (Owned by the Taylor-coefficient work; `gcd::gcd` makes them reduced.)
//! Every value is kept reduced, so sums and products only need gcds of
//! their parts (Henrici's algorithms), not of the whole result.

use super::budget::{Budget, Exceeded};
use super::field::Field;
use super::gcd::{gcd, gcd_within};
use super::poly::QPoly;

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RatFunc {
    num: QPoly,
    den: QPoly,
}

impl RatFunc {
    /// `num / den`, reduced by their gcd. Panics if `den` is zero.
    pub fn new(num: QPoly, den: QPoly) -> Self {
        Self::new_within(num, den, &Budget::unlimited()).expect("an unlimited budget")
    }
    /// `new` within a budget (the gcd is the only costly step).
    pub fn new_within(num: QPoly, den: QPoly, budget: &Budget) -> Result<Self, Exceeded> {
        assert!(!den.is_zero(), "zero denominator");
        if num.is_zero() {
            let n = den.nvars();
            return Ok(RatFunc {
                num,
                den: QPoly::from_i64(n, 1),
            });
        }
        let g = gcd_within(&num, &den, budget)?;
        let (num, den) = if g.is_constant() {
            (num, den)
        } else {
            (exact_div(&num, &g), exact_div(&den, &g))
        };
        // Normalise: integer-primitive denominator with positive leading term.
        let c = den.content();
        let inv = c.inv().expect("non-zero content");
        Ok(RatFunc {
            num: num.scale(&inv),
            den: den.scale(&inv),
        })
    }
    /// `num / den` for coprime `num` and `den` (the caller knows they are):
    /// only the denominator's content and sign are normalised, no gcd is
    /// computed. Panics if `den` is zero.
    pub fn from_coprime(num: QPoly, den: QPoly) -> Self {
        assert!(!den.is_zero(), "zero denominator");
        if num.is_zero() {
            return Self::zero(den.nvars());
        }
        let inv = den.content().inv().expect("non-zero content");
        RatFunc {
            num: num.scale(&inv),
            den: den.scale(&inv),
        }
    }
    pub fn from_poly(p: QPoly) -> Self {
        let n = p.nvars();
        RatFunc {
            num: p,
            den: QPoly::from_i64(n, 1),
        }
    }
    pub fn num(&self) -> &QPoly {
        &self.num
    }
    pub fn den(&self) -> &QPoly {
        &self.den
    }
    pub fn nvars(&self) -> usize {
        self.num.nvars()
    }
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    /// Henrici's sum: only `gcd(den, den')` and a gcd with it are taken,
    /// never one of the whole result (both operands are reduced).
    pub fn add(&self, o: &Self) -> Self {
        if self.is_zero() {
            return o.clone();
        }
        if o.is_zero() {
            return self.clone();
        }
        if self.den == o.den {
            return RatFunc::new(self.num.add(&o.num), self.den.clone());
        }
        let g = gcd(&self.den, &o.den);
        if g.is_constant() {
            return RatFunc::from_coprime(
                self.num.mul(&o.den).add(&o.num.mul(&self.den)),
                self.den.mul(&o.den),
            );
        }
        let (b, d) = (exact_div(&self.den, &g), exact_div(&o.den, &g));
        let num = self.num.mul(&d).add(&o.num.mul(&b));
        if num.is_zero() {
            return Self::zero(self.nvars());
        }
        let h = gcd(&num, &g);
        let (num, g) = if h.is_constant() {
            (num, g)
        } else {
            (exact_div(&num, &h), exact_div(&g, &h))
        };
        RatFunc::from_coprime(num, b.mul(&d).mul(&g))
    }
    pub fn neg(&self) -> Self {
        RatFunc {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }
    pub fn sub(&self, o: &Self) -> Self {
        self.add(&o.neg())
    }
    /// Henrici's product: cross gcds of numerators and denominators only.
    pub fn mul(&self, o: &Self) -> Self {
        if self.is_zero() || o.is_zero() {
            return Self::zero(self.nvars());
        }
        let cancel = |a: &QPoly, b: &QPoly| {
            let g = gcd(a, b);
            if g.is_constant() {
                (a.clone(), b.clone())
            } else {
                (exact_div(a, &g), exact_div(b, &g))
            }
        };
        let (a, d) = cancel(&self.num, &o.den);
        let (c, b) = cancel(&o.num, &self.den);
        RatFunc::from_coprime(a.mul(&c), b.mul(&d))
    }
    /// `None` when dividing by zero.
    pub fn div(&self, o: &Self) -> Option<Self> {
        if o.is_zero() {
            return None;
        }
        Some(self.mul(&RatFunc::from_coprime(o.den.clone(), o.num.clone())))
    }
    pub fn zero(nvars: usize) -> Self {
        Self::from_poly(QPoly::zero(nvars))
    }
    pub fn one(nvars: usize) -> Self {
        Self::from_poly(QPoly::from_i64(nvars, 1))
    }
    /// The variable `x_i`.
    pub fn var(nvars: usize, i: usize) -> Self {
        Self::from_poly(QPoly::q_var(nvars, i))
    }
    /// Whether the denominator is 1 (the value is a polynomial).
    pub fn is_polynomial(&self) -> bool {
        self.den.is_constant()
    }
    /// Evaluates at a rational point; `None` where the denominator vanishes.
    pub fn eval(&self, point: &[super::field::Q]) -> Option<super::field::Q> {
        let d = self.den.eval(point);
        if num_traits::Zero::is_zero(&d) {
            return None;
        }
        Some(self.num.eval(point) / d)
    }
    /// `num/den` in the `.contact` expression syntax (parenthesised where
    /// needed so that it parses back to the same value).
    pub fn display_with(&self, names: &[String]) -> String {
        use super::monomial::MonomialOrder;
        let order = MonomialOrder::Grevlex;
        let num = self.num.display_with(names, &order);
        if self.den.is_constant() {
            return num;
        }
        let den = self.den.display_with(names, &order);
        let num = if self.num.len() > 1 {
            format!("({num})")
        } else {
            num
        };
        let single_factor = self.den.len() == 1 && {
            let (m, c) = &self.den.terms()[0];
            num_traits::One::is_one(c)
                && m.0.iter().filter(|&&e| e > 0).count() == 1
                && m.degree() == 1
        };
        if single_factor {
            format!("{num}/{den}")
        } else {
            format!("{num}/({den})")
        }
    }
    /// ∂/∂x_var by the quotient rule.
    pub fn derivative(&self, var: usize) -> Self {
        // (n/d)' = n'/d + (n/d)·(-d'/d): small gcds only.
        let d = &self.den;
        let first = RatFunc::new(self.num.derivative(var), d.clone());
        let dd = d.derivative(var);
        if dd.is_zero() {
            return first;
        }
        first.add(&self.mul(&RatFunc::new(dd.neg(), d.clone())))
    }
}

/// `a / b` for polynomials where `b` divides `a` exactly.
pub fn exact_div(a: &QPoly, b: &QPoly) -> QPoly {
    try_div(a, b).expect("inexact division")
}

/// `Some(a / b)` when `b` divides `a` in Q[x], `None` otherwise (or when `b`
/// is zero). A single polynomial is a Gröbner basis of its ideal, so the
/// division stops as soon as a leading term is not divisible.
pub fn try_div(a: &QPoly, b: &QPoly) -> Option<QPoly> {
    use super::monomial::MonomialOrder;
    let order = MonomialOrder::Lex;
    let (bm, bc) = b.leading_term(&order)?;
    let (bm, bc) = (bm.clone(), bc.clone());
    if b.is_constant() {
        return Some(a.scale(&bc.inv()?));
    }
    let mut rem = a.clone();
    let mut quot = QPoly::zero(a.nvars());
    // Terms are stored in descending lex order, so the leading lex term is
    // the first one.
    while let Some((m, c)) = rem.terms().first().map(|(m, c)| (m.clone(), c.clone())) {
        let qm = m.div(&bm)?;
        let qc = c.div(&bc)?;
        let t = QPoly::monomial(qm, qc);
        rem = rem.sub(&b.mul(&t));
        quot = quot.add(&t);
    }
    Some(quot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::monomial::Monomial;

    fn p(t: &[([u32; 4], i64)]) -> QPoly {
        QPoly::from_terms(
            4,
            t.iter()
                .map(|(m, c)| (Monomial(m.to_vec()), super::super::field::q(*c))),
        )
    }

    /// Cross-multiplied equality.
    fn same(a: &RatFunc, b: &RatFunc) -> bool {
        a.num().mul(b.den()) == b.num().mul(a.den())
    }

    #[test]
    fn sum_with_a_shared_denominator_factor() {
        // td = x^2 c^2 dd: a whole-result gcd of these (44 and 15 terms) was
        // slow; Henrici's sum only needs gcd(td, dd) and a gcd with dd.
        let tn = p(&[
            ([4, 1, 2, 2], -3),
            ([2, 2, 4, 2], 3),
            ([2, 0, 1, 3], -6),
            ([2, 0, 0, 2], -9),
            ([1, 1, 1, 3], -18),
            ([1, 0, 2, 2], 6),
            ([1, 0, 1, 1], 18),
            ([0, 1, 2, 2], 9),
        ]);
        let td = p(&[
            ([4, 0, 4, 2], 1),
            ([4, 0, 3, 1], 6),
            ([4, 0, 2, 0], 9),
            ([3, 1, 4, 2], 6),
            ([3, 1, 3, 1], 18),
            ([2, 2, 4, 2], 9),
        ]);
        let dn = p(&[([2, 1, 2, 0], 3), ([0, 0, 0, 0], -9)]);
        let dd = p(&[
            ([2, 0, 2, 2], 1),
            ([2, 0, 1, 1], 6),
            ([2, 0, 0, 0], 9),
            ([1, 1, 2, 2], 6),
            ([1, 1, 1, 1], 18),
            ([0, 2, 2, 2], 9),
        ]);
        let a = RatFunc::new(tn.clone(), td.clone());
        let b = RatFunc::new(dn.clone(), dd.clone());
        let s = a.add(&b);
        let want_num = tn.mul(&dd).add(&dn.mul(&td));
        assert!(same(&s, &RatFunc::from_coprime(want_num, td.mul(&dd))));
        // Reduced: the denominator is td (dd divides it).
        assert_eq!(s.den(), &td.primitive());
        assert!(same(&s.sub(&b), &a));
        assert!(same(&s.mul(&b).div(&b).unwrap(), &s));
    }
}
