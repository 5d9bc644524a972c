//! Brown's dense modular gcd of multivariate polynomials over Q.
//!
//! The inputs are scaled to primitive integer polynomials. Modulo each
//! prime p (just below 2^31) the gcd is computed recursively: the last
//! variable is evaluated at points of Z/p, the gcds of the images (one
//! variable fewer) are normalised to the image of a known multiple of the
//! true leading coefficient and interpolated back; the base case is the
//! univariate Euclidean algorithm. Images modulo several primes are
//! combined by the Chinese remainder theorem into integer coefficients in
//! the symmetric range.
//!
//! Interpolation stops early once a further point fits the interpolant,
//! and each new integer lift is tried as a candidate at once, so inputs
//! with small gcds and coefficients cost one prime and few points.
//!
//! Unlucky primes and points are told apart by degrees: as long as the
//! normalising leading coefficient does not vanish, an image gcd is a
//! multiple of the image of the true gcd, so its leading lex monomial is
//! never smaller than the true one, and strictly larger exactly when the
//! image is unlucky. Images with a larger leading monomial are dropped and
//! a smaller one restarts the collection. A constant image proves
//! coprimality. Any other candidate is accepted only once it divides both
//! inputs exactly over Z and its degree in every variable reaches a proven
//! upper bound for the gcd's (from univariate images): a common divisor
//! of full degree is the gcd. So early termination and the degree
//! heuristics can cost time, never correctness. `None` means the algorithm
//! gave up (never seen in practice); the caller then uses the reference
//! algorithm.

use super::budget::{Budget, Exceeded};
use super::field::Q;
use super::modular::is_prime;
use super::monomial::Monomial;
use super::poly::QPoly;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::collections::btree_map::Entry;
use std::collections::BTreeMap;

/// An exponent vector over the variables that occur (compacted).
type Exps = Vec<u32>;

/// A sparse polynomial over Z/p: terms in descending lex order of their
/// exponents, no zero coefficients.
#[derive(Clone, Debug, PartialEq, Eq)]
struct ModPoly {
    terms: Vec<(Exps, u64)>,
}

/// A polynomial viewed in its last variable: for each exponent prefix (the
/// other variables, descending lex) its coefficient, a dense univariate
/// polynomial in the last variable (index = degree, no trailing zeros).
type Grouped = Vec<(Exps, Vec<u64>)>;

/// Arithmetic modulo a prime below 2^31 (products fit in a u64).
#[derive(Clone, Copy)]
struct Fp {
    p: u64,
}

impl Fp {
    fn add(self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }
    fn sub(self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }
    fn mul(self, a: u64, b: u64) -> u64 {
        a * b % self.p
    }
    /// The inverse of a non-zero element (extended Euclid).
    fn inv(self, a: u64) -> u64 {
        debug_assert!(a != 0);
        let (mut r0, mut r1) = (a as i64, self.p as i64);
        let (mut s0, mut s1) = (1i64, 0i64);
        while r1 != 0 {
            let q = r0 / r1;
            (r0, r1) = (r1, r0 - q * r1);
            (s0, s1) = (s1, s0 - q * s1);
        }
        s0.rem_euclid(self.p as i64) as u64
    }
    fn pow(self, mut b: u64, mut e: u32) -> u64 {
        let mut acc = 1;
        while e > 0 {
            if e & 1 == 1 {
                acc = self.mul(acc, b);
            }
            b = self.mul(b, b);
            e >>= 1;
        }
        acc
    }
    fn reduce(self, c: &BigInt) -> u64 {
        c.mod_floor(&BigInt::from(self.p))
            .to_u64()
            .expect("reduced below p")
    }
}

/// A xorshift generator for evaluation points: deterministic, so results
/// and timings are reproducible.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: u64) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0 % n
    }
}

// ------------------------------------------------ dense univariates mod p

fn trim(v: &mut Vec<u64>) {
    while v.last() == Some(&0) {
        v.pop();
    }
}

