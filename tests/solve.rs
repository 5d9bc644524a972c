//! Known answers for the solving layer: real roots, ideal operations and
//! exact real solutions, cross-checked against Singular when installed.

use contact_lint::algebra::field::{q, qq, Q};
use contact_lint::algebra::gcd::gcd;
use contact_lint::algebra::groebner::groebner_basis;
use contact_lint::algebra::ideal::{
    count_distinct_solutions, count_solutions_with_multiplicity, dimension, eliminant, eliminate,
    in_radical, saturate,
};
use contact_lint::algebra::real_roots::{count_roots_in, isolate_real_roots, real_roots, refine};
use contact_lint::algebra::solve::{has_real_point, real_solutions, SignCondition};
use contact_lint::algebra::univariate::UPoly;
use contact_lint::algebra::{Budget, MonomialOrder, QPoly};
use std::process::Command;

fn budget() -> Budget {
    Budget::unlimited()
}

fn var(n: usize, i: usize) -> QPoly {
    QPoly::q_var(n, i)
}

fn cst(n: usize, c: Q) -> QPoly {
    QPoly::constant(n, c)
}

fn ints(n: usize, k: i64) -> QPoly {
    QPoly::from_i64(n, k)
}

// ---------------------------------------------------------------- roots

#[test]
fn wilkinson_roots_are_found_exactly() {
    let roots: Vec<Q> = (1..=10).map(q).collect();
    let p = UPoly::from_roots(&roots);
    let b = budget();
    let mut found = real_roots(&p, &b).unwrap();
    assert_eq!(found.len(), 10);
    for (k, r) in found.iter_mut().enumerate() {
        assert!(r.settle_rational(&b).unwrap());
        assert_eq!(r.as_rational(), Some(&q(k as i64 + 1)));
    }
}

#[test]
fn square_root_of_two_and_no_real_roots() {
    let p = UPoly::from_i64s(&[-2, 0, 1]);
    let iv = isolate_real_roots(&p);
    assert_eq!(iv.len(), 2);
    let fine = refine(&p, &iv[1], &qq(1, 1_000_000));
    assert!(&fine.lo * &fine.lo < q(2) && q(2) < &fine.hi * &fine.hi);
    assert!(fine.width() < qq(1, 1_000_000) && fine.lo > qq(1_414_213, 1_000_000));
    assert!(isolate_real_roots(&UPoly::from_i64s(&[1, 0, 0, 0, 1])).is_empty());
    let mut r = real_roots(&p, &budget()).unwrap();
    assert!(!r[1].settle_rational(&budget()).unwrap());
}

#[test]
fn chebyshev_polynomials_have_all_roots_in_the_unit_interval() {
    let b = budget();
    let (mut prev, mut cur) = (UPoly::one(), UPoly::x());
    for n in 1..=16usize {
        assert_eq!(isolate_real_roots(&cur).len(), n, "T_{n}");
        assert_eq!(count_roots_in(&cur, &q(-1), &q(1), &b).unwrap(), n);
        // cos((2k - 1) pi / 2n) >= 0 for k <= ceil(n / 2).
        assert_eq!(
            count_roots_in(&cur, &q(0), &q(1), &b).unwrap(),
            n.div_ceil(2)
        );
        let next = UPoly::from_i64s(&[0, 2]).mul(&cur).sub(&prev);
        prev = cur;
        cur = next;
    }
}

#[test]
fn mignotte_close_roots_are_separated() {
    // x^n - 2(100x - 1)^2 has two roots within 1e-10 of 1/100.
    let b = budget();
    let square = UPoly::from_i64s(&[-1, 100]).pow(2).scale(&q(2));
    for (n, real) in [(7usize, 3usize), (8, 4)] {
        let mut coeffs = vec![q(0); n + 1];
        coeffs[n] = q(1);
        let p = UPoly::from_coeffs(coeffs).sub(&square);
        assert_eq!(isolate_real_roots(&p).len(), real, "degree {n}");
        let near = count_roots_in(&p, &qq(99_999, 10_000_000), &qq(100_001, 10_000_000), &b);
        assert_eq!(near.unwrap(), 2, "degree {n}");
    }
}

#[test]
fn sign_of_a_polynomial_at_roots() {
    let b = budget();
    let g = UPoly::from_i64s(&[-2, 0, 1]); // x^2 - 2
                                           // x^4 - 4x^2 + 2: roots ±sqrt(2 ± sqrt 2), where x^2 - 2 = ±sqrt 2.
    let p = UPoly::from_i64s(&[2, 0, -4, 0, 1]);
    let signs: Vec<i8> = real_roots(&p, &b)
        .unwrap()
        .iter_mut()
        .map(|r| r.sign_of(&g, &b).unwrap())
        .collect();
    assert_eq!(signs, vec![1, -1, -1, 1]);
    // (x^2 - 2)^2 (x - 5): x^2 - 2 vanishes at the double roots.
    let p = g.pow(2).mul(&UPoly::from_i64s(&[-5, 1]));
    let signs: Vec<i8> = real_roots(&p, &b)
        .unwrap()
        .iter_mut()
        .map(|r| r.sign_of(&g, &b).unwrap())
        .collect();
    assert_eq!(signs, vec![0, 0, 1]);
}

