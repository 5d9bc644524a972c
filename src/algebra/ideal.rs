//! Ideal operations on top of Gröbner bases: dimension and independent sets,
//! counting solutions, membership, radical membership, saturation,
//! elimination and eliminants.

use super::budget::{Budget, Exceeded};
use super::groebner::{groebner_basis, reduce};
use super::monomial::MonomialOrder;
use super::poly::QPoly;
use super::quotient::Quotient;
use super::staircase::standard_monomials;
use super::univariate::UPoly;

/// Why an operation that needs a zero-dimensional ideal could not run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IdealError {
    /// The ideal has infinitely many solutions (over C).
    NotZeroDimensional {
        dim: i64,
    },
    Exceeded(Exceeded),
}

impl From<Exceeded> for IdealError {
    fn from(e: Exceeded) -> Self {
        IdealError::Exceeded(e)
    }
}

impl std::fmt::Display for IdealError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IdealError::NotZeroDimensional { dim } => {
                write!(f, "the ideal is not zero-dimensional (dimension {dim})")
            }
            IdealError::Exceeded(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for IdealError {}

/// Whether a reduced basis is `[1]`.
pub fn is_unit(gb: &[QPoly]) -> bool {
    gb.iter().any(|g| !g.is_zero() && g.is_constant())
}

/// The Krull dimension of the ideal with reduced basis `gb` and a maximal
/// independent set of variables of that size (a largest set of variables
/// no leading monomial lives in). `(-1, None)` for the unit ideal.
pub fn dimension(gb: &[QPoly], nvars: usize, order: &MonomialOrder) -> (i64, Option<Vec<usize>>) {
    if is_unit(gb) {
        return (-1, None);
    }
    let words = nvars.div_ceil(64).max(1);
    let mut supports: Vec<Vec<u64>> = gb
        .iter()
        .filter_map(|g| g.leading_term(order))
        .map(|(m, _)| {
            let mut s = vec![0u64; words];
            for (v, &e) in m.0.iter().enumerate() {
                if e > 0 {
                    s[v / 64] |= 1 << (v % 64);
                }
            }
            s
        })
        .collect();
    // Only minimal supports matter.
    supports.sort_by_key(|s| s.iter().map(|w| w.count_ones()).sum::<u32>());
    let mut minimal: Vec<Vec<u64>> = Vec::new();
    for s in supports {
        if !minimal.iter().any(|m| subset(m, &s)) {
            minimal.push(s);
        }
    }
    let mut best = None;
    let mut chosen = vec![0u64; words];
    let mut current = Vec::new();
    search(0, nvars, &minimal, &mut chosen, &mut current, &mut best);
    let best = best.unwrap_or_default();
    (best.len() as i64, Some(best))
}

fn subset(a: &[u64], b: &[u64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x & !y == 0)
}

/// Branch and bound for a largest independent set.
fn search(
    v: usize,
    nvars: usize,
    supports: &[Vec<u64>],
    chosen: &mut [u64],
    current: &mut Vec<usize>,
    best: &mut Option<Vec<usize>>,
) {
    if let Some(b) = best {
        if current.len() + (nvars - v) <= b.len() {
            return;
        }
    }
    if v == nvars {
        *best = Some(current.clone());
        return;
    }
    chosen[v / 64] |= 1 << (v % 64);
    if !supports.iter().any(|s| subset(s, chosen)) {
        current.push(v);
        search(v + 1, nvars, supports, chosen, current, best);
        current.pop();
    }
    chosen[v / 64] &= !(1 << (v % 64));
    search(v + 1, nvars, supports, chosen, current, best);
}

/// The number of solutions over C counted with multiplicity (the dimension
/// of Q[X]/I); `None` if there are infinitely many. The unit ideal has 0.
pub fn count_solutions_with_multiplicity(
    gb: &[QPoly],
    nvars: usize,
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Option<u64>, Exceeded> {
    Ok(standard_monomials(gb, nvars, order, budget)?.map(|b| b.len() as u64))
}

/// Ideal membership: `f` reduces to zero modulo the Gröbner basis `gb`.
pub fn contains(gb: &[QPoly], order: &MonomialOrder, f: &QPoly) -> bool {
    reduce(f, gb, order).is_zero()
}

fn nvars_of(polys: &[QPoly], f: Option<&QPoly>) -> usize {
    polys
        .first()
        .or(f)
        .map(|p| p.nvars())
        .expect("at least one polynomial")
}

/// The polynomials moved into a ring with one more variable, `z`, placed
/// first (index 0), together with `1 - z*f`.
fn rabinowitsch(polys: &[QPoly], f: &QPoly) -> Vec<QPoly> {
    let n = f.nvars();
    let map: Vec<usize> = (1..=n).collect();
    let mut out: Vec<QPoly> = polys.iter().map(|p| p.rename_vars(&map, n + 1)).collect();
    let z = QPoly::q_var(n + 1, 0);
    let zf = z.mul(&f.rename_vars(&map, n + 1));
    out.push(QPoly::from_i64(n + 1, 1).sub(&zf));
    out
}

/// Whether `f` vanishes on every complex solution of `polys`
/// (Rabinowitsch: `I + (1 - z f)` is the unit ideal).
pub fn in_radical(polys: &[QPoly], f: &QPoly, budget: &Budget) -> Result<bool, Exceeded> {
    if f.is_zero() {
        return Ok(true);
    }
    let gb = groebner_basis(&rabinowitsch(polys, f), &MonomialOrder::Grevlex, budget)?;
    Ok(is_unit(&gb))
}

/// The reduced grevlex basis of the saturation `I : f^∞` (the solutions of
/// `polys` where `f ≠ 0`, closed up), through `I + (1 - z f)` with `z`
/// eliminated.
pub fn saturate(polys: &[QPoly], f: &QPoly, budget: &Budget) -> Result<Vec<QPoly>, Exceeded> {
    let n = f.nvars();
    let order = MonomialOrder::Blocks(vec![1, n]);
    let gb = groebner_basis(&rabinowitsch(polys, f), &order, budget)?;
    let back: Vec<usize> = std::iter::once(0).chain(0..n).collect();
    Ok(gb
        .into_iter()
        .filter(|g| !g.uses_var(0))
        .map(|g| g.rename_vars(&back, n))
        .collect())
}

/// Generators (a reduced grevlex basis in the kept variables) of
/// `I ∩ Q[keep]`, in the same ring as `polys`.
pub fn eliminate(polys: &[QPoly], keep: &[usize], budget: &Budget) -> Result<Vec<QPoly>, Exceeded> {
    let n = nvars_of(polys, None);
    let mut kept: Vec<usize> = keep.to_vec();
    kept.sort_unstable();
    kept.dedup();
    let gone: Vec<usize> = (0..n).filter(|v| !kept.contains(v)).collect();
    if gone.is_empty() {
        return groebner_basis(polys, &MonomialOrder::Grevlex, budget);
    }
    if kept.is_empty() {
        let gb = groebner_basis(polys, &MonomialOrder::Grevlex, budget)?;
        return Ok(if is_unit(&gb) {
            vec![QPoly::from_i64(n, 1)]
        } else {
            Vec::new()
        });
    }
    // Eliminated variables first, each group in its original order.
    let mut to_new = vec![0usize; n];
    for (k, &v) in gone.iter().chain(kept.iter()).enumerate() {
        to_new[v] = k;
    }
    let mut to_old = vec![0usize; n];
    for (v, &k) in to_new.iter().enumerate() {
        to_old[k] = v;
    }
    let moved: Vec<QPoly> = polys.iter().map(|p| p.rename_vars(&to_new, n)).collect();
    let order = MonomialOrder::Blocks(vec![gone.len(), kept.len()]);
    let gb = groebner_basis(&moved, &order, budget)?;
    Ok(gb
        .into_iter()
        .filter(|g| (0..gone.len()).all(|v| !g.uses_var(v)))
        .map(|g| g.rename_vars(&to_old, n))
        .collect())
}

/// The reduced grevlex basis of `polys`, checked to be zero-dimensional
/// (the unit ideal passes, with basis `[1]`).
fn zero_dim_basis(polys: &[QPoly], n: usize, budget: &Budget) -> Result<Vec<QPoly>, IdealError> {
    let gb = groebner_basis(polys, &MonomialOrder::Grevlex, budget)?;
    if is_unit(&gb) {
        return Ok(gb);
    }
    let (dim, _) = dimension(&gb, n, &MonomialOrder::Grevlex);
    if dim != 0 {
        return Err(IdealError::NotZeroDimensional { dim });
    }
    Ok(gb)
}

/// The eliminant of `var`: the monic generator of `I ∩ Q[var]`, for a
/// zero-dimensional ideal (`1` for the unit ideal).
pub fn eliminant(polys: &[QPoly], var: usize, budget: &Budget) -> Result<UPoly, IdealError> {
    let n = nvars_of(polys, None);
    let gb = zero_dim_basis(polys, n, budget)?;
    eliminant_in(&gb, n, &MonomialOrder::Grevlex, var, budget)
}

/// The eliminant of `var` from a reduced basis of a zero-dimensional ideal.
pub fn eliminant_in(
    gb: &[QPoly],
    nvars: usize,
    order: &MonomialOrder,
    var: usize,
    budget: &Budget,
) -> Result<UPoly, IdealError> {
    if is_unit(gb) {
        return Ok(UPoly::one());
    }
    let qr =
        Quotient::new(gb, nvars, order, budget)?.ok_or_else(|| IdealError::NotZeroDimensional {
            dim: dimension(gb, nvars, order).0,
        })?;
    Ok(qr.minimal_polynomial(&QPoly::q_var(nvars, var), budget)?)
}

/// The reduced grevlex basis of the radical of a zero-dimensional ideal:
/// the ideal plus the square-free parts of all eliminants (Seidenberg).
pub fn radical_zero_dim(polys: &[QPoly], budget: &Budget) -> Result<Vec<QPoly>, IdealError> {
    let n = nvars_of(polys, None);
    let gb = zero_dim_basis(polys, n, budget)?;
    if is_unit(&gb) {
        return Ok(gb);
    }
    let mut gens = gb.clone();
    let mut changed = false;
    for v in 0..n {
        let e = eliminant_in(&gb, n, &MonomialOrder::Grevlex, v, budget)?;
        let s = e.squarefree_part();
        if s.deg() < e.deg() {
            changed = true;
        }
        gens.push(s.to_qpoly(n, v));
    }
    if !changed {
        return Ok(gb);
    }
    Ok(groebner_basis(&gens, &MonomialOrder::Grevlex, budget)?)
}

/// The number of distinct complex solutions of a zero-dimensional system.
pub fn count_distinct_solutions(polys: &[QPoly], budget: &Budget) -> Result<u64, IdealError> {
    let n = nvars_of(polys, None);
    let rad = radical_zero_dim(polys, budget)?;
    Ok(count_solutions_with_multiplicity(&rad, n, &MonomialOrder::Grevlex, budget)?.unwrap_or(0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::q;

    fn v(n: usize, i: usize) -> QPoly {
        QPoly::q_var(n, i)
    }
    fn c(n: usize, k: i64) -> QPoly {
        QPoly::from_i64(n, k)
    }
    fn gb(p: &[QPoly]) -> Vec<QPoly> {
        groebner_basis(p, &MonomialOrder::Grevlex, &Budget::unlimited()).unwrap()
    }

    #[test]
    fn dimensions_of_textbook_ideals() {
        let g = MonomialOrder::Grevlex;
        let (x, y, z) = (v(3, 0), v(3, 1), v(3, 2));
        // The twisted cubic (y - x^2, z - x^3): a curve, independent set {z}
        // for grevlex (leading monomials x^2, xy, y^2 ... ).
        let tc = gb(&[&y - &x.pow(2), &z - &x.pow(3)]);
        let (d, s) = dimension(&tc, 3, &g);
        assert_eq!(d, 1);
        assert_eq!(s.unwrap().len(), 1);
        // (xy, xz): the plane x = 0 and the line y = z = 0: dimension 2, {y, z}.
        let (d, s) = dimension(&gb(&[x.mul(&y), x.mul(&z)]), 3, &g);
        assert_eq!((d, s), (2, Some(vec![1, 2])));
        // A point, the unit ideal, the zero ideal.
        assert_eq!(
            dimension(&gb(&[x.clone(), y.clone(), z.clone()]), 3, &g),
            (0, Some(vec![]))
        );
        assert_eq!(
            dimension(&gb(&[x.clone(), &x - &c(3, 1)]), 3, &g),
            (-1, None)
        );
        assert_eq!(dimension(&[], 3, &g), (3, Some(vec![0, 1, 2])));
    }

    #[test]
    fn counts_and_radical() {
        let (x, y) = (v(2, 0), v(2, 1));
        let b = Budget::unlimited();
        // x^2 = 0, y^2 = 1: 4 with multiplicity, 2 distinct.
        let polys = [x.pow(2), &y.pow(2) - &c(2, 1)];
        let g = gb(&polys);
        assert_eq!(
            count_solutions_with_multiplicity(&g, 2, &MonomialOrder::Grevlex, &b).unwrap(),
            Some(4)
        );
        assert_eq!(count_distinct_solutions(&polys, &b).unwrap(), 2);
        assert!(in_radical(&polys, &x, &b).unwrap());
        assert!(!contains(&g, &MonomialOrder::Grevlex, &x));
        assert!(contains(&g, &MonomialOrder::Grevlex, &x.pow(3)));
        assert!(!in_radical(&polys, &y, &b).unwrap());
        // The circle and a line through it: 2 points.
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, 1);
        assert_eq!(
            count_distinct_solutions(&[circle.clone(), &x - &y], &b).unwrap(),
            2
        );
        // Tangent line: one point of multiplicity two.
        let tangent = [circle.clone(), &x - &c(2, 1)];
        assert_eq!(count_distinct_solutions(&tangent, &b).unwrap(), 1);
        assert_eq!(
            count_solutions_with_multiplicity(&gb(&tangent), 2, &MonomialOrder::Grevlex, &b)
                .unwrap(),
            Some(2)
        );
        assert_eq!(
            eliminant(&tangent, 1, &b).unwrap(),
            UPoly::from_i64s(&[0, 0, 1])
        );
        assert!(matches!(
            count_distinct_solutions(&[circle], &b),
            Err(IdealError::NotZeroDimensional { dim: 1 })
        ));
    }

    #[test]
    fn saturation_and_elimination() {
        let (x, y) = (v(2, 0), v(2, 1));
        let b = Budget::unlimited();
        // (xy) : y^inf = (x)
        assert_eq!(saturate(&[x.mul(&y)], &y, &b).unwrap(), vec![x.clone()]);
        // (x^2 y, x y^2) : x^inf = (y^2)... (x^2 y, x y^2) = x y (x, y): : x^inf = (y)
        assert_eq!(
            saturate(&[x.pow(2).mul(&y), x.mul(&y.pow(2))], &x, &b).unwrap(),
            vec![y.clone()]
        );
        // Twisted cubic: eliminating x gives the implicit y^3 = z^2.
        let (x3, y3, z3) = (v(3, 0), v(3, 1), v(3, 2));
        let el = eliminate(&[&y3 - &x3.pow(2), &z3 - &x3.pow(3)], &[1, 2], &b).unwrap();
        assert_eq!(el, vec![&y3.pow(3) - &z3.pow(2)]);
        // Eliminating y from the circle and the line x = y: 2x^2 - 1.
        let circle = &(&x.pow(2) + &y.pow(2)) - &c(2, 1);
        let el = eliminate(&[circle, &x - &y], &[0], &b).unwrap();
        assert_eq!(
            el,
            vec![&x.pow(2) - &QPoly::constant(2, crate::algebra::field::qq(1, 2))]
        );
        assert_eq!(
            eliminate(&[x.clone(), &x - &c(2, 1)], &[], &b).unwrap(),
            vec![c(2, 1)]
        );
        let _ = q(0);
    }
}