fn ueval(f: Fp, u: &[u64], x: u64) -> u64 {
    u.iter().rev().fold(0, |acc, &c| f.add(f.mul(acc, x), c))
}

fn umonic(f: Fp, mut u: Vec<u64>) -> Vec<u64> {
    if let Some(&l) = u.last() {
        if l != 1 {
            let i = f.inv(l);
            for c in &mut u {
                *c = f.mul(*c, i);
            }
        }
    }
    u
}

/// `a` reduced modulo `b` (non-zero) in place; returns the quotient.
fn udivrem(f: Fp, a: &mut Vec<u64>, b: &[u64]) -> Vec<u64> {
    let db = b.len() - 1;
    let inv = f.inv(b[db]);
    if a.len() <= db {
        return Vec::new();
    }
    let mut quot = vec![0; a.len() - db];
    while a.len() > db {
        let k = a.len() - 1;
        let c = f.mul(a[k], inv);
        quot[k - db] = c;
        if c != 0 {
            for (j, &bj) in b.iter().enumerate() {
                a[k - db + j] = f.sub(a[k - db + j], f.mul(c, bj));
            }
        }
        a.pop();
    }
    trim(a);
    quot
}

/// The monic gcd (zero only if both are zero).
fn ugcd(f: Fp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let (mut a, mut b) = (a.to_vec(), b.to_vec());
    while !b.is_empty() {
        udivrem(f, &mut a, &b);
        std::mem::swap(&mut a, &mut b);
    }
    umonic(f, a)
}

fn umul(f: Fp, a: &[u64], b: &[u64]) -> Vec<u64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] = f.add(out[i + j], f.mul(x, y));
        }
    }
    out
}

// ------------------------------------------- polynomials by last variable

fn split_last(p: &ModPoly) -> Grouped {
    let mut out: Grouped = Vec::new();
    for (e, c) in &p.terms {
        let (prefix, last) = e.split_at(e.len() - 1);
        let d = last[0] as usize;
        match out.last_mut() {
            Some((q, u)) if q.as_slice() == prefix => u[d] = *c,
            _ => {
                // The first term of a group has the largest last exponent.
                let mut u = vec![0; d + 1];
                u[d] = *c;
                out.push((prefix.to_vec(), u));
            }
        }
    }
    out
}

fn join_last(g: &Grouped) -> ModPoly {
    let mut terms = Vec::new();
    for (prefix, u) in g {
        for (d, &c) in u.iter().enumerate().rev() {
            if c != 0 {
                let mut e = prefix.clone();
                e.push(d as u32);
                terms.push((e, c));
            }
        }
    }
    ModPoly { terms }
}

/// The gcd of the coefficients in the last variable.
fn content(f: Fp, g: &Grouped) -> Vec<u64> {
    let mut c: Vec<u64> = Vec::new();
    for (_, u) in g {
        c = ugcd(f, &c, u);
        if c.len() == 1 {
            break;
        }
    }
    c
}

fn div_content(f: Fp, g: Grouped, c: &[u64]) -> Grouped {
    if c.len() == 1 {
        return g;
    }
    g.into_iter()
        .map(|(e, mut u)| {
            let q = udivrem(f, &mut u, c);
            debug_assert!(u.is_empty(), "the content divides");
            (e, q)
        })
        .collect()
}

fn eval_last(f: Fp, g: &Grouped, x: u64) -> ModPoly {
    ModPoly {
        terms: g
            .iter()
            .filter_map(|(e, u)| {
                let v = ueval(f, u, x);
                (v != 0).then(|| (e.clone(), v))
            })
            .collect(),
    }
}

fn constant_poly(k: usize, c: &[u64]) -> ModPoly {
    join_last(&vec![(vec![0; k - 1], c.to_vec())])
}

fn is_constant(p: &ModPoly) -> bool {
    p.terms.len() == 1 && p.terms[0].0.iter().all(|&e| e == 0)
}

