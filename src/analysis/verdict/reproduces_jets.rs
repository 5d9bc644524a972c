//! Whether one state reproduces another whose output enters the
//! constraints non-linearly: the output jets matched at a generic point of
//! the output surface, and the multiples of the sensor equation that
//! reproduce it for certain.

use crate::algebra::{Budget, Exceeded};
use crate::analysis::note::Note;
use crate::analysis::system::generic::Rng;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::branches::{cover, Cover};
use crate::analysis::verify::genericity::{self, Check, Outcome};
use crate::model::StateModel;

use crate::algebra::Q;
use crate::analysis::verdict::direction::{
    at_point, describe_correspondence, param_side_values, Direction, Evidence,
};
use crate::analysis::verify::irreducible::multiples_are_exact;
use crate::analysis::verify::real_points::{exists_real, persisting};

/// Critical pairs allowed to the family of a jet system.
pub(crate) const JET_FAMILY_PAIRS: u64 = 600;

/// How many orders past the minimum the jets of a non-linear output are
/// compared before "reproduces" is accepted (each must still be matched).
pub(crate) const JET_ORDERS: u32 = 2;

/// `reproduces` when an output enters non-linearly: the general state's
/// parameters must match the special state's output jets at a generic point
/// (u0, y0) of its output surface. A mismatch at some order is a proof
/// (matching every coefficient is necessary); a match at every order
/// through the minimum order + JET_ORDERS is accepted as order-limited.
pub(crate) fn reproduces_jets(
    d: &Direction,
    notes: &mut Vec<Note>,
    evidence: &mut Evidence,
) -> Result<Option<bool>, Exceeded> {
    let (model, special, general) = (d.model, d.special, d.general);
    let (options, budget) = (d.options, d.budget);
    use crate::analysis::system::surface::surface_point;
    let mut rng = Rng::for_task(
        options.seed,
        &format!("jets|{}|{}", special.name, general.name),
    );
    let Some(point) = surface_point(model, special, &mut rng) else {
        notes.push(Note::text(format!(
            "no rational point on the output surface of {} was found",
            special.name
        )));
        return Ok(None);
    };
    let known = param_side_values(special, &point);
    // Under the exact criterion the multiples decide (and, when they
    // reproduce, the jets are not needed); a "no" still looks for the
    // order whose Taylor coefficients already differ, the paper's witness.
    let exact = match multiples_are_exact(general, special, &point) {
        Some(why) => by_multiples(d, &point, &known, &mut rng)?.map(|m| (why, m)),
        None => None,
    };
    if let Some((why, m)) = &exact {
        if let (true, Some(check)) = (m.reproduces, &m.check) {
            notes.push(Note::text(format!("exact: {why}")));
            let what = format!("reproduces {} for certain", special.name);
            notes.push(at_point(general, special, &what, &point, check));
            evidence.verified = Some(check.outcome == Outcome::Verified);
            evidence.map = m.map.clone();
            return Ok(Some(true));
        }
    }
    // Off the exact criterion the surface may split: the jets must match
    // on every component (see `branches`), one point on each.
    let cover = match exact {
        Some(_) => Cover::Irreducible(String::new()),
        None => cover(model, special, &point, budget)?,
    };
    let points = match &cover {
        Cover::Points(points) => points.clone(),
        _ => vec![point.clone()],
    };
    let mut map = None;
    let (mut limited, mut verified) = (None, Some(true));
    for (i, p) in points.iter().enumerate() {
        evidence.order_limited = None;
        let answer = jets_at(d, p, &known, &exact, &mut rng, notes, evidence)?;
        if i == 0 {
            map = evidence.map.clone();
        }
        match answer {
            Some(true) if evidence.order_limited.is_some() => {
                // The jets matched through an order: the component's own
                // criterion may decide it exactly.
                match on_component(d, p, &known, &mut rng, notes)? {
                    Some((true, check)) => {
                        verified = verified.map(|v| v && check);
                    }
                    Some((false, check)) => {
                        evidence.order_limited = None;
                        evidence.map = None;
                        evidence.verified = Some(check);
                        return Ok(Some(false));
                    }
                    None => limited = evidence.order_limited,
                }
            }
            // A mismatch on one component, or a multiple of the whole
            // surface (every component at once), decides.
            _ => return Ok(answer),
        }
    }
    evidence.map = map;
    evidence.order_limited = limited;
    if limited.is_none() {
        evidence.verified = verified;
    }
    match &cover {
        Cover::Unknown(why) => {
            notes.push(Note::text(format!(
                "{} matches the Taylor coefficients of {} at a point of its output surface, which holds for the outputs on the component through that point; the surface is not proven irreducible there, and not every component could be given a point ({why}), so the others are unchecked",
                general.name, special.name
            )));
            evidence.order_limited = None;
            evidence.map = None;
            Ok(None)
        }
        Cover::Points(points) if points.len() > 1 => {
            notes.push(Note::text(format!(
                "the output surface of {} splits into {} components, each an output of its own; {} matches the Taylor coefficients at a point on each",
                special.name,
                points.len(),
                general.name
            )));
            Ok(Some(true))
        }
        _ => Ok(Some(true)),
    }
}

