//! The model layer: name resolution, semantic checks, and lowering of each
//! state to exact polynomials over Q (the hand-off to the analysis).
//!
//! Depends on `syntax` (the tree) and `algebra` (the polynomial type).

pub mod checks;
pub mod issue;
pub mod lower;
pub mod lowered;
pub mod names;
pub mod trig;

pub use issue::{Issue, Label};
pub use lowered::{Assumption, Equation, EquationKind, Model, Param, StateModel, Var, VarKind};

use crate::syntax::ast;

/// The result of checking a file: the model (as much as could be lowered;
/// a state with errors is left out of `model.states` and listed in
/// `model.skipped`), and every problem found.
#[derive(Clone, Debug, Default)]
pub struct Checked {
    pub model: Model,
    pub issues: Vec<Issue>,
}

/// Resolves names, runs the checks and lowers every state that is sound.
pub fn check(_file: &ast::File) -> Checked {
    // TODO(issue 2): name resolution, checks, lowering.
    Checked::default()
}
