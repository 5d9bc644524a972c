//! Distinguishability of two states (Definition 1 of the paper): can a
//! generic output of one be reproduced by the other, and conversely?
//! Existence is proven by an exact real solution; non-existence by the
//! unit ideal or a real-root count of zero; anything else is inconclusive.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::hermite::{max_independent, Quotient};
use crate::algebra::real_feasibility::real_feasibility;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::report::{PairReport, PairVerdict};
use crate::analysis::system::generic::{
    find_point, input_point, is_param_side, param_point, Conditions, Rng,
};
use crate::analysis::system::identity::{
    explicit_outputs, identity_system, parameter_values, parametric_identity_system,
    IdentitySystem, Side,
};
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::genericity::{self, Check, Outcome};
use crate::model::{Model, StateModel};
use {crate::analysis::fresh_budget, crate::analysis::Options};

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
                if let Some(q) = Quotient::new(&gb, &MonomialOrder::Grevlex, n, budget)? {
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
fn free_variables(solved: &Solved) -> Vec<usize> {
    let n = solved.system.nvars();
    let leads: Vec<Vec<usize>> = solved
        .gb
        .iter()
        .filter_map(|p| p.leading_term(&MonomialOrder::Grevlex))
        .map(|(m, _)| (0..n).filter(|&v| m.0[v] > 0).collect())
        .collect();
    max_independent(&leads, n)
}

/// One direction of a pair: can `general` reproduce `special`?
#[derive(Clone, Copy)]
struct Direction<'a> {
    model: &'a Model,
    special: &'a StateModel,
    general: &'a StateModel,
    options: &'a Options,
    budget: &'a Budget,
}

/// The values of a state's parameter-side variables at a point.
fn param_side_values(state: &StateModel, point: &[Q]) -> Vec<Q> {
    (0..state.nvars())
        .filter(|&v| is_param_side(state, v))
        .map(|v| point[v].clone())
        .collect()
}

