//! Identifiable combinations of the unidentifiable parameters of a state.

use crate::algebra::QPoly;
use crate::analysis::form::render::{render_fraction, render_poly_ascending};
use crate::analysis::report::{Expression, Identifiability, ParamReport};
use crate::model::{StateModel, VarKind};
use num_traits::{Signed, Zero};

use crate::algebra::Q;

/// Identifiable combinations of the unidentifiable parameters: the
/// coefficients of G in the inputs, normalised by a denominator
/// coefficient, that involve an unidentifiable parameter.
pub(crate) fn combinations(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    params: &[ParamReport],
) -> Vec<Expression> {
    let names = state.var_names();
    let unid: Vec<usize> = params
        .iter()
        .enumerate()
        .filter(|(_, p)| p.identifiability == Identifiability::Unidentifiable)
        .flat_map(|(i, _)| {
            let v = state.var_index(&VarKind::Param(i));
            let mut vs = Vec::new();
            if let Some(v) = v {
                vs.push(v);
                for kind in [VarKind::Cos(v), VarKind::Sin(v)] {
                    if let Some(w) = state.var_index(&kind) {
                        vs.push(w);
                    }
                }
            }
            vs
        })
        .collect();
    let mut out: Vec<Expression> = Vec::new();
    for (num, den) in outputs {
        let nc = input_coefficients(state, num);
        let dc = input_coefficients(state, den);
        let norm = dc
            .iter()
            .find(|c| c.is_constant())
            .or_else(|| dc.first())
            .cloned();
        let Some(norm) = norm else { continue };
        for c in nc.iter().chain(dc.iter()) {
            if c.is_constant() || !c.vars().iter().any(|v| unid.contains(v)) {
                continue;
            }
            // Common factors cancelled: `c/c` is no combination, and
            // `(-c*v1)/c` reads `-v1`.
            let (c, norm) = &cancelled(c, &norm);
            if c.is_constant() {
                continue;
            }
            let involved = if norm.is_constant() {
                c.vars()
            } else {
                let mut vs = c.vars();
                vs.extend(norm.vars());
                vs
            };
            let text = if norm.is_constant() {
                let k = norm.constant_term().cloned().unwrap_or_else(Q::zero);
                let mut p = c.scale(&(Q::from_integer(1.into()) / k));
                if p.terms()
                    .iter()
                    .min_by_key(|(m, _)| m.degree())
                    .is_some_and(|(_, c)| c.is_negative())
                {
                    p = p.neg();
                }
                render_poly_ascending(&p, &names)
            } else {
                render_fraction(c, norm, &names)
            };
            if !out.iter().any(|e| e.text == text) {
                out.push(Expression {
                    text,
                    params: identifiers(&involved, &names),
                });
            }
        }
    }
    out
}

/// `c / norm` with their common factor cancelled (the gcd within a short
/// time; uncancelled if it runs out).
fn cancelled(c: &QPoly, norm: &QPoly) -> (QPoly, QPoly) {
    use crate::algebra::gcd::{exact_division, gcd_within};
    let budget = crate::algebra::Budget::with_time(std::time::Duration::from_millis(200));
    let Ok(g) = gcd_within(c, norm, &budget) else {
        return (c.clone(), norm.clone());
    };
    if g.is_constant() {
        return (c.clone(), norm.clone());
    }
    match (exact_division(c, &g), exact_division(norm, &g)) {
        (Some(a), Some(b)) => (a, b),
        _ => (c.clone(), norm.clone()),
    }
}

/// The coefficients of `p` with respect to the input-side monomials, in the
/// state's ring (input variables absent), after reducing sin^2.
pub fn input_coefficients(state: &StateModel, p: &QPoly) -> Vec<QPoly> {
    let n = state.nvars();
    // (p has no output variables, so their pairs change nothing.)
    let pairs = crate::analysis::form::trig_form::sensor_pairs(state);
    let p = crate::analysis::form::trig_form::reduce_sin_squares(p, &pairs);
    let mut groups: std::collections::BTreeMap<Vec<u32>, Vec<(crate::algebra::Monomial, Q)>> =
        Default::default();
    for (m, c) in p.terms() {
        let key: Vec<u32> = (0..n)
            .map(|v| if state.is_input_side(v) { m.0[v] } else { 0 })
            .collect();
        let mut rest = m.0.clone();
        for (v, e) in rest.iter_mut().enumerate() {
            if state.is_input_side(v) {
                *e = 0;
            }
        }
        groups
            .entry(key)
            .or_default()
            .push((crate::algebra::Monomial(rest), c.clone()));
    }
    groups
        .into_values()
        .map(|t| QPoly::from_terms(n, t))
        .collect()
}

/// The identifiers in the names of `vars` (`phi` in `cos(phi)`).
fn identifiers(vars: &[usize], names: &[String]) -> Vec<String> {
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut out: Vec<String> = Vec::new();
    for &v in vars {
        for w in names[v]
            .split(|c: char| !is_ident(c))
            .filter(|w| !w.is_empty())
        {
            if !out.iter().any(|o| o == w) {
                out.push(w.to_string());
            }
        }
    }
    out
}
