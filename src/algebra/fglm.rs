//! FGLM (Faugère–Gianni–Lazard–Mora): the reduced Gröbner basis of a
//! zero-dimensional ideal in one monomial order from its reduced basis in
//! another, by linear algebra in the quotient ring.
//!
//! A lex basis computed directly can take seconds where the grevlex basis
//! takes milliseconds (the lex S-pairs climb to high degrees before they
//! collapse). FGLM only needs normal forms in the quotient, a vector space
//! of dimension D (the number of solutions with multiplicity): it walks the
//! monomials upwards in the target order, and each one's normal form either
//! depends linearly on those of the new staircase found so far (a new basis
//! element, already reduced and monic) or extends the staircase.
//!
//! Normal forms are vectors over the old staircase. Multiplying one by a
//! variable needs the normal forms of the border monomials `x_i * b`; they
//! are built once, in increasing source order, each from a smaller one
//! (no polynomial division at all). Everything is exact in the field; the
//! elimination is incremental, one row per staircase monomial, and the
//! budget is checked inside every loop that grows with D.
//!
//! Over Q the walk runs modulo primes and its result is lifted and then
//! checked exactly in integers (`convert_q`); the exact walk over Q is the
//! fallback.

use super::budget::{Budget, Exceeded};
use super::field::{Field, Zp, Q};
use super::modular::{is_prime, rational_reconstruction};
use super::monomial::{Monomial, MonomialOrder};
use super::poly::Poly;
use super::rational::{gcd, gcd_all, lcm};
use super::staircase::standard_monomials;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, ToPrimitive, Zero};
use std::any::Any;
use std::cmp::Ordering;
use std::collections::{HashMap, HashSet};

/// The reduced Gröbner basis for `to` of the ideal whose reduced Gröbner
/// basis for `from` is `gb`, sorted by ascending leading monomial (the
/// shape `groebner_basis` returns). `None` when the ideal is not
/// zero-dimensional (or `gb` is not a reduced basis for `from`): the caller
/// computes the basis another way.
pub fn fglm<F: Field>(
    gb: &[Poly<F>],
    from: &MonomialOrder,
    to: &MonomialOrder,
    budget: &Budget,
) -> Result<Option<Vec<Poly<F>>>, Exceeded> {
    let Some(first) = gb.iter().find(|p| !p.is_zero()) else {
        return Ok(None);
    };
    let nvars = first.nvars();
    let one = first.terms()[0].1.one_like();
    let Some(staircase) = standard_monomials(gb, nvars, from, budget)? else {
        return Ok(None);
    };
    if staircase.is_empty() {
        return Ok(Some(vec![Poly::constant(nvars, one)]));
    }
    let Some(mult) = Multiplication::new(gb, nvars, from, staircase, &one, budget)? else {
        return Ok(None);
    };
    if let Some(mult_q) = (&mult as &dyn Any).downcast_ref::<Multiplication<Q>>() {
        let basis: Box<dyn Any> = Box::new(convert_q(mult_q, to, budget)?);
        return Ok(Some(
            *basis
                .downcast::<Vec<Poly<F>>>()
                .expect("checked by downcast"),
        ));
    }
    Ok(Some(convert(&mult, to, &one, budget)?.to_polys(&one)))
}

/// The result of the walk: the new staircase in increasing target order,
/// and each new basis element as its leading monomial and its normal form
/// over the staircase (`lead ≡ Σ coords_j staircase_j`).
struct Converted<F: Field> {
    staircase: Vec<Monomial>,
    elements: Vec<(Monomial, Vec<F>)>,
}

impl<F: Field> Converted<F> {
    fn to_polys(&self, one: &F) -> Vec<Poly<F>> {
        let nvars = self.staircase[0].nvars();
        self.elements
            .iter()
            .map(|(lead, coords)| {
                let tail = coords
                    .iter()
                    .zip(&self.staircase)
                    .filter(|(c, _)| !c.is_zero())
                    .map(|(c, s)| (s.clone(), c.neg()));
                let terms = std::iter::once((lead.clone(), one.clone())).chain(tail);
                Poly::from_terms(nvars, terms)
            })
            .collect()
    }
}

/// Where `x_i * b` lands for a staircase monomial `b`.
#[derive(Clone, Copy)]
enum Image {
    /// On the staircase, at this index.
    Standard(usize),
    /// On the border, at this index of `Multiplication::border`.
    Border(usize),
}

