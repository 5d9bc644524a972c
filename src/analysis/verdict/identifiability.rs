//! Identifiability of one state (SPEC §3): S(q), the parameter points that
//! give the same output function as a generic point q, counted exactly.

use crate::algebra::{Budget, Exceeded};
use crate::analysis::report::Identifiability;
use crate::analysis::system::generic::{input_point, param_point, Rng};
use crate::analysis::system::identity::describe_point;
use crate::analysis::system::identity::{explicit_outputs, identity_system, Side};
use crate::analysis::system::solved::{Decision, Solved};
use crate::analysis::verdict::implicit_outputs::decide_implicit;
use crate::analysis::verdict::undecided::{consistency_without_point, unsettled_to_inconclusive};
use crate::analysis::verify::classes::{classify, NOT_ATTAINED};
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
            format!("analysis stopped: {e}"),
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
            completed.note(model).unwrap_or_default(),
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
        return decide_implicit(model, state, options, budget);
    };
    // A point found special (see `genericity`) is replaced by a new draw.
    const DRAWS: usize = 4;
    let mut redrawn: Vec<String> = Vec::new();
    for draw in 1..=DRAWS {
        let side_u = Side {
            state,
            outputs: &outputs,
            point: None,
        };
        let side_q = Side {
            state,
            outputs: &outputs,
            point: Some(&q),
        };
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
            for n in notes.iter_mut() {
                let Some(head) = n.strip_suffix(NOT_ATTAINED) else {
                    continue;
                };
                let fewer = on_slice.as_ref().and_then(|counted| {
                    let i = state
                        .params
                        .iter()
                        .position(|p| head.starts_with(&format!("{}: ", p.name)))?;
                    (counted[i] != params[i]).then(|| counted[i].1.unwrap_or(0))
                });
                *n = match fewer {
                    Some(v) => format!(
                        "{head}, of which {v} satisfy the sign conditions, on the slice {slice} of S(q)"
                    ),
                    None => format!("{head}; each is attained, on the slice {slice} of S(q)"),
                };
            }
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
                redrawn.push(format!(
                    "{seed_note} was special ({}); drawn again",
                    check.note
                ));
                q = next;
                continue;
            }
        }
        notes.push(format!("{seed_note}; {}", check.note));
        let (mut verdict, mut solutions, mut params) = unsettled_to_inconclusive(
            check.outcome,
            (verdict, solutions, params),
            DRAWS,
            &mut notes,
        );
        let mut parts = None;
        if check.outcome == Outcome::Verified {
            use crate::analysis::verify::regions::{
                describe_parts, explore, largest, Exploration, Part, SAMPLES,
            };
            match explore(
                state,
                &outputs,
                &u_star,
                &(solutions, &params),
                &mut rng,
                budget,
            )? {
                Exploration::Same => notes.push(format!(
                    "{SAMPLES} more points drawn over the region gave the same counts"
                )),
                Exploration::Parts(found, seen) => {
                    let here = Part {
                        solutions,
                        params: params.clone(),
                        point: q.clone(),
                    };
                    let (text, separated) = describe_parts(state, &here, &found, &seen);
                    notes.push(format!(
                        "the count differs between parts of the region: {text}; the class is that of the largest (each part checked like q)"
                    ));
                    (solutions, params) = largest(&here, &found);
                    if solutions.is_some() {
                        verdict = crate::analysis::verify::regions::class_of(solutions);
                    }
                    let smaller_sign = |negative: bool| {
                        if negative {
                            Relation::Negative
                        } else {
                            Relation::Positive
                        }
                    };
                    parts = Some((text, separated.map(|(i, neg)| (i, smaller_sign(neg)))));
                }
                Exploration::Unsettled(why) => {
                    notes.push(format!(
                        "inconclusive: the count may differ between parts of the region: {why}"
                    ));
                    verdict = Identifiability::Inconclusive;
                    solutions = None;
                    params = vec![(Identifiability::Inconclusive, None); params.len()];
                }
            }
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
