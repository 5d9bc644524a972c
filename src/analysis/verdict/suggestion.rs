//! A sign assumption that makes a local state global, verified by
//! deciding the state again with it.

use crate::algebra::QPoly;
use crate::analysis::note::Image;
use crate::analysis::report::{Identifiability, ParamReport, SuggestedAssumption};
use crate::analysis::system::solved::Solved;
use crate::analysis::verdict::identifiability::decide;
use crate::analysis::Options;
use crate::model::{Assumption, Model, StateModel, VarKind};
use crate::syntax::ast::Relation;
use num_traits::Signed;

use crate::algebra::Q;

/// For a local state, a sign assumption on one parameter that makes it
/// global, or else one sign for each of several parameters together
/// (`assume u1 > 0` and `assume R > 0` for four solutions `±u1, ±R`),
/// checked by re-deciding the state with the assumptions added.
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
    let signed: Vec<(usize, usize)> = params
        .iter()
        .enumerate()
        .filter(|(_, p)| p.identifiability == Identifiability::Local)
        .filter_map(|(i, _)| state.var_index(&VarKind::Param(i)).map(|v| (i, v)))
        .filter(|&(_, v)| state.equations.iter().any(|e| e.poly.uses_var(v)))
        .collect();
    for &(i, v) in &signed {
        let p = &params[i];
        if p.images.len() + 1 != solutions as usize
            || p.images.iter().any(|im| !im.is(&p.name, true))
        {
            continue;
        }
        for rel in [Relation::Positive, Relation::Negative] {
            if global_with(model, state, options, known, &[(i, v, rel)]) {
                return Some(suggestion(params, &[(p.name.clone(), rel)]));
            }
        }
    }
    if let Some(s) = suggest_angle_sign(model, state, options, params, solutions, known) {
        return Some(s);
    }
    // Several signs: each solution must negate some of these parameters
    // and keep or negate the others, so that fixing all their signs leaves
    // q alone; tried with every sign positive, then with q's signs.
    let flipped: Vec<(usize, usize)> = signed
        .into_iter()
        .filter(|&(i, _)| {
            let p = &params[i];
            p.images.len() + 1 == solutions as usize
                && p.images
                    .iter()
                    .all(|im| im.is(&p.name, true) || im.is(&p.name, false))
        })
        .collect();
    if flipped.len() < 2 || flipped.len() > 4 {
        return None;
    }
    let separates = (0..solutions as usize - 1).all(|k| {
        flipped
            .iter()
            .any(|&(i, _)| params[i].images[k].is(&params[i].name, true))
    });
    if !separates {
        return None;
    }
    let mut tries: Vec<Vec<Relation>> = vec![vec![Relation::Positive; flipped.len()]];
    if let Some((_, q)) = known {
        let own: Vec<Relation> = flipped
            .iter()
            .map(|&(_, v)| {
                if q[v].is_negative() {
                    Relation::Negative
                } else {
                    Relation::Positive
                }
            })
            .collect();
        if !tries.contains(&own) {
            tries.push(own);
        }
    }
    for rels in tries {
        let signs: Vec<(usize, usize, Relation)> = flipped
            .iter()
            .zip(&rels)
            .map(|(&(i, v), &rel)| (i, v, rel))
            .collect();
        if global_with(model, state, options, known, &signs) {
            let chosen: Vec<(String, Relation)> = signs
                .iter()
                .map(|&(i, _, r)| (params[i].name.clone(), r))
                .collect();
            return Some(suggestion(params, &chosen));
        }
    }
    None
}

/// For a local angle parameter whose other solutions all turn it by pi
/// (`beta + pi`) or reflect it (`pi - beta`), both of which change the
/// sign of its cosine: `assume cos(beta) > 0` (or `< 0`), checked like the
/// other signs.
fn suggest_angle_sign(
    model: &Model,
    state: &StateModel,
    options: &Options,
    params: &[ParamReport],
    solutions: u64,
    known: Option<(&Solved, &[Q])>,
) -> Option<SuggestedAssumption> {
    for (i, p) in params.iter().enumerate() {
        let flips_cos =
            |im: &Image| matches!(im, Image::Turned(n) | Image::Reflected(n) if *n == p.name);
        if p.identifiability != Identifiability::Local
            || p.images.len() + 1 != solutions as usize
            || !p.images.iter().all(flips_cos)
        {
            continue;
        }
        let Some(x) = state.var_index(&VarKind::Param(i)) else {
            continue;
        };
        let Some(c) = state.var_index(&VarKind::Cos(x)) else {
            continue;
        };
        for rel in [Relation::Positive, Relation::Negative] {
            if global_with(model, state, options, known, &[(i, c, rel)]) {
                return Some(suggestion(params, &[(format!("cos({})", p.name), rel)]));
            }
        }
    }
    None
}

/// Whether the state is global with the sign assumptions `signs` (param
/// index, variable, relation), from the known exact solutions when they
/// decide it and else by deciding the restricted state again.
fn global_with(
    model: &Model,
    state: &StateModel,
    options: &Options,
    known: Option<(&Solved, &[Q])>,
    signs: &[(usize, usize, Relation)],
) -> bool {
    if let Some(global) = known.and_then(|(solved, q)| global_with_signs(solved, q, signs)) {
        return global;
    }
    let mut s = state.clone();
    for &(i, v, rel) in signs {
        s = with_sign(&s, i, v, rel);
    }
    decide(model, &s, options).verdict == Identifiability::Global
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

/// The suggestion of the signs `signs` (what is signed: a parameter, or
/// `cos(beta)` of an angle; the relation).
pub(crate) fn suggestion(
    params: &[ParamReport],
    signs: &[(String, Relation)],
) -> SuggestedAssumption {
    let fixes = params
        .iter()
        .filter(|p| p.identifiability == Identifiability::Local)
        .map(|p| p.name.clone())
        .collect();
    SuggestedAssumption {
        assumptions: signs
            .iter()
            .map(|(what, rel)| format!("assume {what} {} 0", rel.symbol()))
            .collect(),
        fixes,
    }
}

/// Whether the state stays local with `assume x > 0` (or `< 0`) added for
/// each parameter variable `v` of `signs`, without recomputing: when the
/// generic point q already has those signs it is a generic point of the
/// restricted state too (the assumptions are open conditions), and its S(q)
/// is the known exact solutions that keep the signs; more than one keeps
/// it local. One says nothing of the restricted region's other parts (the
/// new assumption may keep a symmetry on one of them), so that is decided
/// again: `None`, as when the shortcut does not apply.
fn global_with_signs(solved: &Solved, q: &[Q], signs: &[(usize, usize, Relation)]) -> Option<bool> {
    let sign_ok = |x: &Q, rel: Relation| match rel {
        Relation::Positive => x.is_positive(),
        Relation::Negative => x.is_negative(),
        _ => false,
    };
    let mut rings = Vec::new();
    for &(_, v, rel) in signs {
        if !sign_ok(q.get(v)?, rel) {
            return None;
        }
        rings.push((solved.system.ring_index(v)?, rel));
    }
    let points = solved.points.get()?.as_ref()?;
    let kept = points
        .iter()
        .filter(|p| {
            crate::analysis::system::maps::satisfies_signs(solved, p)
                && rings.iter().all(|&(r, rel)| sign_ok(&p[r], rel))
        })
        .count();
    (kept > 1).then_some(false)
}
