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

use crate::algebra::{Monomial, QPoly};
use crate::analysis::form::trig_form::{
    angle_output_pairs, is_angle_circle, reduce_sin_squares, sensor_pairs,
};
use crate::analysis::system::identity::{push_nonzero, push_sign, IdentitySystem};
use crate::analysis::system::jets::sensor_key;
use crate::model::{EquationKind, StateModel};
use crate::syntax::ast::Relation;
use num_traits::Zero;
use std::collections::BTreeMap;

use crate::algebra::Q;

/// A sensor-side monomial named independently of the state's indexing.
type Key = Vec<(String, u32)>;

/// The state's single sensor equation as coefficients (polynomials in the
/// parameter side) of its sensor-side monomials; `None` when the state
/// has several sensor equations. An angle output's circle is not counted:
/// the equation is taken modulo it (F_A ≡ λ·F_B modulo the circle still
/// gives the same zero set on it), as modulo the inputs' identities.
fn coefficients(state: &StateModel) -> Option<BTreeMap<Key, QPoly>> {
    let mut sensor = state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Sensor && !is_angle_circle(state, &e.poly));
    let f = sensor.next()?;
    if sensor.next().is_some() {
        return None;
    }
    let n = state.nvars();
    let mut pairs = sensor_pairs(state);
    pairs.extend(angle_output_pairs(state));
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

/// Maps a polynomial in the parameter side of `state`'s ring into a ring
/// of `width` variables, its unknowns from `offset` on (other variables
/// to 0).
pub(crate) fn into_ring(
    state: &StateModel,
    width: usize,
    offset: usize,
) -> impl Fn(&QPoly) -> QPoly {
    let unknowns = state.unknowns();
    let keep: Vec<Option<usize>> = (0..state.nvars())
        .map(|v| unknowns.iter().position(|&w| w == v).map(|i| offset + i))
        .collect();
    let values: Vec<Option<QPoly>> = keep
        .iter()
        .map(|slot| slot.is_none().then(|| QPoly::zero(width)))
        .collect();
    move |p: &QPoly| p.substitute(&values, &keep, width)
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
    let k = unknown.unknowns().len();
    let cb: BTreeMap<Key, QPoly> = coefficients(fixed)?
        .into_iter()
        .map(|(key, c)| (key, QPoly::constant(k, c.eval(q))))
        .collect();
    build(unknown, cb, &vec![Q::zero(); k], Vec::new())
}

/// The family of `proportional_system` over `fixed`'s point q: its
/// unknowns left symbolic (the ring's last variables) with H(q). Returns
/// it with the parameters' values at `q`.
pub fn proportional_family(
    unknown: &StateModel,
    fixed: &StateModel,
    q: &[Q],
) -> Option<(IdentitySystem, Vec<Q>)> {
    let ku = unknown.unknowns().len();
    let fixed_unknowns = fixed.unknowns();
    let width = ku + fixed_unknowns.len();
    // The parameter side of `fixed`'s ring into the symbols.
    let on_q = into_ring(fixed, width, ku);
    let cb: BTreeMap<Key, QPoly> = coefficients(fixed)?
        .into_iter()
        .map(|(key, c)| (key, on_q(&c)))
        .collect();
    let h: Vec<QPoly> = fixed.param_equations().iter().map(on_q).collect();
    let values: Vec<Q> = fixed_unknowns.iter().map(|&v| q[v].clone()).collect();
    let mut at = vec![Q::zero(); ku];
    at.extend(values.iter().cloned());
    let mut family = build(unknown, cb, &at, h)?;
    // Name the symbols after `fixed`'s parameters.
    family.names.truncate(family.nvars() - fixed_unknowns.len());
    family.names.extend(
        fixed_unknowns
            .iter()
            .map(|&v| format!("{}_q", fixed.vars[v].name)),
    );
    Some((family, values))
}

