//! How a state's decisive coefficient equations determine its parameters,
//! step by step, in the paper's style (`a_11 = -p1/p2` gives `p1/p2`; with
//! `p1^2 + p2^2 = 1`, `p1, p2`; ...). The equations are those of the
//! Taylor table's decisive coefficients at the generic point (q, u0), the
//! ones the verdict's count was found from; a parameter counts as fixed at
//! a step when the elimination ideal of the equations so far in that
//! parameter alone is not zero (it takes finitely many values), which is
//! what the triangular (lexicographic) basis of the system shows.

use crate::algebra::ideal::eliminate;
use crate::algebra::{Budget, Exceeded, QPoly};
use crate::analysis::form::expr_text::{poly_text, Names};
use crate::analysis::report::{CoefficientRef, DerivationStep, Given, StateExplanation};
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Decision;
use crate::analysis::verdict::taylor_table::{coefficient_system, to_unknowns, Decisive};
use crate::model::{Model, StateModel, VarKind};
use num_traits::Signed;

/// One equation a step can take, in the ring of the whole system.
struct Candidate {
    given: Given,
    poly: QPoly,
    /// Coefficients come before constraints that use as few new unknowns.
    is_constraint: bool,
}

/// The derivation of a state decided from its decisive coefficients; `None`
/// where the decision has no solved system or point.
pub fn explain_state(
    model: &Model,
    state: &StateModel,
    d: &Decision,
    decisive: &Decisive,
    budget: &Budget,
) -> Result<Option<StateExplanation>, Exceeded> {
    let Some(solved) = &d.solved else {
        return Ok(None);
    };
    let sys = &solved.system;
    let k = sys.nunknowns();
    let valued: Vec<_> = decisive
        .coefficients
        .iter()
        .map(|(c, v)| (c, v.clone()))
        .collect();
    // The whole system: its ring has a z for every condition, which every
    // step keeps (each is non-zero at the solutions of the whole system).
    let full = coefficient_system(state, &valued, sys, &decisive.u0, true);
    let n = full.nvars();
    let up = |p: &QPoly| to_unknowns(p, k).rename_vars(&(0..k).collect::<Vec<_>>(), n);
    let mut candidates = Vec::new();
    for (c, v) in &valued {
        let one = coefficient_system(state, &[(*c, v.clone())], sys, &decisive.u0, false);
        let Some(e) = one.equations.first() else {
            continue;
        };
        candidates.push(Candidate {
            given: Given::Coefficient(CoefficientRef {
                output: model.outputs.get(c.output).cloned().unwrap_or_default(),
                index: c.index.clone(),
                value: c.text.clone(),
            }),
            poly: up(e),
            is_constraint: false,
        });
    }
    let names = Names::plain(model, state);
    for h in &sys.equations[sys.coefficient_count.min(sys.equations.len())..] {
        let in_state = to_unknowns(h, k).rename_vars(&sys.unknowns, state.nvars());
        candidates.push(Candidate {
            given: Given::Constraint(equation_text(&in_state, &names)),
            poly: up(h),
            is_constraint: true,
        });
    }
    let params = param_unknowns(state, sys);
    let conditions: Vec<QPoly> = full.generators()[full.equations.len()..].to_vec();
    steps(candidates, &params, conditions, k, budget).map(Some)
}

/// Each parameter with its unknowns in the solve ring: itself, or the
/// cosine and sine of an angle parameter.
fn param_unknowns(state: &StateModel, sys: &IdentitySystem) -> Vec<(Vec<usize>, String)> {
    let param_of = |v: usize| match state.vars[v].kind {
        VarKind::Param(i) => Some(i),
        VarKind::Cos(x) | VarKind::Sin(x) => match state.vars.get(x)?.kind {
            VarKind::Param(i) => Some(i),
            _ => None,
        },
        _ => None,
    };
    let mut out: Vec<(Vec<usize>, String)> = Vec::new();
    for (i, p) in state.params.iter().enumerate() {
        let ring: Vec<usize> = (0..sys.nunknowns())
            .filter(|&r| param_of(sys.unknowns[r]) == Some(i))
            .collect();
        if !ring.is_empty() {
            out.push((ring, p.name.clone()));
        }
    }
    out
}

/// The steps: each time, the candidate that uses the fewest unknowns not
/// yet fixed (coefficients first, then the table's order); a step closes
/// when it fixes a parameter.
fn steps(
    mut candidates: Vec<Candidate>,
    params: &[(Vec<usize>, String)],
    conditions: Vec<QPoly>,
    k: usize,
    budget: &Budget,
) -> Result<StateExplanation, Exceeded> {
    let mut fixed = vec![false; k];
    let mut system = conditions;
    let mut out = StateExplanation {
        steps: Vec::new(),
        undetermined: Vec::new(),
    };
    let mut pending: Vec<Given> = Vec::new();
    while !candidates.is_empty() {
        budget.check()?;
        let free_uses = |c: &Candidate| (0..k).filter(|&v| !fixed[v] && c.poly.uses_var(v)).count();
        let next = (0..candidates.len())
            .min_by_key(|&i| (free_uses(&candidates[i]), candidates[i].is_constraint, i))
            .expect("non-empty");
        let c = candidates.remove(next);
        system.push(c.poly);
        pending.push(c.given);
        let mut determined = Vec::new();
        for (ring, name) in params {
            if ring.iter().all(|&v| fixed[v]) {
                continue;
            }
            for &v in ring {
                if !fixed[v] && !eliminate(&system, &[v], budget)?.is_empty() {
                    fixed[v] = true;
                }
            }
            if ring.iter().all(|&v| fixed[v]) {
                determined.push(name.clone());
            }
        }
        if !determined.is_empty() {
            out.steps.push(DerivationStep {
                given: std::mem::take(&mut pending),
                determined,
            });
        }
    }
    if !pending.is_empty() {
        // Equations that fix no further parameter but narrow the values
        // down to the verdict's count.
        out.steps.push(DerivationStep {
            given: pending,
            determined: Vec::new(),
        });
    }
    out.undetermined = params
        .iter()
        .filter(|(ring, _)| !ring.iter().all(|&v| fixed[v]))
        .map(|(_, n)| n.clone())
        .collect();
    Ok(out)
}

/// `p = 0` as the paper writes it, the constant on the right:
/// `p1^2 + p2^2 = 1`.
pub fn equation_text(p: &QPoly, names: &Names) -> String {
    let Some(c) = p.constant_term().filter(|_| p.len() > 1) else {
        return format!("{} = 0", poly_text(p, names));
    };
    let constant = QPoly::constant(p.nvars(), c.clone());
    let rest = p.sub(&constant);
    // The side with more positive terms on the left reads best.
    let negative = rest.terms().iter().filter(|(_, c)| c.is_negative()).count();
    let (rest, c) = if 2 * negative > rest.len() {
        (rest.neg(), c.clone())
    } else {
        (rest, -c.clone())
    };
    format!("{} = {}", poly_text(&rest, names), c)
}
