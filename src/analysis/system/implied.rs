//! Parameter constraints implied by extra sensor equations.
//!
//! A state's sensor equations hold for every input. With more of them than
//! outputs, the outputs are determined by some and the others restrict the
//! parameters: `y = k*x` beside `y = 2*k*x` holds for every `x` only where
//! `k = 0`, and `y = k*x` beside `y = k*x + 1` nowhere. The analysis works
//! over the region the state's constraints allow, so these restrictions
//! join the parameter constraints H before anything is drawn.
//!
//! They are found exactly: eliminate the outputs from the sensor equations
//! (with the trig identities); a generator of the eliminant vanishes for
//! every input at `p` iff each of its coefficients, as a polynomial in the
//! inputs' side in trig normal form (whose monomials are independent
//! functions), vanishes at `p`. Nothing is computed for a state with one
//! sensor equation per output, the usual case.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::ideal::{eliminate, in_radical, is_unit};
use crate::algebra::{Budget, Exceeded, Monomial, MonomialOrder, QPoly, Q};
use crate::analysis::form::expr_text::{poly_text, Names};
use crate::analysis::form::trig_form::reduce_sin_squares;
use crate::analysis::note::Note;
use crate::model::{Equation, EquationKind, Model, StateModel};
use std::borrow::Cow;
use std::collections::BTreeMap;

/// A state with the parameter constraints its sensor equations imply.
#[derive(Clone, Debug)]
pub struct Completed<'a> {
    pub state: Cow<'a, StateModel>,
    /// The constraints added to H (a reduced grevlex basis; `[1]` when the
    /// sensor equations hold for no parameter values at all).
    pub added: Vec<QPoly>,
    /// The chosen equations no longer determine the outputs on the smaller
    /// region (their Jacobian determinant vanishes there identically).
    pub undetermined: bool,
}

impl Completed<'_> {
    /// What the analysis should tell the user, if anything was added.
    pub fn note(&self, model: &Model) -> Option<Note> {
        if self.added.is_empty() {
            return None;
        }
        let names = Names::plain(model, &self.state);
        let sensors = self
            .state
            .equations
            .iter()
            .filter(|e| e.kind == EquationKind::Sensor)
            .count();
        let outputs = model.outputs.len();
        let what = format!(
            "{sensors} sensor equations for {outputs} output{}",
            if outputs == 1 { "" } else { "s" }
        );
        if is_unit(&self.added) {
            return Some(Note::text(format!(
                "the {what} hold at every input for no parameter values"
            )));
        }
        let texts: Vec<String> = self
            .added
            .iter()
            .map(|p| format!("{} = 0", poly_text(p, &names)))
            .collect();
        let mut note = format!(
            "the {what} hold at every input only where {}: analysed on that region",
            texts.join(", ")
        );
        if self.undetermined {
            note.push_str(
                ", where the outputs are not determined by the equations chosen for them",
            );
        }
        Some(Note::text(note))
    }
}

/// `state` with the constraints implied by its extra sensor equations
/// added to H (as `Param` equations spanning the first extra equation).
pub fn complete<'a>(
    model: &Model,
    state: &'a StateModel,
    budget: &Budget,
) -> Result<Completed<'a>, Exceeded> {
    let unchanged = Completed {
        state: Cow::Borrowed(state),
        added: Vec::new(),
        undetermined: false,
    };
    let sensor: Vec<&Equation> = state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Sensor)
        .collect();
    if sensor.len() <= model.outputs.len() {
        return Ok(unchanged);
    }
    let implied = implied_constraints(state, &sensor, budget)?;
    // Already implied by H (and idempotent on a completed state).
    let h = state.param_equations();
    let order = MonomialOrder::Grevlex;
    let h_basis = groebner_basis(h, &order, budget)?;
    let mut new = Vec::new();
    for g in &implied {
        budget.check()?;
        if !crate::algebra::ideal::contains(&h_basis, &order, g) {
            new.push(g.clone());
        }
    }
    if new.is_empty() {
        return Ok(unchanged);
    }
    let span = match crate::analysis::form::io_form::input_output_form_within(model, state, budget)
    {
        Ok(form) => {
            let extra = (0..state.equations.len()).find(|i| {
                state.equations[*i].kind == EquationKind::Sensor && !form.chosen.contains(i)
            });
            extra.map_or(state.span, |i| state.equations[i].span)
        }
        Err(crate::analysis::form::io_form::IoFormError::Exceeded(e)) => return Err(e),
        Err(_) => state.span,
    };
    let added = if is_unit(&implied) {
        vec![QPoly::from_i64(state.nvars(), 1)]
    } else {
        implied
    };
    let completed = state.with_equations(added.iter().map(|p| Equation {
        poly: p.clone(),
        kind: EquationKind::Param,
        span,
    }));
    let undetermined = !is_unit(&added) && undetermined_on(model, &completed, budget)?;
    Ok(Completed {
        state: Cow::Owned(completed),
        added,
        undetermined,
    })
}

