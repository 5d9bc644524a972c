//! The identifiability of a state whose outputs enter the constraints
//! non-linearly: Taylor coefficient equations at a generic point of the
//! output surface, order raised until the solution set settles.

use crate::algebra::{Budget, Exceeded};
use crate::analysis::note::Note;
use crate::analysis::report::Identifiability;
use crate::analysis::system::generic::Rng;
use crate::analysis::system::solved::{Decision, Solved};
use crate::analysis::system::variables::describe_point;
use crate::analysis::verdict::undecided::{consistency_without_point, unsettled_to_inconclusive};
use crate::analysis::verify::classes::classify;
use crate::analysis::verify::genericity::Outcome;
use crate::analysis::verify::irreducible::multiples_are_exact;
use crate::analysis::verify::squeeze::{
    confirmed_by_proportional, verify_multiples, verify_squeeze, CONFIRMED_AT_POINT,
};
use crate::analysis::Options;
use crate::model::{Model, StateModel};

/// Outputs that enter non-linearly: Taylor coefficient equations at a
/// generic point of the output surface, order raised until the solution
/// set (dimension and real count) is the same at two consecutive orders.
pub(crate) fn decide_implicit(
    model: &Model,
    state: &StateModel,
    options: &Options,
    budget: &Budget,
) -> Result<Decision, Exceeded> {
    use crate::analysis::form::taylor::state_min_order;
    use crate::analysis::system::{implicit::implicit_system, surface::surface_point};
    let np = state.params.len();
    let mut rng = Rng::for_task(options.seed, &format!("implicit|{}", state.name));
    let Some(point) = surface_point(model, state, &mut rng) else {
        let mut d = consistency_without_point(state, budget)?;
        if d.verdict == Identifiability::Inconclusive {
            d.notes = vec![Note::text(
                "no rational point (q, u0, y0) on the output surface was found",
            )];
        }
        return Ok(d);
    };
    let m0 = state_min_order(model, state);
    if let Some(why) = multiples_are_exact(state, state, &point) {
        if let Some(d) = decide_by_multiples(state, &point, &why, m0, budget)? {
            return Ok(d);
        }
    }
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
            let mut notes = vec![Note::text(format!(
                "order-limited: an output enters non-linearly; Taylor coefficients at a generic point ({}) through order {m} give the same solution set as through order {}",
                describe_point(state, &point),
                m + 1 - needed as u32
            ))];
            let (mut verdict, mut solutions, mut params) =
                classify(state, &solved, &point, budget, &mut notes)?;
            let found = (verdict, solutions, params.clone());
            let mut verified = None;
            if let Some(multiples) = confirmed_by_proportional(state, &point, &found, budget)? {
                notes.push(Note::text(format!(
                    "{}: the parameters whose sensor equation is a non-zero multiple of q's (the same output surface, so the same output) give the same answer, and they are a subset of the solutions of any order",
                    CONFIRMED_AT_POINT
                )));
                let check = verify_squeeze(model, state, &point, m, &solved, &multiples, budget)?;
                notes.push(check.to_note(&format!(
                    "generic point q = ({}), with (u0, y0) on its output surface; ",
                    describe_point(state, &point),
                )));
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
        Note::text(format!(
            "order-limited analysis did not settle: the solution set still changed at order {}",
            m0 + EXTRA_ORDERS
        )),
    );
    d.exact = false;
    Ok(d)
}

/// The verdict of a state whose sensor equation passes the exact
/// criterion at its point (see `irreducible`): its solution set is that of
/// the multiples, decided without Taylor coefficients. `None` when the
/// multiples' system cannot be built.
fn decide_by_multiples(
    state: &StateModel,
    point: &[crate::algebra::Q],
    why: &str,
    order: u32,
    budget: &Budget,
) -> Result<Option<Decision>, Exceeded> {
    use crate::analysis::system::proportional::proportional_system;
    let Some(system) = proportional_system(state, state, point) else {
        return Ok(None);
    };
    let solved = Solved::solve(system, budget)?;
    let mut notes = vec![Note::text(format!("exact: {why}"))];
    let (verdict, solutions, params) = classify(state, &solved, point, budget, &mut notes)?;
    let check = verify_multiples(state, point, &solved, budget)?;
    notes.push(check.to_note(&format!(
        "generic point q = ({}), with (u0, y0) on its output surface; ",
        describe_point(state, point),
    )));
    let verified = Some(check.outcome == Outcome::Verified);
    let (verdict, solutions, params) =
        unsettled_to_inconclusive(check.outcome, (verdict, solutions, params), 1, &mut notes);
    Ok(Some(Decision {
        verdict,
        solutions,
        params,
        notes,
        exact: true,
        verified,
        solved: Some(solved),
        q: Some(point.to_vec()),
        u_star: Vec::new(),
        outputs: None,
        order_used: Some(order),
        symmetries: Vec::new(),
        parts: None,
    }))
}
