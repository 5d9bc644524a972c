//! Rational functions over Q: a numerator and a denominator polynomial.
//! (Owned by the Taylor-coefficient work; `gcd::gcd` makes them reduced.)

use super::field::Field;
use super::gcd::gcd;
use super::poly::QPoly;

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RatFunc {
    num: QPoly,
    den: QPoly,
}

impl RatFunc {
    /// `num / den`, reduced by their gcd. Panics if `den` is zero.
    pub fn new(num: QPoly, den: QPoly) -> Self {
        assert!(!den.is_zero(), "zero denominator");
        if num.is_zero() {
            let n = den.nvars();
            return RatFunc {
                num,
                den: QPoly::from_i64(n, 1),
            };
        }
        let g = gcd(&num, &den);
        let (num, den) = if g.is_constant() {
            (num, den)
        } else {
            (exact_div(&num, &g), exact_div(&den, &g))
        };
        // Normalise: integer-primitive denominator with positive leading term.
        let c = den.content();
        let inv = c.inv().expect("non-zero content");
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
    pub fn add(&self, o: &Self) -> Self {
        if self.den == o.den {
            return RatFunc::new(self.num.add(&o.num), self.den.clone());
        }
        RatFunc::new(
            self.num.mul(&o.den).add(&o.num.mul(&self.den)),
            self.den.mul(&o.den),
        )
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
    pub fn mul(&self, o: &Self) -> Self {
        RatFunc::new(self.num.mul(&o.num), self.den.mul(&o.den))
    }
    /// `None` when dividing by zero.
    pub fn div(&self, o: &Self) -> Option<Self> {
        if o.is_zero() {
            return None;
        }
        Some(RatFunc::new(self.num.mul(&o.den), self.den.mul(&o.num)))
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
        let n = self
            .num
            .derivative(var)
            .mul(&self.den)
            .sub(&self.num.mul(&self.den.derivative(var)));
        RatFunc::new(n, self.den.mul(&self.den))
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
