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
use crate::analysis::system::generic::{
    find_point, is_input_side, is_param_side, param_equations, Conditions, Rng,
};
use crate::analysis::system::identity::{push_nonzero, push_sign, unknown_vars, IdentitySystem};
use crate::model::{EquationKind, Model, StateModel, VarKind};
use crate::syntax::ast::Relation;
use num_traits::{One, Zero};
use std::collections::HashMap;

use crate::algebra::Q;

/// The jet ring: the state's variables, then y_{o,α} for 1 <= |α| <= order.
struct Jets {
    n: usize,
    total: usize,
    /// (output var index, α) -> ring index; α = 0 is the output variable.
    index: HashMap<(usize, Vec<u32>), usize>,
    alphas: Vec<Vec<u32>>,
}

fn multi_indices(n_inputs: usize, order: u32) -> Vec<Vec<u32>> {
    let mut out = vec![vec![0; n_inputs]];
    let mut frontier = out.clone();
    for _ in 0..order {
        let mut next = Vec::new();
        for a in &frontier {
            for j in 0..n_inputs {
                let mut b = a.clone();
                b[j] += 1;
                if !next.contains(&b) {
                    next.push(b);
                }
            }
        }
        out.extend(next.iter().cloned());
        frontier = next;
    }
    out
}

impl Jets {
    fn new(state: &StateModel, outputs: &[usize], n_inputs: usize, order: u32) -> Jets {
        let n = state.nvars();
        let alphas = multi_indices(n_inputs, order);
        let mut index = HashMap::new();
        let mut total = n;
        for &y in outputs {
            for a in &alphas {
                if a.iter().all(|&x| x == 0) {
                    index.insert((y, a.clone()), y);
                } else {
                    index.insert((y, a.clone()), total);
                    total += 1;
                }
            }
        }
        Jets {
            n,
            total,
            index,
            alphas,
        }
    }

    /// The total derivative d/du_j (through trig and the output jets).
    fn derive(&self, state: &StateModel, f: &QPoly, input_var: usize) -> QPoly {
        let total = self.total;
        let mut acc = f.derivative(input_var);
        for (v, var) in state.vars.iter().enumerate() {
            match var.kind {
                VarKind::Cos(j) if j == input_var && f.uses_var(v) => {
                    if let Some(s) = state.var_index(&VarKind::Sin(j)) {
                        acc = acc.sub(&f.derivative(v).mul(&QPoly::q_var(total, s)));
                    }
                }
                VarKind::Sin(j) if j == input_var && f.uses_var(v) => {
                    if let Some(c) = state.var_index(&VarKind::Cos(j)) {
                        acc = acc.add(&f.derivative(v).mul(&QPoly::q_var(total, c)));
                    }
                }
                _ => {}
            }
        }
        let k = match state.vars[input_var].kind {
            VarKind::Input(k) => k,
            _ => unreachable!("an input variable"),
        };
        for ((y, a), &idx) in &self.index {
            if !f.uses_var(idx) {
                continue;
            }
            let mut b = a.clone();
            b[k] += 1;
            let Some(&next) = self.index.get(&(*y, b)) else {
                continue;
            };
            acc = acc.add(&f.derivative(idx).mul(&QPoly::q_var(total, next)));
        }
        let _ = self.n;
        acc
    }
}

/// Names a sensor-side variable independently of the state's indexing:
/// an input or output (`Plain`), or the cos / sin of one.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum SensorKey {
    Plain(VarKind),
    Cos(VarKind),
    Sin(VarKind),
}

/// The key of variable `v` when it is an input, an output or their trig.
pub fn sensor_key(state: &StateModel, v: usize) -> Option<SensorKey> {
    let plain = |w: usize| match state.vars[w].kind {
        VarKind::Input(_) | VarKind::Output(_) => Some(state.vars[w].kind.clone()),
        _ => None,
    };
    match state.vars[v].kind {
        VarKind::Input(_) | VarKind::Output(_) => {
            Some(SensorKey::Plain(state.vars[v].kind.clone()))
        }
        VarKind::Cos(w) => plain(w).map(SensorKey::Cos),
        VarKind::Sin(w) => plain(w).map(SensorKey::Sin),
        VarKind::Param(_) => None,
    }
}

