//! The roles of a state's variables in an identity system: which are
//! unknowns (the parameter side), and the key of each input-side variable
//! in a ring shared by two states.

use crate::analysis::system::generic::is_param_side;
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

/// The unknowns of a state: its parameter-side variables, leaving out the
/// plain variable of a parameter that only occurs under sin/cos.
pub fn unknown_vars(state: &StateModel) -> Vec<usize> {
    let used = |v: usize| {
        state.equations.iter().any(|e| e.poly.uses_var(v))
            || state.assumptions.iter().any(|a| a.poly.uses_var(v))
    };
    (0..state.nvars())
        .filter(|&v| is_param_side(state, v))
        .filter(|&v| {
            let has_trig = state
                .vars
                .iter()
                .any(|w| matches!(w.kind, VarKind::Cos(j) | VarKind::Sin(j) if j == v));
            used(v) || !has_trig
        })
        .collect()
}

/// The unknowns of a point, `a = 1, b = -2`, for notes.
pub fn describe_point(state: &StateModel, q: &[crate::algebra::Q]) -> String {
    unknown_vars(state)
        .iter()
        .map(|&v| format!("{} = {}", state.vars[v].name, q[v]))
        .collect::<Vec<_>>()
        .join(", ")
}
