//! Whether a basic open semi-algebraic set has a point, and a rational one:
//! strict linear inequalities by Fourier–Motzkin, conditions in one
//! variable by the gaps between their roots, unit circles (angles) through
//! their rational parametrisation, anything else by the critical points of
//! `real_feasibility`.

use crate::algebra::real_feasibility::{real_feasibility, Feasibility};
use crate::algebra::{Budget, Exceeded, QPoly};

/// Whether `{x : p > 0 for every p in positive}` has a point, when every
/// `p` is in one and the same variable (`None` otherwise): the signs are
/// constant between consecutive real roots of their product, so a rational
/// point of each gap between the isolating intervals (and beyond them)
/// decides it exactly, faster than the critical points.
fn open_set_in_one_variable(
    positive: &[QPoly],
    budget: &Budget,
) -> Result<Option<Option<(usize, crate::algebra::Q)>>, Exceeded> {
    use crate::algebra::univariate::UPoly;
    use crate::algebra::Q;
    use num_traits::{One, Signed};
    let mut vars: Vec<usize> = positive.iter().flat_map(|p| p.vars()).collect();
    vars.sort_unstable();
    vars.dedup();
    let [v] = vars[..] else { return Ok(None) };
    let as_upoly = |p: &QPoly| {
        let mut c = vec![Q::from_integer(0.into()); p.degree_in(v) as usize + 1];
        for (m, coeff) in p.terms() {
            c[m.0[v] as usize] = coeff.clone();
        }
        UPoly::from_coeffs(c)
    };
    let polys: Vec<UPoly> = positive.iter().map(as_upoly).collect();
    let roots = crate::algebra::open_cad::separated_roots(&polys, budget)?;
    let one = Q::one();
    let mut samples: Vec<Q> = Vec::new();
    match (roots.first(), roots.last()) {
        (Some(first), Some(last)) => {
            samples.push(&first.lo - &one);
            samples.push(&last.hi + &one);
        }
        _ => samples.push(Q::from_integer(0.into())),
    }
    for w in roots.windows(2) {
        if w[0].hi >= w[1].lo {
            return Ok(None);
        }
        samples.push((&w[0].hi + &w[1].lo) / Q::from_integer(2.into()));
    }
    Ok(Some(
        samples
            .into_iter()
            .find(|x| polys.iter().all(|p| p.eval(x).is_positive()))
            .map(|x| (v, x)),
    ))
}

/// The most variables an open set is decided in by its cells, and the most
/// cells.
const CELL_VARIABLES: usize = 3;
const MAX_CELLS: usize = 4000;

/// Whether `{x : p > 0 for every p in positive}` has a point, by a point of
/// every open cell of the decomposition adapted to the polynomials
/// (`open_cad`): the set is a union of connected parts of the complement
/// of their zeros, each of which holds an open cell, so it is empty exactly
/// when no sample satisfies every condition. `None`: too many variables or
/// cells.
fn open_set_by_cells(
    positive: &[QPoly],
    nvars: usize,
    budget: &Budget,
) -> Result<Option<Open>, Exceeded> {
    use crate::algebra::Q;
    use num_traits::Signed;
    let used: Vec<usize> = (0..nvars)
        .filter(|&v| positive.iter().any(|p| p.uses_var(v)))
        .collect();
    if used.is_empty() || used.len() > CELL_VARIABLES {
        return Ok(None);
    }
    let mut compact = vec![0; nvars];
    for (i, &v) in used.iter().enumerate() {
        compact[v] = i;
    }
    let polys: Vec<QPoly> = positive
        .iter()
        .map(|p| p.rename_vars(&compact, used.len()))
        .collect();
    let Some(samples) =
        crate::algebra::open_cad::open_cell_samples(&polys, used.len(), 1, MAX_CELLS, budget)?
    else {
        return Ok(None);
    };
    let found = samples
        .into_iter()
        .find(|x| polys.iter().all(|p| p.eval(x).is_positive()));
    Ok(Some(match found {
        None => Open::Empty,
        Some(x) => {
            let mut point: Vec<Option<Q>> = vec![None; nvars];
            for (i, &v) in used.iter().enumerate() {
                point[v] = Some(x[i].clone());
            }
            Open::Point(Some(point))
        }
    }))
}

