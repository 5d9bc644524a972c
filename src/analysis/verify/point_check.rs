//! The check that a drawn point q is generic for the verdict found at it:
//! by the output's symmetries for an infinite S(q), else by the basis with
//! q symbolic (see `genericity`), then the parameters' counts.

use crate::algebra::{Budget, Exceeded, QPoly};
use crate::analysis::report::Identifiability;
use crate::analysis::system::identity::{parameter_values, parametric_identity_system, Side};
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::classes::{solutions_persist, verify_classes_on_a_set};
use crate::analysis::verify::genericity::{Check, Outcome};
use crate::model::StateModel;

use crate::algebra::Q;

/// Checks that q is generic for the verdict drawn from it (see
/// `genericity`).
#[allow(clippy::too_many_arguments)]
pub fn verify_point(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    u_star: &[Option<Q>],
    q: &[Q],
    solved: &Solved,
    params: &[(Identifiability, Option<u64>)],
    findings: &mut crate::analysis::verify::symmetry_check::Findings,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let (side_u, side_q) = Side::against_itself(state, outputs, q);
    let family = parametric_identity_system(&side_u, &side_q, u_star);
    let values = parameter_values(state, q);
    if solved.quotient.is_none() {
        // An infinite S(q) explained by translations needs no basis with q
        // symbolic for its dimension (see `symmetry_check`).
        let by_symmetry = crate::analysis::verify::symmetry_check::check(
            state, outputs, &family, &values, q, solved, params, findings, budget,
        )?;
        if let Some(check) = by_symmetry {
            return Ok(check);
        }
    }
    let check = crate::analysis::verify::genericity::check(&family, &values, solved, "q", budget)?;
    if check.outcome != Outcome::Verified {
        return Ok(check);
    }
    if solved.quotient.is_none() {
        return verify_classes_on_a_set(
            state,
            &family,
            &values,
            solved,
            params,
            &[],
            check,
            budget,
        );
    }
    solutions_persist(&family, &values, solved, check, budget)
}
