//! F4 over Z/p (p < 2^31): Faugère's linear-algebra Buchberger.
//!
//! Monomials are interned in a hash table (exponents stored once, hash of a
//! product = sum of hashes); polynomials are rows of monomial ids with u32
//! coefficients. Each round takes the pairs of least lcm degree (normal
//! strategy), builds the Macaulay matrix by symbolic preprocessing, and
//! reduces the non-pivot rows against the pivots in a dense i64 accumulator
//! whose entries stay in [0, p^2) without a division per operation (delayed
//! reduction). Pairs are filtered by the Gebauer–Möller criteria.

use super::budget::{Budget, Exceeded};
use super::field::{Field, Zp};
use super::gb_pairs::{cmp_exps, degree, PairSet};
use super::monomial::{Monomial, MonomialOrder};
use super::poly::Poly;
use std::cmp::Ordering;

/// Interned monomials.
struct MonTable {
    nvars: usize,
    exps: Vec<u32>,
    deg: Vec<u32>,
    mask: Vec<u64>,
    hash: Vec<u64>,
    slots: Vec<u32>,
    rnd: Vec<u64>,
}

impl MonTable {
    fn new(nvars: usize) -> Self {
        // Fixed odd multipliers: hashing is deterministic run to run.
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let rnd = (0..nvars)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                s | 1
            })
            .collect();
        MonTable {
            nvars,
            exps: Vec::new(),
            deg: Vec::new(),
            mask: Vec::new(),
            hash: Vec::new(),
            slots: vec![0; 1 << 12],
            rnd,
        }
    }

    fn len(&self) -> usize {
        self.deg.len()
    }

    fn exps(&self, m: u32) -> &[u32] {
        let n = self.nvars;
        &self.exps[m as usize * n..(m as usize + 1) * n]
    }

    fn hash_of(&self, e: &[u32]) -> u64 {
        e.iter().zip(&self.rnd).fold(0u64, |h, (&x, &r)| {
            h.wrapping_add((x as u64).wrapping_mul(r))
        })
    }

    fn grow(&mut self) {
        let size = self.slots.len() * 2;
        let mut slots = vec![0u32; size];
        for (k, &h) in self.hash.iter().enumerate() {
            let mut i = (h as usize) & (size - 1);
            while slots[i] != 0 {
                i = (i + 1) & (size - 1);
            }
            slots[i] = k as u32 + 1;
        }
        self.slots = slots;
    }

    /// The id of the monomial with exponents `e` and hash `h`.
    fn intern(&mut self, e: &[u32], h: u64) -> u32 {
        let size = self.slots.len();
        let mut i = (h as usize) & (size - 1);
        loop {
            let s = self.slots[i];
            if s == 0 {
                break;
            }
            let k = s - 1;
            if self.hash[k as usize] == h && self.exps(k) == e {
                return k;
            }
            i = (i + 1) & (size - 1);
        }
        let k = self.len() as u32;
        self.slots[i] = k + 1;
        self.exps.extend_from_slice(e);
        self.deg.push(e.iter().sum());
        let mut mask = 0u64;
        for (v, &x) in e.iter().enumerate() {
            if x > 0 {
                mask |= 1 << (v % 64);
            }
        }
        self.mask.push(mask);
        self.hash.push(h);
        if self.len() * 2 > size {
            self.grow();
        }
        k
    }

    fn insert(&mut self, e: &[u32]) -> u32 {
        let h = self.hash_of(e);
        self.intern(e, h)
    }

    fn mul(&mut self, a: u32, b: u32, buf: &mut Vec<u32>) -> u32 {
        buf.clear();
        let n = self.nvars;
        let (ea, eb) = (a as usize * n, b as usize * n);
        for v in 0..n {
            buf.push(self.exps[ea + v] + self.exps[eb + v]);
        }
        let h = self.hash[a as usize].wrapping_add(self.hash[b as usize]);
        self.intern(buf, h)
    }

    /// `a / b` if `b` divides `a`.
    fn div(&mut self, a: u32, b: u32, buf: &mut Vec<u32>) -> Option<u32> {
        if !self.divides(b, a) {
            return None;
        }
        buf.clear();
        let n = self.nvars;
        let (ea, eb) = (a as usize * n, b as usize * n);
        for v in 0..n {
            buf.push(self.exps[ea + v] - self.exps[eb + v]);
        }
        let h = self.hash[a as usize].wrapping_sub(self.hash[b as usize]);
        Some(self.intern(buf, h))
    }

    fn divides(&self, a: u32, b: u32) -> bool {
        if self.mask[a as usize] & !self.mask[b as usize] != 0 {
            return false;
        }
        let n = self.nvars;
        let (ea, eb) = (a as usize * n, b as usize * n);
        (0..n).all(|v| self.exps[ea + v] <= self.exps[eb + v])
    }

    fn cmp(&self, order: &MonomialOrder, a: u32, b: u32) -> Ordering {
        if a == b {
            return Ordering::Equal;
        }
        if let MonomialOrder::Grevlex = order {
            match self.deg[a as usize].cmp(&self.deg[b as usize]) {
                Ordering::Equal => {}
                o => return o,
            }
            let (ea, eb) = (self.exps(a), self.exps(b));
            for v in (0..self.nvars).rev() {
                if ea[v] != eb[v] {
                    return eb[v].cmp(&ea[v]);
                }
            }
            return Ordering::Equal;
        }
        cmp_exps(order, self.exps(a), self.exps(b))
    }
}

