//! The squeeze of an order-limited verdict: the solutions whose sensor
//! equation is a multiple of q's are a subset of S(q), the Taylor system's
//! a superset; when both give the same answer, and both are verified
//! generic, so is S(q) between them.

use crate::algebra::{Budget, Exceeded};
use crate::analysis::report::Identifiability;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::classes::{classify, solutions_persist};
use crate::analysis::verify::genericity::{fibre_system, Check, Outcome};
use crate::model::{Model, StateModel};

use crate::algebra::Q;

/// The start of the note on an order-limited verdict that no higher order
/// would change at its point.
pub const CONFIRMED_AT_POINT: &str = "no order changes this verdict at this point";

/// The solutions reproducing q's output for certain (see `proportional`),
/// when they give the verdict found from the Taylor coefficients, which
/// give a superset: the true S(q) is then squeezed between them. Only
/// finite verdicts, whose real counts are comparable, are confirmed.
#[allow(clippy::type_complexity)]
pub(crate) fn confirmed_by_proportional(
    state: &StateModel,
    point: &[Q],
    found: &(
        Identifiability,
        Option<u64>,
        Vec<(Identifiability, Option<u64>)>,
    ),
    budget: &Budget,
) -> Result<Option<Solved>, Exceeded> {
    use crate::analysis::verify::genericity::{capped, must_stop};
    if found.1.is_none() {
        return Ok(None);
    }
    let Some(system) =
        crate::analysis::system::proportional::proportional_system(state, state, point)
    else {
        return Ok(None);
    };
    let budget = capped(budget);
    let outcome = Solved::solve(system, &budget).and_then(|solved| {
        let mut scratch = Vec::new();
        classify(state, &solved, point, &budget, &mut scratch).map(|sub| (sub, solved))
    });
    match outcome {
        Ok((sub, solved)) => Ok((&sub == found).then_some(solved)),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(None),
    }
}

/// For an order-limited verdict confirmed at its point: both systems of
/// the squeeze are checked like an explicit S(q), each as the fibre of
/// its family over the point (for the Taylor one, q, u0, y0 and q's jets
/// symbolic). Both then have the point's count at every point off a
/// proper algebraic subset, and so does the S(q) between them; with more
/// than one solution, each Taylor solution must also be a map from the
/// point that solves its family.
pub(crate) fn verify_squeeze(
    model: &Model,
    state: &StateModel,
    point: &[Q],
    order: u32,
    taylor: &Solved,
    multiples: &Solved,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    use crate::analysis::verify::genericity::{check, must_stop};
    let unverified = |why: &str| {
        Check::new(
            Outcome::Unverified,
            format!("not verified to be generic: {why}"),
        )
    };
    let Some((tf, tv)) =
        crate::analysis::system::implicit::implicit_family(model, state, state, point, order)
    else {
        return Ok(unverified("no family of the Taylor system over the point"));
    };
    let Some((pf, pv)) =
        crate::analysis::system::proportional::proportional_family(state, state, point)
    else {
        return Ok(unverified("no family of the multiples over the point"));
    };
    // The families' bases are capped like every check (`capped`): the
    // arcs' need about 200 pairs, a cylinder's about 1000; an ellipse's
    // more than the cap, and it stays unverified.
    // Each family is checked against its own fibre at the point, which
    // must give the answer of the system solved there.
    let mut fibres = Vec::new();
    for (family, values, solved, what, budget) in [
        (&tf, &tv, taylor, "the Taylor system", budget),
        (&pf, &pv, multiples, "the multiples", budget),
    ] {
        match as_fibre(family, values, solved, point, budget) {
            Ok(Some(fibre)) => fibres.push(fibre),
            Ok(None) => {
                return Ok(unverified(&format!(
                    "the family of {what} has another solution set at the point"
                )))
            }
            Err(e) if must_stop(&e) => return Err(e),
            Err(e) => {
                return Ok(Check::stopped(
                    format!(
                        "not verified to be generic: the fibre of {what}'s family stopped ({e})"
                    ),
                    e,
                ))
            }
        }
    }
    let (taylor, multiples) = (&fibres[0], &fibres[1]);
    let on_taylor = check(&tf, &tv, taylor, "q", budget)?;
    if on_taylor.outcome != Outcome::Verified {
        return Ok(Check {
            note: format!("{} (the Taylor system)", on_taylor.note),
            ..on_taylor
        });
    }
    let on_multiples = check(&pf, &pv, multiples, "q", budget)?;
    if on_multiples.outcome != Outcome::Verified {
        return Ok(Check {
            note: format!(
                "{} (the multiples of the sensor equation)",
                on_multiples.note
            ),
            ..on_multiples
        });
    }
    let note = format!(
        "{} (the Taylor system through order {order}, with q, the expansion point (u0, y0) and q's jets there all symbolic); likewise for the multiples of the sensor equation, so the solution set between them has that count too",
        on_taylor.note
    );
    let both = Check::new(Outcome::Verified, note);
    // Each parameter's values too (one solution: q's own, at once).
    if taylor.quotient.is_some() {
        return solutions_persist(&tf, &tv, taylor, both, budget);
    }
    Ok(both)
}

