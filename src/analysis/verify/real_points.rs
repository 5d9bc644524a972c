//! Real points of a solved identity system: whether one exists (exactly
//! where the system is zero-dimensional, by slices and critical points
//! otherwise), and whether one found is a map from the point that solves
//! the whole family.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::hermite::TracedQuotient;
use crate::algebra::real_feasibility::real_feasibility;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::system::generic::{find_point, Conditions, Rng};
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::genericity::{self, Check, Outcome};

use crate::algebra::Q;

/// Whether some real parameter point of the unknown state satisfies the
/// identity system: `Some(true)` proven, `Some(false)` proven impossible,
/// `None` undecided. On success, the point found (solve-ring values).
///
/// For a zero-dimensional system, the point returned is a real solution
/// whose coordinates are all ±v for values v of `known` (or 0), if any.
pub fn exists_real(
    solved: &Solved,
    known: &[Q],
    rng: &mut Rng,
    budget: &Budget,
) -> Result<(Option<bool>, Option<Vec<Q>>), Exceeded> {
    let system = &solved.system;
    match solved.dim {
        None => Ok((Some(false), None)),
        Some(0) => {
            let k = solved.count_real(budget)?.unwrap_or(0);
            let point = match k {
                0 => None,
                _ => crate::analysis::system::maps::solutions_among(solved, known, budget)?
                    .and_then(|found| {
                        found
                            .into_iter()
                            .find(|p| crate::analysis::system::maps::satisfies_signs(solved, p))
                    }),
            };
            Ok((Some(k > 0), point))
        }
        Some(_) => {
            let k = system.nunknowns();
            let n = system.nvars();
            let conds = Conditions {
                nonzero: system.nonzero.clone(),
                positive: system.positive.clone(),
            };
            let unknown: Vec<bool> = (0..n).map(|v| v < k).collect();
            let mut fixed: Vec<Option<Q>> = vec![None; n];
            for f in fixed.iter_mut().skip(k) {
                *f = Some(Q::from_integer(0.into()));
            }
            if let Some(p) = find_point(&system.equations, &conds, &unknown, &fixed, rng, 20) {
                return Ok((Some(true), Some(p[..k].to_vec())));
            }
            // Slice by fixing a maximal independent set of variables.
            let free = free_variables(solved);
            for _ in 0..3 {
                let mut gens = solved.gb.clone();
                for &v in &free {
                    gens.push(&QPoly::q_var(n, v) - &QPoly::constant(n, rng.rational()));
                }
                let gb = groebner_basis(&gens, &MonomialOrder::Grevlex, budget)?;
                if let Some(q) = TracedQuotient::new(&gb, &MonomialOrder::Grevlex, n, budget)? {
                    if q.count_real(&system.positive, budget)? > 0 {
                        return Ok((Some(true), None));
                    }
                }
            }
            // Decided exactly when the slices found nothing (only for a
            // system over a point: a family's parameters are not unknowns).
            if system.parameters > 0 {
                return Ok((None, None));
            }
            // Capped: an undecided answer here was the old behaviour, so
            // running out of the cap must not end the whole analysis.
            let capped = genericity::capped(budget);
            let found = real_feasibility(
                &system.equations,
                &system.positive,
                &system.nonzero,
                n,
                &capped,
            );
            match found {
                Ok(found) => Ok((found.map(|f| !f.is_empty()), None)),
                Err(e) if genericity::must_stop(&e) => Err(e),
                Err(_) => Ok((None, None)),
            }
        }
    }
}

/// A maximal set of variables independent modulo the system's leading
/// monomials: fixing them leaves finitely many solutions.
pub(crate) fn free_variables(solved: &Solved) -> Vec<usize> {
    let n = solved.system.nvars();
    crate::algebra::ideal::dimension(&solved.gb, n, &MonomialOrder::Grevlex)
        .1
        .unwrap_or_default()
}

