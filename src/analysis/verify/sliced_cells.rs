//! "Reproduces" over the whole region when the solutions are not finitely
//! many: a slice of the solution set (its free unknowns fixed at
//! constants or at simple multiples of a parameter) is a family of its own, finite, whose real admissible count
//! is constant on every part its border polynomials cut (`cells`). When the
//! slice has such a solution at a point of every part, it has one almost
//! everywhere in the region, and so has the whole set, which contains it.

use crate::algebra::{Budget, Exceeded, QPoly, Q};
use crate::analysis::system::identity::{parameter_values, IdentitySystem};
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::genericity::{fibre_system, must_stop, MAX_PAIRS};
use crate::analysis::verify::real_points::free_variables;
use crate::model::StateModel;

/// The most free unknowns fixed, the constants tried for each (then ±q_j
/// and q_j/2 for each parameter q_j: `a + b = k` in a disk needs b = k/2),
/// and the most slices tried.
const MAX_FREE: usize = 2;
const CONSTANTS: [(i64, i64); 6] = [(0, 1), (1, 1), (-1, 1), (2, 1), (-2, 1), (1, 2)];
const MAX_SLICES: usize = 40;
/// The most free coordinates of the special state's region sliced.
const MAX_REGION: usize = 4;

/// What the slices found.
pub enum Sliced {
    /// A slice has real solutions keeping the sign conditions at a point of
    /// every part of the special state's region: the general state
    /// reproduces it almost everywhere there.
    Reproduces,
    /// Not shown; the points of the slices' parts where a slice had none,
    /// for the whole system to be tried at (it may fail there), and the
    /// limit that stopped the slices, if one did.
    Candidates(Vec<Vec<Q>>, Option<String>),
}

/// The slices of `family`'s fibre (at `values`, a point of the special
/// state's region) tried in turn.
pub fn reproduces_by_slices(
    special: &StateModel,
    family: &IdentitySystem,
    values: &[Q],
    budget: &Budget,
) -> Result<Sliced, Exceeded> {
    // Beyond four free coordinates the slices' cells cost more than a
    // pair's time: the caller says the parts were not visited instead.
    let small = crate::analysis::verify::region_chart::Chart::of(special)
        .is_some_and(|c| c.free.len() <= MAX_REGION);
    if !small {
        return Ok(Sliced::Candidates(Vec::new(), None));
    }
    // Limited by work, like the cells: not by the 1 s cap of a check.
    let mut step = budget.clone();
    step.max_pairs = step.max_pairs.min(MAX_PAIRS);
    let (mut candidates, mut stopped) = (Vec::new(), None);
    match attempt(
        special,
        family,
        values,
        (&mut candidates, &mut stopped),
        &step,
    ) {
        Ok(true) => Ok(Sliced::Reproduces),
        Ok(false) => Ok(Sliced::Candidates(candidates, stopped)),
        Err(e) if must_stop(&e) => Err(e),
        Err(e) => Ok(Sliced::Candidates(candidates, Some(format!("{e}")))),
    }
}

fn attempt(
    special: &StateModel,
    family: &IdentitySystem,
    values: &[Q],
    (candidates, stopped): (&mut Vec<Vec<Q>>, &mut Option<String>),
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let whole = Solved::solve(fibre_system(family, values), budget)?;
    let free = free_variables(&whole);
    let k = family.nunknowns();
    if free.is_empty() || free.len() > MAX_FREE || free.iter().any(|&v| v >= k) {
        return Ok(false);
    }
    let n = family.nvars();
    let first = n - family.parameters;
    let mut choices: Vec<QPoly> = CONSTANTS
        .iter()
        .map(|&(a, b)| QPoly::constant(n, Q::new(a.into(), b.into())))
        .collect();
    for j in first..n {
        let q = QPoly::q_var(n, j);
        choices.push(q.clone());
        choices.push(q.neg());
        choices.push(q.scale(&Q::new(1.into(), 2.into())));
    }
    let combos = choices.len().pow(free.len() as u32).min(MAX_SLICES);
    for c in 0..combos {
        budget.check()?;
        let mut sliced = family.clone();
        let mut rest = c;
        for &v in &free {
            let value = &choices[rest % choices.len()];
            rest /= choices.len();
            sliced.equations.push(&QPoly::q_var(n, v) - value);
        }
        match lacking(special, &sliced, values, budget)? {
            Err(why) => *stopped = Some(why),
            Ok(Some(none)) if none.is_empty() => return Ok(true),
            Ok(Some(none)) => {
                for q in none {
                    if !candidates.contains(&q) {
                        candidates.push(q);
                    }
                }
            }
            Ok(None) => {}
        }
    }
    Ok(false)
}

/// What a slice lacks: the points where it has no solution (`None`: none
/// at p, so the slice is of no use), or why its parts were not visited.
type Lack = Result<Option<Vec<Vec<Q>>>, String>;

/// The points of every part of the special state's region (`cells` of the
/// finite `sliced` family) where it has no admissible real solution;
/// `None` when the slice has none at `values`, why when its parts were
/// not all visited.
fn lacking(
    special: &StateModel,
    sliced: &IdentitySystem,
    values: &[Q],
    budget: &Budget,
) -> Result<Lack, Exceeded> {
    let has_one = |at: &Solved| -> Result<bool, Exceeded> {
        Ok(at.dim == Some(0) && at.count_real(budget)?.unwrap_or(0) > 0)
    };
    let at = Solved::solve(fibre_system(sliced, values), budget)?;
    if !has_one(&at)? {
        return Ok(Ok(None));
    }
    let region = crate::analysis::verify::cells::state_points(special, sliced, &at, budget)?;
    if let Some(why) = region.missed {
        return Ok(Err(why));
    }
    let mut none = Vec::new();
    for q in region.points {
        let here = Solved::solve(fibre_system(sliced, &parameter_values(special, &q)), budget)?;
        if !has_one(&here)? {
            none.push(q);
        }
    }
    Ok(Ok(Some(none)))
}
