//! Taylor coefficients of the outputs with respect to the inputs (the
//! paper's eq. 9–11): `∂^|α| y / ∂u^α` at the expansion point `u0`, as
//! exact rational functions of the parameters and of `u0`.
//!
//! A coefficient lives in the state's own ring: there an input variable
//! stands for its value at the expansion point (`theta` for `theta0`,
//! `cos(theta)` for `cos(theta0)`), and, for implicit forms, an output
//! variable for the output's value `y0 = y(u0)` (tied to `u0` by the
//! equations F(p, u0, y0) = 0). Printed, they are named `theta0`,
//! `cos(theta0)`, `ry0`.

use crate::algebra::ratfunc::RatFunc;
use crate::algebra::{Budget, Exceeded, QPoly};
use crate::analysis::form::derivation::{Derivation, Frac};
use crate::analysis::form::expr_text::{ratfunc_text, Names};
use crate::analysis::form::io_form::{denominator_hints, partial_through_trig, IoForm};
use crate::analysis::form::poly_matrix::det;
use crate::analysis::form::trig_form::TrigPairs;
use crate::analysis::report::{TaylorCoefficient, TaylorTable};
use crate::model::{EquationKind, Model, StateModel, VarKind};
use std::collections::HashMap;

/// One Taylor coefficient.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Coefficient {
    /// Index into `Model::outputs`.
    pub output: usize,
    /// The multi-index α, one entry per input (`Model::inputs` order).
    pub index: Vec<u32>,
    /// `∂^|α| y / ∂u^α` at `u0` (no factorial): numerator in trig normal
    /// form, gcd-reduced, denominator a product of powers of normal-form
    /// factors. Compare values with `TrigPairs::equiv`.
    pub value: RatFunc,
    /// `value` in the `.contact` expression syntax, the expansion point
    /// named `theta0`, `cos(theta0)`, ... (parses back to `value`).
    pub text: String,
}

/// All multi-indices of `n_inputs` entries with `|α| ≤ order`: by total
/// degree, then lexicographically descending, so that for two inputs the
/// degree-n block is the paper's `a_n0, a_n1, ..., a_nn` (α = (n-k, k)).
pub fn multi_indices(n_inputs: usize, order: u32) -> Vec<Vec<u32>> {
    fn fill(rest: usize, d: u32, prefix: &mut Vec<u32>, out: &mut Vec<Vec<u32>>) {
        if rest == 1 {
            prefix.push(d);
            out.push(prefix.clone());
            prefix.pop();
            return;
        }
        for first in (0..=d).rev() {
            prefix.push(first);
            fill(rest - 1, d - first, prefix, out);
            prefix.pop();
        }
    }
    let mut out = Vec::new();
    if n_inputs == 0 {
        out.push(Vec::new());
        return out;
    }
    for d in 0..=order {
        fill(n_inputs, d, &mut Vec::new(), &mut out);
    }
    out
}

/// The number of coefficients through order `m` (the paper's eq. 11):
/// `n_o · C(m + n_i, n_i)`.
pub fn coefficient_count(n_outputs: usize, n_inputs: usize, m: u32) -> u128 {
    // C(m + n_i, n_i) = ∏_{k=1..n_i} (m + k) / k, exact at every step.
    let mut c: u128 = 1;
    for k in 1..=n_inputs as u128 {
        c = c.saturating_mul(m as u128 + k) / k;
    }
    c.saturating_mul(n_outputs as u128)
}

/// The smallest order `m` with `n_c(n_o, n_i, m) ≥ n − β` (eq. 11 and 14):
/// `n_params` unknowns, `beta` parameter-only equations. 0 when no
/// coefficient is needed, and also when more orders cannot add any (no
/// inputs or no outputs).
pub fn min_order(n_outputs: usize, n_inputs: usize, n_params: usize, beta: usize) -> u32 {
    let needed = n_params.saturating_sub(beta) as u128;
    if needed == 0 || n_outputs == 0 || n_inputs == 0 {
        return 0;
    }
    let mut m = 0;
    while coefficient_count(n_outputs, n_inputs, m) < needed {
        m += 1;
    }
    m
}

/// The derivations D_j = d/du_j of the state's ring: through trig, and for
/// implicit forms through the outputs (dy/du_j = -J^-1 ∂F/∂u_j).
fn input_derivations(state: &StateModel, form: &IoForm, trig: &TrigPairs) -> Vec<Derivation> {
    let n = state.nvars();
    form.input_vars
        .iter()
        .map(|iv| {
            let Some(u) = *iv else {
                return Derivation::partial_none(n);
            };
            let mut d = Derivation::partial(n, u, trig);
            if form.explicit.is_none() {
                let jac: Vec<Vec<QPoly>> = form
                    .equations
                    .iter()
                    .map(|f| {
                        form.output_vars
                            .iter()
                            .map(|&y| partial_through_trig(f, y, trig))
                            .collect()
                    })
                    .collect();
                // ∂F/∂u_j with the outputs held fixed: polynomials.
                let fu: Vec<QPoly> = form
                    .equations
                    .iter()
                    .map(|f| partial_through_trig(f, u, trig))
                    .collect();
                for (k, &y) in form.output_vars.iter().enumerate() {
                    let mk: Vec<Vec<QPoly>> = jac
                        .iter()
                        .zip(&fu)
                        .map(|(row, b)| {
                            let mut row = row.clone();
                            row[k] = b.clone();
                            row
                        })
                        .collect();
                    let num = det(&mk, n).neg();
                    d.set(y, Frac::over(num, &form.jacobian_det), trig);
                }
            }
            d
        })
        .collect()
}

