//! Exact counting of the real points of a zero-dimensional ideal with sign
//! conditions, by Hermite's quadratic forms (Tarski queries) on the
//! quotient algebra, and the distinct real values of a polynomial over them.
//!
//! This is the smallest piece of real solving the verdicts need; it works
//! from any reduced Gröbner basis (grevlex) and uses only linear algebra
//! over Q, so every count is exact.

use crate::algebra::real_roots::{real_roots, RealRoot};
use crate::algebra::univariate::UPoly;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use num_traits::{One, Signed, Zero};

use crate::algebra::field::Q;

/// Krull dimension of the ideal whose Gröbner basis is `gb` (any order):
/// the largest set of variables containing the support of no leading
/// monomial. `None` for the unit ideal.
pub fn dimension(gb: &[QPoly], order: &MonomialOrder, nvars: usize) -> Option<usize> {
    let (d, _) = crate::algebra::ideal::dimension(gb, nvars, order);
    usize::try_from(d).ok()
}

/// The quotient algebra Q[x]/I of a zero-dimensional ideal (`algebra::
/// quotient::Quotient`) with what Hermite's forms need: the products and
/// traces of its basis.
pub struct TracedQuotient {
    algebra: crate::algebra::quotient::Quotient,
    nvars: usize,
    /// Coordinates of NF(b_i * b_j), row-major (i, j).
    products: Vec<Vec<Q>>,
    /// Tr(multiplication by b_m) for each basis element.
    traces: Vec<Q>,
}

impl TracedQuotient {
    /// `None` unless the ideal (reduced basis `gb` for `order`) is
    /// zero-dimensional and not the unit ideal.
    pub fn new(
        gb: &[QPoly],
        order: &MonomialOrder,
        nvars: usize,
        budget: &Budget,
    ) -> Result<Option<TracedQuotient>, Exceeded> {
        if dimension(gb, order, nvars) != Some(0) {
            return Ok(None);
        }
        let Some(algebra) = crate::algebra::quotient::Quotient::new(gb, nvars, order, budget)?
        else {
            return Ok(None);
        };
        let mut q = TracedQuotient {
            algebra,
            nvars,
            products: Vec::new(),
            traces: Vec::new(),
        };
        let basis = q.algebra.basis();
        let d = basis.len();
        // The table below holds d^3 rationals: refuse it before it fills
        // the memory.
        budget.check_terms((d as u64).saturating_pow(3))?;
        let mut products: Vec<Vec<Q>> = Vec::with_capacity(d * d);
        for i in 0..d {
            for j in 0..d {
                budget.check()?;
                if j < i {
                    let c = products[j * d + i].clone();
                    products.push(c);
                    continue;
                }
                let m = basis[i].mul(&basis[j]);
                products.push(q.coords(&QPoly::monomial(m, Q::one())));
            }
        }
        let traces = (0..d)
            .map(|m| (0..d).map(|k| products[m * d + k][k].clone()).sum())
            .collect();
        q.products = products;
        q.traces = traces;
        Ok(Some(q))
    }

    /// The number of complex solutions counted with multiplicity (Singular's
    /// `vdim`).
    pub fn vdim(&self) -> usize {
        self.algebra.dim()
    }

    /// Coordinates of the normal form of `f` in the standard basis.
    pub fn coords(&self, f: &QPoly) -> Vec<Q> {
        self.algebra.vector(&self.algebra.normal_form(f))
    }

    /// The matrix of multiplication by `f`: column k is NF(f * b_k).
    pub fn mult_matrix(&self, f: &QPoly, budget: &Budget) -> Result<Matrix, Exceeded> {
        let d = self.vdim();
        let mut cols = Vec::with_capacity(d);
        for b in self.algebra.basis() {
            budget.check()?;
            cols.push(self.coords(&f.mul_term(b, &Q::one())));
        }
        let mut m = Matrix::zero(d);
        for (k, col) in cols.into_iter().enumerate() {
            for (i, c) in col.into_iter().enumerate() {
                m.a[i][k] = c;
            }
        }
        Ok(m)
    }

    /// The Tarski query TaQ(g) = Σ over real roots of sign g, as the
    /// signature of the Hermite form Tr(g b_i b_j). `mg` is the
    /// multiplication matrix of g.
    pub fn tarski(&self, mg: &Matrix, budget: &Budget) -> Result<i64, Exceeded> {
        let (pos, neg) = inertia(self.hermite(mg, budget)?, budget)?;
        Ok(pos as i64 - neg as i64)
    }

