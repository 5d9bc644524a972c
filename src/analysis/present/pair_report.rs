//! The report of a pair of states (Definition 1 of the paper): both
//! directions decided, the verdict with its witness, the order-limited
//! notes. Existence is proven by an exact real solution; non-existence by
//! the unit ideal or a real-root count of zero; anything else is
//! inconclusive.

use crate::algebra::Exceeded;
use crate::analysis::note::Note;
use crate::analysis::report::{
    OrderLimit, PairExplanation, PairReport, PairVerdict, WitnessReason,
};
use crate::model::{Model, StateModel};
use {crate::analysis::fresh_budget, crate::analysis::Options};

use crate::analysis::verdict::direction::{Direction, Evidence};
use crate::analysis::verdict::reproduces::reproduces;
use crate::analysis::verdict::witness::distinguishing_witness;

/// The verdict for a pair of states.
pub fn pair_report(model: &Model, a: &StateModel, b: &StateModel, options: &Options) -> PairReport {
    let budget = fresh_budget(&options.budget);
    let mut notes = Vec::new();
    let (ca, cb) = match completed(model, a, b, &budget, &mut notes) {
        Ok(c) => c,
        Err(report) => return *report,
    };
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
    let limited: Vec<OrderLimit> = [(&ev_ab, a, b), (&ev_ba, b, a)]
        .iter()
        .filter_map(|(e, s, g)| {
            e.order_limited.map(|order| OrderLimit {
                special: s.name.clone(),
                general: g.name.clone(),
                order,
            })
        })
        .collect();
    // The coefficient that cannot match, when both directions fail.
    let found = matches!(result, Ok((Some(false), Some(false))))
        .then(|| distinguishing_witness(model, a, b, options, &budget))
        .flatten();
    let (verdict, witness) = match result {
        Err(e) => {
            notes.push(Note::stopped(e));
            (PairVerdict::Inconclusive, None)
        }
        Ok((Some(true), Some(true))) => (
            PairVerdict::Indistinguishable,
            via(b, a, &b_from_a).or_else(|| via(a, b, &a_from_b)),
        ),
        Ok((Some(false), Some(false))) => (
            PairVerdict::Distinguishable,
            found
                .as_ref()
                .map(|w| w.text.clone())
                .or_else(|| no_match(&ev_ab, &ev_ba, a, b)),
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
        PairVerdict::Nested { special, .. } => limited.iter().any(|l| &l.special == special),
        _ => false,
    };
    let order_limits = if uses_limited { limited } else { Vec::new() };
    notes.extend(order_limits.iter().cloned().map(Note::OrderLimited));
    // Both directions decided the verdict, so both points must be generic.
    let generic_point_verified = match (ev_ab.verified, ev_ba.verified) {
        (Some(x), Some(y)) if verdict != PairVerdict::Inconclusive => Some(x && y),
        _ => None,
    };
    let report = PairReport {
        order_limits,
        states: [a.name.clone(), b.name.clone()],
        verdict,
        witness,
        exact: !uses_limited,
        generic_point_verified,
        notes,
        internal_error: None,
        explanation: None,
        correspondence: ev_ab.sample.take().or_else(|| ev_ba.sample.take()),
        derived_from: None,
    };
    let derived = found.map(|w| super::explain_pair::explain_pair(model, a, b, &w, &budget));
    explained(unverified_to_inconclusive(report), derived)
}

type Completed<'a> = crate::analysis::system::implied::Completed<'a>;

/// Each state over the region its implied constraints allow, with their
/// notes; the inconclusive report when that cannot be known.
fn completed<'a>(
    model: &Model,
    a: &'a StateModel,
    b: &'a StateModel,
    budget: &crate::algebra::Budget,
    notes: &mut Vec<Note>,
) -> Result<(Completed<'a>, Completed<'a>), Box<PairReport>> {
    use crate::analysis::system::implied::complete;
    let states = || [a.name.clone(), b.name.clone()];
    let both = complete(model, a, budget).and_then(|ca| Ok((ca, complete(model, b, budget)?)));
    let (ca, cb) = match both {
        Ok(c) => c,
        Err(e) => {
            return Err(Box::new(PairReport::inconclusive(
                states(),
                vec![Note::stopped(e)],
            )))
        }
    };
    for c in [&ca, &cb] {
        if let Some(note) = c.note(model) {
            notes.push(note.of_state(&c.state.name));
        }
        if c.undetermined {
            return Err(Box::new(PairReport::inconclusive(
                states(),
                std::mem::take(notes),
            )));
        }
    }
    Ok((ca, cb))
}

/// A distinguishable pair with the explanation of its witness: derived
/// where the witness is a coefficient, else only the witness itself.
fn explained(mut report: PairReport, derived: Option<PairExplanation>) -> PairReport {
    if report.verdict == PairVerdict::Distinguishable {
        report.explanation = derived.or_else(|| {
            report.witness.clone().map(|w| PairExplanation {
                witness: w,
                fixed: None,
                unknown: None,
                reason: WitnessReason::Known,
            })
        });
    }
    report
}

/// SPEC §3: a verdict whose points could not be verified is not stated;
/// the directions' notes say why.
fn unverified_to_inconclusive(mut r: PairReport) -> PairReport {
    if r.generic_point_verified != Some(false) || r.verdict == PairVerdict::Inconclusive {
        return r;
    }
    r.notes.push(Note::text(format!(
        "inconclusive: a point drawn could not be verified generic, so the verdict found there ({}) is not stated",
        r.verdict.as_str()
    )));
    r.verdict = PairVerdict::Inconclusive;
    r.witness = None;
    r.order_limits.clear();
    r.exact = true;
    r
}

/// Why neither state reproduces the other, from both directions' evidence.
fn no_match(ev_ab: &Evidence, ev_ba: &Evidence, a: &StateModel, b: &StateModel) -> Option<String> {
    ev_ab.failed_at.zip(ev_ba.failed_at).map(|(m1, m2)| {
        format!(
            "no parameters of {} match the Taylor coefficients of {} through order {m1}, nor of {} those of {} through order {m2}",
            b.name, a.name, a.name, b.name
        )
    }).or_else(|| mismatch(ev_ab, a, b).zip(mismatch(ev_ba, b, a)).map(|(x, y)| format!("{x}; {y}")))
}

/// Why `general` does not reproduce `special`, from one direction's
/// evidence: the order of the Taylor coefficients it cannot match, or the
/// multiples of the sensor equation it cannot make.
fn mismatch(e: &Evidence, special: &StateModel, general: &StateModel) -> Option<String> {
    if let Some(m) = e.failed_at {
        return Some(format!(
            "no parameters of {} match the Taylor coefficients of {} through order {m}",
            general.name, special.name
        ));
    }
    e.no_multiple.then(|| {
        format!(
            "no parameters of {} make its sensor equation a non-zero multiple of that of {}",
            general.name, special.name
        )
    })
}
