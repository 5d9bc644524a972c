//! Identifiability when an output enters the constraints non-linearly:
//! Taylor coefficient equations at a generic point (u0, y0) of the output
//! surface of q, raising the order until the solution count stops
//! shrinking (the verdict is then order-limited, `exact: false`).
//!
//! (u0, y0) is a rational point with F(q, u0, y0) = 0 (found like any
//! generic point), so the derivatives y_α of q's output at u0 are exact
//! rationals: each order solves J y_α = -(lower terms), J = ∂F/∂y. The
//! equations for p are D^α F(p, u0, y0, y_·) = 0 for |α| <= m: p's output
//! passes through the same point with the same derivatives.

use crate::algebra::QPoly;
use crate::analysis::system::identity::{push_nonzero, push_sign, IdentitySystem};
use crate::model::{Model, StateModel};
use crate::syntax::ast::Relation;
use num_traits::{One, Zero};

use crate::algebra::Q;
use crate::analysis::system::jets::{derive_all, jet_values, sensor_key, Derived, JetPoint};
use crate::analysis::system::surface::full_rank_condition;

/// Builds the identity system of order `order` for an implicit state.
/// `q` holds the parameter-side values, `point` the values of the inputs,
/// their trig and the outputs at (u0, y0). `None` when a derivative cannot
/// be solved for (singular ∂F/∂y at the point).
pub fn implicit_system(
    model: &Model,
    state: &StateModel,
    q: &[Q],
    point: &[Q],
    order: u32,
) -> Option<IdentitySystem> {
    let d = derive_all(model, state, order)?;
    let values = jet_values(state, &d, q, point)?;
    system_for(state, &d, &values)
}

/// The system for `state`'s parameters to reproduce the output jets of
/// `target` (another state's, or its own at another point) through order
/// `order`. `None` when `target` lacks a value this state needs.
pub fn jet_system(
    model: &Model,
    state: &StateModel,
    target: &JetPoint,
    order: u32,
) -> Option<IdentitySystem> {
    let d = derive_all(model, state, order)?;
    let n = state.nvars();
    let mut values: Vec<Option<Q>> = vec![None; d.jets.total];
    for (v, slot) in values.iter_mut().enumerate().take(n) {
        if let Some(key) = sensor_key(state, v) {
            *slot = Some(target.sensors.get(&key)?.clone());
        }
    }
    for (j, &y) in d.outs.iter().enumerate() {
        for a in &d.jets.alphas {
            if a.iter().any(|&x| x > 0) {
                values[d.jets.index[&(y, a.clone())]] =
                    Some(target.jets.get(&(j, a.clone()))?.clone());
            }
        }
    }
    system_for(state, &d, &values)
}

/// Every D^α F with the sensor values and jets substituted: equations in
/// the state's unknown parameters.
fn system_for(state: &StateModel, d: &Derived, values: &[Option<Q>]) -> Option<IdentitySystem> {
    let k = state.unknowns().len();
    let value = |v: usize| QPoly::constant(k, values[v].clone().unwrap_or_else(Q::zero));
    Some(assemble(state, d, k, &value))
}