/// Degree of the gcd in the last variable of the two polynomials with the
/// other variables evaluated at a random point, when that point keeps both
/// degrees (then it bounds the true gcd's degree from above).
fn last_degree_bound(f: Fp, a: &Grouped, b: &Grouped, k: usize, rng: &mut Rng) -> Option<usize> {
    let point: Vec<u64> = (0..k - 1).map(|_| rng.below(f.p)).collect();
    let image = |g: &Grouped| {
        let deg = g.iter().map(|(_, u)| u.len()).max().unwrap_or(0);
        let mut out = vec![0; deg];
        for (e, u) in g {
            let mut w = 1;
            for (&x, &d) in point.iter().zip(e) {
                for _ in 0..d {
                    w = f.mul(w, x);
                }
            }
            for (o, &c) in out.iter_mut().zip(u) {
                *o = f.add(*o, f.mul(w, c));
            }
        }
        let kept = out.last().is_some_and(|&c| c != 0);
        kept.then_some(out)
    };
    let (ia, ib) = (image(a)?, image(b)?);
    Some(ugcd(f, &ia, &ib).len() - 1)
}

/// Newton interpolation, one point at a time. `h` interpolates the images
/// at the points so far and `q` is the product of `(y - x_i)` over them;
/// adds `image` (a polynomial in the first k-1 variables) at the new point
/// `x`. Returns whether `h` changed: if not, it already agreed at `x`.
fn newton_step(f: Fp, h: &mut Grouped, q: &mut Vec<u64>, x: u64, image: &ModPoly) -> bool {
    let q_inv = f.inv(ueval(f, q, x));
    let old = std::mem::take(h);
    let mut old = old.into_iter().peekable();
    let mut new = image.terms.iter().peekable();
    let mut changed = false;
    loop {
        // Merge by descending prefix: (prefix, coefficient so far, value at x).
        let (e, mut u, value) = match (old.peek(), new.peek()) {
            (None, None) => break,
            (Some(_), None) => {
                let (e, u) = old.next().expect("peeked");
                (e, u, 0)
            }
            (None, Some(_)) => {
                let (e, c) = new.next().expect("peeked");
                (e.clone(), Vec::new(), *c)
            }
            (Some((eo, _)), Some((en, _))) => match eo.cmp(en) {
                Ordering::Greater => {
                    let (e, u) = old.next().expect("peeked");
                    (e, u, 0)
                }
                Ordering::Less => {
                    let (e, c) = new.next().expect("peeked");
                    (e.clone(), Vec::new(), *c)
                }
                Ordering::Equal => {
                    let (e, u) = old.next().expect("peeked");
                    let (_, c) = new.next().expect("peeked");
                    (e, u, *c)
                }
            },
        };
        let d = f.sub(value, ueval(f, &u, x));
        if d != 0 {
            changed = true;
            let s = f.mul(d, q_inv);
            if u.len() < q.len() {
                u.resize(q.len(), 0);
            }
            for (ui, &qi) in u.iter_mut().zip(q.iter()) {
                *ui = f.add(*ui, f.mul(s, qi));
            }
            trim(&mut u);
        }
        if !u.is_empty() {
            h.push((e, u));
        }
    }
    // q *= (y - x)
    let mut next = vec![0; q.len() + 1];
    for (t, &qt) in q.iter().enumerate() {
        next[t + 1] = f.add(next[t + 1], qt);
        next[t] = f.sub(next[t], f.mul(x, qt));
    }
    *q = next;
    changed
}

