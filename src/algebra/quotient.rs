//! Linear algebra in the quotient ring Q[X]/I of a zero-dimensional ideal:
//! the basis of standard monomials, normal forms as coordinate vectors, and
//! minimal polynomials of elements (the eliminants of coordinates and of
//! linear forms).

use super::budget::{Budget, Exceeded};
use super::field::Q;
use super::groebner::reduce;
use super::monomial::{Monomial, MonomialOrder};
use super::poly::{Poly, QPoly};
use super::univariate::UPoly;
use num_traits::{One, Zero};
use std::collections::HashMap;

/// Q[X]/I for a zero-dimensional ideal given by a reduced Gröbner basis.
#[derive(Clone, Debug)]
pub struct Quotient {
    gb: Vec<QPoly>,
    order: MonomialOrder,
    nvars: usize,
    basis: Vec<Monomial>,
    index: HashMap<Monomial, usize>,
}

impl Quotient {
    /// `None` if the ideal is not zero-dimensional. The unit ideal gives the
    /// zero ring (an empty basis).
    pub fn new(
        gb: &[QPoly],
        nvars: usize,
        order: &MonomialOrder,
        budget: &Budget,
    ) -> Result<Option<Self>, Exceeded> {
        let Some(basis) = standard_monomials(gb, nvars, order, budget)? else {
            return Ok(None);
        };
        let index = basis
            .iter()
            .enumerate()
            .map(|(i, m)| (m.clone(), i))
            .collect();
        Ok(Some(Quotient {
            gb: gb.to_vec(),
            order: order.clone(),
            nvars,
            basis,
            index,
        }))
    }

    /// The vector-space dimension: the number of solutions with multiplicity.
    pub fn dim(&self) -> usize {
        self.basis.len()
    }

    pub fn basis(&self) -> &[Monomial] {
        &self.basis
    }

    pub fn nvars(&self) -> usize {
        self.nvars
    }

    pub fn normal_form(&self, f: &QPoly) -> QPoly {
        reduce(f, &self.gb, &self.order)
    }

    /// Coordinates of a normal form in the standard monomial basis.
    pub fn vector(&self, nf: &QPoly) -> Vec<Q> {
        let mut v = vec![Q::zero(); self.basis.len()];
        for (m, c) in nf.terms() {
            let i = self.index[m];
            v[i] = c.clone();
        }
        v
    }

    /// The minimal polynomial of multiplication by `f` (monic; its roots are
    /// the values of `f` at the solutions).
    pub fn minimal_polynomial(&self, f: &QPoly, budget: &Budget) -> Result<UPoly, Exceeded> {
        let mut krylov = Krylov::new();
        let mut power = self.normal_form(&QPoly::from_i64(self.nvars, 1));
        loop {
            budget.check()?;
            if let Some(minpoly) = krylov.push(self.vector(&power)) {
                return Ok(minpoly);
            }
            power = self.normal_form(&power.mul(f));
        }
    }

    /// If the powers `1, f, ..., f^(D-1)` span the quotient (`f` separates
    /// the solutions of a radical ideal), the minimal polynomial of `f` and
    /// each `targets[i]` written as a polynomial in `f`. `None` otherwise.
    pub fn express_in_powers(
        &self,
        f: &QPoly,
        targets: &[QPoly],
        budget: &Budget,
    ) -> Result<Option<(UPoly, Vec<UPoly>)>, Exceeded> {
        let mut krylov = Krylov::new();
        let mut power = self.normal_form(&QPoly::from_i64(self.nvars, 1));
        let minpoly = loop {
            budget.check()?;
            if let Some(m) = krylov.push(self.vector(&power)) {
                break m;
            }
            power = self.normal_form(&power.mul(f));
        };
        if minpoly.deg() != self.dim() {
            return Ok(None);
        }
        let mut out = Vec::with_capacity(targets.len());
        for t in targets {
            budget.check()?;
            let v = self.vector(&self.normal_form(t));
            match krylov.express(v) {
                Some(p) => out.push(p),
                None => return Ok(None),
            }
        }
        Ok(Some((minpoly, out)))
    }
}

/// Incremental Gaussian elimination on the Krylov vectors `f^k`, remembering
/// each row as a combination of the powers.
struct Krylov {
    rows: Vec<(usize, Vec<Q>, Vec<Q>)>,
    count: usize,
}

impl Krylov {
    fn new() -> Self {
        Krylov {
            rows: Vec::new(),
            count: 0,
        }
    }

    /// Adds the next power; on the first linear dependency returns the monic
    /// relation `sum c_k f^k = 0` as a polynomial.
    fn push(&mut self, mut v: Vec<Q>) -> Option<UPoly> {
        let k = self.count;
        self.count += 1;
        let mut combo = vec![Q::zero(); k + 1];
        combo[k] = Q::one();
        for (pivot, row, rc) in &self.rows {
            if v[*pivot].is_zero() {
                continue;
            }
            let a = v[*pivot].clone();
            for (x, r) in v.iter_mut().zip(row) {
                if !r.is_zero() {
                    *x -= &a * r;
                }
            }
            for (x, r) in combo.iter_mut().zip(rc) {
                if !r.is_zero() {
                    *x -= &a * r;
                }
            }
        }
        match v.iter().position(|x| !x.is_zero()) {
            None => Some(UPoly::from_coeffs(combo)),
            Some(p) => {
                let inv = v[p].recip();
                for x in v.iter_mut() {
                    *x *= &inv;
                }
                for x in combo.iter_mut() {
                    *x *= &inv;
                }
                self.rows.push((p, v, combo));
                None
            }
        }
    }

