//! Reduced Gröbner bases over Q by multi-modular computation.
//!
//! The inputs are scaled to primitive integer polynomials, and their
//! reduced bases are computed by F4 modulo primes just below 2^31. Primes
//! that divide a leading coefficient of an input are skipped; the images
//! are grouped by their leading monomials and the largest group (a majority
//! vote, which sets aside unlucky primes) is combined by the Chinese
//! remainder theorem and lifted by rational reconstruction. A lift is
//! accepted only when
//!   1. it is stable: its image modulo one further prime, computed in full
//!      (without the trace below), equals that prime's basis, and
//!   2. it is checked exactly over Q: every input reduces to zero by it,
//!      and, for bases of at most `EXACT_CHECK_TERMS` terms, every S-pair
//!      left by the Gebauer–Möller criteria reduces to zero, i.e. it is a
//!      Gröbner basis of an ideal J containing the input ideal I.
//!
//! For small bases (the models' ideals) check 2 proves I ⊆ J = ⟨G⟩ with G
//! a Gröbner basis; for larger ones (katsura-7) the S-pair part is left to
//! agreement on the further prime, as the exact check costs seconds. The
//! reverse inclusion J ⊆ I follows from the leading monomials agreeing with
//! the reduced basis of I mod p (check 1) when the input is homogeneous
//! (Hilbert functions: dim(Q[x]/I)_d ≤ dim(F_p[x]/I_p)_d = dim(Q[x]/J)_d ≤
//! dim(Q[x]/I)_d); for inhomogeneous input it rests on the primes being
//! lucky, which the majority vote and the further prime make all but
//! certain (the guarantee of Singular's `modStd`, too).
//!
//! The first prime records an F4 trace (which rows gave new elements);
//! later primes follow it and skip the rows that reduce to zero. If a
//! confirmation fails while following, the lift restarts untraced.

use super::buchberger::is_groebner_basis_of;
use super::budget::{Budget, Exceeded};
use super::f4::{f4, f4_traced, Trace, TraceMode};
use super::field::{Field, Zp, Q};
use super::gb_pairs::cmp_exps;
use super::monomial::{Monomial, MonomialOrder};
use super::poly::Poly;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::collections::BTreeMap;

/// Primes below 2^31, largest first.
struct Primes {
    next: u32,
}

impl Iterator for Primes {
    type Item = u32;
    fn next(&mut self) -> Option<u32> {
        while self.next > 3 {
            let n = self.next;
            self.next -= 2;
            if is_prime(n) {
                return Some(n);
            }
        }
        None
    }
}

/// Miller–Rabin with bases 2, 7 and 61, exact for every `u32` (trial
/// division up to 2^15.5 cost a quarter of a small analysis).
pub(crate) fn is_prime(n: u32) -> bool {
    if n < 2 {
        return false;
    }
    for p in [2u32, 3, 5, 7, 11, 13, 61] {
        if n == p {
            return true;
        }
        if n.is_multiple_of(p) {
            return false;
        }
    }
    let n64 = u64::from(n);
    let mul = |a: u64, b: u64| a * b % n64;
    let pow = |mut b: u64, mut e: u64| {
        let mut r = 1u64;
        b %= n64;
        while e > 0 {
            if e & 1 == 1 {
                r = mul(r, b);
            }
            b = mul(b, b);
            e >>= 1;
        }
        r
    };
    let d0 = n64 - 1;
    let s = d0.trailing_zeros();
    let d = d0 >> s;
    'witness: for a in [2u64, 7, 61] {
        let mut x = pow(a, d);
        if x == 1 || x == n64 - 1 {
            continue;
        }
        for _ in 1..s {
            x = mul(x, x);
            if x == n64 - 1 {
                continue 'witness;
            }
        }
        return false;
    }
    true
}

/// The image modulo `p` of a primitive integer polynomial.
fn image(f: &Poly<Q>, p: u32) -> Option<Poly<Zp>> {
    f.map_coeffs(|c| Zp::from_rational(c, p))
}

/// A coefficient being lifted: its residue modulo the product of the
/// primes so far, and its rational reconstruction once one was found and
/// every later prime agreed with it.
#[derive(Clone)]
struct Coefficient {
    residue: BigInt,
    rational: Option<BigRational>,
}

