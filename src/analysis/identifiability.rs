//! Identifiability of one state (SPEC §3): S(q), the parameter points that
//! give the same output function as a generic point q, counted exactly.

use super::classes::{classify, solutions_persist, NOT_ATTAINED};
use super::generic::{input_point, param_point, Rng};
use super::genericity::{Check, Outcome};
use super::identity::{explicit_outputs, identity_system, unknown_vars, Side};
use super::point_check::verify_point;
use super::render::{render_fraction, render_poly_ascending};
use super::report::{Identifiability, ParamReport, StateReport, SuggestedAssumption, TaylorTable};
use super::solved::{Decision, Solved};
use super::zero_dim::dimension;
use super::{fresh_budget, Options};
use crate::algebra::groebner::groebner_basis;
use crate::algebra::real_feasibility::{real_feasibility, Feasibility};
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::model::{Assumption, Model, StateModel, VarKind};
use crate::syntax::ast::Relation;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

type Q = BigRational;

/// Decides the identifiability of `state`.
pub fn decide(model: &Model, state: &StateModel, options: &Options) -> Decision {
    decide_on(model, state, options, &fresh_budget(&options.budget))
}

/// `decide` within a budget already started (a state's report shares one
/// budget between its verdict, its fixes and its tables).
fn decide_on(model: &Model, state: &StateModel, options: &Options, budget: &Budget) -> Decision {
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
    let completed = super::implied::complete(model, state, budget)?;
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
        let mut findings = super::symmetry_check::Findings::default();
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
            check = super::genericity::with_input_conditions(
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
            use super::regions::{describe_parts, explore, largest, Exploration, Part, SAMPLES};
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
                        verdict = super::regions::class_of(solutions);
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

/// A state's verdict, solution count and parameter classes.
type Classes = (
    Identifiability,
    Option<u64>,
    Vec<(Identifiability, Option<u64>)>,
);

/// No definite verdict rests on a point found special: after the last of
/// `draws` points, what the check could not settle is inconclusive.
fn unsettled_to_inconclusive(
    outcome: Outcome,
    found: Classes,
    draws: usize,
    notes: &mut Vec<String>,
) -> Classes {
    let (verdict, solutions, params) = found;
    let points = if draws == 1 {
        "the point drawn".to_string()
    } else {
        format!("each of the {draws} points drawn")
    };
    match outcome {
        Outcome::Special => {
            notes.push(format!("inconclusive: {points} was special"));
            (
                Identifiability::Inconclusive,
                None,
                vec![(Identifiability::Inconclusive, None); params.len()],
            )
        }
        Outcome::CountOnly => {
            notes.push(format!(
                "the parameters' classes are inconclusive: at {points} they were found at that point only"
            ));
            (
                verdict,
                solutions,
                vec![(Identifiability::Inconclusive, None); params.len()],
            )
        }
        _ => (verdict, solutions, params),
    }
}

/// The start of the note on an order-limited verdict that no higher order
/// would change at its point.
pub const CONFIRMED_AT_POINT: &str = "no order changes this verdict at this point";

/// The solutions reproducing q's output for certain (see `proportional`),
/// when they give the verdict found from the Taylor coefficients, which
/// give a superset: the true S(q) is then squeezed between them. Only
/// finite verdicts, whose real counts are comparable, are confirmed.
#[allow(clippy::type_complexity)]
fn confirmed_by_proportional(
    state: &StateModel,
    point: &[Q],
    found: &(
        Identifiability,
        Option<u64>,
        Vec<(Identifiability, Option<u64>)>,
    ),
    budget: &Budget,
) -> Result<Option<Solved>, Exceeded> {
    use super::genericity::{capped, must_stop};
    if found.1.is_none() {
        return Ok(None);
    }
    let Some(system) = super::proportional::proportional_system(state, state, point) else {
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

/// Critical pairs allowed to the Taylor system's family.
const TAYLOR_FAMILY_PAIRS: u64 = 600;

/// For an order-limited verdict confirmed at its point: both systems of
/// the squeeze are checked like an explicit S(q), each as the fibre of
/// its family over the point (for the Taylor one, q, u0, y0 and q's jets
/// symbolic). Both then have the point's count at every point off a
/// proper algebraic subset, and so does the S(q) between them; with more
/// than one solution, each Taylor solution must also be a map from the
/// point that solves its family.
fn verify_squeeze(
    model: &Model,
    state: &StateModel,
    point: &[Q],
    order: u32,
    taylor: &Solved,
    multiples: &Solved,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    use super::genericity::check;
    let unverified = |why: &str| Check {
        outcome: Outcome::Unverified,
        note: format!("not verified to be generic: {why}"),
    };
    let Some((tf, tv)) = super::implicit::implicit_family(model, state, state, point, order) else {
        return Ok(unverified("no family of the Taylor system over the point"));
    };
    let Some((pf, pv)) = super::proportional::proportional_family(state, state, point) else {
        return Ok(unverified("no family of the multiples over the point"));
    };
    // The arcs' families need about 200 pairs; a larger one (the
    // ellipse's) gives up sooner than a whole check would.
    let mut tight = budget.clone();
    tight.max_pairs = tight.max_pairs.min(TAYLOR_FAMILY_PAIRS);
    let on_taylor = check(&tf, &tv, taylor, "q", &tight)?;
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
    let both = Check {
        outcome: Outcome::Verified,
        note,
    };
    if taylor.quotient.as_ref().is_some_and(|q| q.vdim() > 1) {
        return solutions_persist(&tf, &tv, taylor, both, budget);
    }
    Ok(both)
}

/// Outputs that enter non-linearly: Taylor coefficient equations at a
/// generic point of the output surface, order raised until the solution
/// set (dimension and real count) is the same at two consecutive orders.
fn decide_implicit(
    model: &Model,
    state: &StateModel,
    options: &Options,
    budget: &Budget,
) -> Result<Decision, Exceeded> {
    use super::implicit::{implicit_system, surface_point};
    use super::taylor::min_order;
    let np = state.params.len();
    let mut rng = Rng::for_task(options.seed, &format!("implicit|{}", state.name));
    let Some(point) = surface_point(model, state, &mut rng) else {
        let mut d = consistency_without_point(state, budget)?;
        if d.verdict == Identifiability::Inconclusive {
            d.notes = vec!["no rational point (q, u0, y0) on the output surface was found".into()];
        }
        return Ok(d);
    };
    let k = unknown_vars(state).len();
    let beta = super::generic::param_equations(state).len();
    let m0 = min_order(model.outputs.len(), model.inputs.len(), k, beta);
    const EXTRA_ORDERS: u32 = 4;
    // A positive-dimensional set must persist over three orders, a finite
    // count over two, before it is taken as the answer.
    let mut history: Vec<(Option<usize>, Option<u64>)> = Vec::new();
    for m in m0..=m0 + EXTRA_ORDERS {
        budget.check()?;
        let Some(system) = implicit_system(model, state, &point, &point, m) else {
            break;
        };
        let solved = Solved::solve(system, budget)?;
        let count = solved.count_real(budget)?;
        let now = (solved.dim, count);
        history.push(now);
        let needed = if solved.dim == Some(0) { 2 } else { 3 };
        let settled =
            history.len() >= needed && history[history.len() - needed..].iter().all(|h| *h == now);
        if settled {
            let mut notes = vec![
                format!(
                    "order-limited: an output enters non-linearly; Taylor coefficients at a generic point ({}) through order {m} give the same solution set as through order {}",
                    describe_point(state, &point),
                    m + 1 - needed as u32
                ),
            ];
            let (mut verdict, mut solutions, mut params) =
                classify(state, &solved, &point, budget, &mut notes)?;
            let found = (verdict, solutions, params.clone());
            let mut verified = None;
            if let Some(multiples) = confirmed_by_proportional(state, &point, &found, budget)? {
                notes.push(format!(
                    "{}: the parameters whose sensor equation is a non-zero multiple of q's (the same output surface, so the same output) give the same answer, and they are a subset of the solutions of any order",
                    CONFIRMED_AT_POINT
                ));
                let check = verify_squeeze(model, state, &point, m, &solved, &multiples, budget)?;
                notes.push(format!(
                    "generic point q = ({}), with (u0, y0) on its output surface; {}",
                    describe_point(state, &point),
                    check.note
                ));
                verified = Some(check.outcome == Outcome::Verified);
                (verdict, solutions, params) = unsettled_to_inconclusive(
                    check.outcome,
                    (verdict, solutions, params),
                    1,
                    &mut notes,
                );
            }
            return Ok(Decision {
                verdict,
                solutions,
                params,
                notes,
                exact: false,
                verified,
                solved: Some(solved),
                q: Some(point),
                u_star: Vec::new(),
                outputs: None,
                order_used: Some(m + 1 - needed as u32),
                symmetries: Vec::new(),
                parts: None,
            });
        }
    }
    let mut d = Decision::bare(
        Identifiability::Inconclusive,
        np,
        format!(
            "order-limited analysis did not settle: the solution set still changed at order {}",
            m0 + EXTRA_ORDERS
        ),
    );
    d.exact = false;
    Ok(d)
}

/// When no rational point was found: decide whether H and the assumptions
/// have a real point at all (inconsistent) or give up (inconclusive).
fn consistency_without_point(state: &StateModel, budget: &Budget) -> Result<Decision, Exceeded> {
    let np = state.params.len();
    let unknowns = unknown_vars(state);
    let k = unknowns.len();
    let mut values: Vec<Option<QPoly>> = vec![None; state.nvars()];
    let mut keep: Vec<Option<usize>> = vec![None; state.nvars()];
    for v in 0..state.nvars() {
        match unknowns.iter().position(|&w| w == v) {
            Some(i) => keep[v] = Some(i),
            None => values[v] = Some(QPoly::zero(k)),
        }
    }
    let param_only = |p: &QPoly| p.vars().iter().all(|v| unknowns.contains(v));
    let small = |p: &QPoly| p.substitute(&values, &keep, k);
    let h: Vec<QPoly> = super::generic::param_equations(state)
        .iter()
        .map(small)
        .collect();
    let nonzero: Vec<QPoly> = state
        .assumptions
        .iter()
        .filter(|a| a.relation == Relation::NonZero && param_only(&a.poly))
        .map(|a| small(&a.poly))
        .collect();
    let positive: Vec<QPoly> = state
        .assumptions
        .iter()
        .filter(|a| a.relation != Relation::NonZero && param_only(&a.poly))
        .map(|a| {
            let p = small(&a.poly);
            if a.relation == Relation::Negative {
                p.neg()
            } else {
                p
            }
        })
        .collect();
    let inconsistent = |why: &str| {
        Decision::bare(
            Identifiability::Inconsistent,
            np,
            format!("the constraints and assumptions admit no real parameter point: {why}"),
        )
    };
    let inconclusive = |why: String| Ok(Decision::bare(Identifiability::Inconclusive, np, why));
    match real_feasibility(&h, &positive, &nonzero, k, budget)? {
        Some(Feasibility::Empty) => Ok(inconsistent(
            "proved exactly (the critical points of the distance to a point, which meet every connected component of a real set, include no real one)",
        )),
        Some(Feasibility::Point(point)) => {
            let at: Vec<String> = unknowns
                .iter()
                .zip(&point)
                .map(|(&v, x)| format!("{} = {x}", state.vars[v].name))
                .collect();
            // Finitely many complex solutions: no generic rational point can
            // exist; otherwise the search for one just failed.
            let order = MonomialOrder::Grevlex;
            let finite = dimension(&groebner_basis(&h, &order, budget)?, &order, k) == Some(0);
            if finite {
                inconclusive(format!(
                    "the parameter constraints have only finitely many solutions (a real one: {}), so no generic point exists",
                    at.join(", ")
                ))
            } else {
                inconclusive(format!(
                    "a real parameter point satisfying the constraints and assumptions exists ({}), but no rational one was found to analyse at",
                    at.join(", ")
                ))
            }
        }
        None => inconclusive(
            "no rational parameter point satisfying the constraints and assumptions was found, and whether a real one exists was not decided (the critical-point system was not zero-dimensional)".into(),
        ),
    }
}

fn describe_point(state: &StateModel, q: &[Q]) -> String {
    unknown_vars(state)
        .iter()
        .map(|&v| format!("{} = {}", state.vars[v].name, q[v]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The full report of one state: the decision, the parameter classes,
/// the solution maps, a checked sign assumption, identifiable combinations
/// and the input-output forms.
pub fn state_report(model: &Model, state: &StateModel, options: &Options) -> StateReport {
    let budget = fresh_budget(&options.budget);
    // The region is that of the implied constraints too (see `implied`).
    let completed = super::implied::complete(model, state, &budget);
    let (state, mut d) = match &completed {
        Ok(c) if c.undetermined => (
            &*c.state,
            Decision::bare(
                Identifiability::Inconclusive,
                state.params.len(),
                c.note(model).unwrap_or_default(),
            ),
        ),
        Ok(c) => (&*c.state, decide_on(model, &c.state, options, &budget)),
        Err(e) => (
            state,
            Decision::bare(
                Identifiability::Inconclusive,
                state.params.len(),
                format!("analysis stopped: {e}"),
            ),
        ),
    };
    if let Some(note) = completed.as_ref().ok().and_then(|c| c.note(model)) {
        if !d.notes.contains(&note) {
            d.notes.insert(0, note);
        }
    }
    let mut report = StateReport {
        name: state.name.clone(),
        identifiability: d.verdict,
        solutions: d.solutions,
        params: state
            .params
            .iter()
            .zip(&d.params)
            .map(|(p, &(c, v))| ParamReport {
                name: p.name.clone(),
                identifiability: c,
                values: v,
                images: Vec::new(),
            })
            .collect(),
        exact: d.exact,
        generic_point_verified: d.verified,
        taylor: TaylorTable {
            inputs: model.inputs.clone(),
            outputs: model.outputs.clone(),
            ..TaylorTable::default()
        },
        forms: Vec::new(),
        solution_maps: Vec::new(),
        combinations: Vec::new(),
        symmetries: d.symmetries.clone(),
        suggestion: None,
        parts: d.parts.as_ref().map(|(text, _)| text.clone()),
        notes: d.notes.clone(),
        internal_error: None,
    };
    let form = super::io_form::input_output_form_within(model, state, &budget);
    if let Err(super::io_form::IoFormError::Exceeded(e)) = &form {
        report
            .notes
            .push(format!("input-output form not computed: {e}"));
    }
    if let Ok(form) = form {
        let texts = super::io_form::render(model, state, &form);
        let explicit = form.explicit.is_some();
        for (j, text) in texts.into_iter().enumerate() {
            report.forms.push(super::report::OutputForm {
                output: if explicit {
                    model.outputs.get(j).cloned().unwrap_or_default()
                } else {
                    model.outputs.join(", ")
                },
                text,
                explicit,
            });
        }
        let has_unknowns = d.solved.as_ref().is_some_and(|s| s.system.nunknowns() > 0);
        if has_unknowns {
            match super::taylor_table::taylor_table(model, state, &form, &d, &budget) {
                Ok((table, notes)) => {
                    report.taylor = table;
                    report.notes.extend(notes);
                }
                Err(e) => report.notes.push(format!("Taylor table not computed: {e}")),
            }
        }
    } else if let Some(outputs) = &d.outputs {
        let names = state.var_names();
        for (j, (num, den)) in outputs.iter().enumerate() {
            let y = model.outputs.get(j).cloned().unwrap_or_default();
            report.forms.push(super::report::OutputForm {
                output: y.clone(),
                text: format!("{y} = {}", render_fraction(num, den, &names)),
                explicit: true,
            });
        }
    }
    if let (Some(solved), Some(q)) = (&d.solved, &d.q) {
        if d.verdict == Identifiability::Local {
            if let Err(e) = super::maps::solution_maps(state, solved, q, &mut report, &budget) {
                report
                    .notes
                    .push(format!("solution maps not computed: {e}"));
            }
        }
        if d.verdict == Identifiability::Unidentifiable {
            if let Some(outputs) = &d.outputs {
                report.combinations = combinations(state, outputs, &report.params);
            }
        }
    }
    if let Some((_, Some((i, rel)))) = d.parts {
        // The sign that gives the part with one solution, checked by
        // deciding the state again with it assumed.
        let v = state.var_index(&VarKind::Param(i));
        if let (Some(v), Identifiability::Local) = (v, d.verdict) {
            let s = with_sign(state, i, v, rel);
            if decide_on(model, &s, options, &budget).verdict == Identifiability::Global {
                report.suggestion = Some(suggestion(&report.params, &report.params[i], rel));
            }
        }
    }
    if d.verdict == Identifiability::Local && report.suggestion.is_none() {
        let known = d.solved.as_ref().zip(d.q.as_deref());
        report.suggestion = suggest_sign(
            model,
            state,
            options,
            &report.params,
            report.solutions.unwrap_or(0),
            known,
        );
    }
    report
}

/// For a local state, a sign assumption on one parameter that makes it
/// global, checked by re-deciding the state with the assumption added.
fn suggest_sign(
    model: &Model,
    state: &StateModel,
    options: &Options,
    params: &[ParamReport],
    solutions: u64,
    known: Option<(&Solved, &[Q])>,
) -> Option<SuggestedAssumption> {
    // Every non-trivial solution must be recognised and send this
    // parameter to its negative: then its sign separates q from all of them
    // wherever q lies, not only at the point drawn. The re-decision below
    // confirms it at a fresh point satisfying the assumption.
    for (i, p) in params.iter().enumerate() {
        if p.identifiability != Identifiability::Local {
            continue;
        }
        let negated = format!("-{}", p.name);
        if p.images.len() + 1 != solutions as usize || p.images.iter().any(|im| *im != negated) {
            continue;
        }
        let v = state.var_index(&VarKind::Param(i))?;
        if !state.equations.iter().any(|e| e.poly.uses_var(v)) {
            continue;
        }
        for rel in [Relation::Positive, Relation::Negative] {
            if let Some(global) = known.and_then(|(solved, q)| global_with_sign(solved, q, v, rel))
            {
                if global {
                    return Some(suggestion(params, p, rel));
                }
                continue;
            }
            let s = with_sign(state, i, v, rel);
            let d = decide(model, &s, options);
            if d.verdict == Identifiability::Global {
                return Some(suggestion(params, p, rel));
            }
        }
    }
    None
}

/// The state with `assume p_i > 0` (or `< 0`) added, `v` its variable.
fn with_sign(state: &StateModel, i: usize, v: usize, rel: Relation) -> StateModel {
    let mut s = state.clone();
    s.assumptions.push(Assumption {
        poly: QPoly::q_var(state.nvars(), v),
        relation: rel,
        span: state.params[i].span,
        implicit: false,
    });
    s
}

fn suggestion(params: &[ParamReport], p: &ParamReport, rel: Relation) -> SuggestedAssumption {
    let fixes = params
        .iter()
        .filter(|p| p.identifiability == Identifiability::Local)
        .map(|p| p.name.clone())
        .collect();
    SuggestedAssumption {
        text: format!("assume {} {} 0", p.name, rel.symbol()),
        fixes,
    }
}

/// The decision with `assume x > 0` (or `< 0`) added, for parameter
/// variable `v`, without recomputing: when the generic point q already has
/// that sign it is a generic point of the restricted state too (the
/// assumption is an open condition), and its S(q) is the known exact
/// solutions that keep the sign. `None` when that shortcut does not apply.
fn global_with_sign(solved: &Solved, q: &[Q], v: usize, rel: Relation) -> Option<bool> {
    let r = solved.system.ring_index(v)?;
    let sign_ok = |x: &Q| match rel {
        Relation::Positive => x.is_positive(),
        Relation::Negative => x.is_negative(),
        _ => false,
    };
    if !sign_ok(q.get(v)?) {
        return None;
    }
    let points = solved.points.get()?.as_ref()?;
    let kept = points
        .iter()
        .filter(|p| super::maps::satisfies_signs(solved, p) && sign_ok(&p[r]))
        .count();
    Some(kept == 1)
}

/// Identifiable combinations of the unidentifiable parameters: the
/// coefficients of G in the inputs, normalised by a denominator
/// coefficient, that involve an unidentifiable parameter.
fn combinations(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    params: &[ParamReport],
) -> Vec<String> {
    let names = state.var_names();
    let unid: Vec<usize> = params
        .iter()
        .enumerate()
        .filter(|(_, p)| p.identifiability == Identifiability::Unidentifiable)
        .flat_map(|(i, _)| {
            let v = state.var_index(&VarKind::Param(i));
            let mut vs = Vec::new();
            if let Some(v) = v {
                vs.push(v);
                for kind in [VarKind::Cos(v), VarKind::Sin(v)] {
                    if let Some(w) = state.var_index(&kind) {
                        vs.push(w);
                    }
                }
            }
            vs
        })
        .collect();
    let mut out: Vec<String> = Vec::new();
    for (num, den) in outputs {
        let nc = input_coefficients(state, num);
        let dc = input_coefficients(state, den);
        let norm = dc
            .iter()
            .find(|c| c.is_constant())
            .or_else(|| dc.first())
            .cloned();
        let Some(norm) = norm else { continue };
        for c in nc.iter().chain(dc.iter()) {
            if c.is_constant() || !c.vars().iter().any(|v| unid.contains(v)) {
                continue;
            }
            let text = if norm.is_constant() {
                let k = norm.constant_term().cloned().unwrap_or_else(Q::zero);
                let mut p = c.scale(&(Q::from_integer(1.into()) / k));
                if p.terms()
                    .iter()
                    .min_by_key(|(m, _)| m.degree())
                    .is_some_and(|(_, c)| c.is_negative())
                {
                    p = p.neg();
                }
                render_poly_ascending(&p, &names)
            } else {
                render_fraction(c, &norm, &names)
            };
            if !out.contains(&text) {
                out.push(text);
            }
        }
    }
    out
}

/// The coefficients of `p` with respect to the input-side monomials, in the
/// state's ring (input variables absent), after reducing sin^2.
pub fn input_coefficients(state: &StateModel, p: &QPoly) -> Vec<QPoly> {
    let n = state.nvars();
    // (p has no output variables, so their pairs change nothing.)
    let pairs = super::trig_form::sensor_pairs(state);
    let p = super::trig_form::reduce_sin_squares(p, &pairs);
    let mut groups: std::collections::BTreeMap<Vec<u32>, Vec<(crate::algebra::Monomial, Q)>> =
        Default::default();
    for (m, c) in p.terms() {
        let key: Vec<u32> = (0..n)
            .map(|v| {
                if super::generic::is_input_side(state, v) {
                    m.0[v]
                } else {
                    0
                }
            })
            .collect();
        let mut rest = m.0.clone();
        for (v, e) in rest.iter_mut().enumerate() {
            if super::generic::is_input_side(state, v) {
                *e = 0;
            }
        }
        groups
            .entry(key)
            .or_default()
            .push((crate::algebra::Monomial(rest), c.clone()));
    }
    groups
        .into_values()
        .map(|t| QPoly::from_terms(n, t))
        .collect()
}