/// Multiplication by the variables in the quotient, in coordinates over
/// the old staircase.
struct Multiplication<F: Field> {
    nvars: usize,
    staircase: Vec<Monomial>,
    /// `images[i][b]`: where `x_i * staircase[b]` lands.
    images: Vec<Vec<Image>>,
    /// Normal forms of the border monomials, as dense vectors.
    border: Vec<Vec<F>>,
    zero: F,
}

impl<F: Field> Multiplication<F> {
    /// `None` if `gb` is not a reduced basis for `from` (a tail monomial
    /// off the staircase).
    fn new(
        gb: &[Poly<F>],
        nvars: usize,
        from: &MonomialOrder,
        staircase: Vec<Monomial>,
        one: &F,
        budget: &Budget,
    ) -> Result<Option<Self>, Exceeded> {
        let dim = staircase.len();
        // The D x D matrices are the largest objects here.
        budget.check_terms((dim as u64).saturating_mul(dim as u64))?;
        let index: HashMap<&Monomial, usize> =
            staircase.iter().enumerate().map(|(i, m)| (m, i)).collect();
        let mut border_set: HashSet<Monomial> = HashSet::new();
        for b in &staircase {
            for v in 0..nvars {
                let m = times_var(b, v);
                if !index.contains_key(&m) {
                    border_set.insert(m);
                }
            }
        }
        let mut border_mons: Vec<Monomial> = border_set.into_iter().collect();
        border_mons.sort_by(|a, b| from.cmp(a, b));
        let border_index: HashMap<&Monomial, usize> = border_mons
            .iter()
            .enumerate()
            .map(|(i, m)| (m, i))
            .collect();
        let images: Vec<Vec<Image>> = (0..nvars)
            .map(|v| {
                staircase
                    .iter()
                    .map(|b| {
                        let m = times_var(b, v);
                        match index.get(&m) {
                            Some(&i) => Image::Standard(i),
                            None => Image::Border(border_index[&m]),
                        }
                    })
                    .collect()
            })
            .collect();
        let leads: HashMap<&Monomial, &Poly<F>> = gb
            .iter()
            .filter_map(|g| g.leading_term(from).map(|(m, _)| (m, g)))
            .collect();
        let zero = one.zero_like();
        let mut mult = Multiplication {
            nvars,
            staircase: Vec::new(),
            images,
            border: Vec::with_capacity(border_mons.len()),
            zero: zero.clone(),
        };
        for u in &border_mons {
            budget.check()?;
            let nf = if let Some(g) = leads.get(u) {
                // u = lead(g): its normal form is minus g's tail.
                let lc = g.leading_term(from).expect("non-zero").1;
                let inv = lc.inv().expect("non-zero leading coefficient").neg();
                let mut v = vec![zero.clone(); dim];
                for (m, c) in g.terms() {
                    if m == u {
                        continue;
                    }
                    let Some(&i) = index.get(m) else {
                        return Ok(None);
                    };
                    v[i] = c.mul(&inv);
                }
                v
            } else {
                // A proper multiple of a lead: u = x_k * w with w on the
                // border too, and smaller, so NF(u) = x_k * NF(w) uses only
                // border normal forms already built (all below u).
                let Some((k, w)) = (0..nvars).find_map(|k| {
                    let w = divide_var(u, k)?;
                    border_index.get(&w).map(|&i| (k, i))
                }) else {
                    return Ok(None);
                };
                match mult.multiply(k, &mult.border[w], budget)? {
                    Some(v) => v,
                    None => return Ok(None),
                }
            };
            mult.border.push(nf);
        }
        mult.staircase = staircase;
        Ok(Some(mult))
    }

    fn dim(&self) -> usize {
        self.staircase.len()
    }

    /// The normal form of `x_var * f` from that of `f`; `None` if it needs
    /// a border normal form not built yet (not a reduced basis).
    fn multiply(&self, var: usize, nf: &[F], budget: &Budget) -> Result<Option<Vec<F>>, Exceeded> {
        let mut out = vec![self.zero.clone(); nf.len()];
        for (b, c) in nf.iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            if b % 64 == 63 {
                budget.check()?;
            }
            match self.images[var][b] {
                Image::Standard(i) => out[i] = out[i].add(c),
                Image::Border(t) => {
                    let Some(row) = self.border.get(t) else {
                        return Ok(None);
                    };
                    axpy(&mut out, c, row);
                }
            }
        }
        Ok(Some(out))
    }
}