/// One basis element as a map from exponent vector to a coefficient.
type Residues = BTreeMap<Vec<u32>, Coefficient>;

/// The CRT accumulation of the images with one set of leading monomials.
struct Lift {
    leads: Vec<Vec<u32>>,
    modulus: BigInt,
    elements: Vec<Residues>,
    primes: usize,
}

impl Lift {
    fn new(basis: &[Poly<Zp>], p: u32, order: &MonomialOrder) -> Self {
        Lift {
            leads: leads_of(basis, order),
            modulus: BigInt::from(p),
            elements: basis
                .iter()
                .map(|g| {
                    g.terms()
                        .iter()
                        .map(|(m, c)| {
                            (
                                m.0.clone(),
                                Coefficient {
                                    residue: BigInt::from(c.value),
                                    rational: None,
                                },
                            )
                        })
                        .collect()
                })
                .collect(),
            primes: 1,
        }
    }

    /// Adds the image modulo `p` (same leading monomials).
    fn add(&mut self, basis: &[Poly<Zp>], p: u32) {
        let pb = BigInt::from(p);
        // x' = x + M * ((v - x) * M^{-1} mod p)
        let m_mod_p = (&self.modulus % &pb).to_u64().expect("small");
        let m_inv = Zp::new(m_mod_p as i64, p)
            .inv()
            .expect("distinct primes")
            .value as u64;
        for (acc, g) in self.elements.iter_mut().zip(basis) {
            let mut values: BTreeMap<&[u32], u32> = g
                .terms()
                .iter()
                .map(|(m, c)| (m.0.as_slice(), c.value))
                .collect();
            for (m, x) in acc.iter_mut() {
                let v = values.remove(m.as_slice()).unwrap_or(0) as u64;
                if let Some(r) = &x.rational {
                    if Zp::from_rational(r, p).map(|z| z.value as u64) != Some(v) {
                        x.rational = None;
                    }
                }
                let xm = (&x.residue % &pb).to_u64().expect("small");
                let t = (v + p as u64 - xm) % p as u64 * m_inv % p as u64;
                if t != 0 {
                    x.residue += &self.modulus * BigInt::from(t);
                }
            }
            // Monomials new in this image had residue 0 so far.
            for (m, v) in values {
                let t = v as u64 * m_inv % p as u64;
                acc.insert(
                    m.to_vec(),
                    Coefficient {
                        residue: &self.modulus * BigInt::from(t),
                        rational: None,
                    },
                );
            }
        }
        self.modulus *= pb;
        self.primes += 1;
    }

    /// Rational reconstruction of every coefficient; `None` if one fails.
    /// Coefficients already reconstructed (and confirmed by every later
    /// prime) are kept, so each is reconstructed about once.
    fn reconstruct(&mut self, nvars: usize) -> Option<Vec<Poly<Q>>> {
        let bound = (&self.modulus / BigInt::from(2)).sqrt();
        for acc in self.elements.iter_mut() {
            for x in acc.values_mut() {
                if x.rational.is_none() {
                    x.rational = Some(if x.residue.is_zero() {
                        BigRational::zero()
                    } else {
                        rational_reconstruction(&x.residue, &self.modulus, &bound)?
                    });
                }
            }
        }
        Some(
            self.elements
                .iter()
                .map(|acc| {
                    Poly::from_terms(
                        nvars,
                        acc.iter().filter_map(|(m, x)| {
                            let r = x.rational.clone().expect("reconstructed");
                            (!Zero::is_zero(&r)).then(|| (Monomial(m.clone()), r))
                        }),
                    )
                })
                .collect(),
        )
    }
}

fn leads_of(basis: &[Poly<Zp>], order: &MonomialOrder) -> Vec<Vec<u32>> {
    basis
        .iter()
        .map(|g| g.leading_term(order).expect("non-zero").0 .0.clone())
        .collect()
}

