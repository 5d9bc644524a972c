//! Dense univariate polynomials over Q.
//!
//! Coefficients are stored in ascending degree with no trailing zeros, so the
//! zero polynomial is the empty vector and equal polynomials compare equal.

use super::field::Q;
use super::monomial::Monomial;
use super::poly::QPoly;
use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use std::fmt;

#[derive(Clone, PartialEq, Eq, Hash, Debug, Default)]
pub struct UPoly {
    coeffs: Vec<Q>,
}

impl UPoly {
    pub fn zero() -> Self {
        UPoly { coeffs: Vec::new() }
    }

    pub fn one() -> Self {
        Self::constant(Q::one())
    }

    pub fn constant(c: Q) -> Self {
        Self::from_coeffs(vec![c])
    }

    /// The polynomial `x`.
    pub fn x() -> Self {
        Self::from_coeffs(vec![Q::zero(), Q::one()])
    }

    /// From coefficients in ascending degree (trailing zeros are dropped).
    pub fn from_coeffs(mut coeffs: Vec<Q>) -> Self {
        while coeffs.last().is_some_and(|c| c.is_zero()) {
            coeffs.pop();
        }
        UPoly { coeffs }
    }

    /// From integer coefficients in ascending degree.
    pub fn from_i64s(coeffs: &[i64]) -> Self {
        Self::from_coeffs(coeffs.iter().map(|&c| Q::from_integer(c.into())).collect())
    }

    /// The product of `(x - r)` over the given roots.
    pub fn from_roots(roots: &[Q]) -> Self {
        roots.iter().fold(Self::one(), |acc, r| {
            acc.mul(&Self::from_coeffs(vec![-r.clone(), Q::one()]))
        })
    }

    /// Coefficients in ascending degree.
    pub fn coeffs(&self) -> &[Q] {
        &self.coeffs
    }

    /// The coefficient of `x^k` (zero beyond the degree).
    pub fn coeff(&self, k: usize) -> Q {
        self.coeffs.get(k).cloned().unwrap_or_else(Q::zero)
    }

    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// Constant (including zero).
    pub fn is_constant(&self) -> bool {
        self.coeffs.len() <= 1
    }

