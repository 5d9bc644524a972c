//! The input-output form of a state (the paper's eq. 8): the outputs as
//! functions of the inputs, `y = G(p, u)`, explicit where the outputs enter
//! the sensor equations linearly, implicit otherwise.

use crate::algebra::{ratfunc::RatFunc, Budget, Exceeded, QPoly};
use crate::analysis::form::expr_text::{poly_text, ratfunc_text, Names};
use crate::analysis::form::poly_matrix::{det, rank_mod_trig};
use crate::analysis::form::trig_form::TrigPairs;
use crate::model::{EquationKind, Model, StateModel, VarKind};

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IoForm {
    /// `y_i = G_i(p, u)` for each output i, as rational functions in the
    /// state's ring (no output variable occurs in them), when every output
    /// enters the sensor equations linearly; `None` otherwise.
    /// Numerator and denominator are in trig normal form.
    pub explicit: Option<Vec<RatFunc>>,
    /// The sensor equations F(p, u, y) = 0 chosen to determine the outputs
    /// (as many as outputs; `chosen` says which).
    pub equations: Vec<QPoly>,
    /// det ∂F/∂y of `equations` (with the chain rule through cos/sin of an
    /// output), in trig normal form; it does not vanish identically.
    pub jacobian_det: QPoly,
    /// Indices into `StateModel::equations` of `equations`, ascending.
    pub chosen: Vec<usize>,
    /// For each output `Model::outputs[k]`, its variable in the state's ring.
    pub output_vars: Vec<usize>,
    /// For each input `Model::inputs[j]`, its variable in the state's ring
    /// (`None` if the state's ring lacks it: the output does not depend on it).
    pub input_vars: Vec<Option<usize>>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IoFormError {
    /// ∂F/∂y is singular for every parameter and input value: the output
    /// (index into `Model::outputs`) is not determined by the constraints.
    OutputNotDetermined { output: usize },
    /// Not as many independent sensor equations as outputs.
    EquationCount { equations: usize, outputs: usize },
    /// A `cos(x)` without `sin(x)` (or the reverse) among the state's
    /// variables (index into `StateModel::vars`): a malformed lowering.
    UnpairedTrig { var: usize },
    /// The budget ran out (in a gcd of an output's fraction).
    Exceeded(Exceeded),
}

/// ∂p/∂x_v "through trig": the derivative of `p` with respect to the
/// variable `v`, where `cos(v)` and `sin(v)` depend on `v` too.
pub(crate) fn partial_through_trig(p: &QPoly, v: usize, trig: &TrigPairs) -> QPoly {
    let n = p.nvars();
    let mut d = p.derivative(v);
    for &(c, s, x) in trig.pairs() {
        if x == v {
            // d cos = -sin, d sin = cos
            d = d
                .sub(&p.derivative(c).mul(&QPoly::q_var(n, s)))
                .add(&p.derivative(s).mul(&QPoly::q_var(n, c)));
        }
    }
    d
}

/// Whether `p` has total degree ≤ 1 in the outputs jointly and no output
/// under a trig function.
fn linear_in_outputs(p: &QPoly, outputs: &[usize], trig: &TrigPairs) -> bool {
    let under_trig = trig
        .pairs()
        .iter()
        .filter(|(_, _, x)| outputs.contains(x))
        .any(|&(c, s, _)| p.uses_var(c) || p.uses_var(s));
    !under_trig
        && p.terms()
            .iter()
            .all(|(m, _)| outputs.iter().map(|&y| m.0[y]).sum::<u32>() <= 1)
}

/// All `k`-subsets of `0..n` in lexicographic order, until `f` says stop.
fn first_subset<T>(n: usize, k: usize, mut f: impl FnMut(&[usize]) -> Option<T>) -> Option<T> {
    if k > n {
        return None;
    }
    let mut idx: Vec<usize> = (0..k).collect();
    loop {
        if let Some(t) = f(&idx) {
            return Some(t);
        }
        // Next combination.
        let mut i = k;
        loop {
            if i == 0 {
                return None;
            }
            i -= 1;
            if idx[i] < n - k + i {
                break;
            }
        }
        idx[i] += 1;
        for j in i + 1..k {
            idx[j] = idx[j - 1] + 1;
        }
    }
}

/// Computes the input-output form of `state`.
pub fn input_output_form(model: &Model, state: &StateModel) -> Result<IoForm, IoFormError> {
    input_output_form_within(model, state, &Budget::unlimited())
}

/// `input_output_form` within a budget.
pub fn input_output_form_within(
    model: &Model,
    state: &StateModel,
    budget: &Budget,
) -> Result<IoForm, IoFormError> {
    let trig = TrigPairs::of(state).map_err(|e| IoFormError::UnpairedTrig { var: e.var })?;
    let n = state.nvars();
    let n_out = model.outputs.len();
    let output_vars = (0..n_out)
        .map(|k| {
            state
                .var_index(&VarKind::Output(k))
                .ok_or(IoFormError::OutputNotDetermined { output: k })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let input_vars = (0..model.inputs.len())
        .map(|j| state.var_index(&VarKind::Input(j)))
        .collect();
    let sensor: Vec<usize> = state
        .equations
        .iter()
        .enumerate()
        .filter(|(_, e)| e.kind == EquationKind::Sensor)
        .map(|(i, _)| i)
        .collect();
    if sensor.len() < n_out {
        return Err(IoFormError::EquationCount {
            equations: sensor.len(),
            outputs: n_out,
        });
    }
    // ∂F_e/∂y_k for every sensor equation.
    let jac: Vec<Vec<QPoly>> = sensor
        .iter()
        .map(|&e| {
            let f = &state.equations[e].poly;
            output_vars
                .iter()
                .map(|&y| trig.normal_form(&partial_through_trig(f, y, &trig)))
                .collect()
        })
        .collect();
    let found = first_subset(sensor.len(), n_out, |rows| {
        let m: Vec<Vec<QPoly>> = rows.iter().map(|&r| jac[r].clone()).collect();
        let d = trig.normal_form(&det(&m, n));
        (!d.is_zero()).then(|| (rows.to_vec(), d))
    });
    let Some((rows, jacobian_det)) = found else {
        return Err(IoFormError::OutputNotDetermined {
            output: undetermined_output(&jac, &trig),
        });
    };
    let chosen: Vec<usize> = rows.iter().map(|&r| sensor[r]).collect();
    let equations: Vec<QPoly> = chosen
        .iter()
        .map(|&e| state.equations[e].poly.clone())
        .collect();
    let linear = equations
        .iter()
        .all(|f| linear_in_outputs(f, &output_vars, &trig));
    let explicit = linear.then(|| -> Result<Vec<RatFunc>, Exceeded> {
        // F = A y - b with A = jac (constant in y) and -b = F at y = 0.
        let values: Vec<Option<QPoly>> = (0..n)
            .map(|v| output_vars.contains(&v).then(|| QPoly::zero(n)))
            .collect();
        let keep: Vec<Option<usize>> = (0..n).map(Some).collect();
        let b: Vec<QPoly> = equations
            .iter()
            .map(|f| {
                let fy0 = f.substitute_within(&values, &keep, n, budget)?;
                Ok(trig.normal_form(&fy0.neg()))
            })
            .collect::<Result<_, Exceeded>>()?;
        let a: Vec<Vec<QPoly>> = rows.iter().map(|&r| jac[r].clone()).collect();
        (0..n_out)
            .map(|k| {
                // Cramer: replace column k by b.
                let mk: Vec<Vec<QPoly>> = a
                    .iter()
                    .zip(&b)
                    .map(|(row, bi)| {
                        let mut row = row.clone();
                        row[k] = bi.clone();
                        row
                    })
                    .collect();
                let num = trig.normal_form(&det(&mk, n));
                RatFunc::new_within(num, jacobian_det.clone(), budget)
            })
            .collect()
    });
    let explicit = explicit.transpose().map_err(IoFormError::Exceeded)?;
    Ok(IoForm {
        explicit,
        equations,
        jacobian_det,
        chosen,
        output_vars,
        input_vars,
    })
}

/// An output that the equations leave free: one whose column of ∂F/∂y lies
/// in the span of the others (such a column exists when the rank is short).
fn undetermined_output(jac: &[Vec<QPoly>], trig: &TrigPairs) -> usize {
    let ncols = jac.first().map_or(0, |r| r.len());
    let full = rank_mod_trig(jac, trig);
    (0..ncols)
        .find(|&k| {
            let without: Vec<Vec<QPoly>> = jac
                .iter()
                .map(|r| {
                    r.iter()
                        .enumerate()
                        .filter(|&(j, _)| j != k)
                        .map(|(_, e)| e.clone())
                        .collect()
                })
                .collect();
            rank_mod_trig(&without, trig) == full
        })
        .unwrap_or(0)
}

/// The denominator factors worth showing apart when printing values derived
/// from this form: the primitive Jacobian determinant.
pub fn denominator_hints(form: &IoForm) -> Vec<QPoly> {
    if form.jacobian_det.is_constant() {
        Vec::new()
    } else {
        vec![form.jacobian_det.primitive()]
    }
}

/// The form as `.contact` text, one line per output (`ry = (...)/p2`) when
/// explicit, one equation per line (`F(p, u, y) = 0`) when implicit; an
/// angle output's circle, which every such state has, is left out.
pub fn render(model: &Model, state: &StateModel, form: &IoForm) -> Vec<String> {
    let names = Names::plain(model, state);
    match &form.explicit {
        Some(gs) => gs
            .iter()
            .zip(&form.output_vars)
            .map(|(g, &y)| {
                let hints = denominator_hints(form);
                format!("{} = {}", names.names[y], ratfunc_text(g, &names, &hints))
            })
            .collect(),
        None => form
            .equations
            .iter()
            .filter(|f| !crate::analysis::form::trig_form::is_angle_circle(state, f))
            .map(|f| format!("{} = 0", poly_text(f, &names)))
            .collect(),
    }
}
