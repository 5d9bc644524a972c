//! Whether a state reproduces another over the whole of the other's region,
//! decided exactly when the identity system has one solution, a rational
//! map σ of the special state's parameters (SPEC §3).
//!
//! Points drawn over a region miss a small part of it (`(k - 1)*(10*k - 11)
//! > 0` leaves out 1 < k < 1.1), so sampling cannot prove that σ(q) keeps
//! the general state's signs everywhere. Here the question is a real
//! feasibility problem instead: σ(q) breaks the sign condition g on a part
//! of positive measure exactly when `{q in the region : g(σ(q)) < 0}` (an
//! open subset of the region) has a point, which `real_feasibility` decides.
//!
//! The map comes from the Gröbner basis of the family (the identity system
//! with the special state's parameters symbolic), block order unknowns > q:
//! when it holds `c_r(q)*x_r - e_r(q)` for every unknown x_r, then off
//! `c_r = 0` every solution has x_r = e_r/c_r, so the fibre is that one
//! point or empty; the caller has verified it is not empty off a proper
//! algebraic subset (Kalkbrener), so it is σ(q) there.

use crate::algebra::real_feasibility::{real_feasibility, Feasibility};
use crate::algebra::{groebner::groebner_basis, Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::system::generic::Conditions;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::verify::genericity::{capped, must_stop};
use crate::model::StateModel;

/// Per unknown of the family, σ's coordinate as (numerator, denominator),
/// both in the family's parameter variables.
pub type Map = Vec<(QPoly, QPoly)>;

/// What the exact check found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OverRegion {
    /// σ(q) keeps every sign condition of the general state for every q of
    /// the special state's region off a set of measure zero.
    Reproduces,
    /// σ(q) breaks the condition (shown) on a part of positive measure.
    Fails(String),
}

/// The unique solution of `family` as a rational map of its parameters,
/// when its basis shows one (see the module's comment).
pub fn unique_map(family: &IdentitySystem, budget: &Budget) -> Result<Option<Map>, Exceeded> {
    let n = family.nvars();
    let k = family.nunknowns();
    let main = n - family.parameters;
    if family.parameters == 0 || main == 0 {
        return Ok(None);
    }
    let order = MonomialOrder::Blocks(vec![main, family.parameters]);
    let gb = groebner_basis(&family.generators(), &order, budget)?;
    let mut map: Vec<Option<(QPoly, QPoly)>> = vec![None; k];
    for g in &gb {
        // Linear in one unknown, free of the other main variables.
        let main_vars: Vec<usize> = g.vars().into_iter().filter(|&v| v < main).collect();
        let [r] = main_vars[..] else { continue };
        if r >= k || g.degree_in(r) != 1 || map[r].is_some() {
            continue;
        }
        let (mut c, mut e) = (Vec::new(), Vec::new());
        for (m, coeff) in g.terms() {
            let mut rest = m.clone();
            if rest.0[r] == 1 {
                rest.0[r] = 0;
                c.push((rest, coeff.clone()));
            } else {
                e.push((rest, -coeff.clone()));
            }
        }
        map[r] = Some((QPoly::from_terms(n, e), QPoly::from_terms(n, c)));
    }
    Ok(map.into_iter().collect())
}

/// `g(σ(q))` times an even power of each denominator (so of the same sign
/// wherever σ is defined), in the family's ring.
fn pull_back(g: &QPoly, map: &Map, n: usize) -> QPoly {
    let k = map.len();
    let even = |d: u32| d + d % 2;
    let top: Vec<u32> = (0..k).map(|r| even(g.degree_in(r))).collect();
    let mut out = QPoly::zero(n);
    for (m, c) in g.terms() {
        let mut rest = m.clone();
        let mut t = QPoly::constant(n, c.clone());
        for r in 0..k {
            let a = m.0[r];
            rest.0[r] = 0;
            t = t.mul(&map[r].0.pow(a)).mul(&map[r].1.pow(top[r] - a));
        }
        t = t.mul(&QPoly::from_terms(
            n,
            [(rest, crate::algebra::Q::from_integer(1.into()))],
        ));
        out = &out + &t;
    }
    out
}