    /// The degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.coeffs.len().checked_sub(1)
    }

    /// The degree, with 0 for the zero polynomial.
    pub fn deg(&self) -> usize {
        self.coeffs.len().saturating_sub(1)
    }

    /// The leading coefficient (zero for the zero polynomial).
    pub fn leading_coeff(&self) -> Q {
        self.coeffs.last().cloned().unwrap_or_else(Q::zero)
    }

    pub fn add(&self, o: &Self) -> Self {
        let n = self.coeffs.len().max(o.coeffs.len());
        Self::from_coeffs((0..n).map(|k| self.coeff(k) + o.coeff(k)).collect())
    }

    pub fn sub(&self, o: &Self) -> Self {
        let n = self.coeffs.len().max(o.coeffs.len());
        Self::from_coeffs((0..n).map(|k| self.coeff(k) - o.coeff(k)).collect())
    }

    pub fn neg(&self) -> Self {
        UPoly {
            coeffs: self.coeffs.iter().map(|c| -c).collect(),
        }
    }

    pub fn mul(&self, o: &Self) -> Self {
        if self.is_zero() || o.is_zero() {
            return Self::zero();
        }
        let mut out = vec![Q::zero(); self.coeffs.len() + o.coeffs.len() - 1];
        for (i, a) in self.coeffs.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in o.coeffs.iter().enumerate() {
                out[i + j] += a * b;
            }
        }
        Self::from_coeffs(out)
    }

    pub fn scale(&self, c: &Q) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        UPoly {
            coeffs: self.coeffs.iter().map(|a| a * c).collect(),
        }
    }

    pub fn pow(&self, e: u32) -> Self {
        let mut acc = Self::one();
        let mut base = self.clone();
        let mut e = e;
        while e > 0 {
            if e & 1 == 1 {
                acc = acc.mul(&base);
            }
            e >>= 1;
            if e > 0 {
                base = base.mul(&base);
            }
        }
        acc
    }

    /// Quotient and remainder of division by `d`; panics if `d` is zero.
    pub fn div_rem(&self, d: &Self) -> (Self, Self) {
        let dd = d.degree().expect("division by the zero polynomial");
        let lc_inv = d.leading_coeff().recip();
        let mut rem = self.coeffs.clone();
        if rem.len() <= dd {
            return (Self::zero(), self.clone());
        }
        let mut quot = vec![Q::zero(); rem.len() - dd];
        for k in (dd..rem.len()).rev() {
            if rem[k].is_zero() {
                continue;
            }
            let c = &rem[k] * &lc_inv;
            for (j, dc) in d.coeffs.iter().enumerate() {
                let t = &c * dc;
                rem[k - dd + j] -= t;
            }
            quot[k - dd] = c;
        }
        rem.truncate(dd);
        (Self::from_coeffs(quot), Self::from_coeffs(rem))
    }

    pub fn rem(&self, d: &Self) -> Self {
        self.div_rem(d).1
    }

    /// `self / d` if `d` divides `self` exactly.
    pub fn exact_div(&self, d: &Self) -> Option<Self> {
        let (q, r) = self.div_rem(d);
        r.is_zero().then_some(q)
    }

    /// Divides by the leading coefficient (zero stays zero).
    pub fn monic(&self) -> Self {
        if self.is_zero() {
            return Self::zero();
        }
        self.scale(&self.leading_coeff().recip())
    }

    /// The monic gcd (zero only if both are zero).
    pub fn gcd(&self, o: &Self) -> Self {
        let (mut a, mut b) = (self.clone(), o.clone());
        while !b.is_zero() {
            let r = a.rem(&b);
            // Keeping the remainders monic bounds coefficient growth a little.
            a = b;
            b = r.monic();
        }
        a.monic()
    }

    pub fn derivative(&self) -> Self {
        Self::from_coeffs(
            self.coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| c * Q::from_integer(BigInt::from(k)))
                .collect(),
        )
    }

    /// The monic square-free part `p / gcd(p, p')` (zero stays zero).
    pub fn squarefree_part(&self) -> Self {
        if self.is_constant() {
            return if self.is_zero() {
                Self::zero()
            } else {
                Self::one()
            };
        }
        let g = self.gcd(&self.derivative());
        self.exact_div(&g).expect("gcd divides").monic()
    }

    /// Value at a rational point (Horner).
    pub fn eval(&self, x: &Q) -> Q {
        let (num, den) = self.scaled_value(x);
        super::rational::fraction(num, den)
    }

    /// Whether `x` is a root.
    pub fn vanishes_at(&self, x: &Q) -> bool {
        self.scaled_value(x).0.is_zero()
    }

    /// Sign of the value at `x`: -1, 0 or 1.
    pub fn sign_at(&self, x: &Q) -> i8 {
        // The scale is positive, so the integer has the value's sign.
        match self.scaled_value(x).0.sign() {
            Sign::Minus => -1,
            Sign::NoSign => 0,
            Sign::Plus => 1,
        }
    }

    /// The value at `x = a/b` times `L b^d` (L the lcm of the coefficients'
    /// denominators, d the degree), and that positive scale: Horner on the
    /// integers sum c_i L a^i b^(d-i), so no fraction is normalised on the
    /// way.
    fn scaled_value(&self, x: &Q) -> (BigInt, BigInt) {
        if self.coeffs.is_empty() {
            return (BigInt::zero(), BigInt::one());
        }
        let l = self
            .coeffs
            .iter()
            .fold(BigInt::one(), |l, c| super::rational::lcm(&l, c.denom()));
        let (a, b) = (x.numer(), x.denom());
        let mut acc = BigInt::zero();
        let mut bpow = BigInt::one();
        for c in self.coeffs.iter().rev() {
            let term = if c.denom().is_one() && l.is_one() {
                c.numer() * &bpow
            } else {
                c.numer() * (&l / c.denom()) * &bpow
            };
            acc = acc * a + term;
            bpow *= b;
        }
        // bpow ended as b^(d+1): the scale is L b^d.
        let scale = if b.is_one() { l } else { l * (bpow / b) };
        (acc, scale)
    }

    /// `self(g(x))`.
    pub fn compose(&self, g: &Self) -> Self {
        let mut acc = Self::zero();
        for c in self.coeffs.iter().rev() {
            acc = acc.mul(g).add(&Self::constant(c.clone()));
        }
        acc
    }

    /// Integer coefficients of a positive rational multiple of `self`, with
    /// gcd 1 (empty for zero). The sign of the leading coefficient is kept.
    pub fn integer_coeffs(&self) -> Vec<BigInt> {
        if self.is_zero() {
            return Vec::new();
        }
        let mut den = BigInt::one();
        for c in &self.coeffs {
            den = den.lcm(c.denom());
        }
        let ints: Vec<BigInt> = self
            .coeffs
            .iter()
            .map(|c| (c * Q::from_integer(den.clone())).to_integer())
            .collect();
        let mut g = BigInt::zero();
        for c in &ints {
            g = g.gcd(c);
        }
        ints.into_iter().map(|c| c / &g).collect()
    }

    pub fn from_integers(coeffs: &[BigInt]) -> Self {
        Self::from_coeffs(coeffs.iter().map(|c| Q::from_integer(c.clone())).collect())
    }

    /// The polynomial in `var` as a univariate one, if no other variable
    /// occurs in `p`.
    pub fn from_qpoly(p: &QPoly, var: usize) -> Option<Self> {
        let mut coeffs = vec![Q::zero(); p.degree_in(var) as usize + 1];
        for (m, c) in p.terms() {
            if m.0.iter().enumerate().any(|(v, &e)| v != var && e > 0) {
                return None;
            }
            coeffs[m.0[var] as usize] = c.clone();
        }
        Some(Self::from_coeffs(coeffs))
    }

    /// The same polynomial in variable `var` of a ring with `nvars` variables.
    pub fn to_qpoly(&self, nvars: usize, var: usize) -> QPoly {
        QPoly::from_terms(
            nvars,
            self.coeffs.iter().enumerate().map(|(k, c)| {
                let mut e = vec![0u32; nvars];
                e[var] = k as u32;
                (Monomial(e), c.clone())
            }),
        )
    }

    /// Formats in the `.contact` expression syntax with the given variable.
    pub fn display_with(&self, var: &str) -> String {
        if self.is_zero() {
            return "0".into();
        }
        let mut s = String::new();
        for (k, c) in self.coeffs.iter().enumerate().rev() {
            if c.is_zero() {
                continue;
            }
            let negative = c.is_negative();
            let mag = c.abs();
            if s.is_empty() {
                if negative {
                    s.push('-');
                }
            } else {
                s.push_str(if negative { " - " } else { " + " });
            }
            let mono = match k {
                0 => String::new(),
                1 => var.to_string(),
                _ => format!("{var}^{k}"),
            };
            if mono.is_empty() {
                s.push_str(&mag.to_string());
            } else if mag.is_one() {
                s.push_str(&mono);
            } else {
                s.push_str(&format!("{mag}*{mono}"));
            }
        }
        s
    }
}