/// The coefficients (in the inputs' side, trig normal form) of the
/// generators of the sensor equations' ideal with the outputs eliminated,
/// as a reduced grevlex basis of parameter-side polynomials.
fn implied_constraints(
    state: &StateModel,
    sensor: &[&Equation],
    budget: &Budget,
) -> Result<Vec<QPoly>, Exceeded> {
    let n = state.nvars();
    let mut polys: Vec<QPoly> = sensor.iter().map(|e| e.poly.clone()).collect();
    polys.extend(state.trig_identities.iter().cloned());
    let keep: Vec<usize> = (0..n)
        .filter(|&v| state.is_param_side(v) || state.is_input_side(v))
        .collect();
    let eliminant = eliminate(&polys, &keep, budget)?;
    let input_pairs: Vec<(usize, usize)> = crate::analysis::form::trig_form::sensor_pairs(state)
        .into_iter()
        .filter(|&(c, _)| state.is_input_side(c))
        .collect();
    let mut coefficients: Vec<QPoly> = Vec::new();
    for g in &eliminant {
        budget.check()?;
        let g = reduce_sin_squares(g, &input_pairs);
        // Group the terms by their input-side monomial.
        let mut by_input: BTreeMap<Vec<u32>, Vec<(Monomial, Q)>> = BTreeMap::new();
        for (m, c) in g.terms() {
            let (inputs, params) = split(m, |v| state.is_input_side(v));
            by_input
                .entry(inputs)
                .or_default()
                .push((params, c.clone()));
        }
        coefficients.extend(
            by_input
                .into_values()
                .map(|terms| QPoly::from_terms(n, terms))
                .filter(|p| !p.is_zero()),
        );
    }
    if coefficients.is_empty() {
        return Ok(Vec::new());
    }
    coefficients.extend_from_slice(state.param_equations());
    groebner_basis(&coefficients, &MonomialOrder::Grevlex, budget)
}

/// Whether the determinant of the equations chosen for the outputs vanishes
/// at every input on all of the completed state's parameter region.
fn undetermined_on(model: &Model, state: &StateModel, budget: &Budget) -> Result<bool, Exceeded> {
    let form = match crate::analysis::form::io_form::input_output_form_within(model, state, budget)
    {
        Ok(form) => form,
        Err(crate::analysis::form::io_form::IoFormError::Exceeded(e)) => return Err(e),
        // The state's own checks report an output that is not determined.
        Err(_) => return Ok(false),
    };
    let n = state.nvars();
    let h = state.param_equations();
    let mut by_input: BTreeMap<Vec<u32>, QPoly> = BTreeMap::new();
    for (m, c) in form.jacobian_det.terms() {
        let (inputs, params) = split(m, |v| !state.is_param_side(v));
        let term = QPoly::from_terms(n, [(params, c.clone())]);
        let slot = by_input.entry(inputs).or_insert_with(|| QPoly::zero(n));
        *slot = slot.add(&term);
    }
    for c in by_input.values() {
        if !in_radical(h, c, budget)? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// A monomial as (the exponents of the variables `apart` picks, the
/// monomial of the others).
fn split(m: &Monomial, apart: impl Fn(usize) -> bool) -> (Vec<u32>, Monomial) {
    let mut picked = vec![0u32; m.0.len()];
    let mut rest = m.clone();
    for (v, slot) in picked.iter_mut().enumerate() {
        if apart(v) {
            *slot = m.0[v];
            rest.0[v] = 0;
        }
    }
    (picked, rest)
}
