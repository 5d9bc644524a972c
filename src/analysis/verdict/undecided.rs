//! What a state's verdict is when it cannot be decided at a point: no
//! rational point was found (is the region empty?), or every point drawn
//! was found special.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::hermite::dimension;
use crate::algebra::real_feasibility::{real_feasibility, Feasibility};
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::note::Note;
use crate::analysis::report::Identifiability;
use crate::analysis::system::solved::Decision;
use crate::analysis::verify::classes::Classes;
use crate::analysis::verify::genericity::Outcome;
use crate::model::StateModel;
use crate::syntax::ast::Relation;

/// No definite verdict rests on a point found special: after the last of
/// `draws` points, what the check could not settle is inconclusive.
pub(crate) fn unsettled_to_inconclusive(
    outcome: Outcome,
    found: Classes,
    draws: usize,
    notes: &mut Vec<Note>,
) -> Classes {
    let (verdict, solutions, params) = found;
    let points = if draws == 1 {
        "the point drawn".to_string()
    } else {
        format!("each of the {draws} points drawn")
    };
    match outcome {
        Outcome::Special => {
            notes.push(Note::text(format!("inconclusive: {points} was special")));
            (
                Identifiability::Inconclusive,
                None,
                vec![(Identifiability::Inconclusive, None); params.len()],
            )
        }
        Outcome::CountOnly => {
            notes.push(Note::text(format!(
                "the parameters' classes are inconclusive: at {points} they were found at that point only"
            )));
            (
                verdict,
                solutions,
                vec![(Identifiability::Inconclusive, None); params.len()],
            )
        }
        // SPEC §3: a verdict whose point could not be verified is not
        // stated; the check's note above says why.
        Outcome::Unverified if verdict != Identifiability::Inconclusive => {
            notes.push(Note::text(format!(
                "inconclusive: {points} could not be verified generic, so the verdict found there ({}) is not stated",
                verdict.as_str()
            )));
            (
                Identifiability::Inconclusive,
                None,
                vec![(Identifiability::Inconclusive, None); params.len()],
            )
        }
        _ => (verdict, solutions, params),
    }
}

/// When no rational point was found: decide whether H and the assumptions
/// have a real point at all (inconsistent) or give up (inconclusive).
pub(crate) fn consistency_without_point(
    state: &StateModel,
    budget: &Budget,
) -> Result<Decision, Exceeded> {
    let np = state.params.len();
    let unknowns = state.unknowns();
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
    let h: Vec<QPoly> = state.param_equations().to_vec().iter().map(small).collect();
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
            Note::text(format!(
                "the constraints and assumptions admit no real parameter point: {why}"
            )),
        )
    };
    let inconclusive = |why: String| {
        Ok(Decision::bare(
            Identifiability::Inconclusive,
            np,
            Note::text(why),
        ))
    };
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
