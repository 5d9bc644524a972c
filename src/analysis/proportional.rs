//! A sufficient condition for reproducing an output that enters the
//! constraints non-linearly: p's sensor equation is a non-zero multiple of
//! q's, F_A(p, u, y) ≡ λ·F_B(q, u, y) as polynomials in the sensors (modulo
//! the inputs' trig identities). Both then have the same zero set, so the
//! same output through every point where ∂F/∂y ≠ 0.
//!
//! Its solutions are a subset of the parameters that reproduce q's output;
//! the Taylor coefficient equations through any order give a superset.
//! Where the two give the same answer at a point, no order changes it
//! there. λ is eliminated: with a reference coefficient c_0(q) ≠ 0, the
//! equations are c_β(p)·c_0(q) − c_0(p)·c_β(q) = 0 and c_0(p) ≠ 0.

use super::generic::{is_param_side, param_equations};
use super::identity::{push_nonzero, unknown_vars, IdentitySystem};
use super::implicit::sensor_key;
use super::trig_form::reduce_sin_squares;
use crate::algebra::{Monomial, QPoly};
use crate::model::{EquationKind, StateModel, VarKind};
use crate::syntax::ast::Relation;
use num_rational::BigRational;
use num_traits::Zero;
use std::collections::BTreeMap;

type Q = BigRational;

/// A sensor-side monomial named independently of the state's indexing.
type Key = Vec<(String, u32)>;

/// The state's single sensor equation as coefficients (polynomials in the
/// parameter side) of its sensor-side monomials; `None` when the state
/// has several sensor equations.
fn coefficients(state: &StateModel) -> Option<BTreeMap<Key, QPoly>> {
    let mut sensor = state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Sensor);
    let f = sensor.next()?;
    if sensor.next().is_some() {
        return None;
    }
    let n = state.nvars();
    let pairs: Vec<(usize, usize)> = (0..n)
        .filter_map(|c| match state.vars[c].kind {
            VarKind::Cos(j) if !is_param_side(state, j) => {
                state.var_index(&VarKind::Sin(j)).map(|s| (c, s))
            }
            _ => None,
        })
        .collect();
    let f = reduce_sin_squares(&f.poly, &pairs);
    let mut out: BTreeMap<Key, QPoly> = BTreeMap::new();
    for (m, c) in f.terms() {
        let mut key: Key = Vec::new();
        let mut rest = m.0.clone();
        for (v, e) in m.0.iter().enumerate() {
            if *e > 0 {
                if let Some(k) = sensor_key(state, v) {
                    key.push((format!("{k:?}"), *e));
                    rest[v] = 0;
                }
            }
        }
        key.sort();
        let term = QPoly::monomial(Monomial(rest), c.clone());
        let slot = out.entry(key).or_insert_with(|| QPoly::zero(n));
        *slot = slot.add(&term);
    }
    out.retain(|_, c| !c.is_zero());
    Some(out)
}

/// The system "`unknown`'s sensor equation at p is a non-zero multiple of
/// `fixed`'s at q" (q: values of `fixed`'s variables), with `unknown`'s H
/// and assumptions. `None` when either state has several sensor
/// equations or `unknown` assumes something of the sensors.
pub fn proportional_system(
    unknown: &StateModel,
    fixed: &StateModel,
    q: &[Q],
) -> Option<IdentitySystem> {
    if unknown
        .assumptions
        .iter()
        .any(|a| a.poly.vars().iter().any(|&v| !is_param_side(unknown, v)))
    {
        return None;
    }
    let ca = coefficients(unknown)?;
    let cb: BTreeMap<Key, Q> = coefficients(fixed)?
        .into_iter()
        .map(|(key, c)| (key, c.eval(q)))
        .filter(|(_, c)| !c.is_zero())
        .collect();
    let (key0, c0) = cb.iter().next()?;
    let unknowns = unknown_vars(unknown);
    let k = unknowns.len();
    // The parameter side of `unknown`'s ring into the unknowns.
    let keep: Vec<Option<usize>> = (0..unknown.nvars())
        .map(|v| unknowns.iter().position(|&w| w == v))
        .collect();
    let values: Vec<Option<QPoly>> = keep
        .iter()
        .map(|slot| match slot {
            Some(_) => None,
            None => Some(QPoly::zero(k)),
        })
        .collect();
    let small = |p: &QPoly| p.substitute(&values, &keep, k);
    let a0 = ca.get(key0).map_or_else(|| QPoly::zero(k), &small);
    let mut equations: Vec<QPoly> = Vec::new();
    let keys: std::collections::BTreeSet<&Key> = ca.keys().chain(cb.keys()).collect();
    for key in keys {
        let a = ca.get(key).map_or_else(|| QPoly::zero(k), &small);
        let b = cb.get(key).cloned().unwrap_or_else(Q::zero);
        let e = a.scale(c0).sub(&a0.scale(&b));
        if !e.is_zero() {
            equations.push(e.primitive());
        }
    }
    equations.extend(param_equations(unknown).iter().map(&small));
    let mut nonzero: Vec<QPoly> = Vec::new();
    let mut positive: Vec<QPoly> = Vec::new();
    let mut plain_nonzero: Vec<QPoly> = Vec::new();
    for a in &unknown.assumptions {
        let p = small(&a.poly);
        match a.relation {
            Relation::NonZero => {
                plain_nonzero.push(p.clone());
                push_nonzero(&mut nonzero, p);
            }
            Relation::Positive | Relation::Negative => {
                let p = if a.relation == Relation::Negative {
                    p.neg()
                } else {
                    p
                };
                if !p.is_constant() {
                    positive.push(p);
                }
            }
        }
    }
    // λ ≠ 0.
    push_nonzero(&mut nonzero, a0);
    let n = k + nonzero.len();
    let map: Vec<usize> = (0..k).collect();
    let lift = |p: &QPoly| p.rename_vars(&map, n);
    let mut names: Vec<String> = unknowns
        .iter()
        .map(|&v| unknown.vars[v].name.clone())
        .collect();
    names.extend((1..=nonzero.len()).map(|i| format!("z{i}")));
    let coefficient_count = equations.len();
    Some(IdentitySystem {
        unknowns,
        names,
        equations: equations.iter().map(&lift).collect(),
        nonzero: nonzero.iter().map(&lift).collect(),
        positive: positive.iter().map(&lift).collect(),
        notes: Vec::new(),
        coefficient_count,
        input_conditions: Vec::new(),
        plain_nonzero: plain_nonzero.iter().map(&lift).collect(),
        parameters: 0,
    })
}