/// The gcd over Z/p of two non-zero polynomials in `k` variables, up to a
/// unit; `None` if no good set of points was found.
fn gcd_mod_p(
    f: Fp,
    a: &ModPoly,
    b: &ModPoly,
    k: usize,
    rng: &mut Rng,
    budget: &Budget,
) -> Result<Option<ModPoly>, Exceeded> {
    budget.check()?;
    if a.terms.is_empty() || b.terms.is_empty() {
        return Ok(None);
    }
    let (ga, gb) = (split_last(a), split_last(b));
    if k == 1 {
        return Ok(Some(constant_poly(1, &ugcd(f, &ga[0].1, &gb[0].1))));
    }
    let (ca, cb) = (content(f, &ga), content(f, &gb));
    let c = ugcd(f, &ca, &cb);
    let (pa, pb) = (div_content(f, ga, &ca), div_content(f, gb, &cb));
    // A primitive part free of the other variables is a unit.
    let unit = |g: &Grouped| g.len() == 1 && g[0].0.iter().all(|&e| e == 0);
    if unit(&pa) || unit(&pb) {
        return Ok(Some(constant_poly(k, &c)));
    }
    // The gcd's leading coefficient (in the other variables) divides lg.
    let lg = ugcd(f, &pa[0].1, &pb[0].1);
    let deg = |g: &Grouped| g.iter().map(|(_, u)| u.len() - 1).max().unwrap_or(0);
    let mut bound = deg(&pa).min(deg(&pb));
    for _ in 0..2 {
        if let Some(d) = last_degree_bound(f, &pa, &pb, k, rng) {
            bound = bound.min(d);
            break;
        }
    }
    // Degree in the last variable of lg / lc(gcd) * gcd, plus one.
    let needed = lg.len() + bound;
    let mut points: Vec<u64> = Vec::with_capacity(needed);
    let mut lead: Option<Exps> = None;
    let (mut h, mut q) = (Grouped::new(), vec![1]);
    let mut tries = 0;
    while tries < 4 * needed + 32 {
        budget.check()?;
        tries += 1;
        let x = rng.below(f.p);
        let lx = ueval(f, &lg, x);
        if lx == 0 || points.contains(&x) {
            continue;
        }
        let (ea, eb) = (eval_last(f, &pa, x), eval_last(f, &pb, x));
        let Some(mut g) = gcd_mod_p(f, &ea, &eb, k - 1, rng, budget)? else {
            return Ok(None);
        };
        if is_constant(&g) {
            // The primitive parts are coprime.
            return Ok(Some(constant_poly(k, &c)));
        }
        let s = f.mul(lx, f.inv(g.terms[0].1));
        for t in &mut g.terms {
            t.1 = f.mul(t.1, s);
        }
        let lm = &g.terms[0].0;
        match lead.as_ref().map(|l| lm.cmp(l)) {
            Some(Ordering::Greater) => continue, // an unlucky point
            Some(Ordering::Equal) => {}
            // The first point, or every earlier one was unlucky.
            _ => {
                points.clear();
                (h, q) = (Grouped::new(), vec![1]);
                lead = Some(lm.clone());
            }
        }
        points.push(x);
        let changed = newton_step(f, &mut h, &mut q, x, &g);
        // Early termination: a point that the interpolant already fits
        // means it is (all but certainly) complete; the exact division at
        // the end over Z is what proves the result.
        if !changed || points.len() == needed {
            let ch = content(f, &h);
            let h = div_content(f, h, &ch);
            let h: Grouped = h.into_iter().map(|(e, u)| (e, umul(f, &u, &c))).collect();
            return Ok(Some(join_last(&h)));
        }
    }
    Ok(None)
}

// ------------------------------------------------------ integers and Q

/// A sparse integer polynomial, terms in descending lex order.
type ZPoly = Vec<(Exps, BigInt)>;

