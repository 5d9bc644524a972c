//! The counts drawn from a solved identity system: solutions, each
//! parameter's values, and the checks that they hold near q.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::hermite::TracedQuotient;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::note::Note;
use crate::analysis::report::Identifiability;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::genericity::{Check, Outcome};
use crate::model::{StateModel, VarKind};

/// A state's verdict, solution count and parameter classes.
pub type Classes = (
    Identifiability,
    Option<u64>,
    Vec<(Identifiability, Option<u64>)>,
);

use crate::algebra::Q;

/// The polynomial (in the solve ring) whose values identify parameter `i`:
/// its variable, or cos + λ sin for an angle that only occurs under trig.
pub fn param_function(state: &StateModel, sys: &IdentitySystem, i: usize) -> Option<QPoly> {
    let n = sys.nvars();
    let v = state.var_index(&VarKind::Param(i))?;
    if let Some(r) = sys.ring_index(v) {
        return Some(QPoly::q_var(n, r));
    }
    let c = state
        .var_index(&VarKind::Cos(v))
        .and_then(|c| sys.ring_index(c));
    let s = state
        .var_index(&VarKind::Sin(v))
        .and_then(|s| sys.ring_index(s));
    match (c, s) {
        (Some(c), Some(s)) => {
            // A fixed irrational-free slope: two distinct points of the
            // circle give equal c + λ s only if their chord has slope -1/λ.
            let lambda = Q::new(37.into(), 101.into());
            Some(QPoly::q_var(n, c).add(&QPoly::q_var(n, s).scale(&lambda)))
        }
        (Some(c), None) => Some(QPoly::q_var(n, c)),
        (None, Some(s)) => Some(QPoly::q_var(n, s)),
        (None, None) => None,
    }
}

/// The ring variables of parameter `i` (plain or its cos/sin).
pub fn param_ring_vars(state: &StateModel, sys: &IdentitySystem, i: usize) -> Vec<usize> {
    let Some(v) = state.var_index(&VarKind::Param(i)) else {
        return vec![];
    };
    let mut out = Vec::new();
    for kind in [VarKind::Param(i), VarKind::Cos(v), VarKind::Sin(v)] {
        if let Some(r) = state.var_index(&kind).and_then(|w| sys.ring_index(w)) {
            out.push(r);
        }
    }
    out
}

/// After the count at q is verified: each parameter's values are too when
/// every solution is a map from q that solves the whole family; then the
/// values that coincide at q are the same expression in q.
pub fn solutions_persist(
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    check: Check,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let k = solved.system.nunknowns();
    let at_q_only = |check: Check| {
        Check::new(
            Outcome::CountOnly,
            format!(
                "{}; the values of each parameter are counted at q only",
                check.note
            ),
        )
    };
    // Only the real solutions that satisfy the signs carry values; one
    // alone gives each parameter one value, the same near q (the check
    // found the real count stable). Signs are settled by the count's
    // check: none vanishes at any solution, so each keeps its sign near q.
    if solved.count_real(budget)? == Some(1) {
        return Ok(Check {
            note: format!(
                "{}; one real solution satisfies the sign conditions, so each parameter has as many values near q (one)",
                check.note
            ),
            ..check
        });
    }
    let Some(Some(points)) = solved.points.get() else {
        return Ok(at_q_only(check));
    };
    let counted = points
        .iter()
        .filter(|p| crate::analysis::system::maps::satisfies_signs(solved, p));
    if !crate::analysis::verify::persistence::all_persist(family, counted, k, values, budget)? {
        return Ok(at_q_only(check));
    }
    Ok(Check {
        note: format!(
            "{}; each solution is a map from q (coordinates ±q_j, ±1 or 0) that solves the system for every q' satisfying the constraints, so each parameter has as many values near q",
            check.note
        ),
        ..check
    })
}