    /// Writes `v` as a combination of the powers pushed so far, if possible.
    fn express(&self, mut v: Vec<Q>) -> Option<UPoly> {
        let mut expr = vec![Q::zero(); self.count];
        for (pivot, row, rc) in &self.rows {
            if v[*pivot].is_zero() {
                continue;
            }
            let a = v[*pivot].clone();
            for (x, r) in v.iter_mut().zip(row) {
                if !r.is_zero() {
                    *x -= &a * r;
                }
            }
            for (x, r) in expr.iter_mut().zip(rc) {
                if !r.is_zero() {
                    *x += &a * r;
                }
            }
        }
        v.iter()
            .all(|x| x.is_zero())
            .then(|| UPoly::from_coeffs(expr))
    }
}

/// The smallest `k` with `x_i^k` a leading monomial, for each variable;
/// `None` if some variable has none (the ideal is not zero-dimensional).
/// Any field: FGLM (`fglm.rs`) reads the staircase of Z/p bases too.
pub fn pure_power_bounds<F: super::field::Field>(
    gb: &[Poly<F>],
    nvars: usize,
    order: &MonomialOrder,
) -> Option<Vec<u32>> {
    let mut bounds: Vec<Option<u32>> = vec![None; nvars];
    for g in gb {
        let Some((lm, _)) = g.leading_term(order) else {
            continue;
        };
        if lm.is_one() {
            return Some(vec![0; nvars]);
        }
        let support: Vec<usize> = (0..nvars).filter(|&v| lm.0[v] > 0).collect();
        if let [v] = support[..] {
            let e = lm.0[v];
            bounds[v] = Some(bounds[v].map_or(e, |b| b.min(e)));
        }
    }
    bounds.into_iter().collect()
}

/// The standard monomials (those no leading monomial divides) of a
/// zero-dimensional ideal, ascending lex; `None` if not zero-dimensional.
pub fn standard_monomials<F: super::field::Field>(
    gb: &[Poly<F>],
    nvars: usize,
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Option<Vec<Monomial>>, Exceeded> {
    let Some(bounds) = pure_power_bounds(gb, nvars, order) else {
        return Ok(None);
    };
    let leads: Vec<Monomial> = gb
        .iter()
        .filter_map(|g| g.leading_term(order).map(|(m, _)| m.clone()))
        .collect();
    if leads.iter().any(|m| m.is_one()) {
        return Ok(Some(Vec::new()));
    }
    let mut out = Vec::new();
    let mut current = Monomial::one(nvars);
    walk(0, &mut current, &bounds, &leads, &mut out, budget)?;
    Ok(Some(out))
}

/// Depth-first over exponent vectors; a monomial divisible by a leading
/// monomial has only such multiples, so the branch stops there.
fn walk(
    var: usize,
    current: &mut Monomial,
    bounds: &[u32],
    leads: &[Monomial],
    out: &mut Vec<Monomial>,
    budget: &Budget,
) -> Result<(), Exceeded> {
    if var == bounds.len() {
        out.push(current.clone());
        budget.check_terms(out.len() as u64)?;
        if out.len().is_multiple_of(1024) {
            budget.check()?;
        }
        return Ok(());
    }
    for e in 0..bounds[var] {
        current.0[var] = e;
        if leads.iter().any(|l| l.divides(current)) {
            break;
        }
        walk(var + 1, current, bounds, leads, out, budget)?;
    }
    current.0[var] = 0;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::groebner::groebner_basis;

    #[test]
    fn minimal_polynomials_in_a_quotient() {
        // x^2 - 2, y^2 - 3: x + y has minimal polynomial t^4 - 10t^2 + 1.
        let x = QPoly::q_var(2, 0);
        let y = QPoly::q_var(2, 1);
        let f1 = &x.pow(2) - &QPoly::from_i64(2, 2);
        let f2 = &y.pow(2) - &QPoly::from_i64(2, 3);
        let b = Budget::unlimited();
        let gb = groebner_basis(&[f1, f2], &MonomialOrder::Grevlex, &b).unwrap();
        let qr = Quotient::new(&gb, 2, &MonomialOrder::Grevlex, &b)
            .unwrap()
            .unwrap();
        assert_eq!(qr.dim(), 4);
        let t = &x + &y;
        assert_eq!(
            qr.minimal_polynomial(&t, &b).unwrap(),
            UPoly::from_i64s(&[1, 0, -10, 0, 1])
        );
        assert_eq!(
            qr.minimal_polynomial(&x, &b).unwrap(),
            UPoly::from_i64s(&[-2, 0, 1])
        );
        // x = (t^3 - 9t)/2 where t = x + y... check by expressing.
        let (m, exprs) = qr
            .express_in_powers(&t, &[x.clone(), y.clone()], &b)
            .unwrap()
            .unwrap();
        assert_eq!(m.deg(), 4);
        let xt = &exprs[0];
        // Substituting back: xt(t) - x must vanish in the quotient.
        let back = xt
            .coeffs()
            .iter()
            .enumerate()
            .fold(QPoly::zero(2), |acc, (k, c)| {
                acc.add(&t.pow(k as u32).scale(c))
            });
        assert!(qr.normal_form(&back.sub(&x)).is_zero());
        // x alone does not separate.
        assert!(qr.express_in_powers(&x, &[], &b).unwrap().is_none());
    }
}
