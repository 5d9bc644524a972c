//! The output jets of an implicit output at a point (u0, y0) of its
//! output surface: the derivatives of y with respect to the inputs, by
//! implicit differentiation of the sensor equations, through a given order.

use crate::algebra::QPoly;
use crate::model::{Model, StateModel, VarKind};
use num_traits::Zero;
use std::collections::HashMap;

use crate::algebra::Q;
use crate::analysis::system::surface::{sensor_equations, solve_linear};

/// The jet ring: the state's variables, then y_{o,α} for 1 <= |α| <= order.
pub(crate) struct Jets {
    pub(crate) n: usize,
    pub(crate) total: usize,
    /// (output var index, α) -> ring index; α = 0 is the output variable.
    pub(crate) index: HashMap<(usize, Vec<u32>), usize>,
    pub(crate) alphas: Vec<Vec<u32>>,
}

pub(crate) fn multi_indices(n_inputs: usize, order: u32) -> Vec<Vec<u32>> {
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
        // In no polynomial: its cosine and sine are outputs of their own.
        VarKind::Param(_) | VarKind::Angle { .. } => None,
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
pub(crate) struct Derived {
    pub(crate) jets: Jets,
    pub(crate) outs: Vec<usize>,
    pub(crate) fs: Vec<QPoly>,
    pub(crate) derived: HashMap<Vec<u32>, Vec<QPoly>>,
}

pub(crate) fn derive_all(model: &Model, state: &StateModel, order: u32) -> Option<Derived> {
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

pub(crate) fn jet_values(
    state: &StateModel,
    d: &Derived,
    q: &[Q],
    point: &[Q],
) -> Option<Vec<Option<Q>>> {
    let n = state.nvars();
    let (jets, outs, derived) = (&d.jets, &d.outs, &d.derived);
    let total = jets.total;
    let mut values: Vec<Option<Q>> = vec![None; total];
    for v in 0..n {
        values[v] = Some(if state.is_param_side(v) {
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
