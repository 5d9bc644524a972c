//! A generic parameter point of a state: values for its parameter-side
//! variables with H = 0 and the assumptions holding, drawn at the usual
//! size or, over a region, at a given scale.

use crate::algebra::{QPoly, Q};
use crate::analysis::system::generic::{
    find_point_at_scale, find_point_or_smaller, Conditions, Rng,
};
use crate::model::StateModel;
use num_traits::Zero;

/// A generic parameter point of the state (values for the parameter-side
/// variables, zero elsewhere) with H = 0 and the parameter-only
/// assumptions holding, and assumptions mentioning inputs not vanishing at
/// the input point `u`.
pub fn param_point(state: &StateModel, u: &[Option<Q>], rng: &mut Rng) -> Option<Vec<Q>> {
    param_point_scaled(state, u, rng, None)
}

/// The scale of the `k`-th point drawn over a region: 1, 1/16, 1/256 in
/// turn, so that a part near 0 (`|a + b| < 1`, `0 < k < 1`) is met as
/// often as the others and found whatever the seed.
pub fn sample_scale(k: usize) -> Q {
    Q::new(1.into(), [1, 16, 256][k % 3].into())
}

/// `param_point` with the free values drawn at `scale` (`None`: the
/// usual size, smaller when that fails).
pub fn param_point_scaled(
    state: &StateModel,
    u: &[Option<Q>],
    rng: &mut Rng,
    scale: Option<&Q>,
) -> Option<Vec<Q>> {
    let n = state.nvars();
    let unknown: Vec<bool> = (0..n).map(|v| state.is_param_side(v)).collect();
    let h = state.param_equations();
    let mut conds = Conditions::of_state(state);
    // A condition on an output (`cos(phi) != 0` of a `tan(phi)`) has no
    // value here: the point on the output surface checks it.
    let known = |p: &QPoly| {
        p.vars()
            .iter()
            .all(|&v| state.is_param_side(v) || state.is_input_side(v))
    };
    conds.nonzero.retain(|p| known(p));
    conds.positive.retain(|p| known(p));
    // Conditions that mention inputs are checked with u filled in.
    let mut fixed: Vec<Option<Q>> = vec![None; n];
    for v in 0..n {
        if !unknown[v] {
            fixed[v] = Some(u[v].clone().unwrap_or_else(Q::zero));
        }
    }
    // Smaller draws when the usual ones miss a bounded region (|k| < 1).
    let found = match scale {
        None => find_point_or_smaller(h, &conds, &unknown, &fixed, rng, 40),
        Some(scale) => find_point_at_scale(h, &conds, &unknown, &fixed, rng, 40, scale),
    };
    found.map(|mut p| {
        for v in 0..n {
            if !unknown[v] {
                p[v] = Q::zero();
            }
        }
        p
    })
}