/// For an infinite S(q), each parameter's class checked like the set
/// itself: the family's basis with every other unknown eliminated first
/// has, at a q off its leading coefficients, the generic elimination
/// ideal of the parameter. No element there means infinitely many values
/// at every such q' (unidentifiable); the parameter's own variables as
/// leading monomials mean one value (global, attained by q' itself).
#[allow(clippy::too_many_arguments)]
pub fn verify_classes_on_a_set(
    state: &StateModel,
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    params: &[(Identifiability, Option<u64>)],
    settled: &[usize],
    check: Check,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    use crate::analysis::verify::genericity::{capped, fibre_in, must_stop, Fibre};
    let m = solved.system.nvars();
    let n = family.nvars();
    let generators = family.generators();
    let at_q_only = |check: Check, name: &str| {
        Check::new(
            Outcome::CountOnly,
            format!("{}; the class of {name} is taken at q only", check.note),
        )
    };
    for (i, &(class, _)) in params.iter().enumerate() {
        let targets = param_ring_vars(state, &solved.system, i);
        if targets.is_empty() || settled.contains(&i) {
            continue;
        }
        let t = targets.len();
        // Others first, then the parameter's variables, then q.
        let map = targets_last(&targets, m, n);
        let gens: Vec<QPoly> = generators.iter().map(|g| g.rename_vars(&map, n)).collect();
        let name = &state.params[i].name;
        let leading = match fibre_in(&gens, &[m - t, t], values, &capped(budget)) {
            Ok(Fibre::Generic { leading }) => leading,
            Ok(_) => return Ok(at_q_only(check, name)),
            Err(e) if must_stop(&e) => return Err(e),
            Err(_) => return Ok(at_q_only(check, name)),
        };
        let eliminant: Vec<&[u32]> = leading
            .iter()
            .filter(|e| e[..m - t].iter().all(|&x| x == 0))
            .map(|e| &e[m - t..])
            .collect();
        let unit = |j: usize| {
            eliminant
                .iter()
                .any(|e| e.iter().enumerate().all(|(l, &x)| x == u32::from(l == j)))
        };
        let generic = match class {
            Identifiability::Unidentifiable => eliminant.is_empty(),
            Identifiability::Global => (0..t).all(unit),
            // As many complex values, with multiplicity, as real ones at q:
            // all are real and simple, so they stay so near q.
            // The eliminant's real values are only an upper bound: one
            // may be attained by no real point of S(q) (its fibre complex,
            // or outside the sign conditions), so a count above 1 is left
            // to the slices, which count real points with the signs.
            Identifiability::Local => false,
            _ => false,
        };
        if !generic {
            return Ok(at_q_only(check, name));
        }
    }
    Ok(Check {
        note: format!(
            "{}; so is each parameter's class (its elimination ideal is the generic one)",
            check.note
        ),
        ..check
    })
}

/// The verdict, solution count and parameter classes of a solved system.
#[allow(clippy::type_complexity)]
pub fn classify(
    state: &StateModel,
    solved: &Solved,
    q: &[Q],
    budget: &Budget,
    notes: &mut Vec<Note>,
) -> Result<Classified, Exceeded> {
    classify_with(state, solved, (q, true), budget, notes)
}

/// The state's class and count, `classify`'s parameters left inconclusive
/// where they would cost more (the count of a finite S(q) alone).
pub fn classify_count(
    state: &StateModel,
    solved: &Solved,
    q: &[Q],
    budget: &Budget,
    notes: &mut Vec<Note>,
) -> Result<Classified, Exceeded> {
    classify_with(state, solved, (q, false), budget, notes)
}

/// A state's class, its count, and each parameter's class and count.
pub type Classified = (
    Identifiability,
    Option<u64>,
    Vec<(Identifiability, Option<u64>)>,
);

fn classify_with(
    state: &StateModel,
    solved: &Solved,
    (q, with_params): (&[Q], bool),
    budget: &Budget,
    notes: &mut Vec<Note>,
) -> Result<Classified, Exceeded> {
    let np = state.params.len();
    let mut params = vec![(Identifiability::Inconclusive, None); np];
    let (verdict, solutions) = match solved.dim {
        None => {
            notes.push(Note::Internal(
                "the identity system has no solution, but q is one".into(),
            ));
            (Identifiability::Inconclusive, None)
        }
        Some(0) => {
            let quotient = solved.quotient.as_ref().expect("zero-dimensional");
            let qv = crate::analysis::system::maps::q_values(solved, q);
            if let Some(points) =
                crate::analysis::system::maps::all_solutions_exact(solved, &qv, budget)?
            {
                // Every solution is a known rational point: count directly
                // instead of through Hermite forms.
                let real: Vec<&Vec<Q>> = points
                    .iter()
                    .filter(|p| crate::analysis::system::maps::satisfies_signs(solved, p))
                    .collect();
                for (i, slot) in params.iter_mut().enumerate() {
                    let Some(f) = param_function(state, &solved.system, i) else {
                        *slot = (Identifiability::Unidentifiable, None);
                        continue;
                    };
                    let mut values: Vec<Q> = real.iter().map(|p| f.eval(p)).collect();
                    values.sort();
                    values.dedup();
                    *slot = match values.len() {
                        0 => (Identifiability::Inconclusive, None),
                        1 => (Identifiability::Global, Some(1)),
                        v => (Identifiability::Local, Some(v as u64)),
                    };
                }
                let verdict = match real.len() {
                    0 => {
                        notes.push(Note::Internal("no real solution, but q is one".into()));
                        (Identifiability::Inconclusive, None)
                    }
                    1 => (Identifiability::Global, Some(1)),
                    k => (Identifiability::Local, Some(k as u64)),
                };
                return Ok((verdict.0, verdict.1, params));
            }
            let k = quotient.count_real(&solved.system.positive, budget)?;
            for (i, slot) in params.iter_mut().enumerate().filter(|_| with_params) {
                let Some(f) = param_function(state, &solved.system, i) else {
                    *slot = (Identifiability::Unidentifiable, None);
                    continue;
                };
                let vals = quotient
                    .real_values(&f, &solved.system.positive, budget)?
                    .len() as u64;
                *slot = match vals {
                    0 => (Identifiability::Inconclusive, None),
                    1 => (Identifiability::Global, Some(1)),
                    v => (Identifiability::Local, Some(v)),
                };
            }
            match k {
                0 => {
                    notes.push(Note::Internal("no real solution, but q is one".into()));
                    (Identifiability::Inconclusive, None)
                }
                1 => (Identifiability::Global, Some(1)),
                k => (Identifiability::Local, Some(k)),
            }
        }
        Some(d) => {
            if !smooth_at_q(solved, q, d) {
                notes.push(Note::text(format!(
                    "S(q) has dimension {d} over the complex numbers, but q is a singular point of it (its Jacobian there has rank below {}), so whether S(q) has other real points is not known (`a^2 + b^2 = 0` has only a = b = 0)",
                    solved.system.nvars().saturating_sub(d)
                )));
                return Ok((Identifiability::Inconclusive, None, params));
            }
            notes.push(Note::text(format!(
                "S(q) has dimension {d}; q is a smooth point of it (its Jacobian has rank {}), so near q it is a real manifold of dimension {d}: infinite over the reals",
                solved.system.nvars() - d
            )));
            for (i, slot) in params.iter_mut().enumerate() {
                *slot = param_by_elimination(state, solved, i, budget, notes)?;
            }
            (Identifiability::Unidentifiable, None)
        }
    };
    Ok((verdict, solutions, params))
}