// ---------------------------------------------------------------- gcd

#[test]
fn multivariate_gcd_of_products() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    let f = &(&x.mul(&y) - &z.pow(2)) + &ints(n, 3);
    let a = f.mul(&(&x + &z).pow(2)).mul(&(&y - &ints(n, 1)));
    let b = f.mul(&(&x + &z)).mul(&(&y + &x));
    assert_eq!(gcd(&a, &b), f.mul(&(&x + &z)).primitive());
}

// ---------------------------------------------------------------- ideals

#[test]
fn dimension_of_the_coordinate_axes() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    let g = MonomialOrder::Grevlex;
    let gb = groebner_basis(&[x.mul(&y), y.mul(&z), z.mul(&x)], &g, &budget()).unwrap();
    let (d, s) = dimension(&gb, n, &g);
    assert_eq!(d, 1);
    assert_eq!(s.unwrap().len(), 1);
    // A hypersurface in 3-space.
    let gb = groebner_basis(&[&x.pow(2) + &y.mul(&z)], &g, &budget()).unwrap();
    assert_eq!(dimension(&gb, n, &g), (2, Some(vec![1, 2])));
}

#[test]
fn saturation_removes_a_component() {
    let n = 2;
    let (x, y) = (var(n, 0), var(n, 1));
    let b = budget();
    assert_eq!(saturate(&[x.mul(&y)], &y, &b).unwrap(), vec![x.clone()]);
    // (x(x - 1), x y): the line x = 0 and the point (1, 0); away from x = 0
    // only the point is left.
    let sat = saturate(&[x.mul(&(&x - &ints(n, 1))), x.mul(&y)], &x, &b).unwrap();
    assert_eq!(sat, vec![y.clone(), &x - &ints(n, 1)]);
    assert!(in_radical(&[x.pow(3), y.clone()], &(&x + &y), &b).unwrap());
}

#[test]
fn elimination_and_eliminants() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    let b = budget();
    // Parametrised circle-like curve: x = t^2, y = t^3 with t = z: y^2 = x^3.
    let el = eliminate(&[&x - &z.pow(2), &y - &z.pow(3)], &[0, 1], &b).unwrap();
    assert_eq!(el, vec![&x.pow(3) - &y.pow(2)]);
    // x + y + z = 0, xy + yz + zx = 0, xyz = 1: the cube roots of -1... each
    // coordinate satisfies t^3 = 1 (roots of t^3 - 0 t^2 + 0 t - 1).
    let sys = [
        &(&x + &y) + &z,
        &(&x.mul(&y) + &y.mul(&z)) + &z.mul(&x),
        &x.mul(&y).mul(&z) - &ints(n, 1),
    ];
    assert_eq!(
        eliminant(&sys, 2, &b).unwrap(),
        UPoly::from_i64s(&[-1, 0, 0, 1])
    );
    assert_eq!(count_distinct_solutions(&sys, &b).unwrap(), 6);
    let s = real_solutions(&sys, &b).unwrap();
    assert_eq!((s.points.len(), s.complex_count), (0, 6));
}

fn katsura(n: usize) -> Vec<QPoly> {
    // Variables u_0..u_n, u_{-l} = u_l, u_l = 0 for |l| > n.
    let nv = n + 1;
    let u = |l: i64| -> QPoly {
        let l = l.unsigned_abs() as usize;
        if l <= n {
            var(nv, l)
        } else {
            QPoly::zero(nv)
        }
    };
    let ni = n as i64;
    let mut polys = Vec::new();
    let mut s = ints(nv, -1);
    for l in -ni..=ni {
        s = s.add(&u(l));
    }
    polys.push(s);
    for m in 0..ni {
        let mut s = u(m).neg();
        for l in -ni..=ni {
            s = s.add(&u(l).mul(&u(m - l)));
        }
        polys.push(s);
    }
    polys
}