impl Multiplication<Q> {
    /// The image modulo `p`; `None` if `p` divides a denominator.
    fn modulo(&self, ints: &IntegerBorder, p: u32) -> Option<Multiplication<Zp>> {
        let pw = u64::from(p);
        let dim = self.dim();
        let border = ints
            .rows
            .iter()
            .map(|(den, entries)| {
                let inv = Zp::new(mod_digits(den, pw) as i64, p).inv()?.value as u64;
                let mut v = vec![Zp::new(0, p); dim];
                for (i, negative, digits) in entries {
                    let r = mod_digits(digits, pw) * inv % pw;
                    let r = if *negative && r != 0 { pw - r } else { r };
                    v[*i] = Zp {
                        value: r as u32,
                        modulus: p,
                    };
                }
                Some(v)
            })
            .collect::<Option<Vec<_>>>()?;
        Some(Multiplication {
            nvars: self.nvars,
            staircase: self.staircase.clone(),
            images: self.images.clone(),
            border,
            zero: Zp::new(0, p),
        })
    }

    /// Normal forms of `monomials` (each 1 or a variable times an earlier
    /// one, as a staircase in increasing order is) by the chain of
    /// products from 1, in integers: each as a primitive-over-its-
    /// denominator `IntVector` (rational entries cost a gcd per operation,
    /// and these vectors reach thousands of digits).
    fn integer_normal_forms(
        &self,
        monomials: &[&Monomial],
        budget: &Budget,
    ) -> Result<Option<Vec<IntVector>>, Exceeded> {
        // The border matrix over one common denominator.
        let mut common = BigInt::one();
        for c in self.border.iter().flatten() {
            common = lcm(&common, c.denom());
        }
        let border: Vec<Vec<BigInt>> = self
            .border
            .iter()
            .map(|v| {
                v.iter()
                    .map(|c| c.numer() * (&common / c.denom()))
                    .collect()
            })
            .collect();
        let dim = self.dim();
        let mut at: HashMap<&Monomial, usize> = HashMap::new();
        let mut out: Vec<IntVector> = Vec::with_capacity(monomials.len());
        for (k, m) in monomials.iter().enumerate() {
            budget.check()?;
            let nf = if m.is_one() {
                let Some(i) = self.staircase.iter().position(|s| s == *m) else {
                    return Ok(None);
                };
                let mut num = vec![BigInt::zero(); dim];
                num[i] = BigInt::one();
                IntVector {
                    num,
                    den: BigInt::one(),
                }
            } else {
                let Some((var, parent)) = (0..self.nvars).find_map(|v| {
                    let d = divide_var(m, v)?;
                    at.get(&d).map(|&i| (v, i))
                }) else {
                    return Ok(None);
                };
                let v = &out[parent];
                let mut num = vec![BigInt::zero(); dim];
                for (b, c) in v.num.iter().enumerate() {
                    if c.is_zero() {
                        continue;
                    }
                    if b % 64 == 63 {
                        budget.check()?;
                    }
                    match self.images[var][b] {
                        Image::Standard(i) => num[i] += c * &common,
                        Image::Border(t) => {
                            for (x, r) in num.iter_mut().zip(&border[t]) {
                                if !r.is_zero() {
                                    *x += c * r;
                                }
                            }
                        }
                    }
                }
                IntVector::new(num, &v.den * &common)
            };
            at.insert(m, k);
            out.push(nf);
        }
        Ok(Some(out))
    }
}

/// The border normal forms as integers, each row over its own common
/// denominator, in base-2^32 digits: its image modulo a prime is then one
/// Horner pass per entry and one inverse per row (`Zp::from_rational` on
/// every entry, a division of big integers and an inverse each, was a
/// third of the lift of the 19-solution system).
struct IntegerBorder {
    /// (denominator, non-zero entries as (column, negative, |numerator|)).
    rows: Vec<IntegerRow>,
}

type IntegerRow = (Vec<u32>, Vec<(usize, bool, Vec<u32>)>);

