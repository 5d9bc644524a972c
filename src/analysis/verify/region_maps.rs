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

use crate::algebra::Q;
use crate::algebra::{groebner::groebner_basis, Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::genericity::{capped, must_stop};
use crate::analysis::verify::open_sets::{
    family_to_state, open_point_on_circles, param_conditions, Open,
};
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

/// `p^e`, with `0^0 = 1` (a map's coordinate may be 0).
pub(crate) fn power(p: &QPoly, e: u32) -> QPoly {
    match e {
        0 => QPoly::from_i64(p.nvars(), 1),
        _ => p.pow(e),
    }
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
            t = t
                .mul(&power(&map[r].0, a))
                .mul(&power(&map[r].1, top[r] - a));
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
    describe: &impl Fn(&QPoly) -> String,
    budget: &Budget,
) -> Result<Option<OverRegion>, Exceeded> {
    let n = family.nvars();
    let first = n - family.parameters;
    let to_special = family_to_state(family, special);
    let ns = special.nvars();
    let (region, _) = param_conditions(special);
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
        let decided = open_point_on_circles(equations, &positive, ns, budget).map(|o| match o {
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

/// `unique_map` then `over_region`, within the verification's cap; else,
/// when every solution at p is a map of p (`all_maps`), `over_region_by_maps`;
/// `None` when neither applies or the check did not finish.
pub fn decide(
    special: &StateModel,
    family: &IdentitySystem,
    (solved, values): (&Solved, &[Q]),
    describe: impl Fn(&QPoly) -> String,
    budget: &Budget,
) -> Result<Option<OverRegion>, Exceeded> {
    let step = capped(budget);
    let found = unique_map(family, &step).and_then(|map| match map {
        Some(m) => over_region(special, family, &m, &describe, &step),
        None => match all_maps(family, solved, values, &step)? {
            Some(maps) => over_region_by_maps(special, family, &maps, &describe, &step),
            None => Ok(None),
        },
    });
    match found {
        Ok(x) => Ok(x),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(None),
    }
}

/// The solutions at p as maps σ_i of p (coordinates ±p_j, ±1 or 0 that
/// solve the family for every p'), when every distinct solution is one:
/// then, off a proper algebraic subset where the count is p's, the
/// solutions at p' are exactly the σ_i(p').
fn all_maps(
    family: &IdentitySystem,
    solved: &Solved,
    values: &[Q],
    budget: &Budget,
) -> Result<Option<Vec<Vec<Option<QPoly>>>>, Exceeded> {
    use crate::analysis::system::maps::solutions_among;
    use crate::analysis::verify::persistence::persistent_map;
    let Some(quotient) = solved.quotient.as_ref().filter(|_| solved.dim == Some(0)) else {
        return Ok(None);
    };
    let distinct = quotient.distinct_where_nonzero(None, budget)?;
    let Some(solutions) = solutions_among(solved, values, budget)? else {
        return Ok(None);
    };
    if solutions.len() != distinct || distinct > MAX_SOLUTIONS {
        return Ok(None);
    }
    let k = family.nunknowns();
    let mut maps = Vec::with_capacity(solutions.len());
    for x in &solutions {
        match persistent_map(family, &x[..k], values, false, budget)? {
            Some(sigma) => maps.push(sigma),
            None => return Ok(None),
        }
    }
    Ok(Some(maps))
}

/// For a fibre that is not finite: whether a real solution found at p
/// (`found`, or one `map_solution` reads) is a map σ from p that solves the
/// family for every p' (`persistence`) and keeps the general state's sign
/// conditions almost everywhere in the special state's region. One
/// solution at each p' is enough to reproduce, so only `Reproduces` is
/// told (`None` otherwise).
pub fn one_map_over_region(
    special: &StateModel,
    family: &IdentitySystem,
    (solved, values, known): (&Solved, &[Q], &[Q]),
    found: &Option<Vec<Q>>,
    describe: impl Fn(&QPoly) -> String,
    budget: &Budget,
) -> Result<Option<OverRegion>, Exceeded> {
    use crate::analysis::verify::persistence::persistent_map;
    use crate::analysis::verify::real_points::map_solution;
    let step = capped(budget);
    let k = family.nunknowns();
    let attempt = || -> Result<Option<OverRegion>, Exceeded> {
        let read = map_solution(solved, known, &step)?;
        for x in found.iter().chain(read.iter()) {
            let Some(sigma) = persistent_map(family, &x[..k], values, false, &step)? else {
                continue;
            };
            let decided = over_region_by_maps(special, family, &[sigma], &describe, &step)?;
            if decided == Some(OverRegion::Reproduces) {
                return Ok(decided);
            }
        }
        Ok(None)
    };
    match attempt() {
        Ok(x) => Ok(x),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(None),
    }
}

/// The most solutions `all_maps` takes, and the most combinations of
/// failing conditions `over_region_by_maps` tries.
const MAX_SOLUTIONS: usize = 8;
const MAX_COMBINATIONS: usize = 256;

/// Whether some σ_i(q) keeps the general state's sign conditions for
/// almost every q of the special state's region: it does not exactly when
/// some choice of one condition g_i per map has `g_i(σ_i(q)) < 0` for all i
/// on an open part of the region (each set decided by `open_sets`).
pub(crate) fn over_region_by_maps(
    special: &StateModel,
    family: &IdentitySystem,
    maps: &[Vec<Option<QPoly>>],
    describe: impl Fn(&QPoly) -> String,
    budget: &Budget,
) -> Result<Option<OverRegion>, Exceeded> {
    let n = family.nvars();
    let k = family.nunknowns();
    let first = n - family.parameters;
    let to_special = family_to_state(family, special);
    let ns = special.nvars();
    let mut keep: Vec<Option<usize>> = (0..n).map(Some).collect();
    keep.iter_mut().take(k).for_each(|s| *s = None);
    let conditions = &family.positive;
    if conditions.is_empty() {
        return Ok(Some(OverRegion::Reproduces));
    }
    // pulled[i][j]: condition j at σ_i, in the special state's ring.
    let mut pulled: Vec<Vec<QPoly>> = Vec::with_capacity(maps.len());
    for sigma in maps {
        let mut row = Vec::with_capacity(conditions.len());
        for g in conditions {
            let p = g.substitute(sigma, &keep, n);
            if p.vars().iter().any(|&v| v < first) {
                return Ok(None);
            }
            row.push(p.rename_vars(&to_special, ns));
        }
        pulled.push(row);
    }
    let total = conditions
        .len()
        .checked_pow(maps.len() as u32)
        .filter(|&t| t <= MAX_COMBINATIONS);
    let Some(total) = total else {
        return Ok(None);
    };
    let (region, _) = param_conditions(special);
    for index in 0..total {
        budget.check()?;
        let mut rest = index;
        let mut positive = region.clone();
        let mut failing = Vec::new();
        for row in &pulled {
            let j = rest % conditions.len();
            rest /= conditions.len();
            positive.push(row[j].neg());
            failing.push(j);
        }
        match open_point_on_circles(special.param_equations(), &positive, ns, budget)? {
            Some(Open::Empty) => {}
            Some(Open::Point(_)) => {
                let shown: Vec<String> =
                    failing.iter().map(|&j| describe(&conditions[j])).collect();
                return Ok(Some(OverRegion::Fails(shown.join("`, `"))));
            }
            None => return Ok(None),
        }
    }
    Ok(Some(OverRegion::Reproduces))
}
