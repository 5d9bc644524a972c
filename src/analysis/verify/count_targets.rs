//! Points of a state's region where the most solutions of S(q) that are
//! maps of q keep the sign conditions: a part too thin for random draws is
//! found exactly (SPEC §3).

use crate::algebra::{Budget, Exceeded, QPoly};
use crate::analysis::system::generic::Conditions;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::verify::genericity::{capped, must_stop};
use crate::analysis::verify::open_sets::{open_point_on_circles, unit_circles, Open};
use crate::model::StateModel;

/// The most maps of S(q) tried together in `count_targets` (2^6 subsets).
const MAX_MAPS: usize = 6;

/// Points of the region of `state` where the most solutions of S(q) keep
/// the sign conditions: the solutions found at q that are maps σ_i of q
/// (coordinates ±q_j, ±1 or 0, solving the family for every q'), each
/// admissible where its pulled-back conditions hold, so a rational point of
/// the open set where those of every σ_i in a set T hold has at least |T|
/// solutions. Tried for the largest T first; a part too thin for random
/// draws (`1000*a + 1 > 0` keeps a -> -a only for |a| < 1/1000) is found
/// exactly. Where the parameters satisfy equations, rational points are
/// searched for; a part none is found on is told (`Targets::unreached`).
pub fn count_targets(
    state: &StateModel,
    family: &IdentitySystem,
    solved: &crate::analysis::system::solved::Solved,
    values: &[crate::algebra::Q],
    rng: &mut crate::analysis::system::generic::Rng,
    budget: &Budget,
) -> Result<Targets, Exceeded> {
    use crate::analysis::system::maps::solutions_among;
    use crate::analysis::verify::persistence::persistent_map;
    if family.positive.is_empty() {
        return Ok(Targets::default());
    }
    let step = capped(budget);
    let mut attempt = || -> Result<Targets, Exceeded> {
        let Some(solutions) = solutions_among(solved, values, &step)? else {
            return Ok(Targets::default());
        };
        let n = family.nvars();
        let k = family.nunknowns();
        let to_state = crate::analysis::verify::open_sets::family_to_state(family, state);
        let ns = state.nvars();
        let mut keep: Vec<Option<usize>> = (0..n).map(Some).collect();
        keep.iter_mut().take(k).for_each(|s| *s = None);
        let mut pulled: Vec<Vec<QPoly>> = Vec::new();
        for x in solutions.iter().take(MAX_MAPS) {
            let Some(sigma) = persistent_map(family, &x[..k], values, false, &step)? else {
                continue;
            };
            let conds: Vec<QPoly> = family
                .positive
                .iter()
                .map(|g| g.substitute(&sigma, &keep, n).rename_vars(&to_state, ns))
                .collect();
            if !pulled.contains(&conds) {
                pulled.push(conds);
            }
        }
        if pulled.len() < 2 {
            return Ok(Targets::default());
        }
        let (region, nonzero) = crate::analysis::verify::open_sets::param_conditions(state);
        largest_admissible(state, &pulled, (&region, &nonzero), rng, &step)
    };
    match attempt() {
        Ok(t) => Ok(t),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(Targets::default()),
    }
}

/// What `count_targets` found.
#[derive(Clone, Debug, Default)]
pub struct Targets {
    /// Rational points of the part with the most admissible maps.
    pub points: Vec<Vec<crate::algebra::Q>>,
    /// That part's number of maps when it exists (decided exactly) but no
    /// rational point of it was found: the count there is not known, so
    /// the class is not either.
    pub unreached: Option<u64>,
}