impl IntegerBorder {
    fn new(mult: &Multiplication<Q>, budget: &Budget) -> Result<Self, Exceeded> {
        let mut rows = Vec::with_capacity(mult.border.len());
        for v in &mult.border {
            budget.check()?;
            let mut den = BigInt::one();
            for c in v.iter().filter(|c| !Field::is_zero(*c)) {
                if !(&den % c.denom()).is_zero() {
                    den = lcm(&den, c.denom());
                }
            }
            let entries = v
                .iter()
                .enumerate()
                .filter(|(_, c)| !Field::is_zero(*c))
                .map(|(i, c)| {
                    let n = c.numer() * (&den / c.denom());
                    let (sign, digits) = n.to_u32_digits();
                    (i, sign == num_bigint::Sign::Minus, digits)
                })
                .collect();
            rows.push((den.to_u32_digits().1, entries));
        }
        Ok(IntegerBorder { rows })
    }
}

/// A non-negative integer given by little-endian base-2^32 digits, mod p.
fn mod_digits(digits: &[u32], p: u64) -> u64 {
    digits
        .iter()
        .rev()
        .fold(0u64, |r, &d| ((r << 32) | u64::from(d)) % p)
}

/// A rational vector `num / den`, with `den > 0` and no common factor.
struct IntVector {
    num: Vec<BigInt>,
    den: BigInt,
}

impl IntVector {
    fn new(mut num: Vec<BigInt>, mut den: BigInt) -> Self {
        let g = gcd(&gcd_all(num.iter()), &den);
        if !g.is_one() && !g.is_zero() {
            for x in num.iter_mut() {
                *x /= &g;
            }
            den /= &g;
        }
        IntVector { num, den }
    }
}

/// The FGLM walk proper: monomials in increasing `to` order, from 1 up
/// through the multiples of the new staircase by one variable.
fn convert<F: Field>(
    mult: &Multiplication<F>,
    to: &MonomialOrder,
    one: &F,
    budget: &Budget,
) -> Result<Converted<F>, Exceeded> {
    let nvars = mult.nvars;
    let unit = Monomial::one(nvars);
    let mut nf_one = vec![mult.zero.clone(); mult.dim()];
    let at = mult
        .staircase
        .iter()
        .position(|m| *m == unit)
        .expect("1 is on the staircase of a proper ideal");
    nf_one[at] = one.clone();

    let mut elements: Vec<(Monomial, Vec<F>)> = Vec::new();
    let mut leads: Vec<Monomial> = Vec::new();
    let mut staircase: Vec<Monomial> = Vec::new();
    let mut staircase_nf: Vec<Vec<F>> = Vec::new();
    let mut echelon = Echelon::new(mult.zero.clone(), one.clone());
    // Candidates sorted descending in `to`, so the smallest pops off the
    // end; each is (monomial, variable, index of its staircase parent).
    let mut candidates: Vec<(Monomial, usize, usize)> = Vec::new();
    let mut seen: HashSet<Monomial> = HashSet::new();

    let mut next: Option<(Monomial, Vec<F>)> = Some((unit, nf_one));
    loop {
        budget.check()?;
        if let Some((m, nf)) = next.take() {
            match echelon.push(&nf, budget)? {
                Some(combo) => {
                    // m ≡ Σ combo_j staircase_j: a new basis element, monic,
                    // with a tail of smaller staircase monomials only.
                    leads.push(m.clone());
                    elements.push((m, combo));
                }
                None => {
                    let parent = staircase.len();
                    for v in 0..nvars {
                        let c = times_var(&m, v);
                        if seen.insert(c.clone()) {
                            let at = candidates
                                .partition_point(|(d, _, _)| to.cmp(d, &c) == Ordering::Greater);
                            candidates.insert(at, (c, v, parent));
                        }
                    }
                    staircase.push(m);
                    staircase_nf.push(nf);
                }
            }
        }
        let Some((m, var, parent)) = candidates.pop() else {
            break;
        };
        if leads.iter().any(|l| l.divides(&m)) {
            continue;
        }
        let nf = mult
            .multiply(var, &staircase_nf[parent], budget)?
            .expect("every border normal form is built");
        next = Some((m, nf));
    }
    let dim = staircase.len();
    for (_, coords) in &mut elements {
        coords.resize(dim, mult.zero.clone());
    }
    Ok(Converted {
        staircase,
        elements,
    })
}

