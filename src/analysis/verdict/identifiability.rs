//! Identifiability of one state (SPEC §3): S(q), the parameter points that
//! give the same output function as a generic point q, counted exactly.

use crate::algebra::{Budget, Exceeded, QPoly, Q};
use crate::analysis::note::{Note, SliceCount};
use crate::analysis::report::Identifiability;
use crate::analysis::system::generic::{input_point, Rng};
use crate::analysis::system::identity::{explicit_outputs, identity_system, Side};
use crate::analysis::system::param_point::param_point;
use crate::analysis::system::solved::{Decision, Solved};
use crate::analysis::system::variables::describe_point;
use crate::analysis::verdict::implicit_outputs::decide_implicit;
use crate::analysis::verdict::implicit_regions::over_the_region;
use crate::analysis::verdict::undecided::{consistency_without_point, unsettled_to_inconclusive};
use crate::analysis::verify::classes::classify;
use crate::analysis::verify::classes::Classes;
use crate::analysis::verify::genericity::Outcome;
use crate::analysis::verify::point_check::verify_point;
use crate::model::{Model, StateModel};
use crate::syntax::ast::Relation;
use {crate::analysis::fresh_budget, crate::analysis::Options};

/// Decides the identifiability of `state`.
pub fn decide(model: &Model, state: &StateModel, options: &Options) -> Decision {
    decide_on(model, state, options, &fresh_budget(&options.budget))
}

/// `decide` within a budget already started (a state's report shares one
/// budget between its verdict, its fixes and its tables).
pub(crate) fn decide_on(
    model: &Model,
    state: &StateModel,
    options: &Options,
    budget: &Budget,
) -> Decision {
    match decide_within(model, state, options, budget) {
        Ok(d) => d,
        Err(e) => Decision::bare(
            Identifiability::Inconclusive,
            state.params.len(),
            Note::stopped(e),
        ),
    }
}

fn decide_within(
    model: &Model,
    state: &StateModel,
    options: &Options,
    budget: &Budget,
) -> Result<Decision, Exceeded> {
    let completed = crate::analysis::system::implied::complete(model, state, budget)?;
    if completed.undetermined {
        let mut d = Decision::bare(
            Identifiability::Inconclusive,
            state.params.len(),
            completed.note(model).unwrap_or_else(|| Note::text("")),
        );
        d.exact = false;
        return Ok(d);
    }
    let state = &*completed.state;
    let mut rng = Rng::for_task(options.seed, &state.name);
    let u_star = input_point(state, &mut rng);
    let Some(mut q) = param_point(state, &u_star, &mut rng) else {
        return consistency_without_point(state, budget);
    };
    let Some(outputs) = explicit_outputs(model, state, budget)? else {
        let d = decide_implicit(model, state, options, budget)?;
        return over_the_region(model, state, options, budget, d);
    };
    // A point found special (see `genericity`) is replaced by a new draw.
    const DRAWS: usize = 4;
    let mut redrawn: Vec<Note> = Vec::new();
    for draw in 1..=DRAWS {
        let (side_u, side_q) = Side::against_itself(state, &outputs, &q);
        let system = identity_system(&side_u, &side_q, &u_star);
        let system_notes = system.notes.clone();
        let mut notes = system.notes.clone();
        notes.append(&mut redrawn);
        let solved = Solved::solve(system, budget)?;
        let (verdict, solutions, params) = classify(state, &solved, &q, budget, &mut notes)?;
        let mut findings = crate::analysis::verify::symmetry_check::Findings::default();
        let mut check = verify_point(
            state,
            &outputs,
            &u_star,
            &q,
            &solved,
            &params,
            &mut findings,
            budget,
        )?;
        let on_slice = findings.params.take();
        if let Some(slice) = &findings.attained_on {
            note_counts_on_slice(state, slice, on_slice.as_deref(), &params, &mut notes);
        }
        let params = on_slice.unwrap_or(params);
        if check.outcome == Outcome::Verified {
            check = crate::analysis::verify::input_conditions::with_input_conditions(
                check,
                &solved.system,
                &mut notes,
                budget,
            )?;
        }
        let seed_note = format!(
            "generic point q = ({}) drawn with seed {}",
            describe_point(state, &q),
            options.seed
        );
        let redraw = matches!(check.outcome, Outcome::Special | Outcome::CountOnly);
        if redraw && draw < DRAWS {
            if let Some(next) = param_point(state, &u_star, &mut rng) {
                redrawn = system_notes;
                redrawn.push(Note::text(format!(
                    "{seed_note} was special ({}); drawn again",
                    check.note
                )));
                q = next;
                continue;
            }
        }
        notes.push(check.to_note(&format!("{seed_note}; ")));
        let (mut verdict, mut solutions, mut params) = unsettled_to_inconclusive(
            check.outcome,
            (verdict, solutions, params),
            DRAWS,
            &mut notes,
        );
        let mut parts = None;
        // A count verified alone is explored for its count (SPEC §3).
        let count_only = check.outcome == Outcome::CountOnly && solutions.is_some();
        if check.outcome == Outcome::Verified || count_only {
            let found = (verdict, solutions, params);
            let explored = explore_region(
                state,
                &outputs,
                &u_star,
                (&q, &solved),
                (found, count_only),
                &mut rng,
                budget,
            )?;
            ((verdict, solutions, params), parts) = explored.0;
            notes.push(explored.1);
        }
        return Ok(Decision {
            verdict,
            solutions,
            params,
            notes,
            exact: true,
            verified: Some(check.outcome == Outcome::Verified),
            solved: Some(solved),
            q: Some(q),
            u_star,
            outputs: Some(outputs),
            order_used: None,
            symmetries: findings.symmetries,
            parts,
        });
    }
    unreachable!("the last draw returns")
}

