//! Points on the output surface of a state with implicit outputs: a
//! parameter point q, an input point u0 and outputs y0 where the sensor
//! equations hold and determine the outputs (their Jacobian in y has full
//! rank).

use crate::algebra::QPoly;
use crate::analysis::system::generic::{
    find_point_at_scale, find_point_or_smaller, Conditions, Rng,
};
use crate::model::{EquationKind, Model, StateModel, VarKind};
use num_traits::{One, Zero};

use crate::algebra::Q;

/// The state's sensor equations F, each once: a constraint written twice
/// (or a multiple of another) adds no information, and a square ∂F/∂y
/// keeps the jets' linear systems square.
pub(crate) fn sensor_equations(state: &StateModel) -> Vec<QPoly> {
    let mut seen: Vec<QPoly> = Vec::new();
    let mut out = Vec::new();
    for e in state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Sensor)
    {
        let key = e.poly.primitive();
        if !seen.contains(&key) {
            seen.push(key);
            out.push(e.poly.clone());
        }
    }
    out
}

/// A polynomial that vanishes exactly at the real points where the
/// Jacobian `a` (one row per equation, one column per output) has rank
/// below its column count: the determinant when `a` is square, else the
/// sum of the squares of its maximal minors (more equations than outputs,
/// e.g. `y^2 = a*x` beside `y^2 = 2*a*x`). Zero when there are fewer rows
/// than columns (lowering rejects such states as `output-not-determined`).
pub(crate) fn full_rank_condition(a: &[Vec<QPoly>], n: usize) -> QPoly {
    let cols = a.first().map_or(0, Vec::len);
    if a.len() == cols {
        return crate::analysis::form::poly_matrix::det(a, n);
    }
    if a.len() < cols || a.iter().any(|r| r.len() != cols) {
        return QPoly::zero(n);
    }
    let mut acc = QPoly::zero(n);
    for rows in subsets(a.len(), cols) {
        let minor: Vec<Vec<QPoly>> = rows.iter().map(|&r| a[r].clone()).collect();
        let d = crate::analysis::form::poly_matrix::det(&minor, n);
        acc = acc.add(&d.mul(&d));
    }
    acc
}

/// The `k`-element subsets of `0..n`, each increasing.
pub(crate) fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut pick: Vec<usize> = (0..k).collect();
    if k > n {
        return out;
    }
    loop {
        out.push(pick.clone());
        // The last position that can still move right.
        let Some(i) = (0..k).rev().find(|&i| pick[i] < n - k + i) else {
            return out;
        };
        pick[i] += 1;
        for j in i + 1..k {
            pick[j] = pick[j - 1] + 1;
        }
    }
}

/// Solves a linear system over Q with at least as many equations as
/// unknowns (`a` is rows x `width`); `None` when its rank is below the
/// number of unknowns or the extra equations are inconsistent.
pub(crate) fn solve_linear(mut a: Vec<Vec<Q>>, mut b: Vec<Q>, width: usize) -> Option<Vec<Q>> {
    let rows = b.len();
    if a.len() != rows || rows < width || a.iter().any(|r| r.len() != width) {
        return None;
    }
    for col in 0..width {
        let piv = (col..rows).find(|&r| !a[r][col].is_zero())?;
        a.swap(col, piv);
        b.swap(col, piv);
        let inv = Q::one() / &a[col][col];
        for r in 0..rows {
            if r == col || a[r][col].is_zero() {
                continue;
            }
            let f = &a[r][col] * &inv;
            let pivot_row = a[col].clone();
            for (x, y) in a[r].iter_mut().zip(&pivot_row).skip(col) {
                *x -= &f * y;
            }
            let t = &f * &b[col];
            b[r] -= t;
        }
    }
    // Rows past the pivots are all zero now: their right sides must be too.
    if b[width..].iter().any(|x| !x.is_zero()) {
        return None;
    }
    Some((0..width).map(|i| &b[i] / &a[i][i]).collect())
}

/// A generic point (q, u0, y0) of the state drawn jointly: H(q) = 0,
/// F(q, u0, y0) = 0, the assumptions hold and ∂F/∂y is non-singular. One
/// vector indexed by the state's variables.
pub fn surface_point(model: &Model, state: &StateModel, rng: &mut Rng) -> Option<Vec<Q>> {
    surface_point_scaled(model, state, rng, None)
}

/// `surface_point` with the free values drawn at `scale` (see
/// `param_point::sample_scale`; `None`: the usual size, smaller on failure).
pub fn surface_point_scaled(
    model: &Model,
    state: &StateModel,
    rng: &mut Rng,
    scale: Option<&Q>,
) -> Option<Vec<Q>> {
    surface_point_over(model, state, rng, scale, None)
}

/// A point (q, u0, y0) of the output surface over the parameter point `q`
/// (values of the parameter side), the inputs and outputs drawn.
pub fn surface_point_at(
    model: &Model,
    state: &StateModel,
    q: &[Q],
    rng: &mut Rng,
) -> Option<Vec<Q>> {
    surface_point_over(model, state, rng, None, Some(q))
}

fn surface_point_over(
    model: &Model,
    state: &StateModel,
    rng: &mut Rng,
    scale: Option<&Q>,
    q: Option<&[Q]>,
) -> Option<Vec<Q>> {
    let n = state.nvars();
    let outs: Vec<usize> = (0..model.outputs.len())
        .filter_map(|j| state.var_index(&VarKind::Output(j)))
        .collect();
    let unknown: Vec<bool> = (0..n)
        .map(|v| {
            (state.is_param_side(v) && q.is_none()) || state.is_input_side(v) || outs.contains(&v)
        })
        .collect();
    let fixed: Vec<Option<Q>> = (0..n)
        .map(|v| match (unknown[v], q) {
            (true, _) => None,
            (false, Some(q)) if state.is_param_side(v) => Some(q[v].clone()),
            _ => Some(Q::zero()),
        })
        .collect();
    let sensor = sensor_equations(state);
    let jac: Vec<Vec<QPoly>> = sensor
        .iter()
        .map(|f| outs.iter().map(|&y| f.derivative(y)).collect())
        .collect();
    let mut eqs = sensor;
    eqs.extend_from_slice(state.param_equations());
    for t in &state.trig_identities {
        if !t.vars().iter().all(|&v| state.is_param_side(v)) {
            eqs.push(t.clone());
        }
    }
    let mut conds = Conditions::of_state(state);
    conds.nonzero.push(full_rank_condition(&jac, n));
    match scale {
        None => find_point_or_smaller(&eqs, &conds, &unknown, &fixed, rng, 40),
        Some(scale) => find_point_at_scale(&eqs, &conds, &unknown, &fixed, rng, 40, scale),
    }
}