/// Whether σ keeps the general state's sign conditions (`family.positive`)
/// over the whole region of `special`; `None` when the feasibility of some
/// part was not decided.
pub fn over_region(
    special: &StateModel,
    family: &IdentitySystem,
    map: &Map,
    describe: impl Fn(&QPoly) -> String,
    budget: &Budget,
) -> Result<Option<OverRegion>, Exceeded> {
    let n = family.nvars();
    let first = n - family.parameters;
    let unknowns = special.unknowns();
    // The family's parameter j is the special state's variable unknowns[j].
    let to_special: Vec<usize> = (0..n)
        .map(|v| if v >= first { unknowns[v - first] } else { 0 })
        .collect();
    let ns = special.nvars();
    let param_only = |p: &QPoly| p.vars().iter().all(|&v| special.is_param_side(v));
    let conds = Conditions::of_state(special);
    let region: Vec<QPoly> = conds
        .positive
        .iter()
        .filter(|p| param_only(p))
        .cloned()
        .collect();
    let equations = special.param_equations();
    for g in &family.positive {
        budget.check()?;
        let pulled = pull_back(g, map, n);
        if pulled.vars().iter().any(|&v| v < first) {
            return Ok(None);
        }
        let pulled = pulled.rename_vars(&to_special, ns);
        let mut positive = region.clone();
        positive.push(pulled.neg());
        let decided = open_point(equations, &positive, ns, budget).map(|o| match o {
            Some(Open::Empty) => Some(false),
            Some(Open::Point(_)) => Some(true),
            None => None,
        });
        match decided {
            Ok(Some(false)) => {}
            Ok(Some(true)) => {
                return Ok(Some(OverRegion::Fails(describe(g))));
            }
            Ok(None) => return Ok(None),
            Err(e) if must_stop(&e) => return Err(e),
            Err(_) => return Ok(None),
        }
    }
    Ok(Some(OverRegion::Reproduces))
}

/// `unique_map` then `over_region`, within the verification's cap; `None`
/// when there is no such map or the check did not finish.
pub fn decide(
    special: &StateModel,
    family: &IdentitySystem,
    describe: impl Fn(&QPoly) -> String,
    budget: &Budget,
) -> Result<Option<OverRegion>, Exceeded> {
    let step = capped(budget);
    let map = match unique_map(family, &step) {
        Ok(Some(m)) => m,
        Ok(None) => return Ok(None),
        Err(e) if must_stop(&e) => return Err(e),
        Err(_) => return Ok(None),
    };
    over_region(special, family, &map, describe, &step)
}