/// Can state `general` reproduce the output of `special` at a generic
/// point of `special`?
fn reproduces(
    d: &Direction,
    notes: &mut Vec<String>,
    evidence: &mut Evidence,
) -> Result<Option<bool>, Exceeded> {
    let Direction {
        model,
        special,
        general,
        options,
        budget,
    } = *d;
    let (Some(gs), Some(gg)) = (
        explicit_outputs(model, special, budget)?,
        explicit_outputs(model, general, budget)?,
    ) else {
        return reproduces_jets(d, notes, evidence);
    };
    let mut rng = Rng::for_task(options.seed, &format!("{}|{}", special.name, general.name));
    let u_s = input_point(special, &mut rng);
    let Some(mut p) = param_point(special, &u_s, &mut rng) else {
        notes.push(format!("no generic point found for {}", special.name));
        return Ok(None);
    };
    let u_g = input_point(general, &mut rng);
    // A point found special (see `genericity`) is replaced by a new draw.
    const DRAWS: usize = 3;
    for draw in 1..=DRAWS {
        let unknown = Side {
            state: general,
            outputs: &gg,
            point: None,
        };
        let fixed = Side {
            state: special,
            outputs: &gs,
            point: Some(&p),
        };
        let sys = identity_system(&unknown, &fixed, &u_g);
        let solved = Solved::solve(sys, budget)?;
        let known = param_side_values(special, &p);
        let (found, point) = exists_real(&solved, &known, &mut rng, budget)?;
        if found.is_none() {
            notes.push(format!(
                "could not decide whether {} reproduces {}: the system is positive-dimensional and no real point was found",
                general.name, special.name
            ));
            return Ok(found);
        }
        let family = parametric_identity_system(&unknown, &fixed, &u_g);
        let values = parameter_values(special, &p);
        let mut check = genericity::check(&family, &values, &solved, "p", budget)?;
        if check.outcome == Outcome::Special && draw < DRAWS {
            if let Some(next) = param_point(special, &u_s, &mut rng) {
                notes.push(format!(
                    "the point p of {} drawn for {} was special ({}); drawn again",
                    special.name, general.name, check.note
                ));
                p = next;
                continue;
            }
        }
        if found == Some(true) && solved.dim != Some(0) && check.outcome == Outcome::Verified {
            // The dimension is generic; the real point must persist too.
            let persists = real_map_persists(&family, &values, &solved, &known, &point, budget)?;
            check = if persists {
                Check {
                    outcome: Outcome::Verified,
                    note: format!("{}; the real solution found is a map from p that solves the system for every p' near p", check.note),
                }
            } else {
                Check {
                    outcome: Outcome::Unverified,
                    note: format!("{}; real points were found at p only", check.note),
                }
            };
        }
        if check.outcome == Outcome::Verified {
            check = genericity::with_input_conditions(check, &solved.system, notes, budget)?;
        }
        let what = if found == Some(true) {
            "reproduces"
        } else {
            "cannot reproduce"
        };
        notes.push(format!(
            "{} {what} {} at p = ({}) of seed {}; {}",
            general.name,
            special.name,
            describe_values(special, &p),
            options.seed,
            check.note
        ));
        evidence.verified = Some(check.outcome == Outcome::Verified);
        if found == Some(true) && check.outcome == Outcome::Verified {
            // "Reproduces" must hold over the whole region of `special`,
            // not only near p: a part where it fails disproves it.
            if let Some((answer, note)) = elsewhere(d, &gs, &gg, &u_s, &u_g, &mut rng)? {
                notes.push(note);
                evidence.verified = Some(answer.is_some());
                return Ok(answer);
            }
            notes.push(format!(
                "{} reproduces {} at each of {} more points drawn over the region of {}",
                general.name,
                special.name,
                crate::analysis::verify::regions::SAMPLES,
                special.name
            ));
        }
        if found == Some(true) {
            // A map is shown only when it is one: its coordinates, read as
            // ±p_j, ±1 or 0, solve the family for every p' (not a
            // coincidence of values at p); else the witness names the set.
            let k = solved.system.nunknowns();
            let is_map = match &point {
                Some(x) => genericity::map_persists(&family, &x[..k], &values, true, budget)?,
                None => false,
            };
            evidence.map = match point {
                Some(x) if is_map => describe_correspondence(special, &p, &solved.system, &x),
                _ => None,
            }
            .or_else(|| {
                Some(match solved.dim {
                    Some(0) => "the parameters solving the identity system (finitely many)".into(),
                    Some(dim) => format!(
                        "the parameters solving the identity system (a set of dimension {dim})"
                    ),
                    None => "the parameters solving the identity system".into(),
                })
            });
        }
        return Ok(found);
    }
    unreachable!("the last draw returns")
}

/// Whether `general` fails to reproduce `special` on some part of the
/// latter's region: points drawn over it, each solved; a point with no
/// real solution whose check says the same holds near it is a part of
/// positive measure (`Some(false)`); one that cannot be checked leaves
/// the answer open (`None`). `None` overall: no such point was found.
fn elsewhere(
    d: &Direction,
    gs: &[(QPoly, QPoly)],
    gg: &[(QPoly, QPoly)],
    u_s: &[Option<Q>],
    u_g: &[Option<Q>],
    rng: &mut Rng,
) -> Result<Option<(Option<bool>, String)>, Exceeded> {
    use genericity::{capped, must_stop};
    let (special, general, budget) = (d.special, d.general, d.budget);
    for _ in 0..crate::analysis::verify::regions::SAMPLES {
        budget.check()?;
        let Some(p) = param_point(special, u_s, rng) else {
            continue;
        };
        let unknown = Side {
            state: general,
            outputs: gg,
            point: None,
        };
        let fixed = Side {
            state: special,
            outputs: gs,
            point: Some(&p),
        };
        let step = capped(budget);
        let known = param_side_values(special, &p);
        let solved = Solved::solve(identity_system(&unknown, &fixed, u_g), &step)
            .and_then(|s| exists_real(&s, &known, rng, &step).map(|(found, _)| (s, found)));
        let solved = match solved {
            Ok((s, Some(false))) => s,
            Ok(_) => continue,
            Err(e) if must_stop(&e) => return Err(e),
            Err(_) => continue,
        };
        let family = parametric_identity_system(&unknown, &fixed, u_g);
        let values = parameter_values(special, &p);
        let check = genericity::check(&family, &values, &solved, "p", budget)?;
        let at = format!(
            "{} cannot reproduce {} at p' = ({})",
            general.name,
            special.name,
            describe_values(special, &p)
        );
        return Ok(Some(match check.outcome {
            Outcome::Verified => (
                Some(false),
                format!(
                    "{at}, another part of its region; {}, so not on a part of positive measure",
                    check.note
                ),
            ),
            Outcome::Special => continue,
            _ => (
                None,
                format!(
                    "{at}, and whether that holds on a part of positive measure is unknown: {}",
                    check.note
                ),
            ),
        }));
    }
    Ok(None)
}