/// The system in a ring of `unknown`'s unknowns followed by symbols (the
/// z's are then inserted before the symbols): `cb` are the fixed side's
/// coefficients in that ring, `at` a point of the ring where the
/// reference coefficient must not vanish (q's values on the symbols),
/// `extra` more equations (H(q) for a family).
fn build(
    unknown: &StateModel,
    cb: BTreeMap<Key, QPoly>,
    at: &[Q],
    extra: Vec<QPoly>,
) -> Option<IdentitySystem> {
    let width = at.len();
    if assumes_of_sensors(unknown) {
        return None;
    }
    let ca = coefficients(unknown)?;
    let (key0, c0) = cb.iter().find(|(_, c)| !c.eval(at).is_zero())?;
    // The parameter side of `unknown`'s ring into the unknowns.
    let small = into_ring(unknown, width, 0);
    let zero = QPoly::zero(width);
    let a0 = ca.get(key0).map_or_else(|| zero.clone(), &small);
    let mut equations: Vec<QPoly> = Vec::new();
    let keys: std::collections::BTreeSet<&Key> = ca.keys().chain(cb.keys()).collect();
    for key in keys {
        let a = ca.get(key).map_or_else(|| zero.clone(), &small);
        let b = cb.get(key).unwrap_or(&zero);
        let e = a.mul(c0).sub(&a0.mul(b));
        if !e.is_zero() {
            equations.push(e.primitive());
        }
    }
    // λ ≠ 0.
    Some(assemble(unknown, width, equations, extra, vec![a0]))
}

/// Whether `unknown` assumes a sign of its sensors: that would restrict
/// where outputs are compared, which these systems do not handle. (A
/// `cos(phi) != 0` of a `tan(phi)` removes a closed part of the surface,
/// which no output near a generic point of it sees.)
pub(crate) fn assumes_of_sensors(unknown: &StateModel) -> bool {
    unknown.assumptions.iter().any(|a| {
        a.relation != Relation::NonZero && a.poly.vars().iter().any(|&v| !unknown.is_param_side(v))
    })
}

/// The system from its `equations` in a ring of `width` variables
/// (`unknown`'s unknowns first, then symbols for a family): `unknown`'s H
/// and assumptions added, then the `extra` equations (H(q) for a family)
/// and the `extra_nonzero` conditions.
pub(crate) fn assemble(
    unknown: &StateModel,
    width: usize,
    mut equations: Vec<QPoly>,
    extra: Vec<QPoly>,
    extra_nonzero: Vec<QPoly>,
) -> IdentitySystem {
    let on_sensors =
        |a: &crate::model::Assumption| a.poly.vars().iter().any(|&v| !unknown.is_param_side(v));
    let unknowns = unknown.unknowns();
    let k = unknowns.len();
    let small = into_ring(unknown, width, 0);
    equations.extend(unknown.param_equations().iter().map(&small));
    equations.extend(extra.into_iter().filter(|e| !e.is_zero()));
    let mut nonzero: Vec<QPoly> = Vec::new();
    let mut positive: Vec<QPoly> = Vec::new();
    let mut plain_nonzero: Vec<QPoly> = Vec::new();
    for a in unknown.assumptions.iter().filter(|a| !on_sensors(a)) {
        let p = small(&a.poly);
        match a.relation {
            Relation::NonZero => {
                plain_nonzero.push(p.clone());
                push_nonzero(&mut nonzero, p);
            }
            // As in the Taylor system.
            Relation::Positive | Relation::Negative => {
                push_sign(&mut nonzero, &mut positive, p, a.relation)
            }
        }
    }
    for c in extra_nonzero {
        push_nonzero(&mut nonzero, c);
    }
    let nz = nonzero.len();
    let n = width + nz;
    let map: Vec<usize> = (0..width).map(|i| if i < k { i } else { i + nz }).collect();
    let lift = |p: &QPoly| p.rename_vars(&map, n);
    let mut names: Vec<String> = unknowns
        .iter()
        .map(|&v| unknown.vars[v].name.clone())
        .collect();
    names.extend((1..=nz).map(|i| format!("z{i}")));
    // The fixed side's symbols, if any: q's unknowns.
    names.extend(
        unknowns
            .iter()
            .cycle()
            .take(width - k)
            .map(|&v| format!("{}_q", unknown.vars[v].name)),
    );
    let coefficient_count = equations.len();
    IdentitySystem {
        unknowns: unknowns.to_vec(),
        names,
        equations: equations.iter().map(&lift).collect(),
        nonzero: nonzero.iter().map(&lift).collect(),
        positive: positive.iter().map(&lift).collect(),
        notes: Vec::new(),
        coefficient_count,
        input_conditions: Vec::new(),
        plain_nonzero: plain_nonzero.iter().map(&lift).collect(),
        parameters: width - k,
    }
}
