//! Greatest common divisors of multivariate polynomials over Q.
//!
//! The fast path is Brown's modular algorithm (`modular_gcd`), whose
//! answer is proven by exact division. The reference algorithm, kept as
//! its fallback and for cross-checks, is recursive: split off the monomial
//! factors, certify coprimality cheaply by a modular image when possible,
//! and otherwise run a primitive pseudo-remainder sequence in a main
//! variable, with contents (gcds of coefficients in the other variables)
//! computed recursively. Its coefficients swell, so it is slow on medium
//! inputs.

use super::budget::{Budget, Exceeded};
use super::field::{Field, Zp, Q};
use super::modular_gcd::gcd_modular;
use super::monomial::Monomial;
use super::poly::QPoly;
use num_traits::One;

/// The gcd of `a` and `b` over Q, normalised to an integer primitive
/// polynomial with positive leading lex coefficient; `gcd(0, 0) = 0`.
pub fn gcd(a: &QPoly, b: &QPoly) -> QPoly {
    gcd_within(a, b, &Budget::unlimited()).expect("an unlimited budget")
}

/// `gcd` within a budget: the modular algorithm, falling back to the
/// pseudo-remainder sequence if it gives up.
pub fn gcd_within(a: &QPoly, b: &QPoly, budget: &Budget) -> Result<QPoly, Exceeded> {
    with_monomials_split(a, b, budget, |a, b, budget| {
        match gcd_modular(a, b, budget)? {
            Some(g) => Ok(g),
            None => gcd_rec(a, b, budget),
        }
    })
}

/// The reference algorithm alone (pseudo-remainder sequences), within a
/// budget; same normalisation as `gcd`.
pub fn gcd_prs_within(a: &QPoly, b: &QPoly, budget: &Budget) -> Result<QPoly, Exceeded> {
    with_monomials_split(a, b, budget, gcd_rec)
}

/// Handles zeros and the monomial factors, which both algorithms would
/// otherwise carry through every step.
fn with_monomials_split(
    a: &QPoly,
    b: &QPoly,
    budget: &Budget,
    rest: impl Fn(&QPoly, &QPoly, &Budget) -> Result<QPoly, Exceeded>,
) -> Result<QPoly, Exceeded> {
    if a.is_zero() {
        return Ok(b.primitive());
    }
    if b.is_zero() {
        return Ok(a.primitive());
    }
    let (ma, a1) = split_monomial(a);
    let (mb, b1) = split_monomial(b);
    let m = ma.gcd(&mb);
    let g = rest(&a1, &b1, budget)?;
    Ok(g.mul_term(&m, &Q::one()).primitive())
}

/// The gcd of several polynomials (zero for none).
pub fn gcd_all<'a>(nvars: usize, polys: impl IntoIterator<Item = &'a QPoly>) -> QPoly {
    let mut g = QPoly::zero(nvars);
    for p in polys {
        g = gcd(&g, p);
        if g.is_constant() && !g.is_zero() {
            break;
        }
    }
    g
}

/// `a / d` if `d` divides `a` exactly (`None` otherwise or if `d` is zero).
pub fn exact_division(a: &QPoly, d: &QPoly) -> Option<QPoly> {
    exact_division_within(a, d, &Budget::unlimited()).expect("an unlimited budget")
}

fn exact_division_within(a: &QPoly, d: &QPoly, budget: &Budget) -> Result<Option<QPoly>, Exceeded> {
    let Some((dm, dc)) = d.terms().first() else {
        return Ok(None);
    };
    let Some(dc_inv) = dc.inv() else {
        return Ok(None);
    };
    let mut r = a.clone();
    let mut quot = QPoly::zero(a.nvars());
    // Terms are sorted by descending lex, so the first is the lex leader.
    while let Some((m, c)) = r.terms().first() {
        budget.check()?;
        let Some(qm) = m.div(dm) else {
            return Ok(None);
        };
        let qc = c * &dc_inv;
        r = r.sub(&d.mul_term(&qm, &qc));
        quot = quot.add(&QPoly::monomial(qm, qc));
    }
    Ok(Some(quot))
}