impl fmt::Display for UPoly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.display_with("x"))
    }
}

/// Sign of a rational: -1, 0 or 1.
pub fn sign_q(x: &Q) -> i8 {
    if x.is_zero() {
        0
    } else if x.is_negative() {
        -1
    } else {
        1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::{q, qq};

    #[test]
    fn arithmetic_and_division() {
        let a = UPoly::from_i64s(&[-1, 0, 1]); // x^2 - 1
        let b = UPoly::from_i64s(&[1, 1]); // x + 1
        let (quot, r) = a.div_rem(&b);
        assert_eq!(quot, UPoly::from_i64s(&[-1, 1]));
        assert!(r.is_zero());
        let (quot, r) = UPoly::from_i64s(&[1, 0, 0, 2]).div_rem(&UPoly::from_i64s(&[0, 2]));
        assert_eq!(quot, UPoly::from_i64s(&[0, 0, 1]));
        assert_eq!(r, UPoly::from_i64s(&[1]));
        assert_eq!(a.mul(&b).degree(), Some(3));
        assert_eq!(a.sub(&a), UPoly::zero());
        assert_eq!(a.eval(&qq(1, 2)), qq(-3, 4));
        assert_eq!(a.to_string(), "x^2 - 1");
        assert_eq!(
            UPoly::from_coeffs(vec![qq(1, 2), q(-3)]).to_string(),
            "-3*x + 1/2"
        );
    }

    #[test]
    fn gcd_and_squarefree() {
        let r = |v: &[i64]| v.iter().map(|&x| q(x)).collect::<Vec<_>>();
        let a = UPoly::from_roots(&r(&[1, 2, 2, 3]));
        let b = UPoly::from_roots(&r(&[2, 3, 5]));
        assert_eq!(a.gcd(&b), UPoly::from_roots(&r(&[2, 3])));
        assert_eq!(a.squarefree_part(), UPoly::from_roots(&r(&[1, 2, 3])));
        assert_eq!(a.gcd(&UPoly::zero()), a.monic());
        assert_eq!(
            UPoly::from_i64s(&[1, 0, 1]).gcd(&UPoly::from_i64s(&[-1, 1])),
            UPoly::one()
        );
    }

    #[test]
    fn conversion_from_multivariate() {
        let x = QPoly::q_var(2, 1);
        let p = &x.pow(3) - &QPoly::from_i64(2, 2);
        let u = UPoly::from_qpoly(&p, 1).unwrap();
        assert_eq!(u, UPoly::from_i64s(&[-2, 0, 0, 1]));
        assert_eq!(u.to_qpoly(2, 1), p);
        assert!(UPoly::from_qpoly(&(&p + &QPoly::q_var(2, 0)), 1).is_none());
        assert_eq!(
            u.integer_coeffs(),
            vec![(-2).into(), 0.into(), 0.into(), 1.into()]
        );
        assert_eq!(u.derivative(), UPoly::from_i64s(&[0, 0, 3]));
        assert_eq!(
            u.compose(&UPoly::from_i64s(&[1, 1])),
            UPoly::from_i64s(&[-1, 3, 3, 1])
        );
    }
}
