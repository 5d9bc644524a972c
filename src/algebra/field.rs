//! Coefficient fields: the rationals and word-size prime fields.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};
use std::fmt::{Debug, Display};
use std::hash::Hash;

/// A field element. Elements carry whatever they need (a prime field element
/// carries its modulus), so arithmetic needs no context argument.
pub trait Field: Clone + PartialEq + Eq + Hash + Debug + Display + Send + Sync + 'static {
    fn is_zero(&self) -> bool;
    fn is_one(&self) -> bool;
    /// The zero of the same field as `self`.
    fn zero_like(&self) -> Self;
    /// The one of the same field as `self`.
    fn one_like(&self) -> Self;
    fn add(&self, other: &Self) -> Self;
    fn sub(&self, other: &Self) -> Self;
    fn mul(&self, other: &Self) -> Self;
    fn neg(&self) -> Self;
    /// `None` for zero.
    fn inv(&self) -> Option<Self>;
    fn div(&self, other: &Self) -> Option<Self> {
        other.inv().map(|i| self.mul(&i))
    }
    /// An integer in the same field as `self`.
    #[allow(clippy::wrong_self_convention)] // `self` names the field
    fn from_i64_like(&self, n: i64) -> Self;
}

/// The rationals. `BigRational` keeps itself normalised (gcd 1, positive
/// denominator), so structural equality is value equality.
pub type Q = BigRational;

impl Field for BigRational {
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn is_one(&self) -> bool {
        One::is_one(self)
    }
    fn zero_like(&self) -> Self {
        BigRational::zero()
    }
    fn one_like(&self) -> Self {
        BigRational::one()
    }
    fn add(&self, other: &Self) -> Self {
        super::rational::add(self, other)
    }
    fn sub(&self, other: &Self) -> Self {
        super::rational::sub(self, other)
    }
    fn mul(&self, other: &Self) -> Self {
        super::rational::mul(self, other)
    }
    fn neg(&self) -> Self {
        -self
    }
    fn inv(&self) -> Option<Self> {
        if Zero::is_zero(self) {
            None
        } else {
            Some(self.recip())
        }
    }
    fn from_i64_like(&self, n: i64) -> Self {
        BigRational::from_integer(BigInt::from(n))
    }
}

/// An element of Z/p for a prime `p < 2^31`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Zp {
    pub value: u32,
    pub modulus: u32,
}

impl Zp {
    pub fn new(value: i64, modulus: u32) -> Self {
        debug_assert!((2..(1 << 31)).contains(&modulus));
        let m = modulus as i64;
        Zp {
            value: value.rem_euclid(m) as u32,
            modulus,
        }
    }

    /// The image of a rational number, or `None` if `p` divides its denominator.
    pub fn from_rational(q: &BigRational, modulus: u32) -> Option<Self> {
        let m = BigInt::from(modulus);
        let n = q.numer().mod_floor(&m).to_i64()?;
        let d = q.denom().mod_floor(&m).to_i64()?;
        Zp::new(d, modulus)
            .inv()
            .map(|di| Zp::new(n, modulus).mul(&di))
    }

    fn check(&self, other: &Self) {
        debug_assert_eq!(self.modulus, other.modulus, "mixed prime fields");
    }

    /// a^e mod p.
    pub fn pow(&self, mut e: u64) -> Self {
        let p = self.modulus as u64;
        let mut base = self.value as u64;
        let mut acc = 1u64 % p;
        while e > 0 {
            if e & 1 == 1 {
                acc = acc * base % p;
            }
            base = base * base % p;
            e >>= 1;
        }
        Zp {
            value: acc as u32,
            modulus: self.modulus,
        }
    }

    /// The symmetric representative in (-p/2, p/2].
    pub fn symmetric(&self) -> i64 {
        let v = self.value as i64;
        let p = self.modulus as i64;
        if v > p / 2 {
            v - p
        } else {
            v
        }
    }
}

impl Display for Zp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.value)
    }
}

impl Field for Zp {
    fn is_zero(&self) -> bool {
        self.value == 0
    }
    fn is_one(&self) -> bool {
        self.value == 1
    }
    fn zero_like(&self) -> Self {
        Zp {
            value: 0,
            modulus: self.modulus,
        }
    }
    fn one_like(&self) -> Self {
        Zp {
            value: 1,
            modulus: self.modulus,
        }
    }
    fn add(&self, other: &Self) -> Self {
        self.check(other);
        let s = self.value as u64 + other.value as u64;
        let p = self.modulus as u64;
        Zp {
            value: if s >= p { s - p } else { s } as u32,
            modulus: self.modulus,
        }
    }
    fn sub(&self, other: &Self) -> Self {
        self.check(other);
        let v = if self.value >= other.value {
            self.value - other.value
        } else {
            self.value + (self.modulus - other.value)
        };
        Zp {
            value: v,
            modulus: self.modulus,
        }
    }
    fn mul(&self, other: &Self) -> Self {
        self.check(other);
        Zp {
            value: (self.value as u64 * other.value as u64 % self.modulus as u64) as u32,
            modulus: self.modulus,
        }
    }
    fn neg(&self) -> Self {
        Zp {
            value: if self.value == 0 {
                0
            } else {
                self.modulus - self.value
            },
            modulus: self.modulus,
        }
    }
    fn inv(&self) -> Option<Self> {
        if self.value == 0 {
            return None;
        }
        // Extended Euclid on i64: p < 2^31 keeps everything in range.
        let (mut a, mut b) = (self.value as i64, self.modulus as i64);
        let (mut x0, mut x1) = (1i64, 0i64);
        while b != 0 {
            let q = a / b;
            (a, b) = (b, a - q * b);
            (x0, x1) = (x1, x0 - q * x1);
        }
        Some(Zp::new(x0, self.modulus))
    }
    fn from_i64_like(&self, n: i64) -> Self {
        Zp::new(n, self.modulus)
    }
}

/// Shorthand for an integer rational.
pub fn q(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

/// Shorthand for `n/d` (panics on `d == 0`; for tests and constants).
pub fn qq(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prime_field_arithmetic() {
        let p = 32003;
        let a = Zp::new(12345, p);
        let inv = a.inv().unwrap();
        assert!(a.mul(&inv).is_one());
        assert_eq!(Zp::new(-1, p).value, p - 1);
        assert_eq!(a.sub(&a), a.zero_like());
        assert_eq!(a.pow(p as u64 - 1), a.one_like());
        let half = Zp::from_rational(&qq(1, 2), p).unwrap();
        assert_eq!(half.add(&half), half.one_like());
        assert!(Zp::from_rational(&qq(1, p as i64), p).is_none());
    }
}
