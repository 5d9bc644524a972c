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

use super::budget::{Budget, Exceeded};
use super::field::Field;
use super::monomial::{Monomial, MonomialOrder};
use super::poly::Poly;
use super::quotient::standard_monomials;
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
    convert(&mult, to, &one, budget).map(Some)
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

/// The FGLM walk proper: monomials in increasing `to` order, from 1 up
/// through the multiples of the new staircase by one variable.
fn convert<F: Field>(
    mult: &Multiplication<F>,
    to: &MonomialOrder,
    one: &F,
    budget: &Budget,
) -> Result<Vec<Poly<F>>, Exceeded> {
    let nvars = mult.nvars;
    let unit = Monomial::one(nvars);
    let mut nf_one = vec![mult.zero.clone(); mult.dim()];
    let at = mult
        .staircase
        .iter()
        .position(|m| *m == unit)
        .expect("1 is on the staircase of a proper ideal");
    nf_one[at] = one.clone();

    let mut basis: Vec<Poly<F>> = Vec::new();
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
                    let tail = combo
                        .into_iter()
                        .zip(&staircase)
                        .filter(|(c, _)| !c.is_zero())
                        .map(|(c, s)| (s.clone(), c.neg()));
                    let terms = std::iter::once((m.clone(), one.clone())).chain(tail);
                    basis.push(Poly::from_terms(nvars, terms));
                    leads.push(m);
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
    Ok(basis)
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
}
