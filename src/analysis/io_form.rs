//! The input-output form of a state (the paper's eq. 8): the outputs as
//! functions of the inputs, `y = G(p, u)`, explicit where the outputs enter
//! the sensor equations linearly, implicit otherwise.

use crate::algebra::{ratfunc::RatFunc, QPoly};
use crate::model::{Model, StateModel};

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IoForm {
    /// `y_i = G_i(p, u)` for each output i, as rational functions in the
    /// state's ring (no output variable occurs in them), when every output
    /// enters the sensor equations linearly; `None` otherwise.
    pub explicit: Option<Vec<RatFunc>>,
    /// The sensor equations F(p, u, y) = 0.
    pub equations: Vec<QPoly>,
    /// det ∂F/∂y, which must not vanish identically.
    pub jacobian_det: QPoly,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IoFormError {
    /// ∂F/∂y is singular for every parameter and input value: the output
    /// (index into `Model::outputs`) is not determined by the constraints.
    OutputNotDetermined { output: usize },
    /// Not as many independent sensor equations as outputs.
    EquationCount { equations: usize, outputs: usize },
}

/// Computes the input-output form of `state`.
pub fn input_output_form(_model: &Model, _state: &StateModel) -> Result<IoForm, IoFormError> {
    // TODO(issue 4): being written.
    Err(IoFormError::EquationCount {
        equations: 0,
        outputs: 0,
    })
}
