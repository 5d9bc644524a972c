//! For a family over a state's region: the points where the real count of
//! the fibre can change, and rational points of every part of the region
//! between them (an open CAD of the free coordinates, `region_chart`), so
//! that the parts are all visited, however thin (SPEC §3).
//!
//! Off the zeros of these polynomials in q the admissible real solutions
//! keep their number on each connected part:
//! * the leading coefficients of the basis with q symbolic (block order
//!   x > q): where none vanishes, the normal forms, hence the multiplication
//!   matrices, are continuous in q, so the solutions move continuously and
//!   stay bounded, and their number with multiplicity is constant;
//! * the discriminant in t of the eliminant P(t, q) of a separating linear
//!   form t = ℓ(x) (square-free part, leading coefficient and content too):
//!   where it is non-zero no two solutions meet, so a real one stays real
//!   and a pair of conjugate ones stays non-real;
//! * for each sign condition g, an element in q of the elimination ideal
//!   of the family with g = 0: off its zeros no solution crosses g = 0, so
//!   each keeps its sign.
//!
//! Each polynomial is an element of an elimination ideal (in q alone), so
//! its zeros contain every such point. A polynomial that is zero on the
//! region (a condition vanishing on a solution for every q, or no
//! separating form), a region without a chart, or too many cells, leave
//! the family to the points drawn at random.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::open_cad::{coefficients_in, open_cell_samples};
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly, Q};
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::verify::region_chart::Chart;
use num_traits::{Signed, Zero};

/// Linear forms tried for the eliminant.
const FORMS: usize = 3;

/// The most free coordinates a region is decomposed in.
const MAX_FREE: usize = 6;

/// The most points of the decomposition (beyond, the parts are not all
/// visited).
const MAX_POINTS: usize = 1000;

/// The polynomials in the family's trailing `parameters` variables whose
/// zeros contain every q where the fibre's admissible real count may
/// change, each through `pull` (to the region's free coordinates; the
/// elements of the family's ideal in q alone, which vanish on the region,
/// are left out); `None` when one that is needed vanishes on the region.
/// `distinct`: the number of distinct solutions at a generic q.
pub fn border_polynomials(
    family: &IdentitySystem,
    distinct: usize,
    pull: &dyn Fn(&QPoly) -> QPoly,
    budget: &Budget,
) -> Result<Option<Vec<QPoly>>, Exceeded> {
    let d = family.parameters;
    if d == 0 {
        return Ok(None);
    }
    let n = family.nvars();
    let main = n - d;
    let gens = family.generators();
    let order = MonomialOrder::Blocks(vec![main, d]);
    let mut border: Vec<QPoly> = Vec::new();
    // The leading coefficients.
    let gb = groebner_basis(&gens, &order, budget)?;
    for g in gb.iter().filter(|g| !in_q(g, main)) {
        let c = pull(&leading_coefficient(g, main, &order));
        if c.is_zero() {
            return Ok(None);
        }
        border.push(c);
    }
    // Each sign condition's crossings.
    for c in &family.positive {
        let mut with = gens.clone();
        with.push(c.clone());
        let gb = groebner_basis(&with, &order, budget)?;
        match least_in_q(&gb, main, pull) {
            Some(g) => border.push(g),
            None => return Ok(None),
        }
    }
    // Collisions.
    match collisions(&gens, (main, d), distinct, pull, budget)? {
        Some(c) => border.extend(c),
        None => return Ok(None),
    }
    border.retain(|g| !g.is_constant());
    Ok(Some(border))
}

fn in_q(g: &QPoly, main: usize) -> bool {
    g.vars().iter().all(|&v| v >= main)
}

/// The element of least degree of `gb` in the variables from `main` on
/// that does not vanish on the region, through `pull`.
fn least_in_q(gb: &[QPoly], main: usize, pull: &dyn Fn(&QPoly) -> QPoly) -> Option<QPoly> {
    let mut found: Vec<QPoly> = gb
        .iter()
        .filter(|g| !g.is_zero() && in_q(g, main))
        .map(pull)
        .filter(|g| !g.is_zero())
        .collect();
    found.sort_by_key(|g| g.total_degree());
    found.into_iter().next()
}

