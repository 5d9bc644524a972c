//! Linear algebra in the quotient ring Q[X]/I of a zero-dimensional ideal:
//! the basis of standard monomials, normal forms as coordinate vectors, and
//! minimal polynomials of elements (the eliminants of coordinates and of
//! linear forms).

use super::budget::{Budget, Exceeded};
use super::field::Q;
use super::groebner::reduce;
use super::monomial::{Monomial, MonomialOrder};
use super::poly::QPoly;
use super::staircase::standard_monomials;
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
        self.reduce(&mut v, &mut combo);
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
        let mut minus = vec![Q::zero(); self.count];
        self.reduce(&mut v, &mut minus);
        v.iter()
            .all(|x| x.is_zero())
            .then(|| UPoly::from_coeffs(minus.into_iter().map(|x| -x).collect()))
    }

    /// Reduces `v` by the rows, subtracting from `combo` the combinations
    /// of powers that were taken off.
    fn reduce(&self, v: &mut [Q], combo: &mut [Q]) {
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
    }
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