/// What `open_point` found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Open {
    /// The set has no real point.
    Empty,
    /// It has one; a rational one (the variables that occur in no
    /// polynomial left `None`) when the set is open and one was found.
    Point(Option<Vec<Option<crate::algebra::Q>>>),
}

/// Whether `{x in R^nvars : equations = 0, positive > 0}` has a point, and
/// a rational one when there are no equations (the set is then open, so a
/// box around a real point of it lies in it); `None` undecided.
pub fn open_point(
    equations: &[QPoly],
    positive: &[QPoly],
    nvars: usize,
    budget: &Budget,
) -> Result<Option<Open>, Exceeded> {
    use crate::algebra::Q;
    use num_traits::Signed;
    // The same condition twice (up to a positive factor) once.
    let mut distinct: Vec<QPoly> = Vec::new();
    for p in positive {
        let scale = p.terms().first().map(|(_, c)| c.abs());
        let p = match scale {
            Some(s) => p.scale(&(Q::from_integer(1.into()) / s)),
            None => p.clone(),
        };
        if !distinct.contains(&p) {
            distinct.push(p);
        }
    }
    let positive = &distinct[..];
    if equations.is_empty() {
        if let Some(found) =
            crate::algebra::strict_linear::strict_linear_point(positive, nvars, budget)?
        {
            let used = |v: usize| positive.iter().any(|p| p.uses_var(v));
            return Ok(Some(match found {
                None => Open::Empty,
                Some(x) => Open::Point(Some(
                    x.into_iter()
                        .enumerate()
                        .map(|(v, xv)| used(v).then_some(xv))
                        .collect(),
                )),
            }));
        }
        if let Some(found) = open_set_in_one_variable(positive, budget)? {
            return Ok(Some(match found {
                None => Open::Empty,
                Some((v, x)) => {
                    let mut p = vec![None; nvars];
                    p[v] = Some(x);
                    Open::Point(Some(p))
                }
            }));
        }
    }
    if equations.is_empty() {
        // A point found by drawing proves the set non-empty at once; only
        // an empty set needs the critical points.
        if let Some(point) = drawn_point(positive, nvars, budget)? {
            return Ok(Some(Open::Point(Some(point))));
        }
    }
    if equations.is_empty() {
        if let Some(found) = open_set_by_cells(positive, nvars, budget)? {
            return Ok(Some(found));
        }
    }
    let mut roots = match real_feasibility(equations, positive, &[], nvars, budget)? {
        None => return Ok(None),
        Some(Feasibility::Empty) => return Ok(Some(Open::Empty)),
        Some(Feasibility::Point(_)) if !equations.is_empty() => return Ok(Some(Open::Point(None))),
        Some(Feasibility::Point(roots)) => roots,
    };
    let used: Vec<bool> = (0..nvars)
        .map(|v| positive.iter().any(|p| p.uses_var(v)))
        .collect();
    let mut width = Q::from_integer(1.into());
    for _ in 0..48 {
        budget.check()?;
        let x: Vec<Q> = roots
            .iter()
            .map(|r| {
                r.as_rational()
                    .cloned()
                    .unwrap_or_else(|| r.interval().midpoint())
            })
            .collect();
        if positive.iter().all(|p| p.eval(&x).is_positive()) {
            let point = (0..nvars).map(|v| used[v].then(|| x[v].clone())).collect();
            return Ok(Some(Open::Point(Some(point))));
        }
        width /= Q::from_integer(4.into());
        for r in roots.iter_mut() {
            r.refine_to(&width, budget)?;
        }
    }
    Ok(Some(Open::Point(None)))
}

