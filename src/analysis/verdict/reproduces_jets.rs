//! Whether one state reproduces another whose output enters the
//! constraints non-linearly: the output jets matched at a generic point of
//! the output surface, and the multiples of the sensor equation that
//! reproduce it for certain.

use crate::algebra::{Budget, Exceeded};
use crate::analysis::note::Note;
use crate::analysis::system::generic::Rng;
use crate::analysis::system::solved::Solved;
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
    use crate::analysis::system::implicit::jet_system;
    use crate::analysis::system::jets::jet_point;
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
    let m0 = crate::analysis::form::taylor::state_min_order(model, general);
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
    // Lower orders are cheap and may already prove a mismatch; the answer
    // "reproduces" comes from the top order (its equations include all
    // lower ones).
    let top = m0 + JET_ORDERS;
    for m in 0..=top {
        budget.check()?;
        let Some(jets) = jet_point(model, special, &point, &point, m) else {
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
        let (found, found_point) = exists_real(&solved, &known, &mut rng, budget)?;
        match found {
            Some(false) => {
                evidence.failed_at = Some(m);
                let check = jet_mismatch_check(d, &point, m, &solved)?;
                let what = format!(
                    "cannot match the Taylor coefficients of {} through order {m}",
                    special.name
                );
                // A large jet family stays unverified; under the exact
                // criterion the multiples' family, much smaller, proves
                // the mismatch over the region instead.
                if check.outcome != Outcome::Verified {
                    if let Some(exact) = &exact {
                        return no_multiple_found(d, &point, exact, notes, evidence);
                    }
                }
                notes.push(at_point(general, special, &what, &point, &check));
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
                    evidence.map = describe_correspondence(special, &point, &sys, &p);
                }
                // Matched through the top order, yet no multiple: the
                // jets differ at some higher order.
                if let Some(exact) = &exact {
                    evidence.no_multiple = true;
                    evidence.map = None;
                    return no_multiple_found(d, &point, exact, notes, evidence);
                }
                if let Some((multiples, x)) =
                    reproduces_for_certain(general, special, &point, &known, &mut rng, budget)?
                {
                    notes.push(Note::text(format!(
                        "{} reproduces the output of {} for certain at this point: for some real parameters its sensor equation is a non-zero multiple of that of {} (the same output surface)",
                        general.name, special.name, special.name
                    )));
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
fn solve_multiples(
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
    let check = genericity::check(&family, &values, multiples, "p", budget)?;
    // A finite count verified says that every p' near p has as many real
    // solutions, on which no sign condition vanishes; only a
    // positive-dimensional set needs its real point to be a map from p.
    if check.outcome != Outcome::Verified || multiples.dim == Some(0) {
        return Ok(check);
    }
    persisting(check, &family, &values, multiples, known, &found, budget)
}

/// What the multiples decided for one direction under the exact criterion.
struct ByMultiples {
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
fn no_multiple_check(d: &Direction, point: &[Q], m: &ByMultiples) -> Result<Check, Exceeded> {
    use crate::analysis::system::proportional::proportional_family;
    Ok(match proportional_family(d.general, d.special, point) {
        Some((family, values)) => genericity::check(&family, &values, &m.solved, "p", d.budget)?,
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
    let check = no_multiple_check(d, point, m)?;
    notes.push(Note::text(format!("exact: {why}")));
    let what = no_multiple(d.special);
    notes.push(at_point(d.general, d.special, &what, point, &check));
    evidence.verified = Some(check.outcome == Outcome::Verified);
    Ok(Some(false))
}