/// For a verdict decided exactly by the multiples (see `irreducible`):
/// their family over q keeps the fibre found at the point (Kalkbrener),
/// and with more than one solution each is a map from the point that
/// solves the family.
pub(crate) fn verify_multiples(
    state: &StateModel,
    point: &[Q],
    multiples: &Solved,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let family = crate::analysis::system::proportional::proportional_family(state, state, point);
    verify_family(family, "the multiples", point, multiples, budget)
}

/// For a verdict decided exactly by a system at the point (`what`): its
/// family over q keeps the fibre found at the point (Kalkbrener), and
/// with more than one solution each is a map from the point that solves
/// the family.
pub(crate) fn verify_family(
    family: Option<(IdentitySystem, Vec<Q>)>,
    what: &str,
    point: &[Q],
    solved: &Solved,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    use crate::analysis::verify::genericity::{check, must_stop};
    let unverified = |why: String| Check::new(Outcome::Unverified, why);
    let Some((family, values)) = family else {
        return Ok(unverified(format!(
            "not verified to be generic: no family of {what} over the point"
        )));
    };
    let fibre = match as_fibre(&family, &values, solved, point, budget) {
        Ok(Some(fibre)) => fibre,
        Ok(None) => {
            return Ok(unverified(format!(
                "not verified to be generic: the family of {what} has another solution set at the point"
            )))
        }
        Err(e) if must_stop(&e) => return Err(e),
        Err(e) => {
            return Ok(Check::stopped(
                format!("not verified to be generic: the fibre of the family of {what} stopped ({e})"),
                e,
            ))
        }
    };
    let on = check(&family, &values, &fibre, "q", budget)?;
    if on.outcome == Outcome::Verified && fibre.quotient.is_some() {
        return solutions_persist(&family, &values, &fibre, on, budget);
    }
    Ok(on)
}

/// The fibre of `family` at `values`, solved, when it has the dimension and
/// real count of `solved` (the system built at the point, whose parameter
/// point is `point`); `None` when it does not. Its exact solutions are
/// found as for `solved`, for the maps of `solutions_persist`.
fn as_fibre(
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    point: &[Q],
    budget: &Budget,
) -> Result<Option<Solved>, Exceeded> {
    use crate::analysis::system::maps::{all_solutions_exact, q_values};
    let fibre = Solved::solve(fibre_system(family, values), budget)?;
    let same = fibre.dim == solved.dim && fibre.count_real(budget)? == solved.count_real(budget)?;
    if same && fibre.quotient.is_some() {
        all_solutions_exact(&fibre, &q_values(&fibre, point), budget)?;
    }
    Ok(same.then_some(fibre))
}