/// `open_point`, where every equation is a unit circle `x^2 + y^2 - 1` of
/// its own pair (the angles' cosines and sines): through the rational
/// parametrisation x = (1 - t^2)/(1 + t^2), y = 2t/(1 + t^2) (all of the
/// circle but x = -1) each condition becomes one in t, times an even power
/// of 1 + t^2 > 0, and the set an open one without equations, whose
/// rational points map to rational points of the circles.
pub fn open_point_on_circles(
    equations: &[QPoly],
    positive: &[QPoly],
    nvars: usize,
    budget: &Budget,
) -> Result<Option<Open>, Exceeded> {
    use crate::algebra::Q;
    let Some(pairs) = unit_circles(equations) else {
        return open_point(equations, positive, nvars, budget);
    };
    if pairs.is_empty() {
        return open_point(equations, positive, nvars, budget);
    }
    // t takes x's index; y is substituted away.
    let mut through = Vec::with_capacity(positive.len());
    for p in positive {
        let mut q = p.clone();
        for &(x, y) in &pairs {
            q = crate::algebra::half_angle::half_angle(&q, x, y);
        }
        through.push(q);
    }
    let Some(found) = open_point(&[], &through, nvars, budget)? else {
        return Ok(None);
    };
    let Open::Point(Some(mut point)) = found else {
        return Ok(Some(found));
    };
    let one = Q::from_integer(1.into());
    for &(x, y) in &pairs {
        let t = point[x]
            .clone()
            .unwrap_or_else(|| Q::from_integer(0.into()));
        let d = &one + &(&t * &t);
        point[x] = Some((&one - &(&t * &t)) / &d);
        point[y] = Some((Q::from_integer(2.into()) * &t) / &d);
    }
    Ok(Some(Open::Point(Some(point))))
}

/// The pairs (x, y) when every equation is `x^2 + y^2 - 1` with pairs
/// disjoint; `None` otherwise.
pub(crate) fn unit_circles(equations: &[QPoly]) -> Option<Vec<(usize, usize)>> {
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for e in equations {
        let vars = e.vars();
        let [x, y] = vars[..] else { return None };
        let n = e.nvars();
        let circle =
            &(&QPoly::q_var(n, x).pow(2) + &QPoly::q_var(n, y).pow(2)) - &QPoly::from_i64(n, 1);
        let same = e == &circle || e == &circle.neg();
        if !same
            || pairs
                .iter()
                .any(|&(a, b)| [a, b].contains(&x) || [a, b].contains(&y))
        {
            return None;
        }
        pairs.push((x, y));
    }
    Some(pairs)
}

/// Rational points drawn at scales 1, 1/16 and 1/256 (a fixed sequence, so
/// the answer is the same for every seed) until one makes every `positive`
/// polynomial positive.
fn drawn_point(
    positive: &[QPoly],
    nvars: usize,
    budget: &Budget,
) -> Result<Option<Vec<Option<crate::algebra::Q>>>, Exceeded> {
    use crate::algebra::Q;
    use num_traits::Signed;
    const DRAWS: usize = 96;
    let used: Vec<bool> = (0..nvars)
        .map(|v| positive.iter().any(|p| p.uses_var(v)))
        .collect();
    let mut rng = crate::analysis::system::rng::Rng::new(0x5EED_0F0B);
    for k in 0..DRAWS {
        budget.check()?;
        let scale = Q::new(1.into(), [1, 16, 256][k % 3].into());
        let x: Vec<Q> = (0..nvars)
            .map(|v| match used[v] {
                true => &rng.rational() * &scale,
                false => Q::from_integer(0.into()),
            })
            .collect();
        if positive.iter().all(|p| p.eval(&x).is_positive()) {
            return Ok(Some(
                x.into_iter()
                    .enumerate()
                    .map(|(v, xv)| used[v].then_some(xv))
                    .collect(),
            ));
        }
    }
    Ok(None)
}

/// The conditions `> 0` and `!= 0` of `state` on its parameters alone.
pub(crate) fn param_conditions(state: &crate::model::StateModel) -> (Vec<QPoly>, Vec<QPoly>) {
    let param_only = |p: &QPoly| p.vars().iter().all(|&v| state.is_param_side(v));
    let conds = crate::analysis::system::generic::Conditions::of_state(state);
    let keep = |ps: Vec<QPoly>| ps.into_iter().filter(|p| param_only(p)).collect();
    (keep(conds.positive), keep(conds.nonzero))
}

/// For a family whose trailing `parameters` variables are `state`'s
/// unknowns: each family variable's index in the state's ring (0 for the
/// others, which the polynomials renamed must not use).
pub(crate) fn family_to_state(
    family: &crate::analysis::system::identity::IdentitySystem,
    state: &crate::model::StateModel,
) -> Vec<usize> {
    let n = family.nvars();
    let first = n - family.parameters;
    let unknowns = state.unknowns();
    (0..n)
        .map(|v| if v >= first { unknowns[v - first] } else { 0 })
        .collect()
}
