//! Export of a state's identifiability ideal as a script for another
//! computer algebra system (Singular, Macaulay2).

use crate::model::{Model, StateModel};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportTarget {
    Singular,
    Macaulay2,
}

/// A script that rebuilds the identifiability ideal of `state` at the same
/// generic point the analysis uses and prints its dimension and number of
/// solutions.
pub fn export(
    _model: &Model,
    _state: &StateModel,
    _target: ExportTarget,
    _options: &super::Options,
) -> Result<String, String> {
    // TODO(issue 4): being written.
    Err("export is not implemented yet".into())
}