/// Whether the point of S(q) that q itself gives is a smooth point of a
/// component of dimension `d`: the Jacobian of the generators there has
/// rank `n - d`, so by the implicit function theorem the real solutions
/// near it form a manifold of dimension `d`. (Generators that do not
/// generate the radical only lower the rank: a "no" is never wrong.)
fn smooth_at_q(solved: &Solved, q: &[Q], d: usize) -> bool {
    let qv = crate::analysis::system::maps::q_values(solved, q);
    let Some(point) = crate::analysis::system::maps::full_point(solved, &qv) else {
        return false;
    };
    let n = solved.system.nvars();
    let jacobian: Vec<Vec<Q>> = solved
        .system
        .generators()
        .iter()
        .map(|g| (0..n).map(|v| g.derivative(v).eval(&point)).collect())
        .collect();
    n >= d && crate::algebra::matrix::rank(jacobian) == n - d
}

/// A renaming of `n` variables that puts the first `m` but `targets` first,
/// then `targets` (in order) up to `m`, and keeps the rest.
pub fn targets_last(targets: &[usize], m: usize, n: usize) -> Vec<usize> {
    let mut map: Vec<usize> = (0..n).collect();
    let mut next = 0;
    for (v, slot) in map.iter_mut().enumerate().take(m) {
        if !targets.contains(&v) {
            *slot = next;
            next += 1;
        }
    }
    for (j, &v) in targets.iter().enumerate() {
        map[v] = m - targets.len() + j;
    }
    map
}

/// The class of parameter `i` over a positive-dimensional S(q): eliminate
/// every other variable; a zero eliminant means infinitely many values.
fn param_by_elimination(
    state: &StateModel,
    solved: &Solved,
    i: usize,
    budget: &Budget,
    notes: &mut Vec<Note>,
) -> Result<(Identifiability, Option<u64>), Exceeded> {
    let sys = &solved.system;
    let targets = param_ring_vars(state, sys, i);
    if targets.is_empty() {
        return Ok((Identifiability::Unidentifiable, None));
    }
    let n = sys.nvars();
    let t = targets.len();
    // Rename: others first (eliminated), targets last.
    let map = targets_last(&targets, n, n);
    let gens: Vec<QPoly> = solved.gb.iter().map(|p| p.rename_vars(&map, n)).collect();
    let order = MonomialOrder::elimination(n - t, n);
    let gb = groebner_basis(&gens, &order, budget)?;
    let back: Vec<usize> = (0..n).map(|v| v.saturating_sub(n - t)).collect();
    let elim: Vec<QPoly> = gb
        .iter()
        .filter(|p| p.vars().iter().all(|&v| v >= n - t))
        .map(|p| p.rename_vars(&back, t))
        .collect();
    if elim.is_empty() {
        return Ok((Identifiability::Unidentifiable, None));
    }
    let Some(quotient) = TracedQuotient::new(&elim, &MonomialOrder::Grevlex, t, budget)? else {
        return Ok((Identifiability::Unidentifiable, None));
    };
    let count = quotient.count_real(&[], budget)?;
    Ok(match count {
        0 => (Identifiability::Inconclusive, None),
        1 => (Identifiability::Global, Some(1)),
        c => {
            notes.push(Note::NotAttained {
                param: state.params[i].name.clone(),
                values: c,
                slice: None,
            });
            (Identifiability::Local, Some(c))
        }
    })
}