    /// The number of distinct complex solutions where `g` does not vanish
    /// (all of them for `None`): the rank of the Hermite form of g.
    pub fn distinct_where_nonzero(
        &self,
        g: Option<&QPoly>,
        budget: &Budget,
    ) -> Result<usize, Exceeded> {
        let mg = match g {
            Some(g) => self.mult_matrix(g, budget)?,
            None => Matrix::identity(self.vdim()),
        };
        let (pos, neg) = inertia(self.hermite(&mg, budget)?, budget)?;
        Ok(pos + neg)
    }

    /// The Hermite form Tr(g b_i b_j); `mg` is the multiplication matrix
    /// of g.
    fn hermite(&self, mg: &Matrix, budget: &Budget) -> Result<Matrix, Exceeded> {
        let d = self.vdim();
        // w = M_g^T * traces: the trace functional composed with g.
        let w: Vec<Q> = (0..d)
            .map(|k| (0..d).map(|i| &mg.a[i][k] * &self.traces[i]).sum())
            .collect();
        let mut h = Matrix::zero(d);
        for i in 0..d {
            for j in i..d {
                budget.check()?;
                let p = &self.products[i * d + j];
                let v: Q = p.iter().zip(&w).map(|(a, b)| a * b).sum();
                h.a[i][j] = v.clone();
                h.a[j][i] = v;
            }
        }
        Ok(h)
    }

    /// Real points of the ideal where every polynomial of `positive` is
    /// strictly positive, counted without multiplicity.
    pub fn count_real(&self, positive: &[QPoly], budget: &Budget) -> Result<u64, Exceeded> {
        let mats: Vec<Matrix> = positive
            .iter()
            .map(|g| self.mult_matrix(g, budget))
            .collect::<Result<_, _>>()?;
        self.count_real_mats(&mats, budget)
    }

    /// As `count_real`, with the multiplication matrices given.
    pub fn count_real_mats(&self, mats: &[Matrix], budget: &Budget) -> Result<u64, Exceeded> {
        // #{all g_i > 0} = 2^-k Σ_{e ∈ {1,2}^k} TaQ(Π g_i^e_i): the factor
        // (sign g + sign g^2)/2 is 1 where g > 0 and 0 elsewhere.
        let k = mats.len();
        let squares: Vec<Matrix> = mats.iter().map(|m| m.mul(m)).collect();
        let d = self.vdim();
        let mut total: i64 = 0;
        for mask in 0..(1u64 << k) {
            budget.check()?;
            let mut m = Matrix::identity(d);
            for i in 0..k {
                m = if mask & (1 << i) != 0 {
                    m.mul(&squares[i])
                } else {
                    m.mul(&mats[i])
                };
            }
            total += self.tarski(&m, budget)?;
        }
        debug_assert!(total >= 0 && total % (1i64 << k) == 0);
        Ok((total >> k) as u64)
    }

    /// The minimal polynomial of multiplication by `f`, made square-free:
    /// its roots are the values of `f` at the complex points.
    pub fn value_polynomial(&self, f: &QPoly, budget: &Budget) -> Result<UPoly, Exceeded> {
        Ok(self
            .algebra
            .minimal_polynomial(f, budget)?
            .squarefree_part())
    }

    /// The distinct real values `f` takes at the real points satisfying
    /// `positive`, each as an isolating interval (or an exact rational).
    pub fn real_values(
        &self,
        f: &QPoly,
        positive: &[QPoly],
        budget: &Budget,
    ) -> Result<Vec<RealRoot>, Exceeded> {
        let mu = self.value_polynomial(f, budget)?;
        let mut roots = real_roots(&mu, budget)?;
        // Rational roots exactly: nicer to print and to compare.
        for r in &mut roots {
            r.settle_rational(budget)?;
        }
        let mut mats: Vec<Matrix> = positive
            .iter()
            .map(|g| self.mult_matrix(g, budget))
            .collect::<Result<_, _>>()?;
        let one = QPoly::from_i64(self.nvars, 1);
        let mut out = Vec::new();
        for r in roots.iter() {
            budget.check()?;
            // Points where f lies in an open interval isolating the value
            // (around a rational value, one holding no other root).
            let (lo, hi) = match r.as_rational() {
                Some(v) => {
                    let eps = gap_around(&roots, v);
                    (v - &eps, v + &eps)
                }
                None => (r.interval().lo.clone(), r.interval().hi.clone()),
            };
            let attained = self.attained_in(f, &lo, &hi, &one, &mut mats, budget)?;
            if attained {
                out.push(r.clone());
            }
        }
        Ok(out)
    }