#[test]
fn katsura_4_counts() {
    let sys = katsura(4);
    let b = budget();
    let gb = groebner_basis(&sys, &MonomialOrder::Grevlex, &b).unwrap();
    assert_eq!(
        count_solutions_with_multiplicity(&gb, 5, &MonomialOrder::Grevlex, &b).unwrap(),
        Some(16)
    );
    assert_eq!(count_distinct_solutions(&sys, &b).unwrap(), 16);
    let s = real_solutions(&sys, &b).unwrap();
    assert_eq!(s.complex_count, 16);
    // Every real solution satisfies the system exactly.
    for p in &s.points {
        for f in &sys {
            assert_eq!(p.sign_of(f, &b).unwrap(), 0);
        }
    }
    // Singular (Sturm sequences on an eliminant) finds 12 real solutions.
    assert_eq!(s.points.len(), 12);
    if let Some(k) = singular_real_count(&sys, 16) {
        assert_eq!(k, 12);
    }
}

#[test]
fn katsura_5_has_32_solutions() {
    let sys = katsura(5);
    let b = budget();
    let gb = groebner_basis(&sys, &MonomialOrder::Grevlex, &b).unwrap();
    assert_eq!(
        count_solutions_with_multiplicity(&gb, 6, &MonomialOrder::Grevlex, &b).unwrap(),
        Some(32)
    );
    if let Some(k) = singular_vdim(&sys) {
        assert_eq!(k, 32);
    }
}

// ---------------------------------------------------------------- solving

#[test]
fn circle_and_cusp_mixed_real_and_complex() {
    // x^2 + y^2 = 1, x^2 = y^3: y^3 + y^2 - 1 has one real root (y > 0), two
    // values of x each: 2 real and 4 non-real solutions.
    let n = 2;
    let (x, y) = (var(n, 0), var(n, 1));
    let b = budget();
    let sys = [
        &(&x.pow(2) + &y.pow(2)) - &ints(n, 1),
        &x.pow(2) - &y.pow(3),
    ];
    let s = real_solutions(&sys, &b).unwrap();
    assert_eq!(s.points.len(), 2);
    assert_eq!(s.complex_count, 6);
    assert_eq!(s.nonreal_count(), 4);
    assert_eq!(s.distinct_values(0), 2);
    assert_eq!(s.distinct_values(1), 1);
    assert!(s.points.iter().all(|p| p.sign(1) == 1));
    assert_eq!(
        s.filter_coordinate(0, SignCondition::Positive).points.len(),
        1
    );
    if let Some(k) = singular_vdim(&sys) {
        assert_eq!(k, 6);
    }
}

/// The paper's contact state 1 at q = (3/5, 4/5, 2, -1, 7/3) with
/// cos u10 = 5/13, sin u10 = 12/13, u20 = 1/2: the Taylor coefficients
/// a00, a10, a11, a20 of p equal those of q, p1^2 + p2^2 = 1, z p2 = 1.
fn contact_state_1() -> Vec<QPoly> {
    let n = 6;
    let p: Vec<QPoly> = (0..5).map(|i| var(n, i)).collect();
    let z = var(n, 5);
    let (cu, su, u20) = (qq(5, 13), qq(12, 13), qq(1, 2));
    let qv = [qq(3, 5), qq(4, 5), q(2), q(-1), qq(7, 3)];
    // Numerators over the common denominator p2.
    let numerators = |p: &[QPoly]| -> Vec<QPoly> {
        let a = &p[0].mul(&p[2]) + &p[1].mul(&p[3]); // p1 p3 + p2 p4
        let s = &p[1].mul(&p[2]) - &p[0].mul(&p[3]); // p2 p3 - p1 p4
        vec![
            p[4].sub(&a.scale(&cu))
                .sub(&s.scale(&su))
                .sub(&p[0].scale(&u20)),
            s.scale(&cu).neg().add(&a.scale(&su)),
            p[0].neg(),
            a.scale(&cu).add(&s.scale(&su)),
        ]
    };
    let at_q: Vec<QPoly> = qv.iter().map(|c| cst(n, c.clone())).collect();
    let values: Vec<Q> = numerators(&at_q)
        .iter()
        .map(|v| v.constant_term().cloned().unwrap_or_else(|| q(0)) / &qv[1])
        .collect();
    let mut sys: Vec<QPoly> = numerators(&p)
        .into_iter()
        .zip(values)
        .map(|(num, a)| num.sub(&p[1].scale(&a)))
        .collect();
    sys.push(&(&p[0].pow(2) + &p[1].pow(2)) - &ints(n, 1));
    sys.push(&z.mul(&p[1]) - &ints(n, 1));
    sys
}

