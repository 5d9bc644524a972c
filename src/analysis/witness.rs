//! The witness of a distinguishable pair: the first Taylor coefficient
//! whose equation a_α(p, u0) = b_α(q, u0) alone (with H and the
//! assumptions of the second state) has no solution.

use super::Options;
use crate::algebra::Budget;
use crate::model::{Model, StateModel};

/// E.g. `a21 = b21` (the paper's eq. 21).
pub fn distinguishing_coefficient(
    _model: &Model,
    _a: &StateModel,
    _b: &StateModel,
    _options: &Options,
    _budget: &Budget,
) -> Option<String> {
    None
}