/// A division the algorithm knows to be exact.
fn divide_known(a: &QPoly, d: &QPoly, budget: &Budget) -> Result<QPoly, Exceeded> {
    Ok(exact_division_within(a, d, budget)?.expect("divides"))
}

/// Whether `d` divides `a` (every polynomial divides zero; zero divides only zero).
pub fn divides(d: &QPoly, a: &QPoly) -> bool {
    if d.is_zero() {
        return a.is_zero();
    }
    exact_division(a, d).is_some()
}

/// Splits off the largest monomial dividing `p`: `p = m * rest`.
fn split_monomial(p: &QPoly) -> (Monomial, QPoly) {
    let mut m: Option<Monomial> = None;
    for (t, _) in p.terms() {
        m = Some(match m {
            None => t.clone(),
            Some(g) => g.gcd(t),
        });
    }
    let m = m.unwrap_or_else(|| Monomial::one(p.nvars()));
    if m.is_one() {
        return (m, p.clone());
    }
    let rest = QPoly::from_terms(
        p.nvars(),
        p.terms()
            .iter()
            .map(|(t, c)| (t.div(&m).expect("divides"), c.clone())),
    );
    (m, rest)
}

fn one(n: usize) -> QPoly {
    QPoly::from_i64(n, 1)
}

fn gcd_rec(a: &QPoly, b: &QPoly, budget: &Budget) -> Result<QPoly, Exceeded> {
    budget.check()?;
    let n = a.nvars();
    if a.is_zero() {
        return Ok(b.primitive());
    }
    if b.is_zero() {
        return Ok(a.primitive());
    }
    if a.is_constant() || b.is_constant() {
        return Ok(one(n));
    }
    let va = a.vars();
    let vb = b.vars();
    let common: Vec<usize> = va.iter().copied().filter(|v| vb.contains(v)).collect();
    if common.is_empty() {
        // A common factor could only use variables both use.
        return Ok(one(n));
    }
    if modular_coprime(a, b, &common) {
        return Ok(one(n));
    }
    // The main variable: a common one of least degree keeps the PRS short.
    let v = *common
        .iter()
        .min_by_key(|&&v| a.degree_in(v).max(b.degree_in(v)))
        .expect("non-empty");
    let ca = content_in(a, v, budget)?;
    let cb = content_in(b, v, budget)?;
    let c = gcd_rec(&ca, &cb, budget)?;
    let pa = divide_known(a, &ca, budget)?;
    let pb = divide_known(b, &cb, budget)?;
    let g = prs_gcd(&pa, &pb, v, budget)?;
    Ok(c.mul(&g).primitive())
}

/// The coefficients of `p` as a polynomial in `v`: entry `k` is the
/// coefficient of `v^k` (a polynomial without `v`).
fn coeffs_in(p: &QPoly, v: usize) -> Vec<QPoly> {
    let d = p.degree_in(v) as usize;
    let mut buckets: Vec<Vec<(Monomial, Q)>> = vec![Vec::new(); d + 1];
    for (m, c) in p.terms() {
        let mut e = m.clone();
        let k = e.0[v] as usize;
        e.0[v] = 0;
        buckets[k].push((e, c.clone()));
    }
    buckets
        .into_iter()
        .map(|t| QPoly::from_terms(p.nvars(), t))
        .collect()
}

fn lead_coeff_in(p: &QPoly, v: usize) -> QPoly {
    let d = p.degree_in(v);
    QPoly::from_terms(
        p.nvars(),
        p.terms().iter().filter(|(m, _)| m.0[v] == d).map(|(m, c)| {
            let mut e = m.clone();
            e.0[v] = 0;
            (e, c.clone())
        }),
    )
}

