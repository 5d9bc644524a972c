//! Why a distinguishable pair's witness equation cannot hold, derived from
//! the two coefficients: where one side does not depend on the parameters
//! or inputs (a constant, such as `a21 = 0` in the paper), the other side's
//! equation, cleared of its denominator, is reduced modulo its state's
//! constraints and the circle identities of the inputs (a Gröbner basis).
//! A non-zero constant is a contradiction (the paper's eq. 21: with
//! `q1^2 + q2^2 = 1`, `a21 = b21` would need `1 = 0`); a polynomial that is
//! no identity of the constraints fails at the generic point. Otherwise the
//! explanation is the exact fact the witness search established.

use crate::algebra::groebner::{groebner_basis, reduce};
use crate::algebra::ideal::in_radical;
use crate::algebra::ratfunc::RatFunc;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::form::expr_text::{poly_text, ratfunc_text, Names};
use crate::analysis::form::io_form::{denominator_hints, input_output_form_within};
use crate::analysis::report::{PairExplanation, WitnessReason};
use crate::analysis::verdict::witness::Witness;
use crate::model::{Model, StateModel};

/// The explanation of the witness `w` of the pair (a, b).
pub fn explain_pair(
    model: &Model,
    a: &StateModel,
    b: &StateModel,
    w: &Witness,
    budget: &Budget,
) -> PairExplanation {
    let (fixed, unknown) = if w.fixed_first { (a, b) } else { (b, a) };
    let text = |s: &StateModel, r: &RatFunc| {
        let hints = input_output_form_within(model, s, budget)
            .map(|f| denominator_hints(&f))
            .unwrap_or_default();
        ratfunc_text(r, &Names::at_point(model, s), &hints)
    };
    let reason = reason(model, fixed, unknown, w, budget).unwrap_or(WitnessReason::NoRealSolution);
    PairExplanation {
        witness: w.text.clone(),
        fixed: Some((fixed.name.clone(), text(fixed, &w.fixed_value))),
        unknown: Some((unknown.name.clone(), text(unknown, &w.unknown_value))),
        reason,
    }
}

/// The value of a coefficient that uses no variable at all.
fn constant(r: &RatFunc) -> Option<crate::algebra::Q> {
    let c = |p: &QPoly| {
        p.is_constant()
            .then(|| p.constant_term().cloned().unwrap_or_default())
    };
    Some(c(r.num())? / c(r.den())?)
}

fn reason(
    model: &Model,
    fixed: &StateModel,
    unknown: &StateModel,
    w: &Witness,
    budget: &Budget,
) -> Result<WitnessReason, Exceeded> {
    if let Some(c) = constant(&w.fixed_value) {
        // Any parameters of `unknown` would have to give the constant.
        let r = reduced(unknown, &w.unknown_value, &c, budget)?;
        if let Some((constraints, equation, red)) = r.filter(|r| r.2.is_constant()) {
            let names = Names::at_point(model, unknown);
            return Ok(WitnessReason::Contradiction {
                state: unknown.name.clone(),
                constraints: constraint_texts(model, unknown, &constraints),
                equation: poly_text(&equation, &names),
                reduced: poly_text(&red.primitive(), &names),
            });
        }
    } else if let Some(c) = constant(&w.unknown_value) {
        // The generic point of `fixed` would have to give the constant.
        if let Some((constraints, equation, red)) = reduced(fixed, &w.fixed_value, &c, budget)? {
            let mut all = fixed.param_equations().to_vec();
            all.extend(fixed.trig_identities.iter().cloned());
            if !in_radical(&all, &red, budget)? {
                let names = Names::at_point(model, fixed);
                return Ok(WitnessReason::Forces {
                    state: fixed.name.clone(),
                    constraints: constraint_texts(model, fixed, &constraints),
                    equation: poly_text(&equation, &names),
                    reduced: poly_text(&red, &names),
                });
            }
        }
    }
    Ok(WitnessReason::NoRealSolution)
}

/// `num - c*den` of `value` and its normal form modulo the state's
/// parameter constraints (and, when those alone leave more than a
/// constant, the trig identities of its inputs too), with the constraints
/// that share a variable with the equation; `None` when the normal form is
/// zero (the equation is then no contradiction by itself).
fn reduced(
    state: &StateModel,
    value: &RatFunc,
    c: &crate::algebra::Q,
    budget: &Budget,
) -> Result<Option<(Vec<QPoly>, QPoly, QPoly)>, Exceeded> {
    let equation = value.num().sub(&value.den().scale(c)).primitive();
    let params: Vec<QPoly> = state.param_equations().to_vec();
    let mut all = params.clone();
    all.extend(state.trig_identities.iter().cloned());
    let mut out = None;
    for ideal in [params, all] {
        let order = MonomialOrder::Grevlex;
        let gb = groebner_basis(&ideal, &order, budget)?;
        let red = reduce(&equation, &gb, &order);
        if red.is_zero() {
            return Ok(None);
        }
        let used: Vec<QPoly> = ideal
            .into_iter()
            .filter(|h| (0..h.nvars()).any(|v| h.uses_var(v) && equation.uses_var(v)))
            .collect();
        let done = red.is_constant();
        out = Some((used, equation.clone(), red));
        if done {
            break;
        }
    }
    Ok(out)
}

/// Each constraint as `... = 0` in the state's names at the expansion
/// point.
fn constraint_texts(model: &Model, state: &StateModel, polys: &[QPoly]) -> Vec<String> {
    let names = Names::at_point(model, state);
    polys
        .iter()
        .map(|p| super::explain_state::equation_text(p, &names))
        .collect()
}
