//! The fast rational arithmetic agrees with num-rational's, on machine-size
//! values, multi-word values and the edge cases (zero, one, signs).

use contact_lint::algebra::rational;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};
use proptest::prelude::*;

/// Integers of up to four 64-bit words, often small, one or zero.
fn integer() -> impl Strategy<Value = BigInt> {
    prop_oneof![
        Just(BigInt::zero()),
        Just(BigInt::one()),
        Just(-BigInt::one()),
        (-1000i64..1000).prop_map(BigInt::from),
        any::<i64>().prop_map(BigInt::from),
        (any::<i64>(), any::<u64>(), 0usize..4)
            .prop_map(|(hi, lo, words)| { (BigInt::from(hi) << (64 * words)) + BigInt::from(lo) }),
    ]
}

fn rational_value() -> impl Strategy<Value = BigRational> {
    (integer(), integer(), any::<u8>()).prop_map(|(n, d, shared)| {
        // Shared factors exercise the cancellation paths.
        let k = BigInt::from(shared % 7 + 1);
        let d = if d.is_zero() { BigInt::one() } else { d };
        BigRational::new(n * &k, d * k)
    })
}

/// Normalised: what `BigRational::new` would produce.
fn normalised(q: &BigRational) -> bool {
    let (n, d) = (q.numer(), q.denom());
    d > &BigInt::zero() && n.gcd(d).is_one() || (n.is_zero() && d.is_one())
}

proptest! {
    #[test]
    fn gcd_and_lcm_agree(a in integer(), b in integer()) {
        prop_assert_eq!(rational::gcd(&a, &b), a.gcd(&b));
        prop_assert_eq!(rational::lcm(&a, &b), a.lcm(&b));
    }

    #[test]
    fn arithmetic_agrees_and_stays_normalised(a in rational_value(), b in rational_value()) {
        for (got, want) in [
            (rational::add(&a, &b), &a + &b),
            (rational::sub(&a, &b), &a - &b),
            (rational::mul(&a, &b), &a * &b),
        ] {
            prop_assert!(normalised(&got), "{} / {}", got.numer(), got.denom());
            prop_assert_eq!(got, want);
        }
        if !b.is_zero() {
            prop_assert_eq!(rational::div(&a, &b), &a / &b);
        }
    }

    #[test]
    fn fractions_are_in_lowest_terms(n in integer(), d in integer()) {
        prop_assume!(!d.is_zero());
        let got = rational::fraction(n.clone(), d.clone());
        prop_assert!(normalised(&got));
        prop_assert_eq!(got, BigRational::new(n, d));
    }
}

#[test]
fn edge_cases() {
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    assert_eq!(rational::gcd(&0.into(), &0.into()), BigInt::zero());
    assert_eq!(rational::gcd(&(-12).into(), &18.into()), BigInt::from(6));
    assert_eq!(rational::lcm(&0.into(), &5.into()), BigInt::zero());
    assert_eq!(rational::add(&q(1, 6), &q(-1, 6)), q(0, 1));
    assert_eq!(rational::add(&q(1, 6), &q(1, 3)), q(1, 2));
    assert_eq!(rational::mul(&q(-2, 3), &q(9, 4)), q(-3, 2));
    assert_eq!(rational::fraction((-4).into(), (-6).into()), q(2, 3));
    // gcd of a word-size and a multi-word value finishes in machine words.
    let big = (BigInt::from(3) << 200) * BigInt::from(1u64 << 40);
    assert_eq!(
        rational::gcd(&big, &BigInt::from(6u64 << 50)),
        BigInt::from(6u64 << 50)
    );
    assert_eq!(
        rational::gcd(&(&big + 1), &BigInt::from(6u64 << 50)),
        BigInt::one()
    );
}