/// Whether `d` divides `a` over Z; `d` non-zero. Quotient monomials are
/// kept within the degree bounds an exact quotient must satisfy, so a
/// failing division stops early.
fn divides_z(d: &ZPoly, a: &ZPoly, budget: &Budget) -> Result<bool, Exceeded> {
    let nv = d[0].0.len();
    let max_deg = |p: &ZPoly, v: usize| p.iter().map(|(e, _)| e[v]).max().unwrap_or(0);
    let room: Vec<i64> = (0..nv)
        .map(|v| max_deg(a, v) as i64 - max_deg(d, v) as i64)
        .collect();
    if room.iter().any(|&r| r < 0) {
        return Ok(false);
    }
    let (dm, dc) = &d[0];
    let mut rem: BTreeMap<Exps, BigInt> = a.iter().cloned().collect();
    while let Some((m, c)) = rem.pop_last() {
        budget.check()?;
        let mut qm = Vec::with_capacity(nv);
        for v in 0..nv {
            if m[v] < dm[v] || (m[v] - dm[v]) as i64 > room[v] {
                return Ok(false);
            }
            qm.push(m[v] - dm[v]);
        }
        let (qc, r) = c.div_rem(dc);
        if !r.is_zero() {
            return Ok(false);
        }
        for (e, k) in &d[1..] {
            let key: Exps = e.iter().zip(&qm).map(|(x, y)| x + y).collect();
            match rem.entry(key) {
                Entry::Occupied(mut o) => {
                    *o.get_mut() -= &qc * k;
                    if o.get().is_zero() {
                        o.remove();
                    }
                }
                Entry::Vacant(v) => {
                    v.insert(-(&qc * k));
                }
            }
        }
    }
    Ok(true)
}

/// Primes below 2^31, largest first.
fn primes() -> impl Iterator<Item = u64> {
    (3..(1u32 << 31))
        .rev()
        .step_by(2)
        .filter(|&n| is_prime(n))
        .map(u64::from)
}

/// Primes tried before giving up (each adds about 31 bits of coefficient).
const MAX_PRIMES: usize = 2000;