/// A monic polynomial: monomial ids in descending order, coefficients.
#[derive(Clone)]
struct Row {
    mons: Vec<u32>,
    coefs: Vec<u32>,
}

/// A matrix row before reduction: multiplier times basis element.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
struct Product {
    mult: u32,
    poly: u32,
}

fn inv_mod(a: u32, p: u32) -> u32 {
    Zp {
        value: a,
        modulus: p,
    }
    .inv()
    .expect("non-zero")
    .value
}

/// Which matrix rows of each F4 round gave new basis elements, as
/// (multiplier, basis index): learnt on one prime, it lets the other primes
/// of a multi-modular run skip the rows that reduce to zero.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    rounds: Vec<std::collections::HashSet<(Vec<u32>, u32)>>,
}

/// Whether a run learns a trace, follows one, or neither.
pub enum TraceMode<'t> {
    Off,
    Record(&'t mut Trace),
    Replay(&'t Trace),
}

struct Engine<'a, 't> {
    trace: TraceMode<'t>,
    round: usize,
    useful: Vec<Product>,
    p: u32,
    order: &'a MonomialOrder,
    budget: &'a Budget,
    mons: MonTable,
    basis: Vec<Row>,
    /// The sugar of each basis element (Giovini et al.): in lex the
    /// leading monomial's degree says little, and selecting pairs by lcm
    /// degree alone made some lex bases explode (> 1 GB where Buchberger
    /// with sugar needs half a second).
    sugars: Vec<u64>,
    set: PairSet,
    buf: Vec<u32>,
}

/// The rows of a matrix with their monomials, and its columns (unsorted).
struct Preprocessed {
    pivots: Vec<(u32, Product, Vec<u32>)>,
    todo: Vec<(Product, Vec<u32>)>,
    columns: Vec<u32>,
}

/// Sparse matrix rows in column indices (column 0 is the largest monomial).
struct SparseRow {
    cols: Vec<u32>,
    coefs: Vec<u32>,
}

impl Engine<'_, '_> {
    fn lead(&self, k: usize) -> u32 {
        self.basis[k].mons[0]
    }

    /// An active basis element whose lead divides `m`, preferring the
    /// shortest (fewer terms, less fill-in).
    fn find_reducer(&self, m: u32) -> Option<usize> {
        let mut best: Option<usize> = None;
        for (k, &a) in self.set.active.iter().enumerate() {
            if a && self.mons.divides(self.lead(k), m) {
                match best {
                    Some(b) if self.basis[b].mons.len() <= self.basis[k].mons.len() => {}
                    _ => best = Some(k),
                }
            }
        }
        best
    }

    fn product_mons(&mut self, pr: Product, out: &mut Vec<u32>) {
        out.clear();
        let n = self.basis[pr.poly as usize].mons.len();
        for t in 0..n {
            let m = self.basis[pr.poly as usize].mons[t];
            let id = self.mons.mul(m, pr.mult, &mut self.buf);
            out.push(id);
        }
    }

    /// Symbolic preprocessing: adds reducer rows for every monomial that a
    /// basis lead divides. `pivots` starts with the rows whose lead is
    /// already covered; returns (reducer products keyed by their lead
    /// monomial, all monomials of the matrix).
    fn preprocess(
        &mut self,
        pivots: Vec<(u32, Product)>,
        todo: &[Product],
    ) -> Result<Preprocessed, Exceeded> {
        let mut seen = vec![false; self.mons.len()];
        let mut columns: Vec<u32> = Vec::new();
        let mut stack: Vec<u32> = Vec::new();
        let mark = |m: u32, seen: &mut Vec<bool>, columns: &mut Vec<u32>, stack: &mut Vec<u32>| {
            if m as usize >= seen.len() {
                seen.resize(m as usize + 1, false);
            }
            if !seen[m as usize] {
                seen[m as usize] = true;
                columns.push(m);
                stack.push(m);
            }
        };
        for &(lead, _) in &pivots {
            if lead as usize >= seen.len() {
                seen.resize(lead as usize + 1, false);
            }
            if !seen[lead as usize] {
                seen[lead as usize] = true;
                columns.push(lead);
            }
        }
        let mut pivot_rows = Vec::with_capacity(pivots.len());
        for (lead, pr) in pivots {
            let mut ms = Vec::new();
            self.product_mons(pr, &mut ms);
            for &m in &ms {
                mark(m, &mut seen, &mut columns, &mut stack);
            }
            pivot_rows.push((lead, pr, ms));
        }
        let mut todo_rows = Vec::with_capacity(todo.len());
        for &pr in todo {
            let mut ms = Vec::new();
            self.product_mons(pr, &mut ms);
            for &m in &ms {
                mark(m, &mut seen, &mut columns, &mut stack);
            }
            todo_rows.push((pr, ms));
        }
        let mut count = 0u64;
        while let Some(m) = stack.pop() {
            count += 1;
            if count.is_multiple_of(256) {
                self.budget.check()?;
            }
            if let Some(k) = self.find_reducer(m) {
                let lead = self.lead(k);
                let mult = self.mons.div(m, lead, &mut self.buf).expect("divides");
                let pr = Product {
                    mult,
                    poly: k as u32,
                };
                let mut ms = Vec::new();
                self.product_mons(pr, &mut ms);
                for &t in &ms[1..] {
                    mark(t, &mut seen, &mut columns, &mut stack);
                }
                pivot_rows.push((m, pr, ms));
            }
        }
        Ok(Preprocessed {
            pivots: pivot_rows,
            todo: todo_rows,
            columns,
        })
    }

    fn to_sparse(&self, pr: Product, mons: &[u32], col_of: &[u32]) -> SparseRow {
        SparseRow {
            cols: mons.iter().map(|&m| col_of[m as usize]).collect(),
            coefs: self.basis[pr.poly as usize].coefs.clone(),
        }
    }

    /// Builds and reduces the matrix of `todo` rows against `pivot` rows;
    /// with `tail_only`, reduces each todo row's tail (keeping its lead)
    /// and returns all of them, else returns the rows that became new
    /// pivots. Results are monic rows of monomial ids.
    fn reduce_matrix(
        &mut self,
        pivots: Vec<(u32, Product)>,
        todo: Vec<Product>,
        tail_only: bool,
    ) -> Result<Vec<Row>, Exceeded> {
        let Preprocessed {
            pivots,
            todo,
            mut columns,
        } = self.preprocess(pivots, &todo)?;
        let order = self.order;
        let mons = &self.mons;
        columns.sort_unstable_by(|&a, &b| mons.cmp(order, b, a));
        let mut col_of = vec![u32::MAX; self.mons.len()];
        for (c, &m) in columns.iter().enumerate() {
            col_of[m as usize] = c as u32;
        }
        let ncols = columns.len();
        let mut pivot_rows: Vec<Option<SparseRow>> = (0..ncols).map(|_| None).collect();
        let mut nnz = 0u64;
        for (lead, pr, ms) in pivots {
            let r = self.to_sparse(pr, &ms, &col_of);
            nnz += r.cols.len() as u64;
            let c = col_of[lead as usize] as usize;
            if pivot_rows[c].is_none() {
                pivot_rows[c] = Some(r);
            }
        }
        let mut todo_rows: Vec<(SparseRow, Product)> = todo
            .iter()
            .map(|(pr, ms)| (self.to_sparse(*pr, ms, &col_of), *pr))
            .collect();
        nnz += todo_rows.iter().map(|r| r.0.cols.len() as u64).sum::<u64>();
        self.budget.check_terms(nnz)?;
        self.budget.check()?;
        // Sparse rows with the lowest leads first pivot fewer columns.
        // Ties broken by content, not by monomial ids, so that a traced run
        // meets the rows in the same order as the run that learnt the trace.
        let mons = &self.mons;
        todo_rows.sort_by(|a, b| {
            b.0.cols[0]
                .cmp(&a.0.cols[0])
                .then(a.1.poly.cmp(&b.1.poly))
                .then_with(|| mons.exps(a.1.mult).cmp(mons.exps(b.1.mult)))
        });

        let p = self.p as i64;
        let p2 = p * p;
        let mut dense = vec![0i64; ncols];
        let mut out: Vec<Row> = Vec::new();
        for (k, (row, product)) in todo_rows.iter().enumerate() {
            if k % 16 == 0 {
                self.budget.check()?;
            }
            for (&c, &v) in row.cols.iter().zip(&row.coefs) {
                dense[c as usize] = v as i64;
            }
            let first = row.cols[0] as usize;
            let start = if tail_only { first + 1 } else { first };
            let mut new_lead: Option<usize> = None;
            for c in start..ncols {
                let d = dense[c];
                if d == 0 {
                    continue;
                }
                let v = d % p;
                if v == 0 {
                    dense[c] = 0;
                    continue;
                }
                match &pivot_rows[c] {
                    Some(piv) => {
                        dense[c] = 0;
                        for (&pc, &pv) in piv.cols[1..].iter().zip(&piv.coefs[1..]) {
                            let x = dense[pc as usize] - v * pv as i64;
                            dense[pc as usize] = x + ((x >> 63) & p2);
                        }
                    }
                    None => {
                        dense[c] = v;
                        if !tail_only {
                            new_lead = Some(c);
                            break;
                        }
                    }
                }
            }
            if tail_only {
                let mut r = SparseRow {
                    cols: vec![first as u32],
                    coefs: vec![1],
                };
                dense[first] = 0;
                for (c, d) in dense.iter_mut().enumerate().skip(first + 1) {
                    if *d != 0 {
                        let v = (*d % p) as u32;
                        if v != 0 {
                            r.cols.push(c as u32);
                            r.coefs.push(v);
                        }
                        *d = 0;
                    }
                }
                out.push(Row {
                    mons: r.cols.iter().map(|&c| columns[c as usize]).collect(),
                    coefs: r.coefs,
                });
                continue;
            }
            let Some(lead) = new_lead else {
                continue;
            };
            let inv = inv_mod(dense[lead] as u32, self.p) as i64;
            let mut r = SparseRow {
                cols: Vec::new(),
                coefs: Vec::new(),
            };
            for (c, d) in dense.iter_mut().enumerate().skip(lead) {
                if *d != 0 {
                    let v = (*d % p) * inv % p;
                    if v != 0 {
                        r.cols.push(c as u32);
                        r.coefs.push(v as u32);
                    }
                    *d = 0;
                }
            }
            out.push(Row {
                mons: r.cols.iter().map(|&c| columns[c as usize]).collect(),
                coefs: r.coefs.clone(),
            });
            self.useful.push(*product);
            pivot_rows[lead] = Some(r);
        }
        Ok(out)
    }

    /// Adds a basis element whose sugar is at least `sugar` (its own total
    /// degree counts too).
    fn insert(&mut self, row: Row, sugar: u64) {
        let lead = self.mons.exps(row.mons[0]).to_vec();
        let own = row
            .mons
            .iter()
            .map(|&m| self.mons.deg[m as usize] as u64)
            .max()
            .unwrap_or(0);
        let sugar = sugar.max(own);
        let (sugars, basis, mons) = (&self.sugars, &self.basis, &self.mons);
        let lead_deg = degree(&lead);
        self.set.insert(lead.clone(), |g, l| {
            let dg = mons.deg[basis[g].mons[0] as usize] as u64;
            (sugars[g] + degree(l) - dg).max(sugar + degree(l) - lead_deg)
        });
        self.basis.push(row);
        self.sugars.push(sugar);
    }

    fn run(&mut self) -> Result<(), Exceeded> {
        let mut processed = 0u64;
        while !self.set.pairs.is_empty() {
            self.budget.check()?;
            let sel = self.set.take_min_sugar();
            processed += sel.len() as u64;
            self.budget.check_pairs(processed)?;
            self.budget.check_degree(sel[0].sugar)?;
            let mut pivots: Vec<(u32, Product)> = Vec::new();
            let mut todo: Vec<Product> = Vec::new();
            let mut lead_taken = std::collections::HashSet::new();
            let mut rows_seen = std::collections::HashSet::new();
            for pair in &sel {
                let l = self.mons.insert(&pair.lcm);
                for k in [pair.i, pair.j] {
                    let lead = self.lead(k);
                    let mult = self.mons.div(l, lead, &mut self.buf).expect("lcm");
                    let pr = Product {
                        mult,
                        poly: k as u32,
                    };
                    if !rows_seen.insert(pr) {
                        continue;
                    }
                    if lead_taken.insert(l) {
                        pivots.push((l, pr));
                    } else {
                        todo.push(pr);
                    }
                }
            }
            let round = self.round;
            self.round += 1;
            if let TraceMode::Replay(trace) = self.trace {
                if let Some(useful) = trace.rounds.get(round) {
                    let mons = &self.mons;
                    todo.retain(|pr| useful.contains(&(mons.exps(pr.mult).to_vec(), pr.poly)));
                    if todo.is_empty() {
                        continue;
                    }
                }
            }
            self.useful.clear();
            let new_rows = self.reduce_matrix(pivots, todo, false)?;
            if let TraceMode::Record(trace) = &mut self.trace {
                let mons = &self.mons;
                trace.rounds.push(
                    self.useful
                        .iter()
                        .map(|pr| (mons.exps(pr.mult).to_vec(), pr.poly))
                        .collect(),
                );
            }
            for r in new_rows {
                if self.mons.deg[r.mons[0] as usize] == 0 {
                    // The unit ideal.
                    self.basis = vec![r];
                    self.set = PairSet::new();
                    return Ok(());
                }
                self.insert(r, sel[0].sugar);
            }
        }
        Ok(())
    }

    /// The reduced basis from the active elements.
    fn reduced(&mut self) -> Result<Vec<Row>, Exceeded> {
        let mut keep: Vec<usize> = (0..self.basis.len())
            .filter(|&k| self.set.active.get(k).copied().unwrap_or(true))
            .collect();
        // Active leads are pairwise non-dividing except for equal leads.
        keep.sort_by(|&a, &b| self.mons.cmp(self.order, self.lead(a), self.lead(b)));
        keep.dedup_by(|a, b| self.basis[*a].mons[0] == self.basis[*b].mons[0]);
        let mut minimal: Vec<usize> = Vec::new();
        for k in keep {
            if !minimal
                .iter()
                .any(|&q| self.mons.divides(self.lead(q), self.lead(k)))
            {
                minimal.push(k);
            }
        }
        // Only the minimal elements may serve as reducers now.
        let active: Vec<bool> = (0..self.basis.len())
            .map(|k| minimal.contains(&k))
            .collect();
        self.set.active = active;
        let zeros = vec![0u32; self.mons.nvars];
        let one = self.mons.insert(&zeros);
        let pivots: Vec<(u32, Product)> = minimal
            .iter()
            .map(|&k| {
                (
                    self.lead(k),
                    Product {
                        mult: one,
                        poly: k as u32,
                    },
                )
            })
            .collect();
        let todo: Vec<Product> = pivots.iter().map(|p| p.1).collect();
        let mut rows = self.reduce_matrix(pivots, todo, true)?;
        rows.sort_by(|a, b| self.mons.cmp(self.order, a.mons[0], b.mons[0]));
        Ok(rows)
    }
}

/// The reduced Gröbner basis over Z/p by F4. All inputs must share one
/// prime modulus below 2^31.
pub fn f4(
    polys: &[Poly<Zp>],
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Vec<Poly<Zp>>, Exceeded> {
    f4_traced(polys, order, budget, TraceMode::Off)
}

/// `f4`, learning or following a `Trace`. A followed trace from another
/// prime gives the right basis when that prime and this one behave alike
/// (the multi-modular engine confirms its result on an untraced prime).
pub fn f4_traced(
    polys: &[Poly<Zp>],
    order: &MonomialOrder,
    budget: &Budget,
    trace: TraceMode<'_>,
) -> Result<Vec<Poly<Zp>>, Exceeded> {
    let inputs: Vec<&Poly<Zp>> = polys.iter().filter(|p| !p.is_zero()).collect();
    let Some(first) = inputs.first() else {
        return Ok(Vec::new());
    };
    let nvars = first.nvars();
    let p = first.terms()[0].1.modulus;
    let mut engine = Engine {
        trace,
        round: 0,
        useful: Vec::new(),
        p,
        order,
        budget,
        mons: MonTable::new(nvars),
        basis: Vec::new(),
        sugars: Vec::new(),
        set: PairSet::new(),
        buf: Vec::new(),
    };
    let mut rows: Vec<Row> = inputs
        .iter()
        .map(|f| {
            let mut terms: Vec<(u32, u32)> = f
                .terms()
                .iter()
                .map(|(m, c)| (engine.mons.insert(&m.0), c.value))
                .collect();
            terms.sort_by(|a, b| engine.mons.cmp(order, b.0, a.0));
            let inv = inv_mod(terms[0].1, p) as u64;
            Row {
                mons: terms.iter().map(|t| t.0).collect(),
                coefs: terms
                    .iter()
                    .map(|t| (t.1 as u64 * inv % p as u64) as u32)
                    .collect(),
            }
        })
        .collect();
    rows.sort_by(|a, b| engine.mons.cmp(order, a.mons[0], b.mons[0]));
    for r in rows {
        if engine.mons.deg[r.mons[0] as usize] == 0 {
            return Ok(vec![Poly::constant(nvars, Zp::new(1, p))]);
        }
        engine.insert(r, 0);
    }
    engine.run()?;
    let rows = engine.reduced()?;
    Ok(rows
        .iter()
        .map(|r| {
            Poly::from_terms(
                nvars,
                r.mons.iter().zip(&r.coefs).map(|(&m, &c)| {
                    (
                        Monomial(engine.mons.exps(m).to_vec()),
                        Zp {
                            value: c,
                            modulus: p,
                        },
                    )
                }),
            )
        })
        .collect())
}
