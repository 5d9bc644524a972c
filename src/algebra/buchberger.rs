//! Buchberger's algorithm over any `Field`, with the Gebauer–Möller
//! criteria and the sugar strategy. It is the generic baseline, the
//! reference the faster engines are tested against, and (through
//! `is_groebner_basis`) the exact check of the multi-modular result.

use super::budget::{Budget, Exceeded};
use super::field::Field;
use super::gb_pairs::{cmp_exps, degree, divides, divmask, PairSet};
use super::monomial::{Monomial, MonomialOrder};
use super::poly::Poly;
use std::cmp::Ordering;

/// A polynomial as the engine keeps it: terms in descending `order`.
#[derive(Clone, Debug)]
pub struct SortedPoly<F: Field> {
    pub terms: Vec<(Vec<u32>, F)>,
}

impl<F: Field> SortedPoly<F> {
    pub fn from_poly(p: &Poly<F>, order: &MonomialOrder) -> Self {
        let mut terms: Vec<(Vec<u32>, F)> = p
            .terms()
            .iter()
            .map(|(m, c)| (m.0.clone(), c.clone()))
            .collect();
        terms.sort_by(|a, b| cmp_exps(order, &b.0, &a.0));
        SortedPoly { terms }
    }

    pub fn to_poly(&self, nvars: usize) -> Poly<F> {
        Poly::from_terms(
            nvars,
            self.terms
                .iter()
                .map(|(e, c)| (Monomial(e.clone()), c.clone())),
        )
    }

    pub fn lead(&self) -> &[u32] {
        &self.terms[0].0
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    fn make_monic(&mut self) {
        if let Some((_, c)) = self.terms.first() {
            if !c.is_one() {
                let inv = c.inv().expect("non-zero leading coefficient");
                for t in &mut self.terms {
                    t.1 = t.1.mul(&inv);
                }
            }
        }
    }
}

/// `p - c * x^m * g`, all sorted descending in `order`.
fn sub_mul<F: Field>(
    p: &[(Vec<u32>, F)],
    c: &F,
    m: &[u32],
    g: &[(Vec<u32>, F)],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<(Vec<u32>, F)>, Exceeded> {
    let mut out = Vec::with_capacity(p.len() + g.len());
    let (mut i, mut j) = (0, 0);
    let shifted =
        |t: &(Vec<u32>, F)| -> Vec<u32> { t.0.iter().zip(m).map(|(a, b)| a + b).collect() };
    let mut gj: Option<Vec<u32>> = g.first().map(shifted);
    while i < p.len() || j < g.len() {
        // Every term: over Q one coefficient product can take a good part
        // of a second once coefficients have grown to huge sizes.
        budget.check()?;
        let ord = match (&gj, i < p.len()) {
            (None, _) => Ordering::Greater,
            (Some(_), false) => Ordering::Less,
            (Some(e), true) => cmp_exps(order, &p[i].0, e),
        };
        match ord {
            Ordering::Greater => {
                out.push(p[i].clone());
                i += 1;
            }
            Ordering::Less => {
                out.push((gj.take().unwrap(), c.mul(&g[j].1).neg()));
                j += 1;
                gj = g.get(j).map(shifted);
            }
            Ordering::Equal => {
                let v = p[i].1.sub(&c.mul(&g[j].1));
                if !v.is_zero() {
                    out.push((gj.take().unwrap(), v));
                }
                i += 1;
                j += 1;
                gj = g.get(j).map(shifted);
            }
        }
    }
    Ok(out)
}

/// Divisors available for reduction: monic polynomials with their masks.
struct Reducers<'a, F: Field> {
    polys: Vec<&'a SortedPoly<F>>,
    masks: Vec<u64>,
}

impl<'a, F: Field> Reducers<'a, F> {
    fn new(polys: Vec<&'a SortedPoly<F>>) -> Self {
        let masks = polys.iter().map(|p| divmask(p.lead())).collect();
        Reducers { polys, masks }
    }

    fn find(&self, e: &[u32]) -> Option<&'a SortedPoly<F>> {
        let m = divmask(e);
        self.polys
            .iter()
            .zip(&self.masks)
            .find(|(p, &pm)| pm & !m == 0 && divides(p.lead(), e))
            .map(|(p, _)| *p)
    }
}

