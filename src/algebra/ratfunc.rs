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
    use super::groebner::reduce;
    use super::monomial::MonomialOrder;
    // Division by a single polynomial with lex order: quotient accumulates.
    let order = MonomialOrder::Lex;
    let (bm, bc) = b.leading_term(&order).expect("non-zero divisor");
    let (bm, bc) = (bm.clone(), bc.clone());
    let mut rem = a.clone();
    let mut quot = QPoly::zero(a.nvars());
    while let Some((m, c)) = rem
        .leading_term(&order)
        .map(|(m, c)| (m.clone(), c.clone()))
    {
        let Some(qm) = m.div(&bm) else { break };
        let qc = c.div(&bc).expect("non-zero");
        let t = QPoly::monomial(qm, qc);
        rem = rem.sub(&b.mul(&t));
        quot = quot.add(&t);
    }
    debug_assert!(
        reduce(&rem, std::slice::from_ref(b), &order).is_zero(),
        "inexact division"
    );
    quot
}