/// A state's output near a point (u0, y0): the sensor values there and the
/// derivatives y_{j,α} (1 <= |α| <= order) of every output j, keyed by the
/// model's names, so that another state can be asked to match them.
#[derive(Clone, Debug)]
pub struct JetPoint {
    pub sensors: HashMap<SensorKey, Q>,
    pub jets: HashMap<(usize, Vec<u32>), Q>,
}

/// The equations D^α F for every |α| <= order, in the jet ring.
struct Derived {
    jets: Jets,
    outs: Vec<usize>,
    fs: Vec<QPoly>,
    derived: HashMap<Vec<u32>, Vec<QPoly>>,
}

fn derive_all(model: &Model, state: &StateModel, order: u32) -> Option<Derived> {
    let n = state.nvars();
    let ni = model.inputs.len();
    let outs: Vec<usize> = (0..model.outputs.len())
        .map(|j| state.var_index(&VarKind::Output(j)))
        .collect::<Option<_>>()?;
    let inputs: Vec<Option<usize>> = (0..ni)
        .map(|i| state.var_index(&VarKind::Input(i)))
        .collect();
    let jets = Jets::new(state, &outs, ni, order);
    let total = jets.total;
    let lift = |p: &QPoly| p.rename_vars(&(0..n).collect::<Vec<_>>(), total);
    let fs: Vec<QPoly> = sensor_equations(state).iter().map(lift).collect();
    // D^α F for every α, built from a parent by one derivative.
    let mut derived: HashMap<Vec<u32>, Vec<QPoly>> = HashMap::new();
    for a in &jets.alphas {
        let polys = match a.iter().position(|&x| x > 0) {
            None => fs.clone(),
            Some(j) => {
                let mut parent = a.clone();
                parent[j] -= 1;
                // `jets.alphas` lists parents before children (by degree).
                match (inputs.get(j).copied().flatten(), derived.get(&parent)) {
                    (Some(u), Some(parent)) => {
                        parent.iter().map(|f| jets.derive(state, f, u)).collect()
                    }
                    // An input absent from this state: derivatives vanish.
                    _ => vec![QPoly::zero(total); fs.len()],
                }
            }
        };
        derived.insert(a.clone(), polys);
    }
    Some(Derived {
        jets,
        outs,
        fs,
        derived,
    })
}

/// The jets of the output of the state at parameter values `q` (its
/// parameter-side entries) through (u0, y0) (the other entries of `point`),
/// solved order by order from J y_α = -(lower terms). `None` when ∂F/∂y is
/// singular there.
pub fn jet_point(
    model: &Model,
    state: &StateModel,
    q: &[Q],
    point: &[Q],
    order: u32,
) -> Option<JetPoint> {
    let d = derive_all(model, state, order)?;
    let values = jet_values(state, &d, q, point)?;
    let n = state.nvars();
    let mut sensors = HashMap::new();
    for (v, x) in values.iter().enumerate().take(n) {
        if let (Some(key), Some(x)) = (sensor_key(state, v), x) {
            sensors.insert(key, x.clone());
        }
    }
    let mut jets = HashMap::new();
    for (j, &y) in d.outs.iter().enumerate() {
        for a in &d.jets.alphas {
            if a.iter().any(|&x| x > 0) {
                jets.insert(
                    (j, a.clone()),
                    values[d.jets.index[&(y, a.clone())]].clone()?,
                );
            }
        }
    }
    Some(JetPoint { sensors, jets })
}