/// The gcd of two non-zero polynomials over Q, normalised like
/// `QPoly::primitive`, by Brown's algorithm; `Ok(None)` if it gave up.
pub fn gcd_modular(a: &QPoly, b: &QPoly, budget: &Budget) -> Result<Option<QPoly>, Exceeded> {
    let n = a.nvars();
    let one = || Ok(Some(QPoly::from_i64(n, 1)));
    if a.is_zero() || b.is_zero() {
        return Ok(None);
    }
    if a.is_constant() || b.is_constant() {
        return one();
    }
    let (va, vb) = (a.vars(), b.vars());
    if !va.iter().any(|v| vb.contains(v)) {
        return one();
    }
    // Compact to the variables that occur: that keeps lex order.
    let used: Vec<usize> = (0..n)
        .filter(|v| va.contains(v) || vb.contains(v))
        .collect();
    let to_z = |p: &QPoly| -> ZPoly {
        p.primitive()
            .terms()
            .iter()
            .map(|(m, c)| (used.iter().map(|&v| m.0[v]).collect(), c.numer().clone()))
            .collect()
    };
    let (za, zb) = (to_z(a), to_z(b));
    let k = used.len();
    // The gcd's leading coefficient divides gamma.
    let gamma = za[0].1.gcd(&zb[0].1);
    // Beyond this modulus a lift of correct images is the gcd times
    // gamma / lc (a generous bound on factor coefficients: 3^(sum of partial
    // degrees) * 1-norm), so a failing lift holds a bad image: restart it.
    let factor_bound = |z: &ZPoly| {
        let degrees: u32 = (0..k)
            .map(|v| z.iter().map(|(e, _)| e[v]).max().unwrap_or(0))
            .sum();
        let norm: BigInt = z.iter().map(|(_, c)| c.abs()).sum();
        norm * num_traits::pow(BigInt::from(3), degrees as usize)
    };
    let restart_beyond = BigInt::from(2) * &gamma * factor_bound(&za).min(factor_bound(&zb));
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    // Proven upper bounds on the gcd's degree in each variable, tightened
    // by univariate images before the first candidate is judged.
    let max_deg = |z: &ZPoly, v: usize| z.iter().map(|(e, _)| e[v]).max().unwrap_or(0);
    let mut upper: Vec<u32> = (0..k)
        .map(|v| max_deg(&za, v).min(max_deg(&zb, v)))
        .collect();
    let mut refinements = 0;
    // The lift so far: leading monomial, symmetric residues, modulus.
    let mut lift: Option<(Exps, BTreeMap<Exps, BigInt>, BigInt)> = None;
    let mut failures = 0;
    for p in primes().take(MAX_PRIMES) {
        budget.check()?;
        let f = Fp { p };
        let gp = f.reduce(&gamma);
        if gp == 0 {
            continue;
        }
        let image = |z: &ZPoly| ModPoly {
            terms: z
                .iter()
                .filter_map(|(e, c)| {
                    let r = f.reduce(c);
                    (r != 0).then(|| (e.clone(), r))
                })
                .collect(),
        };
        let Some(mut g) = gcd_mod_p(f, &image(&za), &image(&zb), k, &mut rng, budget)? else {
            failures += 1;
            if failures > 3 {
                return Ok(None);
            }
            continue;
        };
        if is_constant(&g) {
            return one();
        }
        let s = f.mul(gp, f.inv(g.terms[0].1));
        for t in &mut g.terms {
            t.1 = f.mul(t.1, s);
        }
        let lm = g.terms[0].0.clone();
        let stable = match &mut lift {
            Some((l, residues, modulus)) if *l == lm => combine(f, residues, modulus, &g),
            Some((l, _, _)) if *l < lm => continue, // an unlucky prime
            _ => {
                let residues = g
                    .terms
                    .iter()
                    .map(|(e, c)| {
                        let half = p / 2;
                        let v = if *c > half {
                            BigInt::from(*c) - BigInt::from(p)
                        } else {
                            BigInt::from(*c)
                        };
                        (e.clone(), v)
                    })
                    .collect();
                lift = Some((lm, residues, BigInt::from(p)));
                false
            }
        };
        // A candidate is tested as soon as it is new: with small
        // coefficients the first prime already gives the gcd, and a wrong
        // candidate usually fails within a few division steps.
        if stable {
            continue;
        }
        let (_, residues, _) = lift.as_ref().expect("a lift");
        let candidate = primitive_z(residues);
        if refinements == 0 {
            refine_degree_bounds(f, &za, &zb, &mut upper, &mut rng);
            refinements += 1;
        }
        // A common divisor C of A and B divides their gcd G; if also
        // deg_v C >= upper_v >= deg_v G in every variable, G / C is a
        // constant. Short degrees mean a loose bound or a proper divisor
        // (a bad image): tighten the bounds a few times, then move on.
        let short = |upper: &[u32]| (0..k).any(|v| max_deg(&candidate, v) < upper[v]);
        let mut proven = false;
        if divides_z(&candidate, &za, budget)? && divides_z(&candidate, &zb, budget)? {
            for _ in 0..3 {
                if !short(&upper) {
                    proven = true;
                    break;
                }
                refine_degree_bounds(f, &za, &zb, &mut upper, &mut rng);
                refinements += 1;
            }
        }
        if proven {
            let terms = candidate.into_iter().map(|(e, c)| {
                let mut m = vec![0; n];
                for (&v, x) in used.iter().zip(e) {
                    m[v] = x;
                }
                (Monomial(m), Q::from_integer(c))
            });
            return Ok(Some(QPoly::from_terms(n, terms).primitive()));
        }
        if lift.as_ref().is_some_and(|(_, _, m)| *m > restart_beyond) {
            lift = None;
        }
    }
    Ok(None)
}