/// The exact criterion of `divisibility` on the component of `special`'s
/// surface through `point`, when it is linear in the output: whether some
/// real parameters of `general` vanish on all of it (then they reproduce
/// its outputs), with whether that answer was verified over the region.
/// A "no" needs the component irreducible. `None` where the criterion
/// does not apply or its systems cannot be solved within the checks' cap.
fn on_component(
    d: &Direction,
    point: &[Q],
    known: &[Q],
    rng: &mut Rng,
    notes: &mut Vec<Note>,
) -> Result<Option<(bool, bool)>, Exceeded> {
    use crate::analysis::system::divisibility::{
        component_is_irreducible, divisibility_family, divisibility_system, linear_components,
    };
    use crate::analysis::verify::genericity::{capped, must_stop};
    let (general, special) = (d.general, d.special);
    let Some(components) = linear_components(special) else {
        return Ok(None);
    };
    let Some(comp) = components.iter().find(|c| c.contains(point)) else {
        return Ok(None);
    };
    let Some(system) = divisibility_system(general, special, comp, point) else {
        return Ok(None);
    };
    let budget = capped(d.budget);
    let outcome = Solved::solve(system, &budget)
        .and_then(|s| exists_real(&s, known, rng, &budget).map(|found| (s, found)));
    let (solved, (found, x)) = match outcome {
        Ok(o) => o,
        Err(e) if must_stop(&e) => return Err(e),
        Err(_) => return Ok(None),
    };
    let family = divisibility_family(general, special, comp, point);
    let what = match found {
        Some(true) => format!(
            "reproduces the outputs on the component of the output surface of {} through the point: its sensor equation vanishes on all of it",
            special.name
        ),
        Some(false) if component_is_irreducible(special, comp, point) => format!(
            "cannot make its sensor equation vanish on the component of the output surface of {} through the point, which is irreducible and linear in the output, so it cannot give the outputs on it",
            special.name
        ),
        _ => return Ok(None),
    };
    let check = match (found, family) {
        (Some(true), family) => with_family(family, |f, v| {
            certain_everywhere_in(f, v, known, &solved, x, d.budget)
        })?,
        (_, Some((f, v))) => genericity::check(&f, &v, &solved, "p", d.budget)?,
        (_, None) => unverified_family(),
    };
    notes.push(Note::text(format!("exact: {} {what}", general.name)));
    notes.push(at_point(
        general,
        special,
        "decided on that component",
        point,
        &check,
    ));
    Ok(Some((
        found == Some(true),
        check.outcome == Outcome::Verified,
    )))
}

fn unverified_family() -> Check {
    Check::new(
        Outcome::Unverified,
        "not verified to be generic: no family of the component's system".into(),
    )
}

fn with_family(
    family: Option<(IdentitySystem, Vec<Q>)>,
    f: impl FnOnce(&IdentitySystem, &[Q]) -> Result<Check, Exceeded>,
) -> Result<Check, Exceeded> {
    match family {
        Some((family, values)) => f(&family, &values),
        None => Ok(unverified_family()),
    }
}

