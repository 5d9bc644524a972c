//! A sign assumption that makes a local state global, verified by
//! deciding the state again with it.

use crate::algebra::QPoly;
use crate::analysis::report::{Identifiability, ParamReport, SuggestedAssumption};
use crate::analysis::system::solved::Solved;
use crate::analysis::verdict::identifiability::decide;
use crate::analysis::Options;
use crate::model::{Assumption, Model, StateModel, VarKind};
use crate::syntax::ast::Relation;
use num_traits::Signed;

use crate::algebra::Q;

/// For a local state, a sign assumption on one parameter that makes it
/// global, checked by re-deciding the state with the assumption added.
pub(crate) fn suggest_sign(
    model: &Model,
    state: &StateModel,
    options: &Options,
    params: &[ParamReport],
    solutions: u64,
    known: Option<(&Solved, &[Q])>,
) -> Option<SuggestedAssumption> {
    // Every non-trivial solution must be recognised and send this
    // parameter to its negative: then its sign separates q from all of them
    // wherever q lies, not only at the point drawn. The re-decision below
    // confirms it at a fresh point satisfying the assumption.
    for (i, p) in params.iter().enumerate() {
        if p.identifiability != Identifiability::Local {
            continue;
        }
        if p.images.len() + 1 != solutions as usize
            || p.images.iter().any(|im| !im.is(&p.name, true))
        {
            continue;
        }
        let v = state.var_index(&VarKind::Param(i))?;
        if !state.equations.iter().any(|e| e.poly.uses_var(v)) {
            continue;
        }
        for rel in [Relation::Positive, Relation::Negative] {
            if let Some(global) = known.and_then(|(solved, q)| global_with_sign(solved, q, v, rel))
            {
                if global {
                    return Some(suggestion(params, p, rel));
                }
                continue;
            }
            let s = with_sign(state, i, v, rel);
            let d = decide(model, &s, options);
            if d.verdict == Identifiability::Global {
                return Some(suggestion(params, p, rel));
            }
        }
    }
    None
}

/// The state with `assume p_i > 0` (or `< 0`) added, `v` its variable.
pub(crate) fn with_sign(state: &StateModel, i: usize, v: usize, rel: Relation) -> StateModel {
    state.with_assumption(Assumption {
        poly: QPoly::q_var(state.nvars(), v),
        relation: rel,
        span: state.params[i].span,
        implicit: false,
    })
}

pub(crate) fn suggestion(
    params: &[ParamReport],
    p: &ParamReport,
    rel: Relation,
) -> SuggestedAssumption {
    let fixes = params
        .iter()
        .filter(|p| p.identifiability == Identifiability::Local)
        .map(|p| p.name.clone())
        .collect();
    SuggestedAssumption {
        text: format!("assume {} {} 0", p.name, rel.symbol()),
        fixes,
    }
}

/// The decision with `assume x > 0` (or `< 0`) added, for parameter
/// variable `v`, without recomputing: when the generic point q already has
/// that sign it is a generic point of the restricted state too (the
/// assumption is an open condition), and its S(q) is the known exact
/// solutions that keep the sign. `None` when that shortcut does not apply.
fn global_with_sign(solved: &Solved, q: &[Q], v: usize, rel: Relation) -> Option<bool> {
    let r = solved.system.ring_index(v)?;
    let sign_ok = |x: &Q| match rel {
        Relation::Positive => x.is_positive(),
        Relation::Negative => x.is_negative(),
        _ => false,
    };
    if !sign_ok(q.get(v)?) {
        return None;
    }
    let points = solved.points.get()?.as_ref()?;
    let kept = points
        .iter()
        .filter(|p| crate::analysis::system::maps::satisfies_signs(solved, p) && sign_ok(&p[r]))
        .count();
    Some(kept == 1)
}