    fn attained_in(
        &self,
        f: &QPoly,
        lo: &Q,
        hi: &Q,
        one: &QPoly,
        mats: &mut Vec<Matrix>,
        budget: &Budget,
    ) -> Result<bool, Exceeded> {
        let above = f.sub(&one.scale(lo));
        let below = one.scale(hi).sub(f);
        mats.push(self.mult_matrix(&above, budget)?);
        mats.push(self.mult_matrix(&below, budget)?);
        let n = self.count_real_mats(mats, budget);
        mats.pop();
        mats.pop();
        Ok(n? > 0)
    }
}

/// A dense square matrix over Q.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrix {
    pub a: Vec<Vec<Q>>,
}

impl Matrix {
    pub fn zero(d: usize) -> Self {
        Matrix {
            a: vec![vec![Q::zero(); d]; d],
        }
    }
    pub fn identity(d: usize) -> Self {
        let mut m = Matrix::zero(d);
        for i in 0..d {
            m.a[i][i] = Q::one();
        }
        m
    }
    pub fn mul(&self, o: &Matrix) -> Matrix {
        let d = self.a.len();
        let mut m = Matrix::zero(d);
        for i in 0..d {
            for k in 0..d {
                if self.a[i][k].is_zero() {
                    continue;
                }
                for j in 0..d {
                    if !o.a[k][j].is_zero() {
                        m.a[i][j] += &self.a[i][k] * &o.a[k][j];
                    }
                }
            }
        }
        m
    }
}

/// Inertia (numbers of positive and negative eigenvalues) of a symmetric
/// matrix, by symmetric Gaussian elimination (Sylvester's law of inertia).
fn inertia(mut h: Matrix, budget: &Budget) -> Result<(usize, usize), Exceeded> {
    let mut d = h.a.len();
    let (mut pos, mut neg) = (0usize, 0usize);
    // Work on the trailing block; remove one or two rows per step.
    let mut active: Vec<usize> = (0..d).collect();
    while !active.is_empty() {
        budget.check()?;
        // Drop zero rows.
        let snapshot = active.clone();
        active.retain(|&i| snapshot.iter().any(|&j| !h.a[i][j].is_zero()));
        if active.is_empty() {
            break;
        }
        if let Some(&p) = active.iter().find(|&&i| !h.a[i][i].is_zero()) {
            let piv = h.a[p][p].clone();
            if piv.is_positive() {
                pos += 1;
            } else {
                neg += 1;
            }
            let rest: Vec<usize> = active.iter().copied().filter(|&i| i != p).collect();
            for &i in &rest {
                let f = &h.a[i][p] / &piv;
                if f.is_zero() {
                    continue;
                }
                for &j in &rest {
                    let t = &f * &h.a[p][j];
                    h.a[i][j] -= t;
                }
            }
            active = rest;
        } else {
            // All diagonal entries zero: replace e_i by e_i + e_j for some
            // a_ij != 0, which makes the (i, i) entry 2 a_ij.
            let (i, j) = active
                .iter()
                .flat_map(|&i| active.iter().map(move |&j| (i, j)))
                .find(|&(i, j)| i != j && !h.a[i][j].is_zero())
                .expect("a non-zero row");
            for k in 0..d {
                let t = h.a[j][k].clone();
                h.a[i][k] += t;
            }
            for k in 0..d {
                let t = h.a[k][j].clone();
                h.a[k][i] += t;
            }
        }
        d = h.a.len();
    }
    Ok((pos, neg))
}