/// Whether `{x : p > 0 for every p in positive}` has a point, when every
/// `p` is in one and the same variable (`None` otherwise): the signs are
/// constant between consecutive real roots of their product, so a rational
/// point of each gap between the isolating intervals (and beyond them)
/// decides it exactly, faster than the critical points.
fn open_set_in_one_variable(
    positive: &[QPoly],
    budget: &Budget,
) -> Result<Option<Option<(usize, crate::algebra::Q)>>, Exceeded> {
    use crate::algebra::real_roots::{isolate_real_roots, refine};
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
    let product = polys
        .iter()
        .fold(UPoly::one(), |acc, p| acc.mul(p))
        .squarefree_part();
    let mut roots = isolate_real_roots(&product);
    roots.sort_by(|a, b| a.lo.cmp(&b.lo));
    // Separate touching intervals, so that every gap holds a point.
    for _ in 0..200 {
        budget.check()?;
        let touching: Vec<usize> = (1..roots.len())
            .filter(|&i| roots[i - 1].hi >= roots[i].lo)
            .collect();
        if touching.is_empty() {
            break;
        }
        for i in touching {
            for j in [i - 1, i] {
                let w = roots[j].width() / Q::from_integer(4.into());
                roots[j] = refine(&product, &roots[j], &w);
            }
        }
    }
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

/// The most maps of S(q) tried together in `count_targets` (2^6 subsets).
const MAX_MAPS: usize = 6;

/// Points of the region of `state` where the most solutions of S(q) keep
/// the sign conditions: the solutions found at q that are maps σ_i of q
/// (coordinates ±q_j, ±1 or 0, solving the family for every q'), each
/// admissible where its pulled-back conditions hold, so a rational point of
/// the open set where those of every σ_i in a set T hold has at least |T|
/// solutions. Tried for the largest T first; a part too thin for random
/// draws (`1000*a + 1 > 0` keeps a -> -a only for |a| < 1/1000) is found
/// exactly. Only for states whose region is open (no parameter equations).
pub fn count_targets(
    state: &StateModel,
    family: &IdentitySystem,
    solved: &crate::analysis::system::solved::Solved,
    values: &[crate::algebra::Q],
    rng: &mut crate::analysis::system::generic::Rng,
    budget: &Budget,
) -> Result<Vec<Vec<crate::algebra::Q>>, Exceeded> {
    use crate::algebra::Q;
    use crate::analysis::system::maps::solutions_among;
    use crate::analysis::verify::persistence::persistent_map;
    if !state.param_equations().is_empty() || family.positive.is_empty() {
        return Ok(Vec::new());
    }
    let step = capped(budget);
    let mut attempt = || -> Result<Vec<Vec<Q>>, Exceeded> {
        let Some(solutions) = solutions_among(solved, values, &step)? else {
            return Ok(Vec::new());
        };
        let n = family.nvars();
        let k = family.nunknowns();
        let first = n - family.parameters;
        let unknowns = state.unknowns();
        let to_state: Vec<usize> = (0..n)
            .map(|v| if v >= first { unknowns[v - first] } else { 0 })
            .collect();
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
            return Ok(Vec::new());
        }
        let param_only = |p: &QPoly| p.vars().iter().all(|&v| state.is_param_side(v));
        let conds = Conditions::of_state(state);
        let region: Vec<QPoly> = conds
            .positive
            .iter()
            .filter(|p| param_only(p))
            .cloned()
            .collect();
        let nonzero: Vec<QPoly> = conds
            .nonzero
            .iter()
            .filter(|p| param_only(p))
            .cloned()
            .collect();
        // Subsets of the maps, largest first.
        let m = pulled.len();
        let mut subsets: Vec<usize> = (1..(1usize << m)).collect();
        subsets.sort_by_key(|t| std::cmp::Reverse(t.count_ones()));
        for t in subsets {
            if t.count_ones() < 2 {
                break;
            }
            let mut positive = region.clone();
            for (i, c) in pulled.iter().enumerate() {
                if t & (1 << i) != 0 {
                    positive.extend(c.iter().cloned());
                }
            }
            let Some(Open::Point(Some(point))) = open_point(&[], &positive, ns, &step)? else {
                continue;
            };
            let mut p: Vec<Q> = vec![Q::from_integer(0.into()); ns];
            for v in 0..ns {
                if state.is_param_side(v) {
                    p[v] = point[v].clone().unwrap_or_else(|| rng.rational());
                }
            }
            let out = near(state, &p, &positive, &nonzero, rng);
            if !out.is_empty() {
                return Ok(out);
            }
        }
        Ok(Vec::new())
    };
    match attempt() {
        Ok(t) => Ok(t),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(Vec::new()),
    }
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
    let holds = |x: &[Q]| {
        positive.iter().all(|g| g.eval(x).is_positive())
            && nonzero.iter().all(|h| !h.eval(x).is_zero())
    };
    let mut out: Vec<Vec<Q>> = Vec::new();
    let mut size = Q::from_integer(1.into());
    for _ in 0..24 {
        if out.len() == 3 {
            break;
        }
        size /= Q::from_integer(8.into());
        let mut x = p.to_vec();
        for (v, xv) in x.iter_mut().enumerate() {
            if state.is_param_side(v) {
                *xv = &*xv + &(&size * &rng.rational());
            }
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