/// The Taylor coefficients of every output through `order`, in the order
/// of the outputs, then of [`multi_indices`].
pub fn taylor_coefficients(
    model: &Model,
    state: &StateModel,
    form: &IoForm,
    order: u32,
) -> Result<Vec<Coefficient>, Exceeded> {
    // Unlimited in time, still under the size caps: an error is passed on.
    taylor_coefficients_within(model, state, form, order, &Budget::unlimited())
}

/// [`taylor_coefficients`] under a budget (time, cancellation, and the
/// number of terms of a numerator).
pub fn taylor_coefficients_within(
    model: &Model,
    state: &StateModel,
    form: &IoForm,
    order: u32,
    budget: &Budget,
) -> Result<Vec<Coefficient>, Exceeded> {
    coefficients(model, state, form, order, budget, true)
}

/// As `taylor_coefficients_within`, without printing each value (`text`
/// left empty): for callers that only compute with the values.
pub fn taylor_values_within(
    model: &Model,
    state: &StateModel,
    form: &IoForm,
    order: u32,
    budget: &Budget,
) -> Result<Vec<Coefficient>, Exceeded> {
    coefficients(model, state, form, order, budget, false)
}

fn coefficients(
    model: &Model,
    state: &StateModel,
    form: &IoForm,
    order: u32,
    budget: &Budget,
    with_text: bool,
) -> Result<Vec<Coefficient>, Exceeded> {
    // A form from `input_output_form` has paired trig variables.
    let trig = TrigPairs::of(state).unwrap_or_default();
    let n = state.nvars();
    let derivs = input_derivations(state, form, &trig);
    let indices = multi_indices(form.input_vars.len(), order);
    let names = Names::at_point(model, state);
    let mut out = Vec::with_capacity(indices.len() * form.output_vars.len());
    for (k, &y) in form.output_vars.iter().enumerate() {
        let zeroth = match &form.explicit {
            Some(gs) => Frac::over(gs[k].num().clone(), gs[k].den()),
            None => Frac::from_poly(QPoly::q_var(n, y)),
        };
        let mut table: HashMap<Vec<u32>, Frac> = HashMap::new();
        for alpha in &indices {
            budget.check()?;
            let value = match alpha.iter().position(|&a| a > 0) {
                None => zeroth.normalize(&trig),
                Some(j) => {
                    let mut parent = alpha.clone();
                    parent[j] -= 1;
                    // Parents come first in the order (lower degree).
                    derivs[j].apply(&table[&parent]).normalize(&trig)
                }
            };
            budget.check_terms(value.num().len() as u64)?;
            let rat = value.to_ratfunc_within(&trig, budget)?;
            let text = if with_text {
                let mut hints: Vec<QPoly> =
                    value.den_factors().iter().map(|(f, _)| f.clone()).collect();
                hints.extend(denominator_hints(form));
                ratfunc_text(&rat, &names, &hints)
            } else {
                String::new()
            };
            out.push(Coefficient {
                output: k,
                index: alpha.clone(),
                value: rat,
                text,
            });
            table.insert(alpha.clone(), value);
        }
    }
    Ok(out)
}

