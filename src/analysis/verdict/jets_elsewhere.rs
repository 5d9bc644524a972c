//! "Reproduces" over the whole region when an output enters non-linearly
//! (SPEC §3): a match found near one point of the special state's output
//! surface says nothing of another part of its region, where the general
//! state's sign assumptions may fail (`w*cos(phi) = u + b` against the
//! same with `w > 0`: only w > 0 is reproduced). More points are drawn
//! over the region and each is decided again; a verified "no" at one is a
//! part of positive measure where the general state fails.

use crate::algebra::{Exceeded, Q};
use crate::analysis::note::Note;
use crate::analysis::system::generic::Rng;
use crate::analysis::system::param_point::sample_scale;
use crate::analysis::system::surface::surface_point_scaled;
use crate::analysis::verdict::direction::{
    describe_values, param_side_values, Direction, Evidence,
};
use crate::analysis::verdict::reproduces_jets::{
    jets_at, no_multiple_check, reproduces_jets, solve_multiples,
};
use crate::analysis::verify::genericity::{Check, Outcome};
use crate::analysis::verify::irreducible::multiples_are_exact;
use crate::analysis::verify::regions::SAMPLES;

/// `reproduces_jets`, and a "yes" found near its point checked over the
/// rest of the special state's region.
pub(crate) fn reproduces_over_region(
    d: &Direction,
    notes: &mut Vec<Note>,
    evidence: &mut Evidence,
) -> Result<Option<bool>, Exceeded> {
    let answer = reproduces_jets(d, notes, evidence)?;
    if answer == Some(true) {
        if let Some((answer, note)) = fails_elsewhere(d)? {
            notes.push(note);
            evidence.verified = Some(answer.is_some());
            evidence.map = None;
            evidence.order_limited = None;
            return Ok(answer);
        }
    }
    Ok(answer)
}

/// A part of `special`'s region where `general` cannot reproduce it, with
/// the note saying where: `Some((Some(false), note))` when that "no" was
/// verified near the point drawn, `Some((None, note))` when a "no" was
/// found that could not be checked. `None`: every point drawn was
/// reproduced, special or undecided.
pub(crate) fn fails_elsewhere(d: &Direction) -> Result<Option<(Option<bool>, Note)>, Exceeded> {
    let (special, general, budget) = (d.special, d.general, d.budget);
    let mut rng = Rng::for_task(
        d.options.seed,
        &format!("jets elsewhere|{}|{}", special.name, general.name),
    );
    // First a point of every part of the region where the answer may
    // change (`cells`), then points drawn at random.
    let (cells, missed) = cell_points(d, &mut rng)?;
    for k in 0..cells.len() + SAMPLES {
        budget.check()?;
        let scale = sample_scale(k.saturating_sub(cells.len()));
        let Some(point) = (match cells.get(k) {
            Some(c) => Some(c.clone()),
            None => surface_point_scaled(d.model, special, &mut rng, Some(&scale)),
        }) else {
            continue;
        };
        let Some(check) = fails_at(d, &point, &mut rng)? else {
            continue;
        };
        let at = format!(
            "{} cannot reproduce {} at p' = ({})",
            general.name,
            special.name,
            describe_values(special, &point)
        );
        return Ok(match check.outcome {
            Outcome::Verified => Some((
                Some(false),
                Note::text(format!(
                    "{at}, another part of its region; {}, so not on a part of positive measure",
                    check.note
                )),
            )),
            Outcome::Special => continue,
            _ => Some((
                None,
                check.to_note(&format!(
                    "{at}, and whether that holds on a part of positive measure is unknown: "
                )),
            )),
        });
    }
    Ok(missed.map(|why| {
        (
            None,
            crate::analysis::verdict::direction::not_visited(special, general, &why),
        )
    }))
}

/// Points of `special`'s output surface over a point of every part of its
/// region cut by the border polynomials of the multiples' family (where
/// the general state's admissible multiples may change in number, so a
/// thin gap in its assumptions is met), with why the parts were not all
/// visited when the cells were tried and did not finish. Not tried (more
/// than three free coordinates, no family, multiples not finitely many)
/// and a part's point without a rational point of the surface leave the
/// draws to decide: a gap (docs/architecture.md).
fn cell_points(d: &Direction, rng: &mut Rng) -> Result<(Vec<Vec<Q>>, Option<String>), Exceeded> {
    use crate::analysis::system::proportional::proportional_family;
    use crate::analysis::system::surface::{surface_point, surface_point_at};
    // Beyond three free coordinates a surface point over each part's point
    // costs more than the pair's time (rational points of quadrics): the
    // draws decide there, a gap.
    let small = crate::analysis::verify::region_chart::Chart::of(d.special)
        .is_some_and(|c| c.free.len() <= 3);
    let Some(point) = surface_point(d.model, d.special, rng).filter(|_| small) else {
        return Ok((Vec::new(), None));
    };
    let Some((family, _)) = proportional_family(d.general, d.special, &point) else {
        return Ok((Vec::new(), None));
    };
    let known = param_side_values(d.special, &point);
    let Some((solved, _, _)) =
        solve_multiples(d.general, d.special, &point, &known, rng, d.budget)?
    else {
        return Ok((Vec::new(), None));
    };
    let region =
        crate::analysis::verify::cells::state_points(d.special, &family, &solved, d.budget)?;
    let points = region
        .points
        .iter()
        .filter_map(|q| surface_point_at(d.model, d.special, q, rng))
        .collect();
    Ok((points, region.missed.filter(|_| region.finite)))
}

/// Whether `general` fails to reproduce `special` at `point`, with the
/// check of that "no" near it: by the multiples where they are exact (the
/// surface irreducible there), else by the first order of jets that no
/// parameters match. `None` when it reproduces there or it is not known.
fn fails_at(d: &Direction, point: &[Q], rng: &mut Rng) -> Result<Option<Check>, Exceeded> {
    let known = param_side_values(d.special, point);
    if multiples_are_exact(d.general, d.special, point).is_some() {
        return Ok(
            match solve_multiples(d.general, d.special, point, &known, rng, d.budget)? {
                Some((solved, Some(false), _)) => Some(no_multiple_check(d, point, &solved)?),
                _ => None,
            },
        );
    }
    let mut scratch = Vec::new();
    let mut evidence = Evidence::default();
    Ok(
        match jets_at(d, point, &known, &None, rng, &mut scratch, &mut evidence)? {
            Some(false) => Some(Check::new(
                if evidence.verified == Some(true) {
                    Outcome::Verified
                } else {
                    Outcome::Unverified
                },
                format!(
                    "its Taylor coefficients there cannot be matched through order {}{}",
                    evidence.failed_at.unwrap_or(0),
                    if evidence.verified == Some(true) {
                        ", which holds off a proper algebraic subset (Kalkbrener)"
                    } else {
                        ", not verified near that point"
                    }
                ),
            )),
            _ => None,
        },
    )
}