/// The notes on parameter values not all attained, restated for the
/// slice of S(q) the symmetry check counted on (`counted`: the classes
/// there, when they were counted).
fn note_counts_on_slice(
    state: &StateModel,
    slice: &str,
    counted: Option<&[(Identifiability, Option<u64>)]>,
    params: &[(Identifiability, Option<u64>)],
    notes: &mut [Note],
) {
    for n in notes.iter_mut() {
        let Note::NotAttained {
            param, slice: on, ..
        } = n
        else {
            continue;
        };
        let fewer = counted.and_then(|counted| {
            let i = state.params.iter().position(|p| &p.name == param)?;
            (counted[i] != params[i]).then(|| counted[i].1.unwrap_or(0))
        });
        *on = Some(SliceCount {
            slice: slice.to_string(),
            fewer,
        });
    }
}

/// The sign assumption that gives the part of a region with fewer
/// solutions, and the text of the parts.
type Parts = Option<(String, Option<crate::analysis::system::solved::SignedParts>)>;

/// The classes found at a verified q, checked over the whole region: more
/// points drawn, and the parts with other counts (each checked like q);
/// the class is that of the largest. With the note that says which.
fn explore_region(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    u_star: &[Option<Q>],
    (q, solved): (&[Q], &crate::analysis::system::solved::Solved),
    (found, count_only): (Classes, bool),
    rng: &mut Rng,
    budget: &Budget,
) -> Result<((Classes, Parts), Note), Exceeded> {
    use crate::analysis::verify::regions::{
        class_of, describe_parts, explore, largest, Exploration, Part, SAMPLES,
    };
    let (verdict, solutions, params) = found;
    Ok(
        match explore(
            state,
            outputs,
            u_star,
            (q, solved),
            (&(solutions, &params), count_only),
            rng,
            budget,
        )? {
            Exploration::Same => (
                ((verdict, solutions, params), None),
                Note::text(format!(
                    "{SAMPLES} more points drawn over the region gave the same counts"
                )),
            ),
            Exploration::Parts(found, seen) => {
                let here = Part {
                    solutions,
                    params: params.clone(),
                    point: q.to_vec(),
                };
                let (text, separated) = describe_parts(state, &here, &found, &seen);
                let note = format!(
                    "the count differs between parts of the region: {text}; the class is that of the largest (each part checked like q)"
                );
                let (solutions, params) = largest(&here, &found);
                let verdict = if solutions.is_some() {
                    class_of(solutions)
                } else {
                    verdict
                };
                let sign = |negative: bool| {
                    if negative {
                        Relation::Negative
                    } else {
                        Relation::Positive
                    }
                };
                let parts = Some((text, separated.map(|(i, neg, text)| (i, sign(neg), text))));
                (((verdict, solutions, params), parts), Note::text(note))
            }
            Exploration::Unsettled { why, limit } => {
                let unknown = vec![(Identifiability::Inconclusive, None); params.len()];
                (
                    ((Identifiability::Inconclusive, None, unknown), None),
                    Note::Evidence {
                        text: format!(
                            "inconclusive: the count may differ between parts of the region: {why}"
                        ),
                        limit,
                    },
                )
            }
        },
    )
}