/// The coefficient, in the last block, of `g`'s leading monomial in the
/// first `main` variables.
fn leading_coefficient(g: &QPoly, main: usize, order: &MonomialOrder) -> QPoly {
    let Some((lm, _)) = g.leading_term(order) else {
        return QPoly::zero(g.nvars());
    };
    let head = &lm.0[..main];
    QPoly::from_terms(
        g.nvars(),
        g.terms()
            .iter()
            .filter(|(t, _)| &t.0[..main] == head)
            .map(|(t, c)| {
                let mut e = t.0.clone();
                e[..main].fill(0);
                (crate::algebra::Monomial(e), c.clone())
            }),
    )
}

/// The discriminant, leading coefficient and content of the eliminant of
/// a separating linear form, in q (the family's ring); `None` when no form
/// tried separates.
fn collisions(
    gens: &[QPoly],
    (main, d): (usize, usize),
    distinct: usize,
    pull: &dyn Fn(&QPoly) -> QPoly,
    budget: &Budget,
) -> Result<Option<Vec<QPoly>>, Exceeded> {
    let n = main + d;
    // Ring (x, t, q): x keep their indices, t = main, q from main + 1.
    let lift: Vec<usize> = (0..n).map(|v| if v < main { v } else { v + 1 }).collect();
    let lifted: Vec<QPoly> = gens.iter().map(|g| g.rename_vars(&lift, n + 1)).collect();
    let t = QPoly::q_var(n + 1, main);
    // Back to the family's ring: t is gone (index 0, unused by then).
    let back: Vec<usize> = (0..=n).map(|v| if v > main { v - 1 } else { 0 }).collect();
    for form in 0..FORMS {
        budget.check()?;
        let mut ell = QPoly::zero(n + 1);
        for v in 0..main {
            let c = ((v + 2) as i64).pow(form as u32 + 1);
            ell = &ell + &QPoly::q_var(n + 1, v).scale(&Q::from_integer(c.into()));
        }
        let mut with = lifted.clone();
        with.push(&t - &ell);
        let order = MonomialOrder::Blocks(vec![main, 1 + d]);
        let gb = groebner_basis(&with, &order, budget)?;
        // Eliminants in (t, q), the one of least degree in t.
        let Some(p) = gb
            .iter()
            .filter(|g| g.vars().iter().all(|&v| v >= main) && g.degree_in(main) > 0)
            .min_by_key(|g| g.degree_in(main))
        else {
            return Ok(None);
        };
        let common = crate::algebra::gcd::gcd_within(p, &p.derivative(main), budget)?;
        let p = crate::algebra::gcd::exact_division(p, &common).unwrap_or_else(|| p.clone());
        if p.degree_in(main) as usize != distinct {
            continue;
        }
        // t first, for the elimination order.
        let first: Vec<usize> = (0..=n)
            .map(|v| match v.cmp(&main) {
                std::cmp::Ordering::Equal => 0,
                std::cmp::Ordering::Less => v + 1,
                std::cmp::Ordering::Greater => v,
            })
            .collect();
        let gb2 = groebner_basis(
            &[
                p.rename_vars(&first, n + 1),
                p.derivative(main).rename_vars(&first, n + 1),
            ],
            &MonomialOrder::Blocks(vec![main + 1, d]),
            budget,
        )?;
        let down = |g: &QPoly| pull(&g.rename_vars(&back, n));
        let Some(disc) = least_in_q(&gb2, main + 1, &down) else {
            continue;
        };
        let coefficients = coefficients_in(&p, main);
        let top = down(coefficients.last().expect("degree > 0"));
        let content = down(&crate::algebra::gcd::gcd_all(n + 1, coefficients.iter()));
        if top.is_zero() || content.is_zero() {
            continue;
        }
        return Ok(Some(vec![disc, top, content]));
    }
    Ok(None)
}