/// Tightens `upper[v]`, an upper bound on the degree in `x_v` of the gcd
/// G of `a` and `b`, by the degree of the gcd of their univariate images
/// in `x_v` (other variables at a random point mod p). Valid only for
/// images that keep both degrees in `x_v`: then lc_v(G), a factor of
/// lc_v(a), does not vanish either, so G's image keeps its degree and
/// divides the image gcd.
fn refine_degree_bounds(f: Fp, a: &ZPoly, b: &ZPoly, upper: &mut [u32], rng: &mut Rng) {
    let k = upper.len();
    let reduce = |z: &ZPoly| -> Vec<(Exps, u64)> {
        z.iter().map(|(e, c)| (e.clone(), f.reduce(c))).collect()
    };
    let (ra, rb) = (reduce(a), reduce(b));
    for v in 0..k {
        if upper[v] == 0 {
            continue;
        }
        let point: Vec<u64> = (0..k).map(|_| rng.below(f.p)).collect();
        let image = |z: &[(Exps, u64)]| -> Option<Vec<u64>> {
            let deg = z.iter().map(|(e, _)| e[v]).max().unwrap_or(0) as usize;
            let mut out = vec![0; deg + 1];
            for (e, c) in z {
                let mut t = *c;
                for (i, (&x, &d)) in point.iter().zip(e).enumerate() {
                    if i != v && d > 0 {
                        t = f.mul(t, f.pow(x, d));
                    }
                }
                out[e[v] as usize] = f.add(out[e[v] as usize], t);
            }
            (out[deg] != 0).then_some(out)
        };
        if let (Some(ia), Some(ib)) = (image(&ra), image(&rb)) {
            upper[v] = upper[v].min(ugcd(f, &ia, &ib).len() as u32 - 1);
        }
    }
}

/// Adds the image `g` modulo `f.p` to the symmetric residues modulo
/// `modulus` (updated to the product); whether no residue changed (the
/// candidate was already tested).
fn combine(
    f: Fp,
    residues: &mut BTreeMap<Exps, BigInt>,
    modulus: &mut BigInt,
    g: &ModPoly,
) -> bool {
    let p = BigInt::from(f.p);
    let m_inv = f.inv(f.reduce(modulus));
    let new_modulus = &*modulus * &p;
    let half = &new_modulus / 2;
    let image: BTreeMap<&Exps, u64> = g.terms.iter().map(|(e, c)| (e, *c)).collect();
    let mut keys: Vec<Exps> = residues.keys().cloned().collect();
    keys.extend(g.terms.iter().map(|(e, _)| e.clone()));
    keys.sort();
    keys.dedup();
    let mut stable = true;
    for e in keys {
        let s = image.get(&e).copied().unwrap_or(0);
        let r = residues.entry(e).or_insert_with(BigInt::zero);
        let t = f.mul(f.sub(s, f.reduce(r)), m_inv);
        if t != 0 {
            stable = false;
            *r += &*modulus * BigInt::from(t);
            if *r > half {
                *r -= &new_modulus;
            }
        }
    }
    residues.retain(|_, c| !c.is_zero());
    *modulus = new_modulus;
    stable
}

