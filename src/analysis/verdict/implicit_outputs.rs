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
use crate::analysis::verify::branches::{cover, Cover};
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
    use crate::analysis::system::surface::surface_point;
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
    let covered = cover(model, state, &point, budget)?;
    if let Some(d) = decide_by_components(state, &covered, &point, m0, budget)? {
        return Ok(d);
    }
    match covered {
        Cover::Points(points) if points.len() > 1 => {
            decide_on_components(model, state, &points, m0, budget)
        }
        Cover::Irreducible(_) | Cover::Points(_) => decide_at(model, state, point, m0, budget),
        Cover::Unknown(why) => {
            let d = decide_at(model, state, point, m0, budget)?;
            if d.verdict == Identifiability::Inconclusive {
                return Ok(d);
            }
            let mut out = Decision::bare(
                Identifiability::Inconclusive,
                np,
                Note::text(format!(
                    "the answer found at (u0, y0) ({}) holds for the outputs on the component of the output surface through that point; the surface is not proven irreducible at q, and not every component could be given a point ({why}), so the others are unchecked",
                    d.verdict.as_str()
                )),
            );
            out.exact = false;
            Ok(out)
        }
    }
}

/// The Taylor coefficient equations at one point of the output surface,
/// order raised until the solution set settles, with the squeeze's check.
fn decide_at(
    model: &Model,
    state: &StateModel,
    point: Vec<crate::algebra::Q>,
    m0: u32,
    budget: &Budget,
) -> Result<Decision, Exceeded> {
    use crate::analysis::system::implicit::implicit_system;
    let np = state.params.len();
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

/// The verdict of a state whose output surface's components are linear
/// in its output (see `divisibility`), each irreducible: on each, S(q) is
/// the set of p whose sensor equation vanishes on it, decided without
/// Taylor coefficients; the answer holds when every component gives it.
/// `None` when the criterion does not apply or its systems cannot be built.
fn decide_by_components(
    state: &StateModel,
    covered: &Cover,
    point: &[crate::algebra::Q],
    order: u32,
    budget: &Budget,
) -> Result<Option<Decision>, Exceeded> {
    use crate::analysis::system::divisibility::{
        component_is_irreducible, divisibility_family, divisibility_system, linear_components,
    };
    use crate::analysis::verify::squeeze::verify_family;
    let points = match covered {
        Cover::Points(points) => points.clone(),
        Cover::Irreducible(_) => vec![point.to_vec()],
        Cover::Unknown(_) => return Ok(None),
    };
    let Some(components) = linear_components(state) else {
        return Ok(None);
    };
    let mut decisions: Vec<Decision> = Vec::new();
    for p in &points {
        let Some(comp) = components.iter().find(|c| c.contains(p)) else {
            return Ok(None);
        };
        if !component_is_irreducible(state, comp, p) {
            return Ok(None);
        }
        let Some(system) = divisibility_system(state, state, comp, p) else {
            return Ok(None);
        };
        let solved = Solved::solve(system, budget)?;
        let mut notes = vec![Note::text(
            "exact: the output through the point lies on a component of the output surface linear in the output, irreducible there, so the parameters that give it are exactly those whose sensor equation vanishes on that component, at every order",
        )];
        let found = classify(state, &solved, p, budget, &mut notes)?;
        let family = divisibility_family(state, state, comp, p);
        let check = verify_family(family, "the component's system", p, &solved, budget)?;
        decisions.push(exact_decision(state, p, found, check, solved, notes, order));
    }
    Ok(Some(combine_components(state, &points, decisions)))
}

/// The verdict at a point on each component of a split output surface
/// (see `branches`): each component is an output of its own, so the
/// answer holds only when every one of them gives it.
fn decide_on_components(
    model: &Model,
    state: &StateModel,
    points: &[Vec<crate::algebra::Q>],
    m0: u32,
    budget: &Budget,
) -> Result<Decision, Exceeded> {
    let mut decisions = Vec::new();
    for p in points {
        decisions.push(decide_at(model, state, p.clone(), m0, budget)?);
    }
    Ok(combine_components(state, points, decisions))
}

/// One decision from those at a point on each component: theirs when
/// they agree, else inconclusive.
fn combine_components(
    state: &StateModel,
    points: &[Vec<crate::algebra::Q>],
    mut decisions: Vec<Decision>,
) -> Decision {
    let at = |p: &[crate::algebra::Q]| {
        (0..state.nvars())
            .filter(|&v| p[v] != points[0][v])
            .map(|v| format!("{} = {}", state.vars[v].name, p[v]))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let first = &decisions[0];
    let same = decisions.iter().all(|d| {
        (d.verdict, d.solutions, &d.params) == (first.verdict, first.solutions, &first.params)
    });
    if !same {
        let answers: Vec<String> = decisions
            .iter()
            .map(|d| match d.solutions {
                Some(n) => format!("{} ({n})", d.verdict.as_str()),
                None => d.verdict.as_str().to_string(),
            })
            .collect();
        let mut d = Decision::bare(
            Identifiability::Inconclusive,
            state.params.len(),
            Note::text(format!(
                "the output surface splits into components that give different answers ({}): which parameters are identifiable depends on the component the contact is on",
                answers.join(", ")
            )),
        );
        d.exact = false;
        return d;
    }
    if points.len() == 1 {
        return decisions.swap_remove(0);
    }
    let others: Vec<String> = points[1..].iter().map(|p| at(p)).collect();
    let verified = if decisions.iter().all(|d| d.verified == Some(true)) {
        Some(true)
    } else if decisions.iter().any(|d| d.verified == Some(false)) {
        Some(false)
    } else {
        None
    };
    let mut d = decisions.swap_remove(0);
    d.notes.push(Note::text(format!(
        "the output surface splits at q into {} components, each an output of its own; a point on each of the others ({}) gives the same answer",
        points.len(),
        others.join("; ")
    )));
    d.verified = verified;
    d
}

/// The verdict of a state whose sensor equation passes the exact
/// criterion at its point (see `irreducible`): its solution set is that of
/// the multiples, decided without Taylor coefficients. `None` when the
/// multiples' system cannot be built.
pub(crate) fn decide_by_multiples(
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
    let found = classify(state, &solved, point, budget, &mut notes)?;
    let check = verify_multiples(state, point, &solved, budget)?;
    Ok(Some(exact_decision(
        state, point, found, check, solved, notes, order,
    )))
}

/// The decision of an exact system at `point` (no Taylor order in it):
/// what it `found`, kept only where its `check` over the region verified
/// the point.
#[allow(clippy::type_complexity)]
fn exact_decision(
    state: &StateModel,
    point: &[crate::algebra::Q],
    found: (
        Identifiability,
        Option<u64>,
        Vec<(Identifiability, Option<u64>)>,
    ),
    check: crate::analysis::verify::genericity::Check,
    solved: Solved,
    mut notes: Vec<Note>,
    order: u32,
) -> Decision {
    notes.push(check.to_note(&format!(
        "generic point q = ({}), with (u0, y0) on its output surface; ",
        describe_point(state, point),
    )));
    let verified = Some(check.outcome == Outcome::Verified);
    let (verdict, solutions, params) =
        unsettled_to_inconclusive(check.outcome, found, 1, &mut notes);
    Decision {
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
    }
}
