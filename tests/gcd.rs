//! Multivariate gcds over Q: known answers, the modular algorithm against
//! the reference pseudo-remainder algorithm, budgets, and a cross-check
//! against Singular's `gcd` (skipped, saying so, when it is not on PATH).

#[path = "common/random_poly.rs"]
mod random;
#[path = "common/singular.rs"]
mod singular;
use random::random_poly;

use contact_lint::algebra::field::{q, Q};
use contact_lint::algebra::gcd::{divides, gcd, gcd_prs_within, gcd_within};
use contact_lint::algebra::modular_gcd::gcd_modular;
use contact_lint::algebra::reader::parse_system;
use contact_lint::algebra::{Budget, Limit, Monomial, MonomialOrder, QPoly};
use num_bigint::BigInt;
use proptest::prelude::*;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

fn var(n: usize, i: usize) -> QPoly {
    QPoly::q_var(n, i)
}

fn ints(n: usize, k: i64) -> QPoly {
    QPoly::from_i64(n, k)
}

fn big(n: usize, digits: &str) -> QPoly {
    QPoly::constant(n, Q::from_integer(digits.parse::<BigInt>().unwrap()))
}

#[test]
fn known_common_factors_in_several_variables() {
    let n = 4;
    let (x, y, z, w) = (var(n, 0), var(n, 1), var(n, 2), var(n, 3));
    // f = x y - 3 z w^2 + 2, an irreducible common factor.
    let f = &(&x.mul(&y) - &z.mul(&w.pow(2)).scale(&q(3))) + &ints(n, 2);
    let g = &(&x.pow(2) + &z) - &w;
    let h = &y.pow(3) + &x.mul(&w);
    let a = f.mul(&g).mul(&(&y + &ints(n, 1)));
    let b = f.mul(&h).mul(&(&y + &ints(n, 1)));
    let expected = f.mul(&(&y + &ints(n, 1))).primitive();
    assert_eq!(gcd(&a, &b), expected);
    // Squares share the square.
    assert_eq!(gcd(&f.pow(2).mul(&g), &f.pow(3)), f.pow(2).primitive());
    // x^2 - y^2 and x^3 - y^3 share x - y.
    let (a, b) = (&x.pow(2) - &y.pow(2), &x.pow(3) - &y.pow(3));
    assert_eq!(gcd(&a, &b), &x - &y);
    // A factor in one variable only, among others.
    let a = (&z + &ints(n, 7)).mul(&(&x - &w));
    let b = (&z + &ints(n, 7)).mul(&(&y + &w.pow(2)));
    assert_eq!(gcd(&a, &b), &z + &ints(n, 7));
}

#[test]
fn big_coefficients_and_rational_scaling() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    let c1 = big(n, "123456789012345678901234567890123");
    let c2 = big(n, "-98765432109876543210987654321");
    // f has coefficients far beyond one prime: several primes are combined.
    let f =
        &(&x.mul(&c1) + &y.pow(2).mul(&c2)) + &z.mul(&y).mul(&big(n, "31415926535897932384626"));
    let a = f.mul(&(&x + &y.pow(3))).scale(&Q::new(3.into(), 7.into()));
    let b = f
        .mul(&(&z.pow(2) - &x))
        .scale(&Q::new((-5).into(), 11.into()));
    assert_eq!(gcd(&a, &b), f.primitive());
    // Big coefficients in the cofactors only.
    let f = &x - &y.mul(&z);
    let a = f.mul(&(&x.mul(&c1) + &ints(n, 1)));
    let b = f.mul(&(&y.mul(&c2) - &z));
    assert_eq!(gcd(&a, &b), f);
}

#[test]
fn coprime_inputs_give_one() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    let one = ints(n, 1);
    assert_eq!(gcd(&(&x + &ints(n, 1)), &(&x - &ints(n, 1))), one);
    assert_eq!(gcd(&(&x.mul(&y) + &z), &(&x.mul(&z) + &y)), one);
    // No common variable.
    assert_eq!(gcd(&(&x + &ints(n, 2)), &(&y.pow(2) + &z)), one);
    // Same leading terms, different tails.
    let a = &(&x.pow(3) + &y.mul(&z)) + &ints(n, 1);
    let b = &(&x.pow(3) + &y.mul(&z)) + &ints(n, 2);
    assert_eq!(gcd(&a, &b), one);
}

