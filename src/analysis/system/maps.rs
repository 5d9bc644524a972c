//! Recognising the non-trivial solutions of S(q) as maps from q: each
//! coordinate equal to ±q_j or 0 (e.g. `p1 -> -p1, p2 -> -p2, p5 -> -p5`).
//! Candidates are checked against the value polynomials of each
//! coordinate, then whole candidate points against the system, exactly.

use crate::algebra::{Budget, Exceeded};
use crate::analysis::note::{Image, Note};
use crate::analysis::report::StateReport;
use crate::analysis::system::solved::Solved;
use crate::model::{StateModel, VarKind};
use num_traits::{One, Signed, Zero};

use crate::algebra::Q;

const MAX_CANDIDATES: usize = 20_000;

/// Fills `report.solution_maps` and each parameter's `images`.
pub fn solution_maps(
    state: &StateModel,
    solved: &Solved,
    q: &[Q],
    report: &mut StateReport,
    budget: &Budget,
) -> Result<(), Exceeded> {
    let qv = q_values(solved, q);
    let known = all_solutions_exact(solved, &qv, budget)?
        .map(|points| points.into_iter().map(|p| p[..qv.len()].to_vec()).collect());
    let found = match known {
        Some(points) => Some(points),
        None => recognisable_solutions(solved, &qv, budget)?,
    };
    let Some(found) = found else {
        report.notes.push(Note::text(
            "the non-trivial solutions are not of the form ±q_j; no map shown",
        ));
        return Ok(());
    };
    let found: Vec<Vec<Q>> = found
        .into_iter()
        .filter(|p| p != &qv && satisfies_signs(solved, p))
        .collect();
    let expected = report.solutions.unwrap_or(0).saturating_sub(1) as usize;
    if found.len() < expected {
        report.notes.push(Note::text(format!(
            "{} of {} non-trivial solutions recognised as maps from q",
            found.len(),
            expected
        )));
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

/// The generic point's values of the system's unknowns.
pub fn q_values(solved: &Solved, q: &[Q]) -> Vec<Q> {
    solved
        .system
        .unknowns
        .iter()
        .map(|&v| q[v].clone())
        .collect()
}

/// The solutions of the zero-dimensional system (in the unknowns, sign
/// conditions not applied) whose coordinates are each ±q_j or 0, found by
/// filtering candidates with each coordinate's value polynomial and then
/// checking whole points exactly. `None` when some coordinate has no such
/// candidate or there are too many combinations.
pub fn recognisable_solutions(
    solved: &Solved,
    qv: &[Q],
    budget: &Budget,
) -> Result<Option<Vec<Vec<Q>>>, Exceeded> {
    let k = solved.system.nunknowns();
    if qv.len() != k {
        return Ok(None);
    }
    solutions_among(solved, qv, budget)
}

/// The solutions (unknowns only, sign conditions not applied) whose every
/// coordinate is ±v for a value v of `values`, or 0.
pub fn solutions_among(
    solved: &Solved,
    values: &[Q],
    budget: &Budget,
) -> Result<Option<Vec<Vec<Q>>>, Exceeded> {
    let qv = values;
    let sys = &solved.system;
    let Some(quotient) = &solved.quotient else {
        return Ok(None);
    };
    let k = sys.nunknowns();
    let n = sys.nvars();
    let mut cands: Vec<Vec<Q>> = Vec::with_capacity(k);
    for r in 0..k {
        let mu = quotient.value_polynomial(&crate::algebra::QPoly::q_var(n, r), budget)?;
        let mut c: Vec<Q> = Vec::new();
        for qw in qv {
            for v in [qw.clone(), -qw.clone()] {
                if !c.contains(&v) {
                    c.push(v);
                }
            }
        }
        // 0 and ±1 as well: a parameter fixed by the other state's form
        // (c = 1 for a circle seen as an ellipse).
        for v in [Q::zero(), Q::one(), -Q::one()] {
            if !c.contains(&v) {
                c.push(v);
            }
        }
        c.retain(|v| mu.vanishes_at(v));
        cands.push(c);
    }
    let total: usize = cands.iter().map(|c| c.len().max(1)).product();
    if cands.iter().any(|c| c.is_empty()) || total > MAX_CANDIDATES {
        return Ok(None);
    }
    if k == 0 {
        return Ok(Some(
            full_point(solved, &[])
                .map(|_| Vec::new())
                .into_iter()
                .collect(),
        ));
    }
    // Depth-first over the coordinates, checking each equation as soon as
    // its unknowns are all assigned (most combinations die early).
    let checks_at: Vec<Vec<&crate::algebra::QPoly>> = {
        let mut at: Vec<Vec<&crate::algebra::QPoly>> = vec![Vec::new(); k];
        for e in &sys.equations {
            let last = (0..n).rev().find(|&v| e.uses_var(v));
            if let Some(v) = last.filter(|&v| v < k) {
                at[v].push(e);
            }
        }
        at
    };
    let mut found: Vec<Vec<Q>> = Vec::new();
    let mut point = vec![Q::zero(); n];
    let mut idx = vec![0usize; k];
    let mut depth = 0usize;
    loop {
        budget.check()?;
        if idx[depth] == cands[depth].len() {
            // Exhausted this coordinate: back up.
            idx[depth] = 0;
            point[depth] = Q::zero();
            if depth == 0 {
                break;
            }
            depth -= 1;
            idx[depth] += 1;
            continue;
        }
        point[depth] = cands[depth][idx[depth]].clone();
        let fits = checks_at[depth].iter().all(|e| e.vanishes_at(&point));
        if !fits {
            idx[depth] += 1;
        } else if depth + 1 < k {
            depth += 1;
        } else {
            if full_point(solved, &point[..k]).is_some() {
                found.push(point[..k].to_vec());
            }
            idx[depth] += 1;
        }
    }
    Ok(Some(found))
}

/// Every solution of the zero-dimensional system, when all of them are
/// recognisable (see `recognisable_solutions`): as many distinct points as
/// the quotient's dimension means each is simple and none is missed. Each
/// point is given in the full solve ring (non-zero witnesses included).
pub fn all_solutions_exact(
    solved: &Solved,
    qv: &[Q],
    budget: &Budget,
) -> Result<Option<Vec<Vec<Q>>>, Exceeded> {
    if let Some(points) = solved.points.get() {
        return Ok(points.clone());
    }
    let Some(quotient) = &solved.quotient else {
        return Ok(None);
    };
    let points = match recognisable_solutions(solved, qv, budget)? {
        Some(found) if found.len() == quotient.vdim() => {
            found.iter().map(|p| full_point(solved, p)).collect()
        }
        _ => None,
    };
    Ok(solved.points.get_or_init(|| points).clone())
}

/// `p` (values of the unknowns) extended by the non-zero witnesses
/// `z = 1/a(p)`, when it satisfies the system's equations.
pub(crate) fn full_point(solved: &Solved, p: &[Q]) -> Option<Vec<Q>> {
    let sys = &solved.system;
    let mut point = p.to_vec();
    for a in &sys.nonzero {
        let mut full = point.clone();
        full.resize(sys.nvars(), Q::zero());
        let v = a.eval(&full);
        if v.is_zero() {
            return None;
        }
        point.push(Q::from_integer(1.into()) / v);
    }
    sys.equations
        .iter()
        .all(|e| e.vanishes_at(&point))
        .then_some(point)
}

/// Whether a solution (unknowns only, or the full point) satisfies the
/// sign assumptions.
pub fn satisfies_signs(solved: &Solved, p: &[Q]) -> bool {
    match full_point(solved, &p[..solved.system.nunknowns()]) {
        Some(point) => solved
            .system
            .positive
            .iter()
            .all(|e| e.eval(&point).is_positive()),
        None => false,
    }
}

fn image(names: &[String], qv: &[Q], r: usize, value: &Q) -> Image {
    let signed = |w: usize, negative: bool| Image::Signed {
        name: names[w].clone(),
        negative,
    };
    if value == &qv[r] {
        return signed(r, false);
    }
    if value == &-qv[r].clone() {
        return signed(r, true);
    }
    for (w, at_q) in qv.iter().enumerate() {
        if value == at_q {
            return signed(w, false);
        }
        if value == &-at_q.clone() {
            return signed(w, true);
        }
    }
    Image::Value(value.clone())
}

/// The angle map for a (cos, sin) pair, when it is a reflection or a turn.
fn angle_image(name: &str, c0: &Q, s0: &Q, c: &Q, s: &Q) -> Option<Image> {
    let (nc, ns) = (-c0.clone(), -s0.clone());
    let signed = |negative: bool| Image::Signed {
        name: name.to_string(),
        negative,
    };
    if c == c0 && s == s0 {
        Some(signed(false))
    } else if c == c0 && s == &ns {
        Some(signed(true))
    } else if c == &nc && s == &ns {
        Some(Image::Turned(name.to_string()))
    } else if c == &nc && s == s0 {
        Some(Image::Reflected(name.to_string()))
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

fn param_image(state: &StateModel, solved: &Solved, qv: &[Q], p: &[Q], i: usize) -> Image {
    let names = &solved.system.names;
    let name = &state.params[i].name;
    if let Some((c, s)) = trig_pair(state, solved, i) {
        return angle_image(name, &qv[c], &qv[s], &p[c], &p[s])
            .unwrap_or_else(|| Image::CosSin(p[c].clone(), p[s].clone()));
    }
    match state
        .var_index(&VarKind::Param(i))
        .and_then(|v| solved.system.ring_index(v))
    {
        Some(r) => image(names, qv, r, &p[r]),
        None => Image::Signed {
            name: name.clone(),
            negative: false,
        },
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
