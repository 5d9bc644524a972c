//! "Reproduces" over the whole region when the solutions are not finitely
//! many: a slice of the solution set (its free unknowns fixed at
//! constants) is a family of its own, finite, whose real admissible count
//! is constant on every part its border polynomials cut (`cells`). When the
//! slice has such a solution at a point of every part, it has one almost
//! everywhere in the region, and so has the whole set, which contains it.

use crate::algebra::{Budget, Exceeded, QPoly, Q};
use crate::analysis::system::identity::{parameter_values, IdentitySystem};
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::genericity::{capped, fibre_system, must_stop};
use crate::analysis::verify::real_points::free_variables;
use crate::model::StateModel;

/// The most free unknowns fixed, and the constants tried for each.
const MAX_FREE: usize = 2;
const CONSTANTS: [(i64, i64); 6] = [(0, 1), (1, 1), (-1, 1), (2, 1), (-2, 1), (1, 2)];

/// Whether some slice of `family`'s fibre (at `values`, a point of the
/// special state's region) has real solutions keeping the sign conditions
/// at a point of every part of that region: then the general state
/// reproduces the special one almost everywhere in it. `false` when that
/// was not shown (it may still reproduce).
pub fn reproduces_by_slices(
    special: &StateModel,
    family: &IdentitySystem,
    values: &[Q],
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let step = capped(budget);
    match attempt(special, family, values, &step) {
        Ok(found) => Ok(found),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(false),
    }
}

fn attempt(
    special: &StateModel,
    family: &IdentitySystem,
    values: &[Q],
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let whole = Solved::solve(fibre_system(family, values), budget)?;
    let free = free_variables(&whole);
    let k = family.nunknowns();
    if free.is_empty() || free.len() > MAX_FREE || free.iter().any(|&v| v >= k) {
        return Ok(false);
    }
    let n = family.nvars();
    let combos = CONSTANTS.len().pow(free.len() as u32);
    for c in 0..combos {
        budget.check()?;
        let mut sliced = family.clone();
        let mut rest = c;
        for &v in &free {
            let (a, b) = CONSTANTS[rest % CONSTANTS.len()];
            rest /= CONSTANTS.len();
            let value = QPoly::constant(n, Q::new(a.into(), b.into()));
            sliced.equations.push(&QPoly::q_var(n, v) - &value);
        }
        if every_part_has_one(special, &sliced, values, budget)? {
            return Ok(true);
        }
    }
    Ok(false)
}

/// Whether the finite `sliced` family has an admissible real solution at
/// `values` and at a point of every part of the special state's region.
fn every_part_has_one(
    special: &StateModel,
    sliced: &IdentitySystem,
    values: &[Q],
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let has_one = |values: &[Q]| -> Result<bool, Exceeded> {
        let at = Solved::solve(fibre_system(sliced, values), budget)?;
        Ok(at.dim == Some(0) && at.count_real(budget)?.unwrap_or(0) > 0)
    };
    if !has_one(values)? {
        return Ok(false);
    }
    let at = Solved::solve(fibre_system(sliced, values), budget)?;
    let region = crate::analysis::verify::cells::state_points(special, sliced, &at, budget)?;
    if region.missed.is_some() {
        return Ok(false);
    }
    for q in &region.points {
        if !has_one(&parameter_values(special, q))? {
            return Ok(false);
        }
    }
    Ok(true)
}
