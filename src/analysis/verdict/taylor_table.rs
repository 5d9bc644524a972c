//! The Taylor table of a report: the coefficients through the order that
//! decided, and which of them were decisive. For explicit outputs the
//! verdict comes from the identity in the inputs; the table explains it:
//! the lowest order m >= min_order at which the coefficient equations
//! a_α(p, u0) = a_α(q, u0), |α| <= m, already give the same solution set.

use crate::algebra::ratfunc::RatFunc;
use crate::algebra::{Budget, Exceeded, QPoly};
use crate::analysis::form::io_form::IoForm;
use crate::analysis::form::taylor::{
    angle_coefficients, state_min_order, taylor_coefficients_within, Coefficient,
};
use crate::analysis::note::Note;
use crate::analysis::report::{TaylorCoefficient, TaylorTable};
use crate::analysis::system::identity::{push_nonzero, IdentitySystem};
use crate::analysis::system::solved::{Decision, Solved};
use crate::analysis::system::variables::{input_key, InputKey};
use crate::model::{Model, StateModel};
use num_traits::Zero;
use std::collections::HashMap;

use crate::algebra::Q;

/// How many orders beyond `min_order` the table looks for the verdict.
const EXTRA_ORDERS: u32 = 3;

/// The input point u0 keyed by input, the same for every state of a file.
pub fn input_values(state: &StateModel, u: &[Option<Q>]) -> HashMap<InputKey, Q> {
    let mut out = HashMap::new();
    for (v, x) in u.iter().enumerate().take(state.nvars()) {
        if let (Some(k), Some(x)) = (input_key(state, v), x) {
            out.insert(k, x.clone());
        }
    }
    out
}

/// Polynomials of the coefficient `r` for the unknown side: inputs at u0,
/// parameters kept as the system's first variables.
pub fn at_u0_unknown(
    state: &StateModel,
    p: &QPoly,
    sys: &IdentitySystem,
    u0: &HashMap<InputKey, Q>,
) -> QPoly {
    let n = sys.nvars();
    let mut values: Vec<Option<QPoly>> = vec![None; state.nvars()];
    let mut keep: Vec<Option<usize>> = vec![None; state.nvars()];
    for v in 0..state.nvars() {
        if let Some(r) = sys.ring_index(v) {
            keep[v] = Some(r);
        } else {
            let x = input_key(state, v)
                .and_then(|k| u0.get(&k).cloned())
                .unwrap_or_else(Q::zero);
            values[v] = Some(QPoly::constant(n, x));
        }
    }
    p.substitute(&values, &keep, n)
}

/// The value of a coefficient at the fixed point q (parameter side) and u0.
pub fn at_point(state: &StateModel, r: &RatFunc, q: &[Q], u0: &HashMap<InputKey, Q>) -> Option<Q> {
    let point: Vec<Q> = (0..state.nvars())
        .map(|v| {
            if state.is_param_side(v) {
                q[v].clone()
            } else {
                input_key(state, v)
                    .and_then(|k| u0.get(&k).cloned())
                    .unwrap_or_else(Q::zero)
            }
        })
        .collect();
    let d = r.den().eval(&point);
    if d.is_zero() {
        return None;
    }
    Some(r.num().eval(&point) / d)
}

/// The system a_α(p, u0) = value_α for the given coefficients, with the
/// conditions of `base` and each coefficient's denominator non-zero.
pub fn coefficient_system(
    state: &StateModel,
    coeffs: &[(&Coefficient, Q)],
    base: &IdentitySystem,
    u0: &HashMap<InputKey, Q>,
    with_h: bool,
) -> IdentitySystem {
    let k = base.nunknowns();
    // Work in the unknowns only, then add z variables for every condition.
    let small = IdentitySystem {
        names: base.names[..k].to_vec(),
        ..base.clone()
    };
    let mut equations: Vec<QPoly> = Vec::new();
    let mut nonzero: Vec<QPoly> = base.nonzero.iter().map(|p| to_unknowns(p, k)).collect();
    for (c, value) in coeffs {
        let num = at_u0_unknown(state, c.value.num(), &small, u0);
        let den = at_u0_unknown(state, c.value.den(), &small, u0);
        let e = num.sub(&den.scale(value));
        if !e.is_zero() {
            let e = e.primitive();
            if !equations.contains(&e) {
                equations.push(e);
            }
        }
        push_nonzero(&mut nonzero, den);
    }
    let coefficient_count = equations.len();
    if with_h {
        for h in &base.equations[base.coefficient_count..] {
            equations.push(to_unknowns(h, k));
        }
    }
    let n = k + nonzero.len();
    let up = |p: &QPoly| p.rename_vars(&(0..k).collect::<Vec<_>>(), n);
    let mut names = base.names[..k].to_vec();
    for i in 0..nonzero.len() {
        names.push(format!("z{}", i + 1));
    }
    IdentitySystem {
        unknowns: base.unknowns.clone(),
        names,
        equations: equations.iter().map(up).collect(),
        nonzero: nonzero.iter().map(up).collect(),
        positive: base
            .positive
            .iter()
            .map(|p| up(&to_unknowns(p, k)))
            .collect(),
        notes: Vec::new(),
        coefficient_count,
        input_conditions: vec![],
        plain_nonzero: vec![],
        parameters: 0,
    }
}