/// The gcd of the coefficients of `p` in `v`.
fn content_in(p: &QPoly, v: usize, budget: &Budget) -> Result<QPoly, Exceeded> {
    let mut coeffs = coeffs_in(p, v);
    coeffs.retain(|c| !c.is_zero());
    // Small coefficients first: the gcd often becomes 1 quickly.
    coeffs.sort_by_key(|c| c.len());
    let mut g = QPoly::zero(p.nvars());
    for c in &coeffs {
        g = gcd_rec(&g, c, budget)?;
        if g.is_constant() {
            return Ok(one(p.nvars()));
        }
    }
    Ok(g)
}

/// The pseudo-remainder of `f` by `g` in `v`.
fn prem(f: &QPoly, g: &QPoly, v: usize, budget: &Budget) -> Result<QPoly, Exceeded> {
    let n = f.nvars();
    let dg = g.degree_in(v);
    let lg = lead_coeff_in(g, v);
    let mut r = f.clone();
    while !r.is_zero() && r.degree_in(v) >= dg {
        budget.check()?;
        let dr = r.degree_in(v);
        let lr = lead_coeff_in(&r, v);
        let shift = Monomial::var(n, v);
        let mut e = shift.clone();
        e.0[v] = dr - dg;
        r = lg.mul(&r).sub(&lr.mul(&g.mul_term(&e, &Q::one())));
    }
    Ok(r)
}

/// The gcd of two polynomials primitive in `v` (both of positive degree in
/// `v`), by the primitive pseudo-remainder sequence.
fn prs_gcd(a: &QPoly, b: &QPoly, v: usize, budget: &Budget) -> Result<QPoly, Exceeded> {
    let n = a.nvars();
    let (mut f, mut g) = if a.degree_in(v) >= b.degree_in(v) {
        (a.clone(), b.clone())
    } else {
        (b.clone(), a.clone())
    };
    loop {
        budget.check()?;
        let r = prem(&f, &g, v, budget)?;
        if r.is_zero() {
            return Ok(g.primitive());
        }
        if r.degree_in(v) == 0 {
            return Ok(one(n));
        }
        let c = content_in(&r, v, budget)?;
        let r = divide_known(&r, &c, budget)?.primitive();
        f = g;
        g = r;
    }
}

/// The Mersenne prime 2^31 - 1: large enough that a random evaluation
/// rarely hits a leading coefficient.
const PRIME: u32 = 2_147_483_647;

/// A cheap certificate that `gcd(a, b)` is constant: for each common
/// variable, an image modulo a prime with the other variables evaluated
/// keeps both leading degrees and has a constant gcd. `false` means unknown.
fn modular_coprime(a: &QPoly, b: &QPoly, common: &[usize]) -> bool {
    let n = a.nvars();
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        Zp::new((seed % (PRIME as u64 - 2)) as i64 + 1, PRIME)
    };
    'vars: for &v in common {
        for _attempt in 0..2 {
            let point: Vec<Zp> = (0..n).map(|_| next()).collect();
            let (Some(ia), Some(ib)) = (image(a, v, &point), image(b, v, &point)) else {
                return false;
            };
            if ia.len() != a.degree_in(v) as usize + 1 || ib.len() != b.degree_in(v) as usize + 1 {
                continue; // a leading coefficient vanished: try another point
            }
            if zp_gcd_degree(ia, ib) == 0 {
                continue 'vars;
            }
            return false;
        }
        return false;
    }
    true
}

/// `p` modulo `PRIME` with every variable but `v` evaluated at `point`:
/// dense coefficients in `v`, trimmed. `None` if a denominator vanishes.
fn image(p: &QPoly, v: usize, point: &[Zp]) -> Option<Vec<Zp>> {
    let zero = Zp::new(0, PRIME);
    let mut out = vec![zero; p.degree_in(v) as usize + 1];
    for (m, c) in p.terms() {
        let mut t = Zp::from_rational(c, PRIME)?;
        for (i, &e) in m.0.iter().enumerate() {
            if i != v && e > 0 {
                t = t.mul(&point[i].pow(e as u64));
            }
        }
        let k = m.0[v] as usize;
        out[k] = out[k].add(&t);
    }
    trim(&mut out);
    Some(out)
}

