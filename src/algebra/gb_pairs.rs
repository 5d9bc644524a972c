//! What both Gröbner engines share: monomial orders on raw exponent slices
//! and critical-pair bookkeeping with the Gebauer–Möller criteria.

use super::monomial::MonomialOrder;
use std::cmp::Ordering;

/// Compares exponent vectors in `order` (see `MonomialOrder::cmp_exponents`).
pub fn cmp_exps(order: &MonomialOrder, a: &[u32], b: &[u32]) -> Ordering {
    order.cmp_exponents(a, b)
}

pub fn divides(a: &[u32], b: &[u32]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y)
}

pub fn lcm(a: &[u32], b: &[u32]) -> Vec<u32> {
    a.iter().zip(b).map(|(x, y)| *x.max(y)).collect()
}

pub fn coprime(a: &[u32], b: &[u32]) -> bool {
    a.iter().zip(b).all(|(x, y)| *x == 0 || *y == 0)
}

pub fn degree(a: &[u32]) -> u64 {
    a.iter().map(|&e| e as u64).sum()
}

/// A bit per variable (variables past 64 share bits): a cheap necessary
/// condition for divisibility, `mask(a) & !mask(b) == 0` if `a | b`.
pub fn divmask(a: &[u32]) -> u64 {
    let mut m = 0u64;
    for (i, &e) in a.iter().enumerate() {
        if e > 0 {
            m |= 1 << (i % 64);
        }
    }
    m
}

/// A critical pair of basis elements `i < j` with the lcm of their leading
/// monomials and the pair's sugar (or degree) for selection.
#[derive(Clone, Debug)]
pub struct Pair {
    pub i: usize,
    pub j: usize,
    pub lcm: Vec<u32>,
    pub sugar: u64,
}

/// The basis as the pair bookkeeping sees it: leading monomials and which
/// elements are still needed (not made redundant by a later element whose
/// leading monomial divides theirs).
#[derive(Default)]
pub struct PairSet {
    pub leads: Vec<Vec<u32>>,
    pub active: Vec<bool>,
    pub pairs: Vec<Pair>,
}

impl PairSet {
    pub fn new() -> Self {
        PairSet::default()
    }

    /// Adds a new basis element with leading monomial `lead` and updates the
    /// pairs (Gebauer–Möller): new pairs whose lcm is strictly divisible by
    /// another new lcm go (chain criterion M), among equal lcms one is kept,
    /// and none if one of them is coprime (product criterion F); old pairs
    /// whose lcm the new lead divides strictly on both sides go (B); old
    /// elements whose lead the new one divides become inactive. `sugar`
    /// gives a new pair's sugar from the other index and the lcm. Returns
    /// the new element's index.
    pub fn insert(&mut self, lead: Vec<u32>, sugar: impl Fn(usize, &[u32]) -> u64) -> usize {
        let h = self.leads.len();
        // New candidate pairs (g, h) with g active.
        let mut cands: Vec<(usize, Vec<u32>, bool)> = (0..h)
            .filter(|&g| self.active[g])
            .map(|g| {
                let l = lcm(&self.leads[g], &lead);
                let cp = coprime(&self.leads[g], &lead);
                (g, l, cp)
            })
            .collect();
        // Criterion M: drop a pair whose lcm is strictly divisible by another's.
        let n = cands.len();
        let mut keep = vec![true; n];
        for a in 0..n {
            for b in 0..n {
                if a != b
                    && keep[b]
                    && divides(&cands[b].1, &cands[a].1)
                    && cands[b].1 != cands[a].1
                {
                    keep[a] = false;
                    break;
                }
            }
        }
        let mut survivors: Vec<(usize, Vec<u32>, bool)> = cands
            .drain(..)
            .zip(keep)
            .filter(|(_, k)| *k)
            .map(|(c, _)| c)
            .collect();
        // Criterion F and the product criterion, per group of equal lcm.
        survivors.sort_by(|a, b| a.1.cmp(&b.1));
        let mut new_pairs = Vec::new();
        let mut k = 0;
        while k < survivors.len() {
            let mut e = k + 1;
            while e < survivors.len() && survivors[e].1 == survivors[k].1 {
                e += 1;
            }
            if !survivors[k..e].iter().any(|c| c.2) {
                let (g, l, _) = &survivors[k];
                new_pairs.push(Pair {
                    i: *g,
                    j: h,
                    sugar: sugar(*g, l),
                    lcm: l.clone(),
                });
            }
            k = e;
        }
        // Criterion B on the old pairs.
        let leads = &self.leads;
        self.pairs.retain(|p| {
            !(divides(&lead, &p.lcm)
                && lcm(&leads[p.i], &lead) != p.lcm
                && lcm(&leads[p.j], &lead) != p.lcm)
        });
        for g in 0..h {
            if self.active[g] && divides(&lead, &self.leads[g]) {
                self.active[g] = false;
            }
        }
        self.pairs.extend(new_pairs);
        self.leads.push(lead);
        self.active.push(true);
        h
    }

    /// Removes and returns the pairs of least sugar (the normal strategy
    /// when sugar is the lcm degree).
    pub fn take_min_sugar(&mut self) -> Vec<Pair> {
        let Some(min) = self.pairs.iter().map(|p| p.sugar).min() else {
            return Vec::new();
        };
        let (sel, rest): (Vec<Pair>, Vec<Pair>) =
            self.pairs.drain(..).partition(|p| p.sugar == min);
        self.pairs = rest;
        sel
    }
}