/// The system of `system_for` in a ring of the unknowns followed by
/// `width - k` symbols, the sensor side (sensors, their trig, jets) given
/// by `sensor` in that ring; the z's are inserted after the unknowns.
fn assemble(
    state: &StateModel,
    d: &Derived,
    width: usize,
    sensor: &dyn Fn(usize) -> QPoly,
) -> IdentitySystem {
    let n = state.nvars();
    let total = d.jets.total;
    let (jets, outs, fs, derived) = (&d.jets, &d.outs, &d.fs, &d.derived);
    let lift = |p: &QPoly| p.rename_vars(&(0..n).collect::<Vec<_>>(), total);
    let unknowns = state.unknowns();
    let k = unknowns.len();
    let subst = |f: &QPoly| -> QPoly {
        let mut vals: Vec<Option<QPoly>> = vec![None; total];
        let mut keep: Vec<Option<usize>> = vec![None; total];
        for v in 0..total {
            if let Some(i) = unknowns.iter().position(|&w| w == v) {
                keep[v] = Some(i);
            } else if v < n && state.is_param_side(v) {
                vals[v] = Some(QPoly::zero(width));
            } else {
                vals[v] = Some(sensor(v));
            }
        }
        f.substitute(&vals, &keep, width)
    };
    let mut equations: Vec<QPoly> = Vec::new();
    for a in &jets.alphas {
        for f in &derived[a] {
            let p = subst(f);
            if !p.is_zero() {
                let p = p.primitive();
                if !equations.contains(&p) {
                    equations.push(p);
                }
            }
        }
    }
    let coefficient_count = equations.len();
    for h in state.param_equations() {
        let p = subst(&lift(h));
        if !p.is_zero() && !equations.contains(&p) {
            equations.push(p);
        }
    }
    let mut nonzero: Vec<QPoly> = Vec::new();
    let mut positive: Vec<QPoly> = Vec::new();
    for a in &state.assumptions {
        let p = subst(&lift(&a.poly));
        let param_only = a.poly.vars().iter().all(|&v| state.is_param_side(v));
        match a.relation {
            Relation::Positive | Relation::Negative if param_only => {
                push_sign(&mut nonzero, &mut positive, p, a.relation)
            }
            _ => push_nonzero(&mut nonzero, p),
        }
    }
    // ∂F/∂y at p must not vanish (the output is determined there too).
    let jac: Vec<Vec<QPoly>> = fs
        .iter()
        .map(|f| outs.iter().map(|&y| subst(&f.derivative(y))).collect())
        .collect();
    push_nonzero(&mut nonzero, full_rank_condition(&jac, width));
    let nz = nonzero.len();
    let nn = width + nz;
    let map: Vec<usize> = (0..width).map(|i| if i < k { i } else { i + nz }).collect();
    let up = |p: &QPoly| p.rename_vars(&map, nn);
    let mut names: Vec<String> = unknowns
        .iter()
        .map(|&v| state.vars[v].name.clone())
        .collect();
    for i in 0..nz {
        names.push(format!("z{}", i + 1));
    }
    // The symbols (named by the caller).
    names.extend((k..width).map(|i| format!("t{}", i - k + 1)));
    IdentitySystem {
        unknowns: unknowns.to_vec(),
        names,
        equations: equations.iter().map(up).collect(),
        nonzero: nonzero.iter().map(up).collect(),
        positive: positive.iter().map(up).collect(),
        notes: Vec::new(),
        coefficient_count,
        input_conditions: vec![],
        plain_nonzero: vec![],
        parameters: width - k,
    }
}

/// The sensor-side variables of a state's jet ring (sensors, their trig,
/// output jets), each with a name shared by every state of the model.
fn sensor_side(state: &StateModel, d: &Derived) -> Vec<(usize, String)> {
    let n = state.nvars();
    let mut out = Vec::new();
    for v in 0..d.jets.total {
        if v < n {
            if let Some(key) = sensor_key(state, v) {
                out.push((v, format!("{key:?}")));
            }
        } else if let Some(((y, a), _)) = d.jets.index.iter().find(|(_, &w)| w == v) {
            if let Some(j) = d.outs.iter().position(|o| o == y) {
                out.push((v, format!("jet {j} {a:?}")));
            }
        }
    }
    out
}