/// A polynomial of the solve ring that only uses the first `k` variables
/// (the unknowns), moved into a ring of `k` variables.
pub fn to_unknowns(p: &QPoly, k: usize) -> QPoly {
    let map: Vec<usize> = (0..p.nvars()).map(|v| v.min(k.saturating_sub(1))).collect();
    p.rename_vars(&map, k.max(1))
}

/// The decisive coefficients of a table with their values at the generic
/// point, for the explanation of the state (`present::explain_state`).
pub struct Decisive {
    pub coefficients: Vec<(Coefficient, Q)>,
    pub u0: HashMap<InputKey, Q>,
}

/// The Taylor table for a decided explicit state, and its decisive
/// coefficients where the identity's count was found from them exactly.
pub fn taylor_table(
    model: &Model,
    state: &StateModel,
    form: &IoForm,
    decision: &Decision,
    budget: &Budget,
) -> Result<(TaylorTable, Vec<Note>, Option<Decisive>), Exceeded> {
    let mut notes = Vec::new();
    let mut table = TaylorTable {
        inputs: model.inputs.clone(),
        outputs: model.outputs.clone(),
        ..TaylorTable::default()
    };
    let Some(solved) = &decision.solved else {
        return Ok((table, notes, None));
    };
    let sys = &solved.system;
    let m0 = state_min_order(model, state);
    table.min_order = m0;
    let Some(q) = &decision.q else {
        return Ok((table, notes, None));
    };
    if let Some(m) = decision.order_used {
        // Order-limited verdicts: the orders used are the decisive ones.
        let coeffs = taylor_coefficients_within(model, state, form, m, budget)?;
        table.order_used = m;
        table.coefficients = render(model, &coeffs, m);
        // An angle's own coefficients say what its cosine's and sine's did.
        for mut c in angle_coefficients(model, state, form, m, budget)? {
            c.decisive = true;
            table.coefficients.push(c);
        }
        return Ok((table, notes, None));
    }
    let u0 = input_values(state, &decision.u_star);
    let target = (solved.dim, solved.count_real(budget)?);
    let top = m0 + EXTRA_ORDERS;
    // Order by order: the coefficients of higher orders cost the most and
    // are rarely needed, so they are only computed when m0 does not decide.
    let mut decided = None;
    let mut coeffs = Vec::new();
    for m in m0..=top {
        budget.check()?;
        coeffs = taylor_coefficients_within(model, state, form, m, budget)?;
        let mut valued: Vec<(&Coefficient, Q)> = Vec::new();
        for c in &coeffs {
            // Thousands of coefficients of thousands of variables each.
            budget.check()?;
            match at_point(state, &c.value, q, &u0) {
                Some(v) => valued.push((c, v)),
                None => {
                    notes.push(Note::text(
                        "a Taylor coefficient is undefined at the generic point",
                    ));
                    return Ok((table, notes, None));
                }
            }
        }
        let cs = coefficient_system(state, &valued, sys, &u0, true);
        let s = Solved::solve(cs, budget)?;
        if (s.dim, s.count_real(budget)?) == target {
            decided = Some(m);
            break;
        }
    }
    match decided {
        Some(m) => {
            table.order_used = m;
            table.coefficients = render(model, &coeffs, m);
            let valued = valued_through(state, &coeffs, m, q, &u0);
            let keep = match decisive_subset(state, &valued, sys, &u0, target, budget) {
                Ok(keep) => keep,
                Err(e) => {
                    // Every coefficient through m is sufficient; which of
                    // them could go was not found within the budget.
                    notes.push(Note::Stopped {
                        part: crate::analysis::note::Part::TaylorTable,
                        limit: e,
                    });
                    (0..valued.len()).collect()
                }
            };
            mark_decisive(model, &mut table.coefficients, &valued, &keep);
            let coefficients = keep
                .iter()
                .map(|&k| (valued[k].0.clone(), valued[k].1.clone()))
                .collect();
            return Ok((table, notes, Some(Decisive { coefficients, u0 })));
        }
        None => {
            table.order_used = top;
            table.coefficients = render(model, &coeffs, top)
                .into_iter()
                .map(|mut c| {
                    c.decisive = false;
                    c
                })
                .collect();
            notes.push(Note::text(format!(
                "the Taylor coefficients through order {top} do not yet give the exact verdict (found from the identity in the inputs)"
            )));
        }
    }
    Ok((table, notes, None))
}