/// The residues as a primitive integer polynomial, descending lex.
fn primitive_z(residues: &BTreeMap<Exps, BigInt>) -> ZPoly {
    let mut c = BigInt::zero();
    for v in residues.values() {
        c = c.gcd(v);
    }
    let lead_negative = residues
        .values()
        .next_back()
        .is_some_and(|v| v.is_negative());
    if lead_negative {
        c = -c;
    }
    if c.is_zero() {
        c = BigInt::one();
    }
    residues
        .iter()
        .rev()
        .map(|(e, v)| (e.clone(), v / &c))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: u64 = 2_147_483_647;

    #[test]
    fn univariate_gcd_mod_p() {
        let f = Fp { p: 101 };
        // (y + 1)(y + 2) and (y + 1)(y + 3): the monic gcd y + 1.
        assert_eq!(ugcd(f, &[2, 3, 1], &[3, 4, 1]), vec![1, 1]);
        assert_eq!(ugcd(f, &[1, 1], &[2, 1]), vec![1]);
        assert_eq!(ugcd(f, &[], &[4, 2]), vec![2, 1]);
    }

    #[test]
    fn newton_steps_rebuild_a_bivariate_polynomial() {
        let f = Fp { p: P };
        // h = 3 x y^2 + 5 x + (P - 1) y, in x (prefix) and y (last).
        let value = |x_exp: u32, y: u64| match x_exp {
            1 => f.add(f.mul(3, f.mul(y, y)), 5),
            _ => f.sub(0, y),
        };
        let (mut h, mut q) = (Grouped::new(), vec![1]);
        let mut changed = Vec::new();
        for y in [7u64, 11, 13, 17] {
            let terms: Vec<(Exps, u64)> = [1u32, 0]
                .iter()
                .map(|&e| (vec![e], value(e, y)))
                .filter(|(_, c)| *c != 0)
                .collect();
            changed.push(newton_step(f, &mut h, &mut q, y, &ModPoly { terms }));
        }
        // Degree 2 needs three points; the fourth already fits.
        assert_eq!(changed, vec![true, true, true, false]);
        assert_eq!(h, vec![(vec![1], vec![5, 0, 3]), (vec![0], vec![0, P - 1])]);
    }

    #[test]
    fn chinese_remainders_in_the_symmetric_range() {
        let (p1, p2) = (2_147_483_647u64, 2_147_483_629u64);
        let target: i128 = -123_456_789_012_345_678;
        let image = |p: u64| ModPoly {
            terms: vec![(vec![1], target.rem_euclid(p as i128) as u64)],
        };
        let first = image(p1).terms[0].1;
        let mut residues: BTreeMap<Exps, BigInt> =
            [(vec![1], BigInt::from(first) - BigInt::from(p1))].into();
        let mut modulus = BigInt::from(p1);
        assert!(!combine(
            Fp { p: p2 },
            &mut residues,
            &mut modulus,
            &image(p2)
        ));
        assert_eq!(residues[&vec![1]], BigInt::from(target));
        // A third prime agrees: stable.
        let p3 = 2_147_483_587u64;
        assert!(combine(
            Fp { p: p3 },
            &mut residues,
            &mut modulus,
            &image(p3)
        ));
    }

    #[test]
    fn degree_bounds_from_univariate_images() {
        let z = |t: &[(&[u32], i64)]| -> ZPoly {
            t.iter()
                .map(|(e, c)| (e.to_vec(), BigInt::from(*c)))
                .collect()
        };
        // a = (x + y^2) x^3 y, b = (x + y^2)(y + 1): the gcd x + y^2 has
        // degrees (1, 2), below the trivial bounds min(deg a, deg b).
        let a = z(&[(&[4, 1], 1), (&[3, 3], 1)]);
        let b = z(&[(&[1, 1], 1), (&[1, 0], 1), (&[0, 3], 1), (&[0, 2], 1)]);
        let mut upper = vec![1, 3];
        refine_degree_bounds(Fp { p: P }, &a, &b, &mut upper, &mut Rng(1));
        assert_eq!(upper, vec![1, 2]);
    }

    #[test]
    fn integer_trial_division() {
        let b = Budget::unlimited();
        let z = |t: &[(&[u32], i64)]| -> ZPoly {
            t.iter()
                .map(|(e, c)| (e.to_vec(), BigInt::from(*c)))
                .collect()
        };
        // (x + 2y)(3x - y) = 3x^2 + 5xy - 2y^2
        let a = z(&[(&[2, 0], 3), (&[1, 1], 5), (&[0, 2], -2)]);
        assert!(divides_z(&z(&[(&[1, 0], 1), (&[0, 1], 2)]), &a, &b).unwrap());
        assert!(divides_z(&z(&[(&[1, 0], 3), (&[0, 1], -1)]), &a, &b).unwrap());
        assert!(!divides_z(&z(&[(&[1, 0], 1), (&[0, 1], 1)]), &a, &b).unwrap());
        // Not over Z: 2x + 4y divides only over Q.
        assert!(!divides_z(&z(&[(&[1, 0], 2), (&[0, 1], 4)]), &a, &b).unwrap());
    }
}