/// The family of the jet system of `unknown` against `fixed`'s output
/// over `fixed`'s point: `fixed`'s parameters, the sensors at (u0, y0) and
/// `fixed`'s jets there left symbolic (the ring's last variables, with z'
/// for ∂F/∂y ≠ 0 on `fixed`'s side), constrained by `fixed`'s H, its
/// sensor equation and its own jet equations. Returns the family and its
/// parameters' values at `point` (values of `fixed`'s variables).
pub fn implicit_family(
    model: &Model,
    unknown: &StateModel,
    fixed: &StateModel,
    point: &[Q],
    order: u32,
) -> Option<(IdentitySystem, Vec<Q>)> {
    let du = derive_all(model, unknown, order)?;
    let df = derive_all(model, fixed, order)?;
    let values = jet_values(fixed, &df, point, point)?;
    let ku = unknown.unknowns().len();
    let fixed_unknowns = fixed.unknowns();
    let kf = fixed_unknowns.len();
    // Symbols: fixed's unknowns, the sensor side by name, then z'.
    let side_f = sensor_side(fixed, &df);
    let width = ku + kf + side_f.len() + 1;
    let position = |name: &str| side_f.iter().position(|(_, k)| k == name);
    let side_u: Vec<(usize, usize)> = sensor_side(unknown, &du)
        .into_iter()
        .map(|(v, name)| position(&name).map(|j| (v, ku + kf + j)))
        .collect::<Option<_>>()?;
    let sensor = |v: usize| -> QPoly {
        match side_u.iter().find(|(w, _)| *w == v) {
            Some((_, j)) => QPoly::q_var(width, *j),
            None => QPoly::zero(width),
        }
    };
    let mut family = assemble(unknown, &du, width, &sensor);
    // The fixed side, in the same ring before the z's are inserted.
    let total = df.jets.total;
    let nf = fixed.nvars();
    let symbol = |v: usize| -> Option<usize> {
        if let Some(i) = fixed_unknowns.iter().position(|&w| w == v) {
            return Some(ku + i);
        }
        side_f
            .iter()
            .position(|(w, _)| *w == v)
            .map(|j| ku + kf + j)
    };
    let on_fixed = |f: &QPoly| -> QPoly {
        let mut vals: Vec<Option<QPoly>> = vec![None; total];
        let mut keep: Vec<Option<usize>> = vec![None; total];
        for v in 0..total {
            match symbol(v) {
                Some(j) => keep[v] = Some(j),
                None => vals[v] = Some(QPoly::zero(width)),
            }
        }
        f.substitute(&vals, &keep, width)
    };
    let lift = |p: &QPoly| p.rename_vars(&(0..nf).collect::<Vec<_>>(), total);
    let mut constraints: Vec<QPoly> = Vec::new();
    for a in &df.jets.alphas {
        constraints.extend(df.derived[a].iter().map(&on_fixed));
    }
    constraints.extend(fixed.param_equations().iter().map(|h| on_fixed(&lift(h))));
    let jac: Vec<Vec<QPoly>> = df
        .fs
        .iter()
        .map(|f| {
            df.outs
                .iter()
                .map(|&y| on_fixed(&f.derivative(y)))
                .collect()
        })
        .collect();
    let det = full_rank_condition(&jac, width);
    let zq = QPoly::q_var(width, width - 1);
    constraints.push(zq.mul(&det).sub(&QPoly::from_i64(width, 1)));
    // Into the family's ring: the z's sit between the unknowns and the
    // symbols.
    let nz = family.nonzero.len();
    let map: Vec<usize> = (0..width)
        .map(|i| if i < ku { i } else { i + nz })
        .collect();
    for p in constraints {
        let p = p.rename_vars(&map, width + nz);
        if !p.is_zero() && !family.equations.contains(&p) {
            family.equations.push(p.primitive());
        }
    }
    let names = fixed.var_names();
    let symbols = fixed_unknowns
        .iter()
        .map(|&v| format!("{}_q", names[v]))
        .chain(side_f.iter().map(|(v, _)| {
            if *v < nf {
                format!("{}_0", names[*v])
            } else {
                format!("jet{}", v - nf + 1)
            }
        }))
        .chain(std::iter::once("z_q".to_string()));
    family.names.truncate(ku + nz);
    family.names.extend(symbols);
    let mut at: Vec<Q> = fixed_unknowns.iter().map(|&v| point[v].clone()).collect();
    for (v, _) in &side_f {
        at.push(values[*v].clone()?);
    }
    // det is in the ring before the z's: the unknowns (unused), then the
    // symbols, z' last.
    let mut x = vec![Q::zero(); ku];
    x.extend(at.iter().cloned());
    x.push(Q::zero());
    let det_at = det.eval(&x);
    if det_at.is_zero() {
        return None;
    }
    at.push(Q::one() / det_at);
    Some((family, at))
}