#[test]
fn monomial_factors_and_constants() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    // x^2 y z (x + z) and x y^3 (x + z)^2: monomial part times the factor.
    let a = x.pow(2).mul(&y).mul(&z).mul(&(&x + &z));
    let b = x.mul(&y.pow(3)).mul(&(&x + &z).pow(2));
    assert_eq!(gcd(&a, &b), x.mul(&y).mul(&(&x + &z)));
    // Pure monomials.
    assert_eq!(gcd(&x.pow(3).mul(&z), &x.mul(&z.pow(4))), x.mul(&z));
    // One input constant: the gcd is 1, whatever the other.
    assert_eq!(gcd(&ints(n, 6), &a), ints(n, 1));
    assert_eq!(
        gcd(&a, &QPoly::constant(n, Q::new(2.into(), 3.into()))),
        ints(n, 1)
    );
    // Zero: the other input, normalised.
    let neg = a.scale(&q(-4));
    assert_eq!(gcd(&QPoly::zero(n), &neg), a.primitive());
    assert_eq!(gcd(&neg, &QPoly::zero(n)), a.primitive());
    // A polynomial with itself and with an associate.
    assert_eq!(gcd(&neg, &a), a.primitive());
}

#[test]
fn unlucky_primes_are_detected() {
    // The modular algorithm's first prime is 2^31 - 1.
    let n = 2;
    let (x, y) = (var(n, 0), var(n, 1));
    let p = ints(n, 2_147_483_647);
    // Modulo p the cofactors x + p and x + 2p both become x: that image's
    // gcd has a larger leading monomial and must be discarded.
    let a = (&x + &y).mul(&(&x + &p));
    let b = (&x + &y).mul(&(&x + &p.scale(&q(2))));
    assert_eq!(gcd(&a, &b), &x + &y);
    // Coprime over Q, not modulo p.
    assert_eq!(gcd(&(&x + &p), &(&x + &p.scale(&q(3)))), ints(n, 1));
    // p divides both leading coefficients: the prime is skipped.
    let f = &x.mul(&p) + &ints(n, 1);
    let a = f.mul(&(&x + &y));
    let b = f.mul(&(&y + &ints(n, 3)));
    assert_eq!(gcd(&a, &b), f);
}

#[test]
fn modular_and_reference_agree_on_a_known_case() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    let f = &(&x.mul(&y) - &z.pow(2)) + &ints(n, 3);
    let a = f.mul(&(&x + &z).pow(2)).mul(&(&y - &ints(n, 1)));
    let b = f.mul(&(&x + &z)).mul(&(&y + &x));
    let expected = f.mul(&(&x + &z)).primitive();
    let b0 = Budget::unlimited();
    assert_eq!(gcd_modular(&a, &b, &b0).unwrap(), Some(expected.clone()));
    assert_eq!(gcd_prs_within(&a, &b, &b0).unwrap(), expected);
}

#[test]
fn medium_random_products() {
    // The shape that once took the reference algorithm over a minute: 4-5
    // variables, a common factor of about ten terms.
    let mut seed = 0x2545_F491_4F6C_DD1D;
    for n in [4, 5] {
        let f = random_poly(n, 10, 3, 9, &mut seed);
        let g = random_poly(n, 12, 4, 9, &mut seed);
        let h = random_poly(n, 6, 3, 9, &mut seed);
        let (a, b) = (f.mul(&g), f.mul(&h));
        let d = gcd(&a, &b);
        // f times gcd(g, h), and random g, h are coprime (checked by the
        // cofactors being coprime).
        let (ca, cb) = (
            contact_lint::algebra::gcd::exact_division(&a, &d).unwrap(),
            contact_lint::algebra::gcd::exact_division(&b, &d).unwrap(),
        );
        assert_eq!(gcd(&ca, &cb), ints(n, 1));
        assert!(divides(&f, &d), "{n} variables");
        assert_eq!(d, f.mul(&gcd(&g, &h)).primitive());
        // The modular algorithm answered by itself (no fallback).
        let split_free = gcd_modular(&a, &b, &Budget::unlimited()).unwrap();
        assert_eq!(split_free.as_ref(), Some(&d));
    }
}

