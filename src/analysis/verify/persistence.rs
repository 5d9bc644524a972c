//! Whether a solution found at the point q is a map from q (each
//! coordinate ±q_j, ±1 or 0) that solves the family for every q' near q,
//! not a coincidence of values at q.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::system::identity::IdentitySystem;
use num_traits::Zero;

use crate::algebra::Q;
use crate::analysis::verify::genericity::{capped, must_stop};

/// Whether a real solution found at the point (`solution`: values of the
/// unknowns) is the value at `values` of a map σ whose every coordinate is
/// ±(a parameter), a constant ±1 or 0, with σ(q') a solution for every q'
/// satisfying the constraints: each equation of the family vanishes at
/// (σ(q), q) modulo the constraints' ideal, and each non-zero condition and
/// sign condition (with `signs`) holds strictly at q, hence near q. Then
/// real solutions exist at every q' near q, not only at q. Where values of
/// q coincide, each reading is tried (the same index first), up to
/// `MAX_MAPS`.
pub fn map_persists(
    family: &IdentitySystem,
    solution: &[Q],
    values: &[Q],
    signs: bool,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    Ok(persistent_map(family, solution, values, signs, budget)?.is_some())
}

/// The map σ of `map_persists` (its value for each unknown, `None`
/// elsewhere), when there is one.
pub fn persistent_map(
    family: &IdentitySystem,
    solution: &[Q],
    values: &[Q],
    signs: bool,
    budget: &Budget,
) -> Result<Option<Vec<Option<QPoly>>>, Exceeded> {
    use num_traits::{One, Signed};
    const MAX_MAPS: usize = 64;
    let n = family.nvars();
    let k = family.nunknowns();
    let first = n - family.parameters;
    let one = Q::one();
    // The readings of each coordinate as an expression in q.
    let mut readings: Vec<Vec<QPoly>> = Vec::with_capacity(k);
    for (r, v) in solution.iter().enumerate().take(k) {
        let mut here: Vec<QPoly> = Vec::new();
        if v.is_zero() {
            here.push(QPoly::zero(n));
        } else {
            let mut order: Vec<usize> = (0..values.len()).collect();
            order.sort_by_key(|&j| j != r);
            for j in order {
                if &values[j] == v {
                    here.push(QPoly::q_var(n, first + j));
                } else if values[j] == -v.clone() {
                    here.push(QPoly::q_var(n, first + j).neg());
                }
            }
            if v.abs() == one {
                here.push(QPoly::constant(n, v.clone()));
            }
        }
        if here.is_empty() {
            return Ok(None);
        }
        readings.push(here);
    }
    // The constraints on q alone: the family's equations in its last block.
    let on_q: Vec<QPoly> = family
        .equations
        .iter()
        .filter(|e| e.vars().iter().all(|&v| v >= first))
        .cloned()
        .collect();
    let gb = groebner_basis(&on_q, &MonomialOrder::Grevlex, &capped(budget))?;
    let mut at_q: Vec<Q> = vec![Q::zero(); first];
    at_q.extend_from_slice(values);
    let mut keep: Vec<Option<usize>> = (0..n).map(Some).collect();
    for slot in keep.iter_mut().take(k) {
        *slot = None;
    }
    let maps = readings
        .iter()
        .try_fold(1usize, |acc, r| acc.checked_mul(r.len()))
        .unwrap_or(usize::MAX);
    for index in 0..maps.min(MAX_MAPS) {
        budget.check()?;
        let mut sigma: Vec<Option<QPoly>> = vec![None; n];
        let mut rest = index;
        for (r, options) in readings.iter().enumerate() {
            sigma[r] = Some(options[rest % options.len()].clone());
            rest /= options.len();
        }
        let solves = family.equations.iter().all(|e| {
            let image = e.substitute(&sigma, &keep, n);
            crate::algebra::groebner::reduce(&image, &gb, &MonomialOrder::Grevlex).is_zero()
        });
        if !solves {
            continue;
        }
        let holds = |p: &QPoly, strict_positive: bool| {
            let v = p.substitute(&sigma, &keep, n).eval(&at_q);
            if strict_positive {
                v.is_positive()
            } else {
                !v.is_zero()
            }
        };
        if family.nonzero.iter().all(|a| holds(a, false))
            && (!signs || family.positive.iter().all(|g| holds(g, true)))
        {
            return Ok(Some(sigma));
        }
    }
    Ok(None)
}

/// Whether every one of `points` (solve-ring values, unknowns first) is a
/// map from q that solves the family; `false` also where a check ran out of
/// its own cap, an error only where the whole analysis must stop.
pub fn all_persist<'a>(
    family: &IdentitySystem,
    points: impl IntoIterator<Item = &'a Vec<Q>>,
    k: usize,
    values: &[Q],
    budget: &Budget,
) -> Result<bool, Exceeded> {
    for p in points {
        match map_persists(family, &p[..k], values, false, budget) {
            Ok(true) => {}
            Err(e) if must_stop(&e) => return Err(e),
            _ => return Ok(false),
        }
    }
    Ok(true)
}