/// Over Q the walk's elimination is where the rationals grow (a 19-point
/// system: the walk over Q took 220 ms, this route 20 ms, Singular's `std`
/// in `lp` 280 ms). So the walk runs modulo primes below 2^31,
/// its coordinates are lifted by the Chinese remainder theorem and
/// rational reconstruction, and the lift is accepted when a later prime
/// has confirmed every reconstructed coordinate and it checks exactly:
/// every element's normal
/// form over Q (by the chain of products, no elimination) vanishes, so
/// G ⊆ I, and the staircase of G's leads has D monomials, so ⟨LT(G)⟩ =
/// LT(I) and G is the reduced basis of I. Any doubt (differing leads,
/// a failed check, `MAX_PRIMES` used up) falls back to the walk over Q.
fn convert_q(
    mult: &Multiplication<Q>,
    to: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<Poly<Q>>, Exceeded> {
    let one = Q::from_integer(BigInt::from(1));
    match lift(mult, to, &one, budget)? {
        Some(basis) => Ok(basis),
        None => Ok(convert(mult, to, &one, budget)?.to_polys(&one)),
    }
}

/// Primes tried by `lift` before the walk over Q takes over.
const MAX_PRIMES: usize = 1024;

fn lift(
    mult: &Multiplication<Q>,
    to: &MonomialOrder,
    one: &Q,
    budget: &Budget,
) -> Result<Option<Vec<Poly<Q>>>, Exceeded> {
    let mut shape: Option<(Vec<Monomial>, Vec<Monomial>)> = None;
    let mut lifted: Vec<Vec<Coefficient>> = Vec::new();
    let mut modulus = BigInt::one();
    // Primes combined so far, and when to try reconstruction next.
    let (mut used, mut next_attempt) = (0usize, 0usize);
    let primes = ((1u32 << 30)..(1u32 << 31))
        .rev()
        .step_by(2)
        .filter(|&n| is_prime(n))
        .take(MAX_PRIMES);
    let ints = IntegerBorder::new(mult, budget)?;
    for p in primes {
        budget.check()?;
        let Some(image) = mult.modulo(&ints, p) else {
            continue;
        };
        let walked = convert(&image, to, &Zp::new(1, p), budget)?;
        let leads: Vec<Monomial> = walked.elements.iter().map(|e| e.0.clone()).collect();
        match &shape {
            None => {
                shape = Some((walked.staircase.clone(), leads));
                lifted = walked
                    .elements
                    .iter()
                    .map(|(_, c)| c.iter().map(|_| Coefficient::default()).collect())
                    .collect();
            }
            Some((staircase, known)) => {
                if *staircase != walked.staircase || *known != leads {
                    return Ok(None);
                }
            }
        }
        // x' = x + M * ((v - x) * M^{-1} mod p); a reconstruction stands
        // while every later prime agrees with it.
        let pb = BigInt::from(p);
        let m_mod_p = (&modulus % &pb).to_i64().expect("below p");
        let m_inv = Zp::new(m_mod_p, p).inv().expect("distinct primes");
        for (acc, (_, coords)) in lifted.iter_mut().zip(&walked.elements) {
            for (x, v) in acc.iter_mut().zip(coords) {
                if let Some(r) = &x.rational {
                    x.confirmed = Zp::from_rational(r, p) == Some(*v);
                    if !x.confirmed {
                        x.rational = None;
                    }
                }
                let xm = (&x.residue % &pb).to_i64().expect("below p");
                let t = v.sub(&Zp::new(xm, p)).mul(&m_inv);
                if t.value != 0 {
                    x.residue += &modulus * BigInt::from(t.value);
                }
            }
        }
        modulus *= &pb;
        used += 1;
        // Reconstruct what is missing, stopping at the first failure (it
        // needs more primes anyway). After a failure the next attempt waits
        // for a quarter more primes: each attempt costs a Euclid on the
        // whole modulus, and attempting at every prime was a third of the
        // time of the 19-point system. A lift waiting only for its
        // confirmation is looked at every prime.
        let waiting = lifted.iter().flatten().all(|x| x.rational.is_some());
        if used < next_attempt && !waiting {
            continue;
        }
        let bound = (&modulus / BigInt::from(2)).sqrt();
        // The coordinates mostly share one denominator: a multiple of the
        // denominators found so far is tried first (one product instead of
        // a Euclid on the whole modulus, which dominated the 19-point
        // system); it gives the same fraction, the only one within `bound`.
        let mut den = BigInt::one();
        let complete = lifted.iter_mut().flatten().all(|x| {
            if x.rational.is_none() {
                x.rational = if x.residue.is_zero() {
                    Some(Q::zero())
                } else {
                    with_denominator(&x.residue, &modulus, &bound, &den)
                        .or_else(|| rational_reconstruction(&x.residue, &modulus, &bound))
                };
                if let Some(r) = &x.rational {
                    if !(&den % r.denom()).is_zero() {
                        den = lcm(&den, r.denom());
                    }
                }
            }
            x.rational.is_some()
        });
        if !complete {
            next_attempt = used + (used / 4).max(1);
            continue;
        }
        if !lifted.iter().flatten().all(|x| x.confirmed) {
            continue;
        }
        let (staircase, leads) = shape.as_ref().expect("set by the first prime");
        let elements = leads
            .iter()
            .cloned()
            .zip(lifted.iter().map(|acc| {
                acc.iter()
                    .map(|x| x.rational.clone().expect("complete"))
                    .collect()
            }))
            .collect();
        let candidate = Converted {
            staircase: staircase.clone(),
            elements,
        };
        return verified(mult, candidate, to, one, budget);
    }
    Ok(None)
}

/// The fraction n/d with d dividing `den`, |n| and d at most `bound`,
/// and n ≡ d·u (mod m), if `den` itself is within the bound and gives one.
fn with_denominator(u: &BigInt, m: &BigInt, bound: &BigInt, den: &BigInt) -> Option<Q> {
    if den > bound {
        return None;
    }
    let mut n = (u * den).mod_floor(m);
    if &n > bound {
        n -= m;
        if -&n > *bound {
            return None;
        }
    }
    Some(Q::new(n, den.clone()))
}

/// A coordinate being lifted: its residue modulo the primes so far, its
/// reconstruction, and whether a prime after that one agreed with it.
#[derive(Default)]
struct Coefficient {
    residue: BigInt,
    rational: Option<Q>,
    confirmed: bool,
}

/// The lifted basis if it checks exactly (see `convert_q`).
fn verified(
    mult: &Multiplication<Q>,
    candidate: Converted<Q>,
    to: &MonomialOrder,
    one: &Q,
    budget: &Budget,
) -> Result<Option<Vec<Poly<Q>>>, Exceeded> {
    if candidate.staircase.len() != mult.dim() {
        return Ok(None);
    }
    // Staircase and leads together, in increasing order: each is 1 or a
    // variable times an earlier one.
    let mut monomials: Vec<&Monomial> = candidate
        .staircase
        .iter()
        .chain(candidate.elements.iter().map(|e| &e.0))
        .collect();
    monomials.sort_by(|a, b| to.cmp(a, b));
    let Some(nfs) = mult.integer_normal_forms(&monomials, budget)? else {
        return Ok(None);
    };
    let nf_of: HashMap<&Monomial, &IntVector> = monomials.iter().copied().zip(&nfs).collect();
    for (lead, coords) in &candidate.elements {
        budget.check()?;
        // NF(lead) = Σ c_j NF(s_j), times the common denominator of all
        // its terms: an identity between integer vectors.
        let terms: Vec<(&Q, &IntVector)> = coords
            .iter()
            .zip(&candidate.staircase)
            .filter(|(c, _)| !Field::is_zero(*c))
            .map(|(c, s)| (c, nf_of[s]))
            .collect();
        let lead_nf = nf_of[lead];
        let mut common = lead_nf.den.clone();
        for (c, v) in &terms {
            common = lcm(&common, &(c.denom() * &v.den));
        }
        let scale = &common / &lead_nf.den;
        let mut residual: Vec<BigInt> = lead_nf.num.iter().map(|x| x * &scale).collect();
        for (c, v) in &terms {
            let factor = c.numer() * (&common / (c.denom() * &v.den));
            for (x, w) in residual.iter_mut().zip(&v.num) {
                if !w.is_zero() {
                    *x -= &factor * w;
                }
            }
        }
        if residual.iter().any(|x| !x.is_zero()) {
            return Ok(None);
        }
    }
    let basis = candidate.to_polys(one);
    let nvars = mult.nvars;
    match standard_monomials(&basis, nvars, to, budget)? {
        Some(s) if s.len() == mult.dim() => Ok(Some(basis)),
        _ => Ok(None),
    }
}

/// Incremental Gaussian elimination on normal forms, each row kept with
/// its combination of the new staircase's normal forms.
struct Echelon<F: Field> {
    /// (pivot column, row with 1 at the pivot, its combination).
    rows: Vec<(usize, Vec<F>, Vec<F>)>,
    zero: F,
    one: F,
}

impl<F: Field> Echelon<F> {
    fn new(zero: F, one: F) -> Self {
        Echelon {
            rows: Vec::new(),
            zero,
            one,
        }
    }

    /// Adds the normal form of the next monomial. If it depends on those
    /// before, returns its coordinates over them (nothing is added);
    /// otherwise it becomes a new row.
    fn push(&mut self, nf: &[F], budget: &Budget) -> Result<Option<Vec<F>>, Exceeded> {
        let k = self.rows.len();
        let mut v = nf.to_vec();
        let mut coords = vec![self.zero.clone(); k];
        for (r, (pivot, row, combo)) in self.rows.iter().enumerate() {
            if r % 32 == 31 {
                budget.check()?;
            }
            if v[*pivot].is_zero() {
                continue;
            }
            let a = v[*pivot].clone();
            axpy(&mut v, &a.neg(), row);
            axpy(&mut coords, &a, combo);
        }
        let Some(p) = v.iter().position(|x| !x.is_zero()) else {
            return Ok(Some(coords));
        };
        // v = nf_k - Σ coords_j nf_j; scale so the pivot is 1.
        let inv = v[p].inv().expect("non-zero pivot");
        for x in v.iter_mut() {
            if !x.is_zero() {
                *x = x.mul(&inv);
            }
        }
        let minus_inv = inv.neg();
        let mut combo: Vec<F> = coords
            .iter()
            .map(|c| {
                if c.is_zero() {
                    c.clone()
                } else {
                    c.mul(&minus_inv)
                }
            })
            .collect();
        combo.push(self.one.mul(&inv));
        self.rows.push((p, v, combo));
        Ok(None)
    }
}

/// `out += a * row` over the common length (a combination may be shorter
/// than the vector it is added to: later staircase monomials are zero).
fn axpy<F: Field>(out: &mut [F], a: &F, row: &[F]) {
    for (x, r) in out.iter_mut().zip(row) {
        if !r.is_zero() {
            *x = x.add(&a.mul(r));
        }
    }
}

fn times_var(m: &Monomial, v: usize) -> Monomial {
    let mut e = m.0.clone();
    e[v] += 1;
    Monomial(e)
}

fn divide_var(m: &Monomial, v: usize) -> Option<Monomial> {
    (m.0[v] > 0).then(|| {
        let mut e = m.0.clone();
        e[v] -= 1;
        Monomial(e)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::buchberger::buchberger;
    use crate::algebra::field::{Zp, Q};
    use crate::algebra::poly::QPoly;

    #[test]
    fn grevlex_to_lex_over_q() {
        // Cox–Little–O'Shea, Ch. 2 §8, Example 2, from its grevlex basis.
        let x = QPoly::q_var(3, 0);
        let y = QPoly::q_var(3, 1);
        let z = QPoly::q_var(3, 2);
        let one = QPoly::from_i64(3, 1);
        let polys = vec![
            &(&(&x.pow(2) + &y) + &z) - &one,
            &(&(&x + &y.pow(2)) + &z) - &one,
            &(&(&x + &y) + &z.pow(2)) - &one,
        ];
        let b = Budget::unlimited();
        let grevlex = buchberger(&polys, &MonomialOrder::Grevlex, &b).unwrap();
        let lex = fglm(&grevlex, &MonomialOrder::Grevlex, &MonomialOrder::Lex, &b)
            .unwrap()
            .unwrap();
        assert_eq!(lex, buchberger(&polys, &MonomialOrder::Lex, &b).unwrap());
        assert_eq!(lex.len(), 4);
        // And back again.
        let back = fglm(&lex, &MonomialOrder::Lex, &MonomialOrder::Grevlex, &b)
            .unwrap()
            .unwrap();
        assert_eq!(back, grevlex);
    }

    /// The lifted basis, the exact walk over Q and the check agree, and
    /// the check turns down a basis with one coefficient changed.
    #[test]
    fn the_lift_over_q_is_the_exact_walk_and_is_checked() {
        let x = QPoly::q_var(2, 0);
        let y = QPoly::q_var(2, 1);
        let c = |n: i64| QPoly::from_i64(2, n);
        // 3x^2 + 2xy - 7, 5y^2 - x/3 + 1: 4 solutions, no rational shape.
        let polys = vec![
            &(&x.pow(2).scale(&Q::from_integer(3.into()))
                + &(&x * &y).scale(&Q::from_integer(2.into())))
                - &c(7),
            &(&y.pow(2).scale(&Q::from_integer(5.into())) - &x.scale(&Q::new(1.into(), 3.into())))
                + &c(1),
        ];
        let b = Budget::unlimited();
        let grevlex = buchberger(&polys, &MonomialOrder::Grevlex, &b).unwrap();
        let staircase = standard_monomials(&grevlex, 2, &MonomialOrder::Grevlex, &b)
            .unwrap()
            .unwrap();
        let one = Q::from_integer(1.into());
        let mult = Multiplication::new(&grevlex, 2, &MonomialOrder::Grevlex, staircase, &one, &b)
            .unwrap()
            .unwrap();
        let exact = convert(&mult, &MonomialOrder::Lex, &one, &b).unwrap();
        let lifted = lift(&mult, &MonomialOrder::Lex, &one, &b).unwrap().unwrap();
        assert_eq!(lifted, exact.to_polys(&one));
        assert_eq!(lifted, buchberger(&polys, &MonomialOrder::Lex, &b).unwrap());
        let mut wrong = exact;
        let k = wrong.elements[0]
            .1
            .iter()
            .position(|c| !Field::is_zero(c))
            .unwrap();
        wrong.elements[0].1[k] = wrong.elements[0].1[k].add(&one);
        assert_eq!(
            verified(&mult, wrong, &MonomialOrder::Lex, &one, &b).unwrap(),
            None
        );
    }

    #[test]
    fn unit_and_positive_dimensional_ideals() {
        let b = Budget::unlimited();
        let one = Zp::new(1, 101);
        let unit = vec![Poly::constant(2, one)];
        assert_eq!(
            fglm(&unit, &MonomialOrder::Grevlex, &MonomialOrder::Lex, &b).unwrap(),
            Some(unit.clone())
        );
        // <x*y>: no pure power of x, not zero-dimensional.
        let xy = vec![Poly::monomial(Monomial(vec![1, 1]), one)];
        assert_eq!(
            fglm(&xy, &MonomialOrder::Grevlex, &MonomialOrder::Lex, &b).unwrap(),
            None
        );
        assert_eq!(
            fglm::<Q>(&[], &MonomialOrder::Grevlex, &MonomialOrder::Lex, &b).unwrap(),
            None
        );
    }

    #[test]
    fn a_known_denominator_gives_the_euclidean_reconstruction() {
        // M = two primes below 2^31; fractions well within sqrt(M/2).
        let m = BigInt::from(2_147_483_647u64) * BigInt::from(2_147_483_629u64);
        let bound = (&m / BigInt::from(2)).sqrt();
        for (a, b) in [(7i64, 12i64), (-5, 12), (1, 4), (-123_456, 789), (0, 1)] {
            let (a, b) = (BigInt::from(a), BigInt::from(b));
            let b_inv = b.extended_gcd(&m).x.mod_floor(&m);
            let u = (&a * b_inv).mod_floor(&m);
            let want = Q::new(a.clone(), b.clone());
            if !a.is_zero() {
                assert_eq!(rational_reconstruction(&u, &m, &bound), Some(want.clone()));
            }
            // The denominator itself, a multiple of it, and one without it.
            assert_eq!(with_denominator(&u, &m, &bound, &b), Some(want.clone()));
            assert_eq!(
                with_denominator(&u, &m, &bound, &(&b * 35)),
                Some(want.clone())
            );
            if b != BigInt::one() {
                assert_eq!(with_denominator(&u, &m, &bound, &BigInt::from(13)), None);
            }
        }
        // A denominator past the bound is never used.
        let u = BigInt::from(3);
        assert_eq!(with_denominator(&u, &m, &bound, &(&bound + 1)), None);
    }
}
