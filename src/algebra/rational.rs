//! Fast paths for exact rational arithmetic.
//!
//! `num-rational` normalises every result with `num-bigint`'s gcd, which is
//! Stein's algorithm on `BigUint` with an allocating shift per step: a gcd
//! of two 60-bit numbers, or of any number and 1, costs dozens of
//! allocations. Most of our coefficients are integers or fit in a machine
//! word, so these functions skip the gcds that cannot matter (with a
//! denominator of one) and take the others in machine arithmetic once the
//! values are small.
//! Every result is normalised (gcd 1, positive denominator), as
//! `BigRational` requires for structural equality to be value equality.

use num_bigint::{BigInt, BigUint, Sign};
use num_traits::{One, Signed, ToPrimitive, Zero};

// (not `field::Q`: the field module builds on this one)
use num_rational::BigRational as Q;

/// gcd of two machine words (binary, no division).
fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// gcd of magnitudes: Euclid's remainders until both fit a word.
fn gcd_biguint(a: &BigUint, b: &BigUint) -> BigUint {
    let (mut x, mut y) = if a >= b {
        (a.clone(), b.clone())
    } else {
        (b.clone(), a.clone())
    };
    loop {
        if y.is_zero() {
            return x;
        }
        if let Some(small) = y.to_u64() {
            // x mod y fits a word too: finish in machine arithmetic.
            let r = (&x % small).to_u64().expect("a remainder below a word");
            return BigUint::from(gcd_u64(small, r));
        }
        let r = &x % &y;
        x = y;
        y = r;
    }
}

/// The non-negative gcd of two integers (`gcd(0, 0) = 0`).
pub fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    if a.is_one() || b.is_one() {
        return BigInt::one();
    }
    if a.is_zero() {
        return b.abs();
    }
    if b.is_zero() {
        return a.abs();
    }
    if let (Some(x), Some(y)) = (a.magnitude().to_u64(), b.magnitude().to_u64()) {
        return BigInt::from(gcd_u64(x, y));
    }
    BigInt::from_biguint(Sign::Plus, gcd_biguint(a.magnitude(), b.magnitude()))
}

/// The non-negative lcm of two integers (zero if either is zero).
pub fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    if a.is_zero() || b.is_zero() {
        return BigInt::zero();
    }
    if b.is_one() {
        return a.abs();
    }
    if a.is_one() {
        return b.abs();
    }
    (a / gcd(a, b) * b).abs()
}

/// `n / d` in lowest terms (`d` non-zero).
pub fn fraction(n: BigInt, d: BigInt) -> Q {
    assert!(!d.is_zero(), "a fraction with denominator zero");
    if n.is_zero() {
        return Q::zero();
    }
    let g = gcd(&n, &d);
    let (mut n, mut d) = if g.is_one() { (n, d) } else { (n / &g, d / &g) };
    if d.is_negative() {
        n = -n;
        d = -d;
    }
    Q::new_raw(n, d)
}

/// An integer as a rational.
fn integer(n: BigInt) -> Q {
    Q::new_raw(n, BigInt::one())
}

pub fn mul(a: &Q, b: &Q) -> Q {
    if a.is_zero() || b.is_zero() {
        return Q::zero();
    }
    let (an, ad, bn, bd) = (a.numer(), a.denom(), b.numer(), b.denom());
    if ad.is_one() && bd.is_one() {
        return integer(an * bn);
    }
    // Cross-cancel: a and b are each in lowest terms, so the product is.
    let g1 = gcd(an, bd);
    let g2 = gcd(bn, ad);
    let (n1, d2) = if g1.is_one() {
        (an.clone(), bd.clone())
    } else {
        (an / &g1, bd / &g1)
    };
    let (n2, d1) = if g2.is_one() {
        (bn.clone(), ad.clone())
    } else {
        (bn / &g2, ad / &g2)
    };
    Q::new_raw(n1 * n2, d1 * d2)
}

pub fn add(a: &Q, b: &Q) -> Q {
    if a.is_zero() {
        return b.clone();
    }
    if b.is_zero() {
        return a.clone();
    }
    let (an, ad, bn, bd) = (a.numer(), a.denom(), b.numer(), b.denom());
    if ad.is_one() && bd.is_one() {
        return integer(an + bn);
    }
    if ad == bd {
        return fraction(an + bn, ad.clone());
    }
    // Henrici: with g = gcd(ad, bd), only gcd(t, g) can cancel.
    let g = gcd(ad, bd);
    if g.is_one() {
        return Q::new_raw(an * bd + bn * ad, ad * bd);
    }
    let (ad_g, bd_g) = (ad / &g, bd / &g);
    let t = an * &bd_g + bn * &ad_g;
    if t.is_zero() {
        return Q::zero();
    }
    let g2 = gcd(&t, &g);
    if g2.is_one() {
        Q::new_raw(t, ad_g * bd)
    } else {
        Q::new_raw(t / &g2, ad_g * (bd / g2))
    }
}

pub fn sub(a: &Q, b: &Q) -> Q {
    add(a, &-b)
}

/// `a / b` (`b` non-zero).
pub fn div(a: &Q, b: &Q) -> Q {
    mul(a, &b.recip())
}

/// The non-negative gcd of several integers (zero for none).
pub fn gcd_all<'a>(values: impl IntoIterator<Item = &'a BigInt>) -> BigInt {
    let mut g = BigInt::zero();
    for v in values {
        g = gcd(&g, v);
        if g.is_one() {
            break;
        }
    }
    g
}