/// A real solution of a positive-dimensional system whose every
/// coordinate is 0 or ± a value of `known`: the free variables (a maximal
/// independent set, at most two) are fixed to such values and the
/// zero-dimensional slices searched (`maps::solutions_among`).
fn map_solution(solved: &Solved, known: &[Q], budget: &Budget) -> Result<Option<Vec<Q>>, Exceeded> {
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

/// `name = value` for each parameter-side unknown of a state at a point.
fn describe_values(state: &StateModel, point: &[Q]) -> String {
    crate::analysis::system::identity::unknown_vars(state)
        .iter()
        .map(|&v| format!("{} = {}", state.vars[v].name, point[v]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// What one direction of a pair found besides its answer.
#[derive(Default)]
struct Evidence {
    /// How the general state's parameters write the special one's point.
    map: Option<String>,
    /// The answer rests on Taylor coefficients through this order only.
    order_limited: Option<u32>,
    /// No parameters matched the coefficients through this order.
    failed_at: Option<u32>,
    /// Whether the point of the special state was verified generic.
    verified: Option<bool>,
}

/// Critical pairs allowed to the family of a jet system.
const JET_FAMILY_PAIRS: u64 = 600;

/// How many orders past the minimum the jets of a non-linear output are
/// compared before "reproduces" is accepted (each must still be matched).
const JET_ORDERS: u32 = 2;

/// `reproduces` when an output enters non-linearly: the general state's
/// parameters must match the special state's output jets at a generic point
/// (u0, y0) of its output surface. A mismatch at some order is a proof
/// (matching every coefficient is necessary); a match at every order
/// through the minimum order + JET_ORDERS is accepted as order-limited.
fn reproduces_jets(
    d: &Direction,
    notes: &mut Vec<String>,
    evidence: &mut Evidence,
) -> Result<Option<bool>, Exceeded> {
    let (model, special, general) = (d.model, d.special, d.general);
    let (options, budget) = (d.options, d.budget);
    use crate::analysis::system::implicit::{
        implicit_family, jet_point, jet_system, surface_point,
    };
    let mut rng = Rng::for_task(
        options.seed,
        &format!("jets|{}|{}", special.name, general.name),
    );
    let Some(point) = surface_point(model, special, &mut rng) else {
        notes.push(format!(
            "no rational point on the output surface of {} was found",
            special.name
        ));
        return Ok(None);
    };
    let k = crate::analysis::system::identity::unknown_vars(general).len();
    let beta = crate::analysis::system::generic::param_equations(general).len();
    let m0 =
        crate::analysis::form::taylor::min_order(model.outputs.len(), model.inputs.len(), k, beta);
    let known = param_side_values(special, &point);
    // Lower orders are cheap and may already prove a mismatch; the answer
    // "reproduces" comes from the top order (its equations include all
    // lower ones).
    let top = m0 + JET_ORDERS;
    for m in 0..=top {
        budget.check()?;
        let Some(jets) = jet_point(model, special, &point, &point, m) else {
            notes.push(format!(
                "the output of {} is singular at the generic point",
                special.name
            ));
            return Ok(None);
        };
        let Some(sys) = jet_system(model, general, &jets, m) else {
            return Ok(None);
        };
        let solved = Solved::solve(sys.clone(), budget)?;
        let (found, found_point) = exists_real(&solved, &known, &mut rng, budget)?;
        match found {
            Some(false) => {
                evidence.failed_at = Some(m);
                // The mismatch holds at every point of the special state's
                // output surface off a proper algebraic subset when the jet
                // system's family over it has no generic solution either.
                let check = match implicit_family(model, general, special, &point, m) {
                    Some((family, values)) => {
                        // As for a state's Taylor family: a mismatch proved
                        // within 600 pairs (arc vs line) is cheap, a larger
                        // family (arc vs ellipse, ~800 pairs, 0.3 s) is
                        // left unverified.
                        let mut tight = budget.clone();
                        tight.max_pairs = tight.max_pairs.min(JET_FAMILY_PAIRS);
                        genericity::check(&family, &values, &solved, "p", &tight)?
                    }
                    None => Check {
                        outcome: Outcome::Unverified,
                        note: "not verified to be generic: no family of the jet system".into(),
                    },
                };
                let what = format!(
                    "cannot match the Taylor coefficients of {} through order {m}",
                    special.name
                );
                notes.push(at_point(general, special, &what, &point, &check));
                evidence.verified = Some(check.outcome == Outcome::Verified);
                return Ok(Some(false));
            }
            None if m == top => {
                notes.push(format!(
                    "could not decide whether {} matches the Taylor coefficients of {} through order {m}",
                    general.name, special.name
                ));
                return Ok(None);
            }
            Some(true) if m == top => {
                if let Some(p) = found_point {
                    evidence.map = describe_correspondence(special, &point, &sys, &p);
                }
                if let Some((multiples, x)) =
                    reproduces_for_certain(general, special, &point, &known, &mut rng, budget)?
                {
                    notes.push(format!(
                        "{} reproduces the output of {} for certain at this point: for some real parameters its sensor equation is a non-zero multiple of that of {} (the same output surface)",
                        general.name, special.name, special.name
                    ));
                    let check = certain_everywhere(
                        general, special, &point, &known, &multiples, x, budget,
                    )?;
                    let what = format!("reproduces {} for certain", special.name);
                    notes.push(at_point(general, special, &what, &point, &check));
                    evidence.verified = Some(check.outcome == Outcome::Verified);
                }
            }
            _ => {}
        }
    }
    evidence.order_limited = Some(m0 + JET_ORDERS);
    Ok(Some(true))
}

/// When some real parameters of `general` give a sensor equation that is
/// a non-zero multiple of `special`'s at `point` (see `proportional`):
/// that system, solved, with the real point found.
#[allow(clippy::type_complexity)]
fn reproduces_for_certain(
    general: &StateModel,
    special: &StateModel,
    point: &[Q],
    known: &[Q],
    rng: &mut Rng,
    budget: &Budget,
) -> Result<Option<(Solved, Option<Vec<Q>>)>, Exceeded> {
    use crate::analysis::verify::genericity::{capped, must_stop};
    let Some(system) =
        crate::analysis::system::proportional::proportional_system(general, special, point)
    else {
        return Ok(None);
    };
    let budget = capped(budget);
    let outcome = Solved::solve(system, &budget)
        .and_then(|s| exists_real(&s, known, rng, &budget).map(|found| (s, found)));
    match outcome {
        Ok((solved, (Some(true), x))) => Ok(Some((solved, x))),
        Ok(_) => Ok(None),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(None),
    }
}

/// "`general` `what` at p = (...); `check`'s note".
fn at_point(
    general: &StateModel,
    special: &StateModel,
    what: &str,
    p: &[Q],
    check: &Check,
) -> String {
    format!(
        "{} {what} at p = ({}); {}",
        general.name,
        describe_values(special, p),
        check.note
    )
}

/// Whether a real solution of `solved` (the one `found`, else one on
/// slices of the solution set through p's values) is a map from p that
/// solves the whole `family`.
fn real_map_persists(
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    known: &[Q],
    found: &Option<Vec<Q>>,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    if let Some(x) = found {
        if genericity::map_persists(family, x, values, true, budget)? {
            return Ok(true);
        }
    }
    match map_solution(solved, known, budget)? {
        Some(x) => genericity::map_persists(family, &x, values, true, budget),
        None => Ok(false),
    }
}

/// The multiples found at `point` exist near every point of `special`
/// off a proper algebraic subset: their family over `special`'s
/// parameters keeps its fibre (Kalkbrener), and the real solution found
/// is a map from the point that solves the family.
fn certain_everywhere(
    general: &StateModel,
    special: &StateModel,
    point: &[Q],
    known: &[Q],
    multiples: &Solved,
    found: Option<Vec<Q>>,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let Some((family, values)) =
        crate::analysis::system::proportional::proportional_family(general, special, point)
    else {
        return Ok(Check {
            outcome: Outcome::Unverified,
            note: "not verified to be generic: no family of the multiples".into(),
        });
    };
    let check = genericity::check(&family, &values, multiples, "p", budget)?;
    if check.outcome != Outcome::Verified {
        return Ok(check);
    }
    let persists = real_map_persists(&family, &values, multiples, known, &found, budget)?;
    Ok(if persists {
        Check {
            outcome: Outcome::Verified,
            note: format!(
                "{}; the real solution found is a map from p that solves the system for every p' near p",
                check.note
            ),
        }
    } else {
        Check {
            outcome: Outcome::Unverified,
            note: format!("{}; real points were found at p only", check.note),
        }
    })
}

/// How `general`'s parameters at `point` (the identity system's unknowns)
/// are written in `special`'s at its generic point `p`, e.g.
/// `cos(phi) = n1, sin(phi) = n2, d = d`; `None` unless every coordinate is
/// recognised as ± one of `special`'s values (or 0).
fn describe_correspondence(
    special: &StateModel,
    p: &[Q],
    sys: &IdentitySystem,
    point: &[Q],
) -> Option<String> {
    use num_traits::{Signed, Zero};
    let side: Vec<usize> = (0..special.nvars())
        .filter(|&v| is_param_side(special, v))
        .collect();
    let mut parts = Vec::new();
    for (r, value) in point.iter().enumerate().take(sys.nunknowns()) {
        let rhs = if value.is_zero() || value.abs() == Q::from_integer(1.into()) {
            value.to_string()
        } else {
            // Prefer a variable of the same name (the same offset `d`).
            let same = side.iter().find(|&&w| {
                special.vars[w].name == sys.names[r] && (&p[w] == value || p[w] == -value.clone())
            });
            let w = same.or_else(|| {
                side.iter()
                    .find(|&&w| &p[w] == value || p[w] == -value.clone())
            })?;
            let name = &special.vars[*w].name;
            if &p[*w] == value {
                name.clone()
            } else {
                format!("-{name}")
            }
        };
        parts.push(format!("{} = {rhs}", sys.names[r]));
    }
    Some(parts.join(", "))
}

/// The verdict for a pair of states.
pub fn pair_report(model: &Model, a: &StateModel, b: &StateModel, options: &Options) -> PairReport {
    let budget = fresh_budget(&options.budget);
    let mut notes = Vec::new();
    // Each state over the region its implied constraints allow.
    let completed = crate::analysis::system::implied::complete(model, a, &budget).and_then(|ca| {
        Ok((
            ca,
            crate::analysis::system::implied::complete(model, b, &budget)?,
        ))
    });
    let (ca, cb) = match completed {
        Ok(c) => c,
        Err(e) => {
            let states = [a.name.clone(), b.name.clone()];
            return PairReport::inconclusive(states, vec![format!("analysis stopped: {e}")]);
        }
    };
    for c in [&ca, &cb] {
        if let Some(note) = c.note(model) {
            notes.push(format!("{}: {note}", c.state.name));
        }
        if c.undetermined {
            return PairReport::inconclusive([a.name.clone(), b.name.clone()], notes);
        }
    }
    let (a, b) = (&*ca.state, &*cb.state);
    // How b's parameters write a's generic point, and conversely.
    let (mut ev_ab, mut ev_ba) = (Evidence::default(), Evidence::default());
    let result = (|| -> Result<(Option<bool>, Option<bool>), Exceeded> {
        let direction = |special, general| Direction {
            model,
            special,
            general,
            options,
            budget: &budget,
        };
        let ab = reproduces(&direction(a, b), &mut notes, &mut ev_ab)?;
        let ba = reproduces(&direction(b, a), &mut notes, &mut ev_ba)?;
        Ok((ab, ba))
    })();
    let (b_from_a, a_from_b) = (ev_ab.map.clone(), ev_ba.map.clone());
    let via = |general: &StateModel, special: &StateModel, map: &Option<String>| {
        map.as_ref()
            .map(|m| format!("{} reproduces {} with {m}", general.name, special.name))
    };
    // A "reproduces" found from finitely many coefficients is order-limited.
    let limited: Vec<(u32, &str, &str)> = [(&ev_ab, a, b), (&ev_ba, b, a)]
        .iter()
        .filter_map(|(e, s, g)| {
            e.order_limited
                .map(|m| (m, s.name.as_str(), g.name.as_str()))
        })
        .collect();
    let (verdict, witness) = match result {
        Err(e) => {
            notes.push(format!("analysis stopped: {e}"));
            (PairVerdict::Inconclusive, None)
        }
        Ok((Some(true), Some(true))) => (
            PairVerdict::Indistinguishable,
            via(b, a, &b_from_a).or_else(|| via(a, b, &a_from_b)),
        ),
        Ok((Some(false), Some(false))) => (
            PairVerdict::Distinguishable,
            crate::analysis::verdict::witness::distinguishing_coefficient(model, a, b, options, &budget).or_else(|| {
                ev_ab.failed_at.zip(ev_ba.failed_at).map(|(m1, m2)| {
                    format!(
                        "no parameters of {} match the Taylor coefficients of {} through order {m1}, nor of {} those of {} through order {m2}",
                        b.name, a.name, a.name, b.name
                    )
                })
            }),
        ),
        // `b` reproduces `a`'s outputs: `a` is the special case.
        Ok((Some(true), Some(false))) => (
            PairVerdict::Nested {
                special: a.name.clone(),
                general: b.name.clone(),
            },
            via(b, a, &b_from_a),
        ),
        Ok((Some(false), Some(true))) => (
            PairVerdict::Nested {
                special: b.name.clone(),
                general: a.name.clone(),
            },
            via(a, b, &a_from_b),
        ),
        Ok(_) => (PairVerdict::Inconclusive, None),
    };
    // Only a verdict that used a "reproduces" rests on finitely many orders.
    let uses_limited = match &verdict {
        PairVerdict::Indistinguishable => !limited.is_empty(),
        PairVerdict::Nested { special, .. } => limited.iter().any(|(_, s, _)| s == special),
        _ => false,
    };
    if uses_limited {
        for (m, s, g) in &limited {
            notes.push(format!(
                "order-limited: an output enters non-linearly; {g} matches the Taylor coefficients of {s} through order {m}"
            ));
        }
    }
    // Both directions decided the verdict, so both points must be generic.
    let generic_point_verified = match (ev_ab.verified, ev_ba.verified) {
        (Some(x), Some(y)) if verdict != PairVerdict::Inconclusive => Some(x && y),
        _ => None,
    };
    PairReport {
        states: [a.name.clone(), b.name.clone()],
        verdict,
        witness,
        exact: !uses_limited,
        generic_point_verified,
        notes,
        internal_error: None,
    }
}