/// The part of the region where the most maps (each its pulled-back
/// conditions, `pulled`) keep the signs, over subsets of at least two, the
/// largest first: rational points of it, or its size when it has none
/// that was found.
fn largest_admissible(
    state: &StateModel,
    pulled: &[Vec<QPoly>],
    (region, nonzero): (&[QPoly], &[QPoly]),
    rng: &mut crate::analysis::system::generic::Rng,
    budget: &Budget,
) -> Result<Targets, Exceeded> {
    use crate::algebra::Q;
    let equations = state.param_equations();
    let ns = state.nvars();
    let m = pulled.len();
    let mut subsets: Vec<usize> = (1..(1usize << m)).collect();
    subsets.sort_by_key(|t| std::cmp::Reverse(t.count_ones()));
    for t in subsets {
        if t.count_ones() < 2 {
            break;
        }
        let mut positive = region.to_vec();
        for (i, c) in pulled.iter().enumerate() {
            if t & (1 << i) != 0 {
                positive.extend(c.iter().cloned());
            }
        }
        let point = match open_point_on_circles(equations, &positive, ns, budget)? {
            Some(Open::Point(Some(point))) => point,
            Some(Open::Point(None)) => {
                // On a variety (c^2 + s^2 = 1): rational points of the part
                // are searched with its conditions, at smaller and smaller
                // scales.
                return Ok(match search_on(state, &positive, nonzero, rng) {
                    Some(p) => Targets {
                        points: vec![p],
                        unreached: None,
                    },
                    None => Targets {
                        points: Vec::new(),
                        unreached: Some(t.count_ones() as u64),
                    },
                });
            }
            _ => continue,
        };
        let mut p: Vec<Q> = vec![Q::from_integer(0.into()); ns];
        for v in 0..ns {
            if state.is_param_side(v) {
                p[v] = point[v].clone().unwrap_or_else(|| rng.rational());
            }
        }
        let points = near(state, &p, &positive, nonzero, rng);
        if !points.is_empty() {
            return Ok(Targets {
                points,
                unreached: None,
            });
        }
    }
    Ok(Targets::default())
}

/// A rational point of the state's parameter equations where `positive`
/// and `nonzero` hold, drawn at scales 1, 1/16, ..., 1/16^5.
fn search_on(
    state: &StateModel,
    positive: &[QPoly],
    nonzero: &[QPoly],
    rng: &mut crate::analysis::system::generic::Rng,
) -> Option<Vec<crate::algebra::Q>> {
    use crate::algebra::Q;
    use crate::analysis::system::generic::find_point_at_scale;
    let n = state.nvars();
    let unknown: Vec<bool> = (0..n).map(|v| state.is_param_side(v)).collect();
    let fixed: Vec<Option<Q>> = (0..n)
        .map(|v| (!unknown[v]).then(|| Q::from_integer(0.into())))
        .collect();
    let conditions = Conditions {
        positive: positive.to_vec(),
        nonzero: nonzero.to_vec(),
    };
    let mut scale = Q::from_integer(1.into());
    for _ in 0..6 {
        let found = find_point_at_scale(
            state.param_equations(),
            &conditions,
            &unknown,
            &fixed,
            rng,
            40,
            &scale,
        );
        if found.is_some() {
            return found;
        }
        scale /= Q::from_integer(16.into());
    }
    None
}

/// Up to 3 points near `p` in the open set where `positive` and `nonzero`
/// hold: the point found may be special (a = 0 between -1/1000 and
/// 1/1000, where the solutions meet); each point is checked by the caller.
fn near(
    state: &StateModel,
    p: &[crate::algebra::Q],
    positive: &[QPoly],
    nonzero: &[QPoly],
    rng: &mut crate::analysis::system::generic::Rng,
) -> Vec<Vec<crate::algebra::Q>> {
    use crate::algebra::Q;
    use num_traits::{Signed, Zero};
    let equations = state.param_equations();
    let holds = |x: &[Q]| {
        positive.iter().all(|g| g.eval(x).is_positive())
            && nonzero.iter().all(|h| !h.eval(x).is_zero())
            && equations.iter().all(|e| e.eval(x).is_zero())
    };
    // A point of a unit circle moves along it, by its parameter t.
    let circles = unit_circles(equations).unwrap_or_default();
    let on_circle = |v: usize| circles.iter().any(|&(a, b)| v == a || v == b);
    let one = Q::from_integer(1.into());
    let mut out: Vec<Vec<Q>> = Vec::new();
    let mut size = Q::from_integer(1.into());
    for _ in 0..24 {
        if out.len() == 3 {
            break;
        }
        size /= Q::from_integer(8.into());
        let mut x = p.to_vec();
        for (v, xv) in x.iter_mut().enumerate() {
            if state.is_param_side(v) && !on_circle(v) {
                *xv = &*xv + &(&size * &rng.rational());
            }
        }
        for &(a, b) in &circles {
            if (&one + &p[a]).is_zero() {
                continue;
            }
            let t = &p[b] / &(&one + &p[a]) + &size * &rng.rational();
            let d = &one + &(&t * &t);
            x[a] = (&one - &(&t * &t)) / &d;
            x[b] = (Q::from_integer(2.into()) * &t) / &d;
        }
        if holds(&x) {
            out.push(x);
        }
    }
    // `p` itself only when no point near it was found: it is often a
    // symmetric one (q1 = q2 from the elimination), special for the count.
    if out.is_empty() && holds(p) {
        out.push(p.to_vec());
    }
    out
}