/// Points of the region of `state` in every part cut by `family`'s border
/// polynomials (`family`'s parameters are the state's unknowns), or why
/// there are none.
fn region_samples(
    state: &crate::model::StateModel,
    family: &IdentitySystem,
    chart: &Chart,
    distinct: usize,
    budget: &Budget,
) -> Result<Result<Vec<Vec<Q>>, &'static str>, Exceeded> {
    use crate::analysis::verify::open_sets::{family_to_state, param_conditions};
    let ns = state.nvars();
    let to_state = family_to_state(family, state);
    let (region, nonzero) = param_conditions(state);
    let d = chart.free.len();
    let mut compact = vec![0; ns];
    for (i, &v) in chart.free.iter().enumerate() {
        compact[v] = i;
    }
    let to_free = |g: &QPoly| chart.pull(g).rename_vars(&compact, d);
    let pull = |g: &QPoly| to_free(&g.rename_vars(&to_state, ns));
    let Some(mut polys) = border_polynomials(family, distinct, &pull, budget)? else {
        return Ok(Err(
            "a polynomial where its count may change vanishes on it",
        ));
    };
    for g in region.iter().chain(&nonzero) {
        let pulled = to_free(g);
        if pulled.is_zero() {
            return Ok(Err("a condition vanishes on its chart"));
        }
        polys.push(pulled);
    }
    // The chart's denominators vanish there: no point on them.
    polys.extend(chart.nonzero().iter().map(|g| g.rename_vars(&compact, d)));
    let per_gap = match d {
        1 => 3,
        2 => 2,
        _ => 1,
    };
    let Some(samples) = open_cell_samples(&polys, d, per_gap, MAX_POINTS, budget)? else {
        return Ok(Err("its decomposition has too many cells"));
    };
    let holds = |p: &[Q]| {
        region.iter().all(|g| g.eval(p).is_positive())
            && nonzero.iter().all(|g| !g.eval(p).is_zero())
    };
    Ok(Ok(samples
        .into_iter()
        .map(|s| {
            let mut at = vec![Q::zero(); ns];
            for (i, &v) in chart.free.iter().enumerate() {
                at[v] = s[i].clone();
            }
            chart.point(&at)
        })
        .filter(|p| holds(p))
        .collect()))
}

/// Points of every part of a state's region (`state_points`), or why the
/// parts could not all be visited: then points drawn at random may miss
/// one, and a verdict that needs all of them is not known.
pub struct RegionPoints {
    pub points: Vec<Vec<Q>>,
    /// Why not every part was visited; `None` when every one was.
    pub missed: Option<String>,
    /// The distinct complex solutions of the family at a generic q: no
    /// part has more real ones.
    pub bound: Option<usize>,
    /// Whether the fibre at a generic q is finite (the cells need it).
    pub finite: bool,
}

impl RegionPoints {
    fn missed(why: impl Into<String>, bound: Option<usize>) -> RegionPoints {
        RegionPoints {
            points: Vec::new(),
            missed: Some(why.into()),
            bound,
            finite: true,
        }
    }
}

/// Parameter points of `state` (at most `MAX_FREE` free coordinates of its
/// region, `region_chart`) in every part cut by the border polynomials of
/// `family` (whose parameters are the state's unknowns), `solved` the fibre
/// at a generic point.
pub fn state_points(
    state: &crate::model::StateModel,
    family: &IdentitySystem,
    solved: &crate::analysis::system::solved::Solved,
    budget: &Budget,
) -> Result<RegionPoints, Exceeded> {
    use crate::analysis::verify::genericity::{must_stop, MAX_PAIRS};
    let Some(quotient) = solved.quotient.as_ref().filter(|_| solved.dim == Some(0)) else {
        return Ok(RegionPoints {
            finite: false,
            ..RegionPoints::missed("the solutions are not finitely many", None)
        });
    };
    let Some(chart) = Chart::of(state) else {
        return Ok(RegionPoints::missed(
            "its parameter equations have no chart",
            None,
        ));
    };
    if chart.free.is_empty() {
        // The region is a point: nothing but it to visit.
        return Ok(RegionPoints {
            points: Vec::new(),
            missed: None,
            bound: None,
            finite: true,
        });
    }
    if chart.free.len() > MAX_FREE {
        return Ok(RegionPoints::missed(
            format!(
                "it has {} free coordinates, more than {MAX_FREE}",
                chart.free.len()
            ),
            None,
        ));
    }
    // Limited by work (critical pairs, points), not time: whether every
    // part is visited must not depend on the machine's speed or load.
    let mut step = budget.clone();
    step.max_pairs = step.max_pairs.min(MAX_PAIRS);
    let distinct = match quotient.distinct_where_nonzero(None, &step) {
        Ok(d) => d,
        Err(e) if must_stop(&e) => return Err(e),
        Err(e) => {
            return Ok(RegionPoints::missed(
                format!("its count stopped at {e}"),
                None,
            ))
        }
    };
    let bound = Some(distinct);
    Ok(
        match region_samples(state, family, &chart, distinct, &step) {
            Ok(Ok(points)) => RegionPoints {
                points,
                missed: None,
                bound,
                finite: true,
            },
            Ok(Err(why)) => RegionPoints::missed(why, bound),
            Err(e) if must_stop(&e) => return Err(e),
            Err(e) => RegionPoints::missed(format!("its decomposition stopped at {e}"), bound),
        },
    )
}