/// The jets of `special` at `point` matched by `general`, order by order:
/// `Some(false)` at the first order no parameters match (a proof),
/// `Some(true)` when they match through the top order (order-limited,
/// `evidence.order_limited` set) or a multiple of the sensor equation
/// reproduces it for certain (not order-limited).
pub(crate) fn jets_at(
    d: &Direction,
    point: &[Q],
    known: &[Q],
    exact: &Option<(String, ByMultiples)>,
    rng: &mut Rng,
    notes: &mut Vec<Note>,
    evidence: &mut Evidence,
) -> Result<Option<bool>, Exceeded> {
    use crate::analysis::system::implicit::jet_system;
    use crate::analysis::system::jets::jet_point;
    let (model, special, general, budget) = (d.model, d.special, d.general, d.budget);
    let m0 = crate::analysis::form::taylor::state_min_order(model, general);
    // Lower orders are cheap and may already prove a mismatch; the answer
    // "reproduces" comes from the top order (its equations include all
    // lower ones).
    let top = m0 + JET_ORDERS;
    for m in 0..=top {
        budget.check()?;
        let Some(jets) = jet_point(model, special, point, point, m) else {
            notes.push(Note::text(format!(
                "the output of {} is singular at the generic point",
                special.name
            )));
            return Ok(None);
        };
        let Some(sys) = jet_system(model, general, &jets, m) else {
            return Ok(None);
        };
        let solved = Solved::solve(sys.clone(), budget)?;
        let (found, found_point) = exists_real(&solved, known, rng, budget)?;
        match found {
            Some(false) => {
                evidence.failed_at = Some(m);
                let check = jet_mismatch_check(d, point, m, &solved)?;
                let what = format!(
                    "cannot match the Taylor coefficients of {} through order {m}",
                    special.name
                );
                // A large jet family stays unverified; under the exact
                // criterion the multiples' family, much smaller, proves
                // the mismatch over the region instead.
                if check.outcome != Outcome::Verified {
                    if let Some(exact) = exact {
                        return no_multiple_found(d, point, exact, notes, evidence);
                    }
                }
                notes.push(at_point(general, special, &what, point, &check));
                evidence.verified = Some(check.outcome == Outcome::Verified);
                return Ok(Some(false));
            }
            None if m == top => {
                notes.push(Note::text(format!(
                    "could not decide whether {} matches the Taylor coefficients of {} through order {m}",
                    general.name, special.name
                )));
                return Ok(None);
            }
            Some(true) if m == top => {
                if let Some(p) = found_point {
                    evidence.map = describe_correspondence(special, point, &sys, &p);
                }
                // Matched through the top order, yet no multiple: the
                // jets differ at some higher order.
                if let Some(exact) = exact {
                    evidence.no_multiple = true;
                    evidence.map = None;
                    return no_multiple_found(d, point, exact, notes, evidence);
                }
                if let Some((multiples, x)) =
                    reproduces_for_certain(general, special, point, known, rng, budget)?
                {
                    notes.push(Note::text(format!(
                        "{} reproduces the output of {} for certain at this point: for some real parameters its sensor equation is a non-zero multiple of that of {} (the same output surface)",
                        general.name, special.name, special.name
                    )));
                    let check =
                        certain_everywhere(general, special, point, known, &multiples, x, budget)?;
                    let what = format!("reproduces {} for certain", special.name);
                    notes.push(at_point(general, special, &what, point, &check));
                    evidence.verified = Some(check.outcome == Outcome::Verified);
                    // A proof, whatever the order, and for every component
                    // of the surface at once.
                    if check.outcome == Outcome::Verified {
                        return Ok(Some(true));
                    }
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
pub(crate) fn reproduces_for_certain(
    general: &StateModel,
    special: &StateModel,
    point: &[Q],
    known: &[Q],
    rng: &mut Rng,
    budget: &Budget,
) -> Result<Option<(Solved, Option<Vec<Q>>)>, Exceeded> {
    Ok(
        match solve_multiples(general, special, point, known, rng, budget)? {
            Some((solved, Some(true), x)) => Some((solved, x)),
            _ => None,
        },
    )
}

/// The multiples' system of `general` against `special` at `point`,
/// solved within the checks' cap, with whether it has a real solution
/// (and one found); `None` when it cannot be built or its solving stopped.
#[allow(clippy::type_complexity)]
pub(crate) fn solve_multiples(
    general: &StateModel,
    special: &StateModel,
    point: &[Q],
    known: &[Q],
    rng: &mut Rng,
    budget: &Budget,
) -> Result<Option<(Solved, Option<bool>, Option<Vec<Q>>)>, Exceeded> {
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
        Ok((solved, (found, x))) => Ok(Some((solved, found, x))),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(None),
    }
}

/// The multiples found at `point` exist near every point of `special`
/// off a proper algebraic subset: their family over `special`'s
/// parameters keeps its fibre (Kalkbrener), and the real solution found
/// is a map from the point that solves the family.
pub(crate) fn certain_everywhere(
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
        return Ok(Check::new(
            Outcome::Unverified,
            "not verified to be generic: no family of the multiples".into(),
        ));
    };
    certain_everywhere_in(&family, &values, known, multiples, found, budget)
}

/// The real solution found of a system at the point exists near every
/// point off a proper algebraic subset: its `family` over the special
/// state's parameters keeps its fibre, and the solution is a map from the
/// point that solves the family.
fn certain_everywhere_in(
    family: &IdentitySystem,
    values: &[Q],
    known: &[Q],
    solved: &Solved,
    found: Option<Vec<Q>>,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let check = genericity::check(family, values, solved, "p", budget)?;
    // A finite count verified says that every p' near p has as many real
    // solutions, on which no sign condition vanishes; only a
    // positive-dimensional set needs its real point to be a map from p.
    if check.outcome != Outcome::Verified || solved.dim == Some(0) {
        return Ok(check);
    }
    persisting(check, family, values, solved, known, &found, budget)
}

/// What the multiples decided for one direction under the exact criterion.
pub(crate) struct ByMultiples {
    reproduces: bool,
    /// The check over the region, computed at once for "reproduces".
    check: Option<Check>,
    solved: Solved,
    map: Option<String>,
}

/// "cannot make its sensor equation a multiple of that of S".
fn no_multiple(special: &StateModel) -> String {
    format!(
        "cannot make its sensor equation a non-zero multiple of that of {}",
        special.name
    )
}

/// Whether the general state's sensor equation can be a non-zero multiple
/// of the special one's at `point` for real parameters, with the check of
/// that answer over the special state's region; `None` when the multiples'
/// system could not be built or solved within the cap.
fn by_multiples(
    d: &Direction,
    point: &[Q],
    known: &[Q],
    rng: &mut Rng,
) -> Result<Option<ByMultiples>, Exceeded> {
    let (general, special, budget) = (d.general, d.special, d.budget);
    let Some((solved, found, x)) = solve_multiples(general, special, point, known, rng, budget)?
    else {
        return Ok(None);
    };
    match found {
        Some(true) => {
            let map = x
                .as_ref()
                .and_then(|x| describe_correspondence(special, point, &solved.system, x));
            let check = certain_everywhere(general, special, point, known, &solved, x, budget)?;
            Ok(Some(ByMultiples {
                reproduces: true,
                check: Some(check),
                solved,
                map,
            }))
        }
        Some(false) => Ok(Some(ByMultiples {
            reproduces: false,
            check: None,
            solved,
            map: None,
        })),
        None => Ok(None),
    }
}

/// The check of a "no multiple" over the special state's region: the
/// multiples' family over its parameters has no solution off a proper
/// algebraic subset. Computed only when the jets' own check did not
/// prove the mismatch, being the dearer of the two where both apply.
pub(crate) fn no_multiple_check(
    d: &Direction,
    point: &[Q],
    solved: &Solved,
) -> Result<Check, Exceeded> {
    use crate::analysis::system::proportional::proportional_family;
    Ok(match proportional_family(d.general, d.special, point) {
        Some((family, values)) => genericity::check(&family, &values, solved, "p", d.budget)?,
        None => Check::new(
            Outcome::Unverified,
            "not verified to be generic: no family of the multiples".into(),
        ),
    })
}

/// The mismatch of the jets at order `m` holds at every point of the
/// special state's output surface off a proper algebraic subset when the
/// jet system's family over it has no generic solution either.
fn jet_mismatch_check(
    d: &Direction,
    point: &[Q],
    m: u32,
    solved: &Solved,
) -> Result<Check, Exceeded> {
    use crate::analysis::system::implicit::implicit_family;
    Ok(
        match implicit_family(d.model, d.general, d.special, point, m) {
            Some((family, values)) => {
                // As for a state's Taylor family: a mismatch proved within 600
                // pairs (arc vs line) is cheap, a larger family (arc vs
                // ellipse, ~800 pairs, 0.3 s) is left to the multiples.
                let mut tight = d.budget.clone();
                tight.max_pairs = tight.max_pairs.min(JET_FAMILY_PAIRS);
                genericity::check(&family, &values, solved, "p", &tight)?
            }
            None => Check::new(
                Outcome::Unverified,
                "not verified to be generic: no family of the jet system".into(),
            ),
        },
    )
}

/// "No" decided by the multiples under the exact criterion, with its
/// check over the special state's region.
fn no_multiple_found(
    d: &Direction,
    point: &[Q],
    (why, m): &(String, ByMultiples),
    notes: &mut Vec<Note>,
    evidence: &mut Evidence,
) -> Result<Option<bool>, Exceeded> {
    let check = no_multiple_check(d, point, &m.solved)?;
    notes.push(Note::text(format!("exact: {why}")));
    let what = no_multiple(d.special);
    notes.push(at_point(d.general, d.special, &what, point, &check));
    evidence.verified = Some(check.outcome == Outcome::Verified);
    Ok(Some(false))
}