#[test]
fn budgets_stop_the_computation() {
    let mut seed = 7;
    let n = 4;
    let f = random_poly(n, 8, 3, 5, &mut seed);
    let a = f.mul(&random_poly(n, 8, 3, 5, &mut seed));
    let b = f.mul(&random_poly(n, 8, 3, 5, &mut seed));
    let spent = Budget::with_time(Duration::ZERO);
    let err = gcd_within(&a, &b, &spent).unwrap_err();
    assert_eq!(err.limit, Limit::Time(Duration::ZERO));
    let err = gcd_prs_within(&a, &b, &spent).unwrap_err();
    assert_eq!(err.limit, Limit::Time(Duration::ZERO));
    let cancelled = Budget::unlimited().cancelled_by(Arc::new(AtomicBool::new(true)));
    assert_eq!(
        gcd_within(&a, &b, &cancelled).unwrap_err().limit,
        Limit::Cancelled
    );
    // With room to run, the budgeted form is the plain one.
    let roomy = Budget::with_time(Duration::from_secs(600));
    assert_eq!(gcd_within(&a, &b, &roomy).unwrap(), gcd(&a, &b));
}

fn arb_poly(n: usize) -> impl Strategy<Value = QPoly> {
    prop::collection::vec((prop::collection::vec(0u32..3, n), -6i64..7), 1..5)
        .prop_map(move |ts| QPoly::from_terms(n, ts.into_iter().map(|(e, c)| (Monomial(e), q(c)))))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn gcd_of_products_is_the_factor_times_the_cofactor_gcd(
        f in arb_poly(3), g in arb_poly(3), h in arb_poly(3)
    ) {
        prop_assume!(!f.is_zero() && !g.is_zero() && !h.is_zero());
        let (a, b) = (f.mul(&g), f.mul(&h));
        let d = gcd(&a, &b);
        prop_assert_eq!(&d, &f.mul(&gcd(&g, &h)).primitive());
        prop_assert!(divides(&d, &a) && divides(&d, &b));
        // The normal form: integer primitive, positive leading coefficient.
        prop_assert_eq!(&d.primitive(), &d);
    }

    #[test]
    fn modular_agrees_with_the_reference(
        f in arb_poly(4), g in arb_poly(4), h in arb_poly(4)
    ) {
        prop_assume!(!f.is_zero() && !g.is_zero() && !h.is_zero());
        let (a, b) = (f.mul(&g), f.mul(&h));
        let d = gcd_within(&a, &b, &Budget::unlimited()).unwrap();
        // The pseudo-remainder sequence's coefficients can grow without bound
        // (1 case in ~3000 of these ran past 10 s in release): its budget is
        // time, and past it the answer is still checked, by divisibility.
        match gcd_prs_within(&a, &b, &Budget::with_time(Duration::from_secs(5))) {
            Ok(reference) => prop_assert_eq!(d, reference),
            Err(_) => {
                prop_assert!(divides(&d, &a) && divides(&d, &b));
                prop_assert!(divides(&f, &d));
            }
        }
    }
}

#[test]
fn medium_gcds_agree_with_singular() {
    if !singular::available() {
        println!("skipped: Singular is not on PATH");
        return;
    }
    let mut seed = 0x1234_5678_9ABC_DEF1;
    for (n, fterms, deg) in [(3, 8, 3), (4, 10, 3), (5, 10, 2), (6, 8, 2)] {
        let f = random_poly(n, fterms, deg, 50, &mut seed);
        let a = f.mul(&random_poly(n, 12, deg + 1, 50, &mut seed));
        let b = f.mul(&random_poly(n, 8, deg, 50, &mut seed)).mul(&f);
        let names: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
        let show = |p: &QPoly| p.display_with(&names, &MonomialOrder::Lex);
        let script = format!(
            "ring r = 0, ({}), lp;\nshort = 0;\npoly a = {};\npoly b = {};\nprint(gcd(a, b));\nquit;\n",
            names.join(","),
            show(&a),
            show(&b)
        );
        let out = singular::run(&script).expect("Singular ran");
        let body: Vec<&str> = out
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .collect();
        let theirs = parse_system(&format!("vars {}\n{}", names.join(", "), body.join(" ")))
            .expect("Singular's answer reads back")
            .polys[0]
            .primitive();
        // f (and so f's content-free part) divides both: a real test.
        assert!(theirs.total_degree() >= f.primitive().total_degree());
        assert_eq!(gcd(&a, &b), theirs, "{n} variables");
    }
}