/// A positive gap g such that (v - g, v + g) holds no root of `roots` other
/// than the exact root v (half the distance to the nearest other root's
/// isolating interval).
fn gap_around(roots: &[RealRoot], v: &Q) -> Q {
    let two = Q::from_integer(2.into());
    roots
        .iter()
        .filter(|r| r.as_rational() != Some(v))
        .map(|r| {
            let (lo, hi) = (&r.interval().lo, &r.interval().hi);
            if hi < v {
                v - hi
            } else {
                lo - v
            }
        })
        .min()
        .map_or_else(Q::one, |d| d / &two)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::q;
    use crate::algebra::groebner::groebner_basis;

    fn x(n: usize, i: usize) -> QPoly {
        QPoly::q_var(n, i)
    }

    fn rationals(roots: &[RealRoot]) -> Vec<Option<Q>> {
        roots.iter().map(|r| r.as_rational().cloned()).collect()
    }

    #[test]
    fn counts_real_points_with_signs() {
        // x^2 - 2 = 0, y^2 + 1 = 0 has no real point; x^2 - 2, y - x has 2.
        let b = Budget::unlimited();
        let o = MonomialOrder::Grevlex;
        let two = QPoly::from_i64(2, 2);
        let one = QPoly::from_i64(2, 1);
        let f = &x(2, 0).pow(2) - &two;
        let g = groebner_basis(&[f.clone(), &x(2, 1).pow(2) + &one], &o, &b).unwrap();
        let qt = TracedQuotient::new(&g, &o, 2, &b).unwrap().unwrap();
        assert_eq!(qt.vdim(), 4);
        assert_eq!(qt.count_real(&[], &b).unwrap(), 0);
        let g = groebner_basis(&[f, &x(2, 1) - &x(2, 0)], &o, &b).unwrap();
        let qt = TracedQuotient::new(&g, &o, 2, &b).unwrap().unwrap();
        assert_eq!(qt.count_real(&[], &b).unwrap(), 2);
        assert_eq!(qt.count_real(&[x(2, 1)], &b).unwrap(), 1);
        assert_eq!(qt.count_real(&[x(2, 1), x(2, 0).neg()], &b).unwrap(), 0);
        let vals = qt.real_values(&x(2, 0).pow(2), &[], &b).unwrap();
        assert_eq!(rationals(&vals), vec![Some(q(2))]);
        let vals = qt.real_values(&x(2, 0), &[], &b).unwrap();
        assert_eq!(vals.len(), 2);
        assert!(vals
            .iter()
            .all(|v| v.as_rational().is_none()
                && !(v.interval().lo < q(0) && q(0) < v.interval().hi)));
    }

    #[test]
    fn multiplicities_are_not_counted() {
        // (x - 1)^3 (x + 2) = 0: two distinct real points, vdim 4.
        let b = Budget::unlimited();
        let o = MonomialOrder::Grevlex;
        let one = QPoly::from_i64(1, 1);
        let f = &(&x(1, 0) - &one).pow(3) * &(&x(1, 0) + &one.scale(&q(2)));
        let g = groebner_basis(&[f], &o, &b).unwrap();
        let qt = TracedQuotient::new(&g, &o, 1, &b).unwrap().unwrap();
        assert_eq!(qt.vdim(), 4);
        assert_eq!(qt.count_real(&[], &b).unwrap(), 2);
        assert_eq!(qt.count_real(&[x(1, 0)], &b).unwrap(), 1);
        let r = real_roots(
            &UPoly::from_coeffs(vec![q(-2), q(3), q(0), q(-1)]).squarefree_part(),
            &b,
        )
        .unwrap();
        assert_eq!(r.len(), 2);
        // x takes the values -2 and 1, each once.
        let mu = qt.value_polynomial(&x(1, 0), &b).unwrap();
        assert_eq!(mu, UPoly::from_coeffs(vec![q(-2), q(1), q(1)]));
        let vals = qt.real_values(&x(1, 0), &[], &b).unwrap();
        assert_eq!(rationals(&vals), vec![Some(q(-2)), Some(q(1))]);
        assert_eq!(
            rationals(&qt.real_values(&x(1, 0), &[x(1, 0)], &b).unwrap()),
            vec![Some(q(1))]
        );
    }

    #[test]
    fn dimension_of_monomial_supports() {
        let o = MonomialOrder::Grevlex;
        let g = vec![x(3, 0).mul(&x(3, 1))];
        assert_eq!(dimension(&g, &o, 3), Some(2));
        assert_eq!(dimension(&[QPoly::from_i64(3, 1)], &o, 3), None);
        assert_eq!(dimension(&[], &o, 3), Some(3));
    }
}