/// The Taylor coefficients of each angle output itself through `order`,
/// from its cosine c and sine s: ∂_j phi = c ∂_j s - s ∂_j c (c² + s² = 1
/// on the output surface), and higher orders by the same derivations; the
/// zeroth is the angle at the point, `phi0`. Reduced modulo c² + s² = 1,
/// which the derivations keep (they solve the derivative of c² + s² = 1
/// along with F's). None marked decisive.
pub fn angle_coefficients(
    model: &Model,
    state: &StateModel,
    form: &IoForm,
    order: u32,
    budget: &Budget,
) -> Result<Vec<TaylorCoefficient>, Exceeded> {
    let trig = TrigPairs::of(state).unwrap_or_default();
    let n = state.nvars();
    let derivs = input_derivations(state, form, &trig);
    let names = Names::at_point(model, state);
    let mut out = Vec::new();
    for angle in &model.angles {
        let (Some(c), Some(s), Some(x)) = (
            state.var_index(&VarKind::Output(angle.cos)),
            state.var_index(&VarKind::Output(angle.sin)),
            state.var_index(&VarKind::Angle {
                cos: angle.cos,
                sin: angle.sin,
            }),
        ) else {
            continue;
        };
        let mut pairs = trig.pairs().to_vec();
        pairs.push((c, s, x));
        let circle = TrigPairs::new(pairs);
        let (fc, fs) = (
            Frac::from_poly(QPoly::q_var(n, c)),
            Frac::from_poly(QPoly::q_var(n, s)),
        );
        let mut table: HashMap<Vec<u32>, Frac> = HashMap::new();
        for alpha in multi_indices(form.input_vars.len(), order) {
            budget.check()?;
            let Some(j) = alpha.iter().position(|&a| a > 0) else {
                out.push(TaylorCoefficient {
                    output: angle.name.clone(),
                    index: alpha,
                    value: model.point_name(&angle.name),
                    decisive: false,
                });
                continue;
            };
            let mut parent = alpha.clone();
            parent[j] -= 1;
            let value = match table.get(&parent) {
                Some(f) => derivs[j].apply(f),
                None => fc
                    .mul(&derivs[j].apply(&fs))
                    .add(&fs.mul(&derivs[j].apply(&fc)).neg()),
            }
            .normalize(&circle);
            budget.check_terms(value.num().len() as u64)?;
            let rat = value.to_ratfunc_within(&circle, budget)?;
            let mut hints: Vec<QPoly> =
                value.den_factors().iter().map(|(f, _)| f.clone()).collect();
            hints.extend(denominator_hints(form));
            out.push(TaylorCoefficient {
                output: angle.name.clone(),
                index: alpha.clone(),
                value: ratfunc_text(&rat, &names, &hints),
                decisive: false,
            });
            table.insert(alpha, value);
        }
    }
    Ok(out)
}

/// The number of parameter-only equations of a state (the paper's β).
fn param_equation_count(state: &StateModel) -> usize {
    state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Param)
        .count()
}

/// The minimum order of a state (eq. 14): its parameters (an angle is one,
/// however many of cos and sin it uses) less its parameter constraints.
/// The one recipe every stage uses.
pub fn state_min_order(model: &Model, state: &StateModel) -> u32 {
    // An angle's cosine and sine are one output function between them.
    min_order(
        model.outputs.len() - model.angles.len(),
        model.inputs.len(),
        state.params.len(),
        param_equation_count(state),
    )
}

/// The report's Taylor table of a state: [`min_order`] and the
/// coefficients through `order` (the minimum order when `None`), none of
/// them marked decisive (the verdict sets that).
pub fn taylor_table(
    model: &Model,
    state: &StateModel,
    form: &IoForm,
    order: Option<u32>,
    budget: &Budget,
) -> Result<TaylorTable, Exceeded> {
    let m0 = state_min_order(model, state);
    let order = order.unwrap_or(m0);
    let mut coefficients: Vec<TaylorCoefficient> =
        taylor_coefficients_within(model, state, form, order, budget)?
            .into_iter()
            .map(|c| TaylorCoefficient {
                output: model.outputs.get(c.output).cloned().unwrap_or_default(),
                index: c.index,
                value: c.text,
                decisive: false,
            })
            .collect();
    coefficients.extend(angle_coefficients(model, state, form, order, budget)?);
    Ok(TaylorTable {
        inputs: model.inputs.clone(),
        outputs: model.outputs.clone(),
        min_order: m0,
        order_used: order,
        coefficients,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multi_index_order_is_the_papers() {
        let got = multi_indices(2, 2);
        let want: Vec<Vec<u32>> = vec![
            vec![0, 0],
            vec![1, 0],
            vec![0, 1],
            vec![2, 0],
            vec![1, 1],
            vec![0, 2],
        ];
        assert_eq!(got, want);
        assert_eq!(multi_indices(3, 1).len(), 4);
        assert_eq!(
            multi_indices(3, 3).len() as u128,
            coefficient_count(1, 3, 3)
        );
        assert_eq!(multi_indices(0, 4), vec![Vec::<u32>::new()]);
    }

    #[test]
    fn minimum_orders() {
        // The paper's states: 5 params, 1 constraint, 2 inputs, 1 output.
        assert_eq!(min_order(1, 2, 5, 1), 2);
        assert_eq!(coefficient_count(1, 2, 1), 3);
        assert_eq!(coefficient_count(1, 2, 2), 6);
        // Spring: 2 params, 1 input: order 1 (y, y').
        assert_eq!(min_order(1, 1, 2, 0), 1);
        assert_eq!(min_order(1, 1, 3, 0), 2);
        assert_eq!(min_order(2, 1, 3, 0), 1);
        assert_eq!(min_order(1, 2, 1, 0), 0);
        assert_eq!(min_order(1, 2, 2, 3), 0);
        assert_eq!(min_order(0, 2, 4, 0), 0);
    }
}