#[test]
fn contact_state_1_has_two_real_solutions() {
    let sys = contact_state_1();
    let b = budget();
    let names: Vec<String> = ["p1", "p2", "p3", "p4", "p5", "z"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    eprintln!("start {:?}", std::time::Instant::now());
    let gb = groebner_basis(&sys, &MonomialOrder::Grevlex, &b).unwrap();
    eprintln!("gb {:?}", std::time::Instant::now());
    let mut shown: Vec<String> = gb
        .iter()
        .map(|g| g.primitive().display_with(&names, &MonomialOrder::Grevlex))
        .collect();
    shown.sort();
    let mut expected = vec![
        "16*z^2 - 25",
        "25*p1 - 12*z",
        "25*p2 - 16*z",
        "p3 - 2",
        "p4 + 1",
        "15*p5 - 28*z",
    ];
    expected.sort();
    assert_eq!(shown, expected);

    let s = real_solutions(&sys, &b).unwrap();
    eprintln!("solved {:?}", std::time::Instant::now());
    assert_eq!(s.points.len(), 2);
    assert_eq!(s.complex_count, 2);
    assert_eq!(s.distinct_values(0), 2);
    assert_eq!(s.distinct_values(2), 1);
    let p1: Vec<Q> = s
        .points
        .iter()
        .map(|p| p.rational(0).unwrap().clone())
        .collect();
    let mut sorted = p1.clone();
    sorted.sort();
    assert_eq!(sorted, vec![qq(-3, 5), qq(3, 5)]);
    let positive = s.filter_coordinate(0, SignCondition::Positive);
    assert_eq!(positive.points.len(), 1);
    let only = &positive.points[0];
    let values: Vec<Q> = (0..6).map(|i| only.rational(i).unwrap().clone()).collect();
    assert_eq!(
        values,
        vec![qq(3, 5), qq(4, 5), q(2), q(-1), qq(7, 3), qq(5, 4)]
    );
    // The same filter through a polynomial sign condition.
    let p1_poly = var(6, 0);
    assert_eq!(
        s.filter_poly(&p1_poly, SignCondition::Positive, &b)
            .unwrap()
            .points
            .len(),
        1
    );
    assert_eq!(has_real_point(&sys, &b).unwrap(), Some(true));
}

#[test]
fn real_point_on_a_positive_dimensional_variety() {
    let n = 3;
    let (x, y, z) = (var(n, 0), var(n, 1), var(n, 2));
    let b = budget();
    // A sphere: real points exist.
    let sphere = &(&(&x.pow(2) + &y.pow(2)) + &z.pow(2)) - &ints(n, 4);
    assert_eq!(has_real_point(&[sphere], &b).unwrap(), Some(true));
    // x^2 + y^2 + 1 = 0 together with anything in z: provably none.
    let none = &(&x.pow(2) + &y.pow(2)) + &ints(n, 1);
    assert_eq!(has_real_point(&[none, &z - &x], &b).unwrap(), Some(false));
}

// ---------------------------------------------------------------- Singular

/// Writes a Singular ring (variables x0..x(n-1) and T) and the ideal.
fn singular_ideal(sys: &[QPoly]) -> String {
    let n = sys[0].nvars();
    let names: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
    let gens: Vec<String> = sys
        .iter()
        .map(|p| p.display_with(&names, &MonomialOrder::Grevlex))
        .collect();
    format!(
        "ring r = 0, ({}, T), dp;\noption(redSB);\nideal i = {};\n",
        names.join(","),
        gens.join(",\n  ")
    )
}

fn run_singular(script: &str) -> Option<String> {
    let out = Command::new("Singular")
        .arg("-q")
        .arg("-c")
        .arg(script)
        .output();
    match out {
        Ok(o) if o.status.success() => Some(String::from_utf8_lossy(&o.stdout).into_owned()),
        _ => {
            eprintln!("Singular is not installed: skipping the cross-check");
            None
        }
    }
}

fn singular_vdim(sys: &[QPoly]) -> Option<usize> {
    let script = format!(
        "{}ideal j = std(i + ideal(T));\nvdim(j);\nquit;\n",
        singular_ideal(sys)
    );
    run_singular(&script)?.trim().parse().ok()
}

/// Real solutions counted by Singular: distinct real roots (Sturm,
/// `rootsur.lib`) of the eliminant of a linear form, which separates the
/// solutions when the eliminant has as many distinct roots as there are.
fn singular_real_count(sys: &[QPoly], distinct_solutions: usize) -> Option<usize> {
    let n = sys[0].nvars();
    let t: Vec<String> = (0..n)
        .map(|i| format!("{}*x{i}", i * i + 2 * i + 1))
        .collect();
    let elim: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
    let script = format!(
        "{}ideal e = eliminate(i + ideal(T - ({})), {});\nLIB \"rootsur.lib\";\n\
         ring s = 0, (T), dp;\npoly f = imap(r, e)[1];\nnrroots(f);\n\
         deg(f / gcd(f, diff(f, T)));\nquit;\n",
        singular_ideal(sys),
        t.join(" + "),
        elim.join("*")
    );
    let out = run_singular(&script)?;
    let nums: Vec<usize> = out
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    match nums[..] {
        [real, distinct] if distinct == distinct_solutions => Some(real),
        _ => None,
    }
}
