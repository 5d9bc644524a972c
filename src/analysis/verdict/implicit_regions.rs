//! The parts of the region of a state whose output enters non-linearly
//! (SPEC §3), as `verify::regions` does for explicit outputs: the verdict
//! found at one point of the output surface holds near it; another part of
//! the region may have another count (`y^2 + y = (a + b)*x + a*b*x^2` with
//! `a > 0` swaps a and b where b > 0 too, not where b < 0). More points
//! are drawn over the surface and counted by the multiples where they are
//! exact; a part with another count, verified like q, makes the class that
//! of the largest count; one that cannot be verified makes it
//! inconclusive.

use crate::algebra::{Budget, Exceeded, Q};
use crate::analysis::note::Note;
use crate::analysis::report::Identifiability;
use crate::analysis::system::generic::Rng;
use crate::analysis::system::param_point::sample_scale;
use crate::analysis::system::proportional::proportional_system;
use crate::analysis::system::solved::{Decision, Solved};
use crate::analysis::system::surface::surface_point_scaled;
use crate::analysis::system::variables::describe_point;
use crate::analysis::verdict::implicit_outputs::decide_by_multiples;
use crate::analysis::verify::classes::classify;
use crate::analysis::verify::genericity::{capped, must_stop};
use crate::analysis::verify::irreducible::multiples_are_exact;
use crate::analysis::verify::regions::{class_of, describe_parts, largest, Part, SAMPLES};
use crate::analysis::Options;
use crate::model::{Model, StateModel};
use crate::syntax::ast::Relation;

/// `d`, decided exactly at one point of the surface, checked over the
/// whole region: unchanged when every point drawn gives its counts.
pub(crate) fn over_the_region(
    model: &Model,
    state: &StateModel,
    options: &Options,
    budget: &Budget,
    mut d: Decision,
) -> Result<Decision, Exceeded> {
    let definite = matches!(
        d.verdict,
        Identifiability::Global | Identifiability::Local | Identifiability::Unidentifiable
    );
    let (true, true, Some(q)) = (d.exact, definite, d.q.clone()) else {
        return Ok(d);
    };
    let mut rng = Rng::for_task(options.seed, &format!("implicit regions|{}", state.name));
    let order = d.order_used.unwrap_or(0);
    let mut parts: Vec<Part> = Vec::new();
    let mut seen: Vec<(Option<u64>, Vec<Q>)> = Vec::new();
    for k in 0..SAMPLES {
        budget.check()?;
        let scale = sample_scale(k);
        let Some(p) = surface_point_scaled(model, state, &mut rng, Some(&scale)) else {
            continue;
        };
        let Some(counted) = count_at(state, &p, budget)? else {
            continue;
        };
        let same = |s: Option<u64>, params: &Vec<(Identifiability, Option<u64>)>| {
            s == counted.0 && *params == counted.1
        };
        if same(d.solutions, &d.params) || parts.iter().any(|x| same(x.solutions, &x.params)) {
            seen.push((counted.0, p));
            continue;
        }
        // Another count: decided and verified like q.
        let why = multiples_are_exact(state, state, &p).unwrap_or_default();
        let other = decide_by_multiples(state, &p, &why, order, budget)?;
        match other {
            Some(o) if o.verified == Some(true) && o.verdict != Identifiability::Inconclusive => {
                seen.push((o.solutions, p.clone()));
                parts.push(Part {
                    solutions: o.solutions,
                    params: o.params,
                    point: p,
                });
            }
            _ => {
                let mut out = Decision::bare(
                    Identifiability::Inconclusive,
                    state.params.len(),
                    Note::text(format!(
                        "inconclusive: the count may differ between parts of the region: the point ({}) gives {} solutions, but that could not be verified",
                        describe_point(state, &p),
                        counted.0.map_or("infinitely many".to_string(), |s| s.to_string())
                    )),
                );
                out.exact = false;
                return Ok(out);
            }
        }
    }
    if parts.is_empty() {
        d.notes.push(Note::text(format!(
            "{SAMPLES} more points drawn over the output surface gave the same counts"
        )));
        return Ok(d);
    }
    let here = Part {
        solutions: d.solutions,
        params: d.params.clone(),
        point: q,
    };
    let (text, separated) = describe_parts(state, &here, &parts, &seen);
    let (solutions, params) = largest(&here, &parts);
    if solutions.is_some() {
        d.verdict = class_of(solutions);
    }
    d.solutions = solutions;
    d.params = params;
    d.notes.push(Note::text(format!(
        "the count differs between parts of the region: {text}; the class is that of the largest (each part checked like q)"
    )));
    let sign = |negative: bool| {
        if negative {
            Relation::Negative
        } else {
            Relation::Positive
        }
    };
    d.parts = Some((text, separated.map(|(i, neg, text)| (i, sign(neg), text))));
    Ok(d)
}

/// The counts of the multiples at `p` where they are exact there, within
/// the checks' cap; `None` elsewhere or when they cannot be solved.
#[allow(clippy::type_complexity)]
fn count_at(
    state: &StateModel,
    p: &[Q],
    budget: &Budget,
) -> Result<Option<(Option<u64>, Vec<(Identifiability, Option<u64>)>)>, Exceeded> {
    if multiples_are_exact(state, state, p).is_none() {
        return Ok(None);
    }
    let Some(system) = proportional_system(state, state, p) else {
        return Ok(None);
    };
    let step = capped(budget);
    let outcome = Solved::solve(system, &step).and_then(|solved| {
        let mut scratch = Vec::new();
        classify(state, &solved, p, &step, &mut scratch)
    });
    match outcome {
        Ok((_, solutions, params)) => Ok(Some((solutions, params))),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(None),
    }
}
