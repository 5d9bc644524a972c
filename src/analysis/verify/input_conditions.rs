//! The conditions on the input point u* under which a verdict was reached
//! (a denominator non-zero there), checked to hold for every input.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::note::Note;
use crate::analysis::system::identity::IdentitySystem;

use crate::analysis::verify::genericity::{capped, must_stop, Check};

/// Whether imposing each condition `c(p, u) ≢ 0` only at the random
/// input point u* (as `c(p, u*) != 0`) lost no solution: a lost one would
/// satisfy the equations, the plain `!=` conditions and c(p, u*) = 0 while
/// some coefficient c_α of c in the inputs is non-zero. Each such system
/// (one per condition and coefficient, with z c_α - 1) must be the unit
/// ideal; the first without one coefficient proves it for all.
pub fn input_point_conditions_hold(
    system: &IdentitySystem,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    if system.input_conditions.is_empty() {
        return Ok(true);
    }
    let budget = capped(budget);
    let k = system.nunknowns();
    let m = system.plain_nonzero.len();
    let n = k + m + 1;
    let first = system.nvars() - system.parameters;
    // Into [unknowns, one z per plain condition, w]; the system's z's and
    // parameters do not occur in what is mapped.
    let map: Vec<usize> = (0..system.nvars()).map(|v| v.min(n - 1)).collect();
    let down = |p: &QPoly| p.rename_vars(&map, n);
    let mut base: Vec<QPoly> = system
        .equations
        .iter()
        .filter(|e| e.vars().iter().all(|&v| v < first))
        .map(down)
        .collect();
    for (j, a) in system.plain_nonzero.iter().enumerate() {
        base.push(&QPoly::q_var(n, k + j).mul(&down(a)) - &QPoly::from_i64(n, 1));
    }
    let unit = |gens: Vec<QPoly>| -> Result<bool, Exceeded> {
        let gb = groebner_basis(&gens, &MonomialOrder::Grevlex, &budget)?;
        Ok(crate::algebra::ideal::is_unit(&gb))
    };
    for c in &system.input_conditions {
        let mut gens = base.clone();
        gens.push(down(&c.at_point));
        if unit(gens.clone())? {
            continue;
        }
        let w = QPoly::q_var(n, n - 1);
        for a in &c.coefficients {
            let mut with = gens.clone();
            with.push(&w.mul(&down(a)) - &QPoly::from_i64(n, 1));
            if !unit(with)? {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// A verified check, kept verified only if the conditions imposed at the
/// input point lost nothing; their notes in `notes` say which.
pub fn with_input_conditions(
    check: Check,
    system: &IdentitySystem,
    notes: &mut [Note],
    budget: &Budget,
) -> Result<Check, Exceeded> {
    match input_point_conditions_hold(system, budget) {
        Ok(true) => {
            crate::analysis::system::identity::mark_input_conditions_checked(notes);
            Ok(check)
        }
        Ok(false) => Ok(Check::unverified(format!(
            "{}; but a condition required at the random input point may exclude solutions",
            check.note
        ))),
        Err(e) if must_stop(&e) => Err(e),
        Err(e) => Ok(Check::stopped(
            format!(
                "{}; the conditions at the random input point were not checked ({e})",
                check.note
            ),
            e,
        )),
    }
}
