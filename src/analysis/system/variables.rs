//! The roles of a state's variables in an identity system: which are
//! unknowns (the parameter side), and the key of each input-side variable
//! in a ring shared by two states.

use crate::model::{StateModel, VarKind};

/// An input-side variable, the same in every state of a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InputKey {
    Plain(usize),
    Cos(usize),
    Sin(usize),
}

pub fn input_key(state: &StateModel, v: usize) -> Option<InputKey> {
    match &state.vars[v].kind {
        VarKind::Input(i) => Some(InputKey::Plain(*i)),
        VarKind::Cos(j) => match state.vars[*j].kind {
            VarKind::Input(i) => Some(InputKey::Cos(i)),
            _ => None,
        },
        VarKind::Sin(j) => match state.vars[*j].kind {
            VarKind::Input(i) => Some(InputKey::Sin(i)),
            _ => None,
        },
        _ => None,
    }
}

/// The unknowns of a point, `a = 1, b = -2`, for notes.
pub fn describe_point(state: &StateModel, q: &[crate::algebra::Q]) -> String {
    state
        .unknowns()
        .iter()
        .map(|&v| format!("{} = {}", state.vars[v].name, q[v]))
        .collect::<Vec<_>>()
        .join(", ")
}
