//! One direction of a pair (can `general` reproduce `special`?), what it
//! found besides its answer, and the texts of its notes.

use crate::algebra::Budget;
use crate::analysis::note::Note;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::verify::genericity::Check;
use crate::analysis::Options;
use crate::model::{Model, StateModel};

use crate::algebra::Q;

/// One direction of a pair: can `general` reproduce `special`?
#[derive(Clone, Copy)]
pub(crate) struct Direction<'a> {
    pub(crate) model: &'a Model,
    pub(crate) special: &'a StateModel,
    pub(crate) general: &'a StateModel,
    pub(crate) options: &'a Options,
    pub(crate) budget: &'a Budget,
}

/// What one direction of a pair found besides its answer.
#[derive(Default)]
pub(crate) struct Evidence {
    /// How the general state's parameters write the special one's point.
    pub(crate) map: Option<String>,
    /// The answer rests on Taylor coefficients through this order only.
    pub(crate) order_limited: Option<u32>,
    /// No parameters matched the coefficients through this order.
    pub(crate) failed_at: Option<u32>,
    /// Whether the point of the special state was verified generic.
    pub(crate) verified: Option<bool>,
    /// No parameters made the general state's sensor equation a multiple
    /// of the special one's (the exact criterion decided "no").
    pub(crate) no_multiple: bool,
    /// The values at which `general` reproduced `special` (a candidate
    /// map for `verdict::classes`, never evidence by itself).
    pub(crate) sample: Option<crate::analysis::report::Correspondence>,
}

/// The values of both sides at a real solution `point` of `sys` (its
/// unknowns first) found at `special`'s point `p`.
pub(crate) fn correspondence(
    special: &StateModel,
    general: &StateModel,
    p: &[Q],
    sys: &IdentitySystem,
    point: &[Q],
) -> crate::analysis::report::Correspondence {
    crate::analysis::report::Correspondence {
        special: special.name.clone(),
        general: general.name.clone(),
        special_values: special
            .unknowns()
            .iter()
            .map(|&v| (special.vars[v].name.clone(), p[v].clone()))
            .collect(),
        general_values: (0..sys.nunknowns().min(point.len()))
            .map(|r| (sys.names[r].clone(), point[r].clone()))
            .collect(),
    }
}

/// The values of a state's parameter-side variables at a point.
pub(crate) fn param_side_values(state: &StateModel, point: &[Q]) -> Vec<Q> {
    (0..state.nvars())
        .filter(|&v| state.is_param_side(v))
        .map(|v| point[v].clone())
        .collect()
}

/// `name = value` for each parameter-side unknown of a state at a point.
pub(crate) fn describe_values(state: &StateModel, point: &[Q]) -> String {
    state
        .unknowns()
        .iter()
        .map(|&v| format!("{} = {}", state.vars[v].name, point[v]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// "`general` `what` at p = (...); `check`'s note".
pub(crate) fn at_point(
    general: &StateModel,
    special: &StateModel,
    what: &str,
    p: &[Q],
    check: &Check,
) -> Note {
    check.to_note(&format!(
        "{} {what} at p = ({}); ",
        general.name,
        describe_values(special, p),
    ))
}

/// How `general`'s parameters at `point` (the identity system's unknowns)
/// are written in `special`'s at its generic point `p`, e.g.
/// `cos(phi) = n1, sin(phi) = n2, d = d`; `None` unless every coordinate is
/// recognised as ± one of `special`'s values (or 0).
pub(crate) fn describe_correspondence(
    special: &StateModel,
    p: &[Q],
    sys: &IdentitySystem,
    point: &[Q],
) -> Option<String> {
    use num_traits::{Signed, Zero};
    let side: Vec<usize> = (0..special.nvars())
        .filter(|&v| special.is_param_side(v))
        .collect();
    let mut parts = Vec::new();
    for (r, value) in point.iter().enumerate().take(sys.nunknowns()) {
        let rhs = if value.is_zero() || value.abs() == Q::from_integer(1.into()) {
            value.to_string()
        } else {
            // Prefer a variable of the same name (the same offset `d`).
            let same = side.iter().find(|&&w| {
                special.vars[w].name == sys.names[r] && (&p[w] == value || p[w] == -value.clone())
            });
            let w = same.or_else(|| {
                side.iter()
                    .find(|&&w| &p[w] == value || p[w] == -value.clone())
            })?;
            let name = &special.vars[*w].name;
            if &p[*w] == value {
                name.clone()
            } else {
                format!("-{name}")
            }
        };
        parts.push(format!("{} = {rhs}", sys.names[r]));
    }
    Some(parts.join(", "))
}

/// The note of a "reproduces" found at every point tried when the parts of
/// the special state's region could not all be visited.
pub(crate) fn not_visited(special: &StateModel, general: &StateModel, why: &str) -> Note {
    Note::text(format!(
        "whether {} reproduces {} over the whole region of {} is not known: {} reproduces it at every point tried, but the parts of that region where this may change were not all visited ({why})",
        general.name, special.name, special.name, general.name
    ))
}