/// A real solution of a positive-dimensional system whose every
/// coordinate is 0 or ± a value of `known`: the free variables (a maximal
/// independent set, at most two) are fixed to such values and the
/// zero-dimensional slices searched (`maps::solutions_among`).
pub(crate) fn map_solution(
    solved: &Solved,
    known: &[Q],
    budget: &Budget,
) -> Result<Option<Vec<Q>>, Exceeded> {
    use num_traits::Zero;
    const MAX_FREE: usize = 2;
    let system = &solved.system;
    let n = system.nvars();
    let free = free_variables(solved);
    if free.is_empty() || free.len() > MAX_FREE || free.iter().any(|&v| v >= system.nunknowns()) {
        return Ok(None);
    }
    let mut values: Vec<Q> = vec![Q::zero()];
    for v in known {
        for c in [v.clone(), -v.clone()] {
            if !values.contains(&c) {
                values.push(c);
            }
        }
    }
    let combos = values.len().pow(free.len() as u32);
    for c in 0..combos {
        budget.check()?;
        let mut slice = system.clone();
        let mut rest = c;
        for &v in &free {
            let value = &values[rest % values.len()];
            rest /= values.len();
            slice
                .equations
                .push(&QPoly::q_var(n, v) - &QPoly::constant(n, value.clone()));
        }
        let sliced = Solved::solve(slice, budget)?;
        if sliced.dim != Some(0) {
            continue;
        }
        if let Some(found) = crate::analysis::system::maps::solutions_among(&sliced, known, budget)?
        {
            if let Some(x) = found
                .into_iter()
                .find(|x| crate::analysis::system::maps::satisfies_signs(&sliced, x))
            {
                return Ok(Some(x));
            }
        }
    }
    Ok(None)
}

/// Whether a real solution of `solved` (the one `found`, else one on
/// slices of the solution set through p's values) is a map from p that
/// solves the whole `family`.
pub(crate) fn real_map_persists(
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    known: &[Q],
    found: &Option<Vec<Q>>,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    if let Some(x) = found {
        if crate::analysis::verify::persistence::map_persists(family, x, values, true, budget)? {
            return Ok(true);
        }
    }
    if let Some(x) = map_solution(solved, known, budget)? {
        if crate::analysis::verify::persistence::map_persists(family, &x, values, true, budget)? {
            return Ok(true);
        }
    }
    sliced_persists(family, values, budget)
}

/// Real solutions near every p' near p without a map from p: the
/// solution set cut by its free unknowns fixed at constants (0, 1, -1,
/// 2, -2, 1/2, not values of p) is a family of its own; when its fibre at
/// p is finite with a real solution satisfying the signs and the check
/// verifies it, every p' near p has as many real solutions on that slice
/// (simple, no sign condition vanishing), hence in the whole set.
fn sliced_persists(
    family: &IdentitySystem,
    values: &[Q],
    budget: &Budget,
) -> Result<bool, Exceeded> {
    use crate::analysis::verify::genericity::{capped, fibre_system, must_stop};
    const MAX_FREE: usize = 2;
    let budget = capped(budget);
    let whole = match Solved::solve(fibre_system(family, values), &budget) {
        Ok(s) => s,
        Err(e) if must_stop(&e) => return Err(e),
        Err(_) => return Ok(false),
    };
    let free = free_variables(&whole);
    let k = family.nunknowns();
    if free.is_empty() || free.len() > MAX_FREE || free.iter().any(|&v| v >= k) {
        return Ok(false);
    }
    let n = family.nvars();
    let constants: Vec<Q> = [(0, 1), (1, 1), (-1, 1), (2, 1), (-2, 1), (1, 2)]
        .iter()
        .map(|&(a, b)| Q::new(a.into(), b.into()))
        .collect();
    let combos = constants.len().pow(free.len() as u32);
    for c in 0..combos {
        budget.check()?;
        let mut sliced = family.clone();
        let mut rest = c;
        for &v in &free {
            let value = &constants[rest % constants.len()];
            rest /= constants.len();
            sliced
                .equations
                .push(&QPoly::q_var(n, v) - &QPoly::constant(n, value.clone()));
        }
        let at = match Solved::solve(fibre_system(&sliced, values), &budget) {
            Ok(s) => s,
            Err(e) if must_stop(&e) => return Err(e),
            Err(_) => continue,
        };
        if at.dim != Some(0) || at.count_real(&budget)?.unwrap_or(0) == 0 {
            continue;
        }
        let check = genericity::check(&sliced, values, &at, "p", &budget)?;
        if check.outcome == Outcome::Verified {
            return Ok(true);
        }
    }
    Ok(false)
}

/// A verified check of a positive-dimensional system, kept verified when
/// the real point found is a map from p that solves the whole family.
pub(crate) fn persisting(
    check: Check,
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    known: &[Q],
    point: &Option<Vec<Q>>,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let persists = real_map_persists(family, values, solved, known, point, budget)?;
    Ok(if persists {
        Check::new(Outcome::Verified, format!("{}; the real solution found is a map from p that solves the system for every p' near p", check.note))
    } else {
        Check::new(
            Outcome::Unverified,
            format!("{}; real points were found at p only", check.note),
        )
    })
}