fn trim(p: &mut Vec<Zp>) {
    while p.last().is_some_and(|c| c.is_zero()) {
        p.pop();
    }
}

/// Degree of the gcd of two dense polynomials over Z/p (both non-zero).
fn zp_gcd_degree(mut a: Vec<Zp>, mut b: Vec<Zp>) -> usize {
    while !b.is_empty() {
        // a mod b
        let db = b.len() - 1;
        let inv = b[db].inv().expect("trimmed");
        while a.len() > db && !a.is_empty() {
            let k = a.len() - 1;
            let c = a[k].mul(&inv);
            for j in 0..=db {
                let t = c.mul(&b[j]);
                a[k - db + j] = a[k - db + j].sub(&t);
            }
            trim(&mut a);
        }
        std::mem::swap(&mut a, &mut b);
    }
    a.len().saturating_sub(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::q;
    use proptest::prelude::*;

    fn v(i: usize) -> QPoly {
        QPoly::q_var(3, i)
    }
    fn c(k: i64) -> QPoly {
        QPoly::from_i64(3, k)
    }

    #[test]
    fn known_gcds() {
        let (x, y, z) = (v(0), v(1), v(2));
        // (x + y)(x - z) and (x + y)(y + 1)
        let f = &x + &y;
        let a = f.mul(&(&x - &z));
        let b = f.mul(&(&y + &c(1)));
        assert_eq!(gcd(&a, &b), f);
        // x^2 y and x y^3 z: monomial part
        let a = x.pow(2).mul(&y);
        let b = x.mul(&y.pow(3)).mul(&z);
        assert_eq!(gcd(&a, &b), x.mul(&y));
        // rational scaling and sign normalisation
        let a = f
            .scale(&crate::algebra::field::qq(-3, 7))
            .mul(&(&x.pow(2) + &c(1)));
        let b = f.mul(&(&z.pow(2) - &c(2)));
        assert_eq!(gcd(&a, &b), f);
        assert_eq!(gcd(&(&x + &c(1)), &(&x - &c(1))), c(1));
        assert_eq!(gcd(&QPoly::zero(3), &a), a.primitive());
        // x^2 - y^2 and x^3 - y^3 share x - y
        let a = &x.pow(2) - &y.pow(2);
        let b = &x.pow(3) - &y.pow(3);
        assert_eq!(gcd(&a, &b), &x - &y);
        // a factor in x only, content in y
        let a = (&x + &c(2)).mul(&(&y + &c(3))).mul(&(&y - &x));
        let b = (&x + &c(2)).mul(&(&y + &c(3))).mul(&(&y + &z));
        assert_eq!(gcd(&a, &b), (&x + &c(2)).mul(&(&y + &c(3))));
        assert!(divides(&(&x + &c(2)), &a));
        assert!(!divides(&(&x + &c(5)), &a));
        let _ = q(0);
    }

    fn arb_poly() -> impl Strategy<Value = QPoly> {
        prop::collection::vec(((0u32..3, 0u32..3, 0u32..2), -4i64..5), 1..4).prop_map(|ts| {
            QPoly::from_terms(
                3,
                ts.into_iter()
                    .map(|((a, b, cc), k)| (Monomial(vec![a, b, cc]), q(k))),
            )
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn gcd_of_products(a in arb_poly(), b in arb_poly(), f in arb_poly()) {
            prop_assume!(!a.is_zero() && !b.is_zero() && !f.is_zero());
            let g = gcd(&a.mul(&f), &b.mul(&f));
            let expected = gcd(&a, &b).mul(&f).primitive();
            prop_assert_eq!(&g, &expected);
            prop_assert!(divides(&g, &a.mul(&f)));
            prop_assert!(divides(&g, &b.mul(&f)));
        }
    }
}
