//! The witness of a distinguishable pair: the first Taylor coefficient
//! whose equation a_α(p, u0) = b_α(q, u0) alone (with H and the
//! assumptions of the second state) has no solution — the paper's
//! a21 = b21 (eq. 21) for the two peg-in-hole states.

use super::generic::{param_point, Rng};
use super::identifiability::Solved;
use super::identity::{identity_system, InputKey, Side};
use super::io_form::input_output_form;
use super::taylor::{min_order, taylor_coefficients_within, Coefficient};
use super::taylor_table::{at_point, coefficient_name, coefficient_system};
use super::Options;
use crate::algebra::{Budget, Exceeded};
use crate::model::{Model, StateModel, VarKind};
use num_rational::BigRational;
use std::collections::HashMap;

type Q = BigRational;

/// A generic input point for every input of the model (plain value and a
/// rational point of the unit circle for its cos/sin).
pub fn model_input_point(model: &Model, rng: &mut Rng) -> HashMap<InputKey, Q> {
    let mut u = HashMap::new();
    for i in 0..model.inputs.len() {
        u.insert(InputKey::Plain(i), rng.rational());
        let (c, s) = super::generic::circle_point(&rng.rational());
        u.insert(InputKey::Cos(i), c);
        u.insert(InputKey::Sin(i), s);
    }
    u
}

fn state_values(state: &StateModel, u0: &HashMap<InputKey, Q>) -> Vec<Option<Q>> {
    (0..state.nvars())
        .map(|v| super::identity::input_key(state, v).and_then(|k| u0.get(&k).cloned()))
        .collect()
}

/// E.g. `a21 = b21`, where `a` is the first state's coefficient.
pub fn distinguishing_coefficient(
    model: &Model,
    a: &StateModel,
    b: &StateModel,
    options: &Options,
    budget: &Budget,
) -> Option<String> {
    let first = one_way(model, a, b, "a", "b", options, budget)
        .ok()
        .flatten();
    first.or_else(|| {
        one_way(model, b, a, "b", "a", options, budget)
            .ok()
            .flatten()
    })
}

/// A coefficient of `fixed` (at a generic point) that `unknown` cannot
/// match on its own.
fn one_way(
    model: &Model,
    fixed: &StateModel,
    unknown: &StateModel,
    fixed_letter: &str,
    unknown_letter: &str,
    options: &Options,
    budget: &Budget,
) -> Result<Option<String>, Exceeded> {
    let (Ok(ff), Ok(fu)) = (
        input_output_form(model, fixed),
        input_output_form(model, unknown),
    ) else {
        return Ok(None);
    };
    let (Some(gf), Some(gu)) = (&ff.explicit, &fu.explicit) else {
        return Ok(None);
    };
    let mut rng = Rng::for_task(
        options.seed,
        &format!("witness|{}|{}", fixed.name, unknown.name),
    );
    let u0 = model_input_point(model, &mut rng);
    let Some(p) = param_point(fixed, &state_values(fixed, &u0), &mut rng) else {
        return Ok(None);
    };
    let Some(q) = param_point(unknown, &state_values(unknown, &u0), &mut rng) else {
        return Ok(None);
    };
    // The unknown state's conditions and H, in its solve ring.
    let outs = |g: &[crate::algebra::ratfunc::RatFunc]| -> Vec<_> {
        g.iter()
            .map(|r| (r.num().clone(), r.den().clone()))
            .collect()
    };
    let gu = outs(gu);
    let _ = outs(gf);
    let base = identity_system(
        &Side {
            state: unknown,
            outputs: &gu,
            point: None,
        },
        &Side {
            state: unknown,
            outputs: &gu,
            point: Some(&q),
        },
        &state_values(unknown, &u0),
    );
    let beta = |s: &StateModel| super::generic::param_equations(s).len();
    let count = |s: &StateModel| {
        s.vars
            .iter()
            .filter(|v| matches!(v.kind, VarKind::Param(_)))
            .count()
    };
    let top = min_order(
        model.outputs.len(),
        model.inputs.len(),
        count(fixed),
        beta(fixed),
    )
    .max(min_order(
        model.outputs.len(),
        model.inputs.len(),
        count(unknown),
        beta(unknown),
    )) + 1;
    let cf = taylor_coefficients_within(model, fixed, &ff, top, budget)?;
    let cu = taylor_coefficients_within(model, unknown, &fu, top, budget)?;
    let by_index: HashMap<(usize, Vec<u32>), &Coefficient> = cu
        .iter()
        .map(|c| ((c.output, c.index.clone()), c))
        .collect();
    for c in &cf {
        budget.check()?;
        let Some(value) = at_point(fixed, &c.value, &p, &u0) else {
            continue;
        };
        let Some(other) = by_index.get(&(c.output, c.index.clone())) else {
            continue;
        };
        let sys = coefficient_system(unknown, &[(other, value)], &base, &u0, true);
        let s = Solved::solve(sys, budget)?;
        let impossible = match s.dim {
            None => true,
            Some(0) => s.count_real(budget)? == Some(0),
            Some(_) => false,
        };
        if impossible {
            return Ok(Some(format!(
                "{} = {}",
                coefficient_name(fixed_letter, model, c),
                coefficient_name(unknown_letter, model, other)
            )));
        }
    }
    Ok(None)
}
