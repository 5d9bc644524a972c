//! Recognising the non-trivial solutions of S(q) as maps from q: each
//! coordinate equal to ±q_j or 0 (e.g. `p1 -> -p1, p2 -> -p2, p5 -> -p5`).
//! Candidates are checked against the value polynomials of each
//! coordinate, then whole candidate points against the system, exactly.

use super::identifiability::Solved;
use super::report::StateReport;
use super::zero_dim::eval_uni;
use crate::algebra::{Budget, Exceeded};
use crate::model::{StateModel, VarKind};
use num_rational::BigRational;
use num_traits::{Signed, Zero};

type Q = BigRational;

const MAX_CANDIDATES: usize = 20_000;

/// Fills `report.solution_maps` and each parameter's `images`.
pub fn solution_maps(
    state: &StateModel,
    solved: &Solved,
    q: &[Q],
    report: &mut StateReport,
    budget: &Budget,
) -> Result<(), Exceeded> {
    let sys = &solved.system;
    let Some(quotient) = &solved.quotient else {
        return Ok(());
    };
    let k = sys.nunknowns();
    let n = sys.nvars();
    let qv: Vec<Q> = sys.unknowns.iter().map(|&v| q[v].clone()).collect();
    let mut cands: Vec<Vec<Q>> = Vec::with_capacity(k);
    for r in 0..k {
        let mu = quotient.value_polynomial(&crate::algebra::QPoly::q_var(n, r), budget)?;
        let mut c: Vec<Q> = vec![qv[r].clone()];
        for qw in &qv {
            for v in [qw.clone(), -qw.clone()] {
                if !c.contains(&v) {
                    c.push(v);
                }
            }
        }
        if !c.contains(&Q::zero()) {
            c.push(Q::zero());
        }
        c.retain(|v| eval_uni(&mu, v).is_zero());
        cands.push(c);
    }
    let total: usize = cands.iter().map(|c| c.len().max(1)).product();
    if cands.iter().any(|c| c.is_empty()) || total > MAX_CANDIDATES {
        report
            .notes
            .push("the non-trivial solutions are not of the form ±q_j; no map shown".into());
        return Ok(());
    }
    let mut found: Vec<Vec<Q>> = Vec::new();
    let mut idx = vec![0usize; k];
    'enumerate: loop {
        budget.check()?;
        let p: Vec<Q> = (0..k).map(|r| cands[r][idx[r]].clone()).collect();
        if is_solution(solved, &p) && p != qv {
            found.push(p);
        }
        let mut r = 0;
        loop {
            if r == k {
                break 'enumerate;
            }
            idx[r] += 1;
            if idx[r] < cands[r].len() {
                break;
            }
            idx[r] = 0;
            r += 1;
        }
    }
    let expected = report.solutions.unwrap_or(0).saturating_sub(1) as usize;
    if found.len() < expected {
        report.notes.push(format!(
            "{} of {} non-trivial solutions recognised as maps from q",
            found.len(),
            expected
        ));
    }
    for p in &found {
        report
            .solution_maps
            .push(describe_map(state, solved, &qv, p));
        for (i, pr) in report.params.iter_mut().enumerate() {
            pr.images.push(param_image(state, solved, &qv, p, i));
        }
    }
    Ok(())
}

fn is_solution(solved: &Solved, p: &[Q]) -> bool {
    let sys = &solved.system;
    let mut point = p.to_vec();
    for a in &sys.nonzero {
        let mut full = point.clone();
        full.resize(sys.nvars(), Q::zero());
        let v = a.eval(&full);
        if v.is_zero() {
            return false;
        }
        point.push(Q::from_integer(1.into()) / v);
    }
    sys.equations.iter().all(|e| e.eval(&point).is_zero())
        && sys.positive.iter().all(|e| e.eval(&point).is_positive())
}

fn image(names: &[String], qv: &[Q], r: usize, value: &Q) -> String {
    if value == &qv[r] {
        return names[r].clone();
    }
    if value == &-qv[r].clone() {
        return format!("-{}", names[r]);
    }
    for w in 0..qv.len() {
        if value == &qv[w] {
            return names[w].clone();
        }
        if value == &-qv[w].clone() {
            return format!("-{}", names[w]);
        }
    }
    value.to_string()
}

/// The angle map for a (cos, sin) pair, when it is a reflection or a turn.
fn angle_image(name: &str, c0: &Q, s0: &Q, c: &Q, s: &Q) -> Option<String> {
    let (nc, ns) = (-c0.clone(), -s0.clone());
    if c == c0 && s == s0 {
        Some(name.to_string())
    } else if c == c0 && s == &ns {
        Some(format!("-{name}"))
    } else if c == &nc && s == &ns {
        Some(format!("{name} + pi"))
    } else if c == &nc && s == s0 {
        Some(format!("pi - {name}"))
    } else {
        None
    }
}

fn trig_pair(state: &StateModel, solved: &Solved, i: usize) -> Option<(usize, usize)> {
    let v = state.var_index(&VarKind::Param(i))?;
    let sys = &solved.system;
    if sys.ring_index(v).is_some() {
        return None;
    }
    let c = sys.ring_index(state.var_index(&VarKind::Cos(v))?)?;
    let s = sys.ring_index(state.var_index(&VarKind::Sin(v))?)?;
    Some((c, s))
}

fn param_image(state: &StateModel, solved: &Solved, qv: &[Q], p: &[Q], i: usize) -> String {
    let names = &solved.system.names;
    let name = &state.params[i].name;
    if let Some((c, s)) = trig_pair(state, solved, i) {
        return angle_image(name, &qv[c], &qv[s], &p[c], &p[s])
            .unwrap_or_else(|| format!("cos -> {}, sin -> {}", p[c], p[s]));
    }
    match state
        .var_index(&VarKind::Param(i))
        .and_then(|v| solved.system.ring_index(v))
    {
        Some(r) => image(names, qv, r, &p[r]),
        None => name.clone(),
    }
}

fn describe_map(state: &StateModel, solved: &Solved, qv: &[Q], p: &[Q]) -> String {
    let names = &solved.system.names;
    let mut parts = Vec::new();
    let mut done = vec![false; qv.len()];
    for i in 0..state.params.len() {
        if let Some((c, s)) = trig_pair(state, solved, i) {
            done[c] = true;
            done[s] = true;
            if p[c] != qv[c] || p[s] != qv[s] {
                parts.push(format!(
                    "{} -> {}",
                    state.params[i].name,
                    param_image(state, solved, qv, p, i)
                ));
            }
        }
    }
    for r in 0..qv.len() {
        if !done[r] && p[r] != qv[r] {
            parts.push(format!("{} -> {}", names[r], image(names, qv, r, &p[r])));
        }
    }
    parts.join(", ")
}