fn jet_values(state: &StateModel, d: &Derived, q: &[Q], point: &[Q]) -> Option<Vec<Option<Q>>> {
    let n = state.nvars();
    let (jets, outs, derived) = (&d.jets, &d.outs, &d.derived);
    let total = jets.total;
    let mut values: Vec<Option<Q>> = vec![None; total];
    for v in 0..n {
        values[v] = Some(if is_param_side(state, v) {
            q[v].clone()
        } else {
            point[v].clone()
        });
    }
    for a in &jets.alphas {
        if a.iter().all(|&x| x == 0) {
            continue;
        }
        let unknown: Vec<usize> = outs.iter().map(|&y| jets.index[&(y, a.clone())]).collect();
        // Each D^α F_k is linear in the unknown jets: coefficients and rest.
        let mut mat: Vec<Vec<Q>> = Vec::new();
        let mut rhs: Vec<Q> = Vec::new();
        for f in &derived[a] {
            let mut row = vec![Q::zero(); unknown.len()];
            let mut rest = Q::zero();
            for (m, c) in f.terms() {
                let mut t = c.clone();
                let mut which = None;
                for (v, &e) in m.0.iter().enumerate() {
                    if e == 0 {
                        continue;
                    }
                    if let Some(pos) = unknown.iter().position(|&u| u == v) {
                        which = Some(pos);
                        continue;
                    }
                    t *= num_traits::pow(values[v].clone()?, e as usize);
                }
                match which {
                    Some(pos) => row[pos] += t,
                    None => rest += t,
                }
            }
            mat.push(row);
            rhs.push(-rest);
        }
        let sol = solve_linear(mat, rhs, unknown.len())?;
        for (u, s) in unknown.iter().zip(sol) {
            values[*u] = Some(s);
        }
    }
    Some(values)
}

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
    let k = unknown_vars(state).len();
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
    let unknowns = unknown_vars(state);
    let k = unknowns.len();
    let subst = |f: &QPoly| -> QPoly {
        let mut vals: Vec<Option<QPoly>> = vec![None; total];
        let mut keep: Vec<Option<usize>> = vec![None; total];
        for v in 0..total {
            if let Some(i) = unknowns.iter().position(|&w| w == v) {
                keep[v] = Some(i);
            } else if v < n && is_param_side(state, v) {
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
    for h in param_equations(state) {
        let p = subst(&lift(&h));
        if !p.is_zero() && !equations.contains(&p) {
            equations.push(p);
        }
    }
    let mut nonzero: Vec<QPoly> = Vec::new();
    let mut positive: Vec<QPoly> = Vec::new();
    for a in &state.assumptions {
        let p = subst(&lift(&a.poly));
        let param_only = a.poly.vars().iter().all(|&v| is_param_side(state, v));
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
        unknowns,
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
    let ku = unknown_vars(unknown).len();
    let fixed_unknowns = unknown_vars(fixed);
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
    constraints.extend(param_equations(fixed).iter().map(|h| on_fixed(&lift(h))));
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

/// The state's sensor equations F, each once: a constraint written twice
/// (or a multiple of another) adds no information, and a square ∂F/∂y
/// keeps the jets' linear systems square.
fn sensor_equations(state: &StateModel) -> Vec<QPoly> {
    let mut seen: Vec<QPoly> = Vec::new();
    let mut out = Vec::new();
    for e in state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Sensor)
    {
        let key = e.poly.primitive();
        if !seen.contains(&key) {
            seen.push(key);
            out.push(e.poly.clone());
        }
    }
    out
}

/// A polynomial that vanishes exactly at the real points where the
/// Jacobian `a` (one row per equation, one column per output) has rank
/// below its column count: the determinant when `a` is square, else the
/// sum of the squares of its maximal minors (more equations than outputs,
/// e.g. `y^2 = a*x` beside `y^2 = 2*a*x`). Zero when there are fewer rows
/// than columns (lowering rejects such states as `output-not-determined`).
fn full_rank_condition(a: &[Vec<QPoly>], n: usize) -> QPoly {
    let cols = a.first().map_or(0, Vec::len);
    if a.len() == cols {
        return determinant(a, n);
    }
    if a.len() < cols || a.iter().any(|r| r.len() != cols) {
        return QPoly::zero(n);
    }
    let mut acc = QPoly::zero(n);
    for rows in subsets(a.len(), cols) {
        let minor: Vec<Vec<QPoly>> = rows.iter().map(|&r| a[r].clone()).collect();
        let d = determinant(&minor, n);
        acc = acc.add(&d.mul(&d));
    }
    acc
}

/// The `k`-element subsets of `0..n`, each increasing.
fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut pick: Vec<usize> = (0..k).collect();
    if k > n {
        return out;
    }
    loop {
        out.push(pick.clone());
        // The last position that can still move right.
        let Some(i) = (0..k).rev().find(|&i| pick[i] < n - k + i) else {
            return out;
        };
        pick[i] += 1;
        for j in i + 1..k {
            pick[j] = pick[j - 1] + 1;
        }
    }
}

/// The determinant of a square matrix (the caller checks the shape).
fn determinant(a: &[Vec<QPoly>], n: usize) -> QPoly {
    match a.len() {
        0 => QPoly::from_i64(n, 1),
        1 => a[0][0].clone(),
        m => {
            let mut acc = QPoly::zero(n);
            for j in 0..m {
                let minor: Vec<Vec<QPoly>> = a[1..]
                    .iter()
                    .map(|r| {
                        r.iter()
                            .enumerate()
                            .filter(|(c, _)| *c != j)
                            .map(|(_, p)| p.clone())
                            .collect()
                    })
                    .collect();
                let t = a[0][j].mul(&determinant(&minor, n));
                acc = if j % 2 == 0 { acc.add(&t) } else { acc.sub(&t) };
            }
            acc
        }
    }
}

/// Solves a linear system over Q with at least as many equations as
/// unknowns (`a` is rows x `width`); `None` when its rank is below the
/// number of unknowns or the extra equations are inconsistent.
fn solve_linear(mut a: Vec<Vec<Q>>, mut b: Vec<Q>, width: usize) -> Option<Vec<Q>> {
    let rows = b.len();
    if a.len() != rows || rows < width || a.iter().any(|r| r.len() != width) {
        return None;
    }
    for col in 0..width {
        let piv = (col..rows).find(|&r| !a[r][col].is_zero())?;
        a.swap(col, piv);
        b.swap(col, piv);
        let inv = Q::one() / &a[col][col];
        for r in 0..rows {
            if r == col || a[r][col].is_zero() {
                continue;
            }
            let f = &a[r][col] * &inv;
            let pivot_row = a[col].clone();
            for (x, y) in a[r].iter_mut().zip(&pivot_row).skip(col) {
                *x -= &f * y;
            }
            let t = &f * &b[col];
            b[r] -= t;
        }
    }
    // Rows past the pivots are all zero now: their right sides must be too.
    if b[width..].iter().any(|x| !x.is_zero()) {
        return None;
    }
    Some((0..width).map(|i| &b[i] / &a[i][i]).collect())
}

/// A generic point (q, u0, y0) of the state drawn jointly: H(q) = 0,
/// F(q, u0, y0) = 0, the assumptions hold and ∂F/∂y is non-singular. One
/// vector indexed by the state's variables.
pub fn surface_point(model: &Model, state: &StateModel, rng: &mut Rng) -> Option<Vec<Q>> {
    let n = state.nvars();
    let outs: Vec<usize> = (0..model.outputs.len())
        .filter_map(|j| state.var_index(&VarKind::Output(j)))
        .collect();
    let unknown: Vec<bool> = (0..n)
        .map(|v| is_param_side(state, v) || is_input_side(state, v) || outs.contains(&v))
        .collect();
    let fixed: Vec<Option<Q>> = (0..n)
        .map(|v| if unknown[v] { None } else { Some(Q::zero()) })
        .collect();
    let sensor = sensor_equations(state);
    let jac: Vec<Vec<QPoly>> = sensor
        .iter()
        .map(|f| outs.iter().map(|&y| f.derivative(y)).collect())
        .collect();
    let mut eqs = sensor;
    eqs.extend(param_equations(state));
    for t in &state.trig_identities {
        if !t.vars().iter().all(|&v| is_param_side(state, v)) {
            eqs.push(t.clone());
        }
    }
    let mut conds = Conditions::of_state(state);
    conds.nonzero.push(full_rank_condition(&jac, n));
    find_point(&eqs, &conds, &unknown, &fixed, rng, 40)
}