/// The fraction a/b with |a|, b ≤ bound and a ≡ b·u (mod m), if any (Wang).
pub fn rational_reconstruction(u: &BigInt, m: &BigInt, bound: &BigInt) -> Option<BigRational> {
    let (mut r0, mut r1) = (m.clone(), u.mod_floor(m));
    let (mut t0, mut t1) = (BigInt::zero(), BigInt::one());
    while &r1 > bound {
        let (q, r) = r0.div_rem(&r1);
        r0 = std::mem::replace(&mut r1, r);
        let t = &t0 - &q * &t1;
        t0 = std::mem::replace(&mut t1, t);
    }
    if t1.is_zero() || &t1.abs() > bound || !r1.gcd(&t1).is_one() {
        return None;
    }
    Some(BigRational::new(r1, t1))
}

/// Whether `candidate` reduces modulo `p` to exactly `basis`.
fn agrees_mod(candidate: &[Poly<Q>], basis: &[Poly<Zp>], p: u32) -> bool {
    candidate.len() == basis.len()
        && candidate
            .iter()
            .zip(basis)
            .all(|(c, b)| image(c, p).as_ref() == Some(b))
}

/// The reduced basis of the image modulo one large prime: a forecast of
/// the basis over Q (the same leading monomials for all but finitely many
/// primes), for cheaply filtering candidates that are then decided exactly.
/// `None` when the first primes tried do not reduce every input.
pub fn groebner_mod_prime(
    polys: &[Poly<Q>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Option<Vec<Poly<Zp>>>, Exceeded> {
    let inputs: Vec<&Poly<Q>> = polys.iter().filter(|p| !p.is_zero()).collect();
    for p in (Primes {
        next: (1u32 << 31) - 1,
    })
    .take(4)
    {
        let pb = BigInt::from(p);
        let keeps_leads = inputs.iter().all(|f| {
            let lead = f.leading_term(order).expect("non-zero").1;
            !(lead.numer() % &pb).is_zero()
        });
        let images = inputs
            .iter()
            .map(|f| image(f, p))
            .collect::<Option<Vec<_>>>();
        if let (true, Some(images)) = (keeps_leads, images) {
            return f4(&images, order, budget).map(Some);
        }
    }
    Ok(None)
}

/// Inputs of at most this many terms in all first try Buchberger's
/// algorithm over Q, within `DIRECT_TIME` and `DIRECT_PAIRS`.
const DIRECT_TERMS: usize = 200;
const DIRECT_TIME: std::time::Duration = std::time::Duration::from_millis(2);
const DIRECT_PAIRS: u64 = 500;

/// The reduced Gröbner basis over Q. Small systems (the models' identity
/// and Taylor systems) usually need less time by Buchberger's algorithm
/// over Q than it takes to compute and verify three modular images, and
/// its result is exact outright; where it does not finish quickly, the
/// multi-modular computation takes over. Both give the one reduced basis,
/// so which one answered never shows.
pub fn groebner_q(
    polys: &[Poly<Q>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<Poly<Q>>, Exceeded> {
    match groebner_q_quick(polys, order, budget)? {
        Some(basis) => Ok(basis),
        None => groebner_q_multimodular(polys, order, budget),
    }
}

/// The first step of `groebner_q`: Buchberger's algorithm over Q for a
/// small system, within `DIRECT_TIME` and `DIRECT_PAIRS`; `None` if the
/// system is larger or the step did not finish.
pub fn groebner_q_quick(
    polys: &[Poly<Q>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Option<Vec<Poly<Q>>>, Exceeded> {
    let terms: usize = polys.iter().map(|p| p.len()).sum();
    if terms > DIRECT_TERMS {
        return Ok(None);
    }
    let cap = std::time::Instant::now() + DIRECT_TIME;
    let direct = Budget {
        deadline: Some(budget.deadline.map_or(cap, |d| d.min(cap))),
        max_pairs: budget.max_pairs.min(DIRECT_PAIRS),
        ..budget.clone()
    };
    match super::buchberger::buchberger(polys, order, &direct) {
        Ok(basis) => Ok(Some(basis)),
        // The caller's own limits end the computation; ours only hand it on.
        Err(_) => budget.check().map(|()| None),
    }
}

/// The reduced Gröbner basis over Q by modular images (see the module
/// comment for how the result is checked).
pub fn groebner_q_multimodular(
    polys: &[Poly<Q>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<Poly<Q>>, Exceeded> {
    let inputs: Vec<Poly<Q>> = polys
        .iter()
        .filter(|p| !p.is_zero())
        .map(|p| p.primitive())
        .collect();
    let Some(nvars) = inputs.first().map(|p| p.nvars()) else {
        return Ok(Vec::new());
    };
    let lead_coeffs: Vec<BigInt> = inputs
        .iter()
        .map(|f| f.leading_term(order).expect("non-zero").1.numer().clone())
        .collect();
    let mut groups: Vec<Lift> = Vec::new();
    let mut pending: Option<Vec<Poly<Q>>> = None;
    // The first prime learns which matrix rows matter; later primes follow
    // it, except the confirming ones, which compute in full.
    let mut trace = Trace::default();
    let mut tracing = Tracing::Learn;
    for p in (Primes {
        next: (1u32 << 31) - 1,
    }) {
        budget.check()?;
        let pb = BigInt::from(p);
        if lead_coeffs.iter().any(|c| (c % &pb).is_zero()) {
            continue;
        }
        let Some(images) = inputs
            .iter()
            .map(|f| image(f, p))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let basis = match (&tracing, pending.is_some()) {
            (Tracing::Follow, false) => {
                f4_traced(&images, order, budget, TraceMode::Replay(&trace))?
            }
            (Tracing::Learn, _) => {
                tracing = Tracing::Follow;
                f4_traced(&images, order, budget, TraceMode::Record(&mut trace))?
            }
            _ => f4(&images, order, budget)?,
        };
        // A lift waiting for its confirming prime.
        if let Some(candidate) = pending.take() {
            let agree = agrees_mod(&candidate, &basis, p);
            let ok = agree && verify(&candidate, &inputs, order, budget)?;
            if !ok && tracing == Tracing::Follow {
                // The traced images may share one error: start again from
                // this full computation, without the trace.
                tracing = Tracing::Off;
                groups.clear();
            }
            if ok {
                let mut out = candidate;
                out.sort_by(|a, b| {
                    cmp_exps(
                        order,
                        &a.leading_term(order).unwrap().0 .0,
                        &b.leading_term(order).unwrap().0 .0,
                    )
                });
                return Ok(out);
            }
        }
        let leads = leads_of(&basis, order);
        match groups.iter_mut().position(|g| g.leads == leads) {
            Some(k) => groups[k].add(&basis, p),
            None => groups.push(Lift::new(&basis, p, order)),
        }
        let best = groups
            .iter_mut()
            .max_by_key(|g| g.primes)
            .expect("non-empty");
        if best.leads == leads {
            pending = best.reconstruct(nvars);
        }
    }
    unreachable!("ran out of primes below 2^31")
}

#[derive(PartialEq, Eq)]
enum Tracing {
    Learn,
    Follow,
    Off,
}

/// Bases with at most this many terms get the full exact S-pair check.
pub const EXACT_CHECK_TERMS: usize = 400;

/// The exact part of the acceptance test (see the module comment): every
/// input reduces to zero over Q, and for bases up to `EXACT_CHECK_TERMS`
/// terms every S-pair does too.
fn verify(
    candidate: &[Poly<Q>],
    inputs: &[Poly<Q>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let terms: usize = candidate.iter().map(|g| g.len()).sum();
    if terms <= EXACT_CHECK_TERMS {
        return is_groebner_basis_of(candidate, inputs, order, budget);
    }
    for f in inputs {
        budget.check()?;
        if !super::buchberger::remainder_within(f, candidate, order, budget)?.is_zero() {
            return Ok(false);
        }
    }
    Ok(true)
}

#[cfg(test)]
mod tests {
    use super::is_prime;

    #[test]
    fn miller_rabin_agrees_with_trial_division() {
        let slow = |n: u32| {
            let n = u64::from(n);
            n >= 2 && (2u64..).take_while(|d| d * d <= n).all(|d| n % d != 0)
        };
        // Small numbers, the top of the range the engine draws from, and
        // strong pseudoprimes to some of the bases.
        let cases = (0..20_000u32)
            .chain((1u32 << 31) - 20_000..(1u32 << 31))
            .chain([25_326_001, 3_215_031_751, 4_294_967_291, u32::MAX]);
        for n in cases {
            assert_eq!(is_prime(n), slow(n), "{n}");
        }
    }
}