/// The coefficients through order `upto` with their values at (q, u0).
fn valued_through<'a>(
    state: &StateModel,
    coeffs: &'a [Coefficient],
    upto: u32,
    q: &[Q],
    u0: &HashMap<InputKey, Q>,
) -> Vec<(&'a Coefficient, Q)> {
    coeffs
        .iter()
        .filter(|c| c.index.iter().sum::<u32>() <= upto)
        .filter_map(|c| Some((c, at_point(state, &c.value, q, u0)?)))
        .collect()
}

/// The coefficients (positions in `valued`) whose equations, with H and
/// the conditions, are needed for `target` (the dimension and real count
/// of all of them). A coefficient whose equation is trivial (`a21 = 0` at
/// p and q alike: the value does not depend on the parameters, so its
/// denominator is a constant too) adds nothing to the system and is never
/// needed. For a finite count, the others are dropped in turn, highest
/// order first, and stay dropped when the exact real count is unchanged:
/// a smaller system has at least the solutions of a larger one, so an
/// unchanged finite count is an unchanged real solution set, and the set
/// left is inclusion-minimal. A positive dimension alone does not pin the
/// solution set down, so there only the trivial ones are left out.
pub fn decisive_subset(
    state: &StateModel,
    valued: &[(&Coefficient, Q)],
    sys: &IdentitySystem,
    u0: &HashMap<InputKey, Q>,
    target: (Option<usize>, Option<u64>),
    budget: &Budget,
) -> Result<Vec<usize>, Exceeded> {
    let mut keep: Vec<usize> = (0..valued.len())
        .filter(|&i| {
            coefficient_system(state, &valued[i..=i], sys, u0, false).coefficient_count > 0
        })
        .collect();
    if target.0 != Some(0) || target.1.is_none() {
        return Ok(keep);
    }
    for i in (0..valued.len()).rev() {
        let Some(at) = keep.iter().position(|&k| k == i) else {
            continue;
        };
        budget.check()?;
        let mut fewer = keep.clone();
        fewer.remove(at);
        if same_solutions(state, valued, &fewer, sys, u0, target, budget)? {
            keep = fewer;
        }
    }
    Ok(keep)
}

/// Whether the coefficients at `chosen` (positions in `valued`) with H give
/// `target`.
fn same_solutions(
    state: &StateModel,
    valued: &[(&Coefficient, Q)],
    chosen: &[usize],
    sys: &IdentitySystem,
    u0: &HashMap<InputKey, Q>,
    target: (Option<usize>, Option<u64>),
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let subset: Vec<(&Coefficient, Q)> = chosen.iter().map(|&i| valued[i].clone()).collect();
    let cs = coefficient_system(state, &subset, sys, u0, true);
    let s = Solved::solve(cs, budget)?;
    Ok((s.dim, s.count_real(budget)?) == target)
}

/// Marks the table's rows of the coefficients at `keep` decisive, the
/// others not.
fn mark_decisive(
    model: &Model,
    rows: &mut [TaylorCoefficient],
    valued: &[(&Coefficient, Q)],
    keep: &[usize],
) {
    for row in rows.iter_mut() {
        row.decisive = keep.iter().any(|&k| {
            let c = valued[k].0;
            c.index == row.index && model.outputs.get(c.output) == Some(&row.output)
        });
    }
}

fn render(model: &Model, coeffs: &[Coefficient], upto: u32) -> Vec<TaylorCoefficient> {
    coeffs
        .iter()
        .filter(|c| c.index.iter().sum::<u32>() <= upto)
        .map(|c| TaylorCoefficient {
            output: model.outputs.get(c.output).cloned().unwrap_or_default(),
            index: c.index.clone(),
            value: c.text.clone(),
            decisive: true,
        })
        .collect()
}

/// The paper's name of a coefficient: `a21` for α = (1, 1) with two inputs
/// (a_nk, α = (n-k, k)), `a[1,0,2]` otherwise; the output is named when
/// there are several.
pub fn coefficient_name(letter: &str, model: &Model, c: &Coefficient) -> String {
    let n: u32 = c.index.iter().sum();
    let base = match c.index.len() {
        2 => format!("{letter}{}{}", n, c.index[1]),
        1 => format!("{letter}{n}"),
        _ => format!(
            "{letter}[{}]",
            c.index
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(",")
        ),
    };
    if model.outputs.len() > 1 {
        format!("{base}({})", model.outputs[c.output])
    } else {
        base
    }
}