/// Full normal form of `p` by the monic `reducers` (top and tail).
fn normal_form<F: Field>(
    mut p: Vec<(Vec<u32>, F)>,
    reducers: &Reducers<'_, F>,
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<(Vec<u32>, F)>, Exceeded> {
    let mut done: Vec<(Vec<u32>, F)> = Vec::new();
    let mut steps = 0u64;
    // `p[i..]` is what is left to reduce.
    let mut i = 0;
    while i < p.len() {
        steps += 1;
        // Every step: over Q one step can cost seconds once coefficients
        // have grown (a lex draw overran a 3 s budget by minutes).
        budget.check()?;
        if steps.is_multiple_of(64) {
            budget.check_terms((p.len() - i + done.len()) as u64)?;
        }
        match reducers.find(&p[i].0) {
            Some(g) => {
                let m: Vec<u32> = p[i].0.iter().zip(g.lead()).map(|(a, b)| a - b).collect();
                let c = p[i].1.clone();
                // The leading terms cancel exactly; skip them.
                p = sub_mul(&p[i + 1..], &c, &m, &g.terms[1..], order, budget)?;
                i = 0;
            }
            None => {
                // Terms leave `p` in descending order, so `done` stays sorted.
                done.push(p[i].clone());
                i += 1;
            }
        }
    }
    Ok(done)
}

fn s_poly<F: Field>(
    f: &SortedPoly<F>,
    g: &SortedPoly<F>,
    lcm: &[u32],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<(Vec<u32>, F)>, Exceeded> {
    let mf: Vec<u32> = lcm.iter().zip(f.lead()).map(|(a, b)| a - b).collect();
    let mg: Vec<u32> = lcm.iter().zip(g.lead()).map(|(a, b)| a - b).collect();
    let one = f.terms[0].1.one_like();
    // x^mf * f (monic) minus x^mg * g (monic), without their equal leads.
    let a = sub_mul(&[], &one.neg(), &mf, &f.terms[1..], order, budget)?;
    sub_mul(&a, &one, &mg, &g.terms[1..], order, budget)
}

fn sugar_of<F: Field>(p: &[(Vec<u32>, F)]) -> u64 {
    p.iter().map(|(e, _)| degree(e)).max().unwrap_or(0)
}

/// The reduced Gröbner basis by Buchberger's algorithm (Gebauer–Möller
/// criteria, sugar strategy), monic and sorted by ascending leading monomial.
pub fn buchberger<F: Field>(
    polys: &[Poly<F>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<Poly<F>>, Exceeded> {
    let Some(nvars) = polys.first().map(|p| p.nvars()) else {
        return Ok(Vec::new());
    };
    let mut basis: Vec<SortedPoly<F>> = Vec::new();
    let mut sugars: Vec<u64> = Vec::new();
    let mut set = PairSet::new();
    let mut inputs: Vec<SortedPoly<F>> = polys
        .iter()
        .filter(|p| !p.is_zero())
        .map(|p| SortedPoly::from_poly(p, order))
        .collect();
    // Small leads first: they make later inputs redundant less often.
    inputs.sort_by(|a, b| cmp_exps(order, a.lead(), b.lead()));
    let mut queue: Vec<(SortedPoly<F>, u64)> = inputs
        .into_iter()
        .map(|p| {
            let s = sugar_of(&p.terms);
            (p, s)
        })
        .collect();
    queue.reverse();
    let mut processed = 0u64;
    loop {
        // Input polynomials enter (reduced) before any pair of higher sugar.
        let next_pair = set
            .pairs
            .iter()
            .enumerate()
            .min_by(|(_, a), (_, b)| {
                a.sugar
                    .cmp(&b.sugar)
                    .then_with(|| cmp_exps(order, &a.lcm, &b.lcm))
            })
            .map(|(k, p)| (k, p.sugar));
        let take_input = match (queue.last(), next_pair) {
            (Some((_, s)), Some((_, ps))) => *s <= ps,
            (Some(_), None) => true,
            (None, Some(_)) => false,
            (None, None) => break,
        };
        let (candidate, sugar) = if take_input {
            let (p, s) = queue.pop().unwrap();
            (p.terms, s)
        } else {
            let (k, _) = next_pair.unwrap();
            let pair = set.pairs.swap_remove(k);
            processed += 1;
            budget.check_pairs(processed)?;
            budget.check_degree(degree(&pair.lcm))?;
            let s = s_poly(&basis[pair.i], &basis[pair.j], &pair.lcm, order, budget)?;
            (s, pair.sugar)
        };
        budget.check()?;
        let active: Vec<&SortedPoly<F>> = basis
            .iter()
            .zip(&set.active)
            .filter(|(_, a)| **a)
            .map(|(p, _)| p)
            .collect();
        let reducers = Reducers::new(active);
        let r = normal_form(candidate, &reducers, order, budget)?;
        if r.is_empty() {
            continue;
        }
        budget.check_terms(r.len() as u64)?;
        budget.check_degree(sugar_of(&r))?;
        let mut r = SortedPoly { terms: r };
        r.make_monic();
        if r.lead().iter().all(|&e| e == 0) {
            let one = r.terms[0].1.clone();
            return Ok(vec![Poly::constant(nvars, one)]);
        }
        let lead = r.lead().to_vec();
        let sugars_ref = &sugars;
        let basis_ref = &basis;
        let new_sugar = sugar;
        set.insert(lead.clone(), |g, l| {
            let sg = sugars_ref[g] + degree(l) - degree(basis_ref[g].lead());
            let sh = new_sugar + degree(l) - degree(&lead);
            sg.max(sh)
        });
        basis.push(r);
        sugars.push(sugar);
    }
    let kept: Vec<SortedPoly<F>> = basis
        .into_iter()
        .zip(&set.active)
        .filter(|(_, a)| **a)
        .map(|(p, _)| p)
        .collect();
    reduce_basis(kept, order, budget).map(|g| g.iter().map(|p| p.to_poly(nvars)).collect())
}

/// From a Gröbner basis to the reduced one: keeps minimal leading
/// monomials, makes monic, reduces tails, sorts by ascending lead.
pub fn reduce_basis<F: Field>(
    g: Vec<SortedPoly<F>>,
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<SortedPoly<F>>, Exceeded> {
    let mut g: Vec<SortedPoly<F>> = g.into_iter().filter(|p| !p.is_zero()).collect();
    for p in &mut g {
        p.make_monic();
    }
    g.sort_by(|a, b| cmp_exps(order, a.lead(), b.lead()));
    let mut minimal: Vec<SortedPoly<F>> = Vec::new();
    for p in g {
        if !minimal.iter().any(|q| divides(q.lead(), p.lead())) {
            minimal.push(p);
        }
    }
    let mut out = Vec::with_capacity(minimal.len());
    for k in 0..minimal.len() {
        let others = Reducers::new(
            minimal
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != k)
                .map(|(_, p)| p)
                .collect(),
        );
        let tail = normal_form(minimal[k].terms[1..].to_vec(), &others, order, budget)?;
        let mut terms = vec![minimal[k].terms[0].clone()];
        terms.extend(tail);
        out.push(SortedPoly { terms });
    }
    Ok(out)
}

/// The remainder of `f` on division by `g` (any polynomials, not
/// necessarily monic or a Gröbner basis).
pub fn remainder<F: Field>(f: &Poly<F>, g: &[Poly<F>], order: &MonomialOrder) -> Poly<F> {
    remainder_within(f, g, order, &Budget::unlimited()).expect("an unlimited budget")
}

/// The non-zero polynomials of `g`, sorted for `order` and made monic.
fn monic_sorted<F: Field>(g: &[Poly<F>], order: &MonomialOrder) -> Vec<SortedPoly<F>> {
    g.iter()
        .filter(|p| !p.is_zero())
        .map(|p| {
            let mut p = SortedPoly::from_poly(p, order);
            p.make_monic();
            p
        })
        .collect()
}

/// `remainder` within a budget.
pub fn remainder_within<F: Field>(
    f: &Poly<F>,
    g: &[Poly<F>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Poly<F>, Exceeded> {
    let monic = monic_sorted(g, order);
    let reducers = Reducers::new(monic.iter().collect());
    let r = normal_form(
        SortedPoly::from_poly(f, order).terms,
        &reducers,
        order,
        budget,
    )?;
    Ok(SortedPoly { terms: r }.to_poly(f.nvars()))
}

/// Whether `g` is a Gröbner basis (every S-pair left by the Gebauer–Möller
/// criteria reduces to zero) and every polynomial of `inputs` reduces to
/// zero by it, i.e. `g` is a Gröbner basis of an ideal containing `inputs`.
pub fn is_groebner_basis_of<F: Field>(
    g: &[Poly<F>],
    inputs: &[Poly<F>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let basis = monic_sorted(g, order);
    let reducers = Reducers::new(basis.iter().collect());
    for f in inputs {
        budget.check()?;
        let r = normal_form(
            SortedPoly::from_poly(f, order).terms,
            &reducers,
            order,
            budget,
        )?;
        if !r.is_empty() {
            return Ok(false);
        }
    }
    let mut set = PairSet::new();
    for p in &basis {
        set.insert(p.lead().to_vec(), |_, l| degree(l));
    }
    for pair in std::mem::take(&mut set.pairs) {
        budget.check()?;
        let s = s_poly(&basis[pair.i], &basis[pair.j], &pair.lcm, order, budget)?;
        if !normal_form(s, &reducers, order, budget)?.is_empty() {
            return Ok(false);
        }
    }
    Ok(true)
}
