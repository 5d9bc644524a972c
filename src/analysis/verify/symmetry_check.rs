//! The check of an infinite S(q) by the outputs' symmetries (see
//! `symmetry`), instead of a Gröbner basis with q symbolic.
//!
//! - Every parameter a symmetry moves, with a velocity non-zero at q,
//!   takes a line of values in S(q') at every q' where that velocity is
//!   non-zero (the group is checked with s symbolic): unidentifiable.
//! - If the symmetries independent at q span the tangent space of S(q) at
//!   q, and S(q) has that dimension, then near q the set is their orbit,
//!   and every parameter they do not move is constant there.
//! - The number of values of those parameters comes from a slice
//!   x_J = q_J on which the velocities of x_J are constants forming an
//!   invertible matrix, when every condition is unchanged along the
//!   groups: each orbit is then a whole affine plane of S(q'), meeting the
//!   slice exactly once, so the sliced set has the same values of the
//!   unmoved parameters at every q'. The sliced set is finite and is
//!   checked like a finite S(q) (Kalkbrener, maps from q). Without such a
//!   slice, each unmoved parameter's elimination family is checked.

use crate::algebra::{Budget, Exceeded, QPoly};
use crate::analysis::report::Identifiability;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::classes::{classify, solutions_persist, verify_classes_on_a_set};
use crate::analysis::verify::genericity::{capped, must_stop, Check, Outcome};
use crate::analysis::verify::symmetry::{self, Symmetry};
use crate::model::{StateModel, VarKind};
use num_traits::Zero;

use crate::algebra::Q;

/// Critical pairs allowed to each elimination family when no exact slice
/// exists (a whole check allows `genericity::MAX_PAIRS`).
const FALLBACK_PAIRS: u64 = 500;

/// What the check learnt besides its outcome.
#[derive(Default)]
pub struct Findings {
    /// The groups independent at q, as text.
    pub symmetries: Vec<crate::analysis::report::Expression>,
    /// The slice (as text) on which the unmoved parameters were found to
    /// take as many values as in S(q): each value is then attained.
    pub attained_on: Option<String>,
    /// The parameters' classes as counted on an exact slice, with every
    /// sign condition: they replace those counted on S(q) from the
    /// eliminants, which ignore the signs (a normal `n` with `n2 > 0` has
    /// one real value, not the eliminant's two).
    pub params: Option<Vec<(Identifiability, Option<u64>)>>,
}

/// `None` when the symmetries do not explain S(q) at q (the caller falls
/// back to the family's basis); otherwise the outcome and its note.
#[allow(clippy::too_many_arguments)]
pub fn check(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    family: &IdentitySystem,
    values: &[Q],
    q: &[Q],
    solved: &Solved,
    params: &[(Identifiability, Option<u64>)],
    findings: &mut Findings,
    budget: &Budget,
) -> Result<Option<Check>, Exceeded> {
    let found = match symmetry::find(state, outputs, &capped(budget)) {
        Ok(found) => found,
        Err(e) if must_stop(&e) => return Err(e),
        Err(_) => return Ok(None),
    };
    let chosen = independent_at(&found, q, state);
    // The same span, written with fewer variables shared between groups.
    let tidied = match symmetry::tidy(&chosen, state, outputs, &capped(budget)) {
        Ok(t) => t,
        Err(e) if must_stop(&e) => return Err(e),
        Err(_) => chosen.iter().map(|g| (*g).clone()).collect(),
    };
    let chosen: Vec<&Symmetry> = tidied.iter().collect();
    let k = chosen.len();
    findings
        .symmetries
        .extend(chosen.iter().map(|g| g.expression(state)));
    if k == 0 || solved.dim != Some(k) || tangent_dimension(&solved.system, q) != Some(k) {
        return Ok(None);
    }
    let groups: Vec<String> = chosen.iter().map(|g| g.describe(state)).collect();
    let s = symmetry::group_parameter(state);
    let mut note = format!(
        "the outputs do not change along {} for any {s} (checked with {s} symbolic), and these groups span the tangent space of S(q) at q, of dimension {k}",
        groups
            .iter()
            .map(|g| format!("({g})"))
            .collect::<Vec<_>>()
            .join(" and ")
    );
    // Classes: moved parameters are unidentifiable, the others constant
    // near q.
    let mut moved: Vec<usize> = Vec::new();
    for (i, &(class, _)) in params.iter().enumerate() {
        let Some(v) = state.var_index(&VarKind::Param(i)) else {
            continue;
        };
        let name = &state.params[i].name;
        let velocities: Vec<&QPoly> = chosen.iter().filter_map(|g| g.velocity(v)).collect();
        if velocities.is_empty() {
            if class == Identifiability::Unidentifiable {
                // Infinitely many values, but not near q: another part of
                // S(q), which the groups say nothing about.
                return Ok(None);
            }
            continue;
        }
        if velocities.iter().all(|vel| vel.eval(q).is_zero()) {
            return Ok(Some(finish(
                Outcome::Special,
                format!("{note}, but none moves {name} at q"),
            )));
        }
        if class != Identifiability::Unidentifiable {
            return Ok(Some(finish(
                Outcome::Unverified,
                format!("{note}; they move {name}, found with finitely many values"),
            )));
        }
        moved.push(i);
    }
    if !moved.is_empty() {
        let names: Vec<&str> = moved
            .iter()
            .map(|&i| state.params[i].name.as_str())
            .collect();
        note.push_str(&format!(
            "; so {} take a line of values at every q' where their velocities are non-zero",
            names.join(", ")
        ));
    }
    let slice = slice_coordinates(&chosen, q);
    if !slice.exact {
        // No slice meeting every orbit exactly once: each remaining class
        // from its elimination family, else a lower bound from a slice.
        // The symmetries settle the moved parameters, so the families
        // left get a tighter limit than a whole check.
        let mut tight = budget.clone();
        tight.max_pairs = tight.max_pairs.min(FALLBACK_PAIRS);
        let check = Check::new(Outcome::Verified, note.clone());
        let check =
            verify_classes_on_a_set(state, family, values, solved, params, &moved, check, &tight)?;
        if check.outcome == Outcome::Verified {
            return Ok(Some(finish(Outcome::Verified, check.note)));
        }
        return Ok(Some(check_on_slice(
            state, family, values, q, solved, params, &moved, &slice, note, findings, budget,
        )?));
    }
    Ok(Some(check_on_slice(
        state, family, values, q, solved, params, &moved, &slice, note, findings, budget,
    )?))
}

/// A check's note, prefixed like those of `genericity::check`.
fn finish(outcome: Outcome, text: String) -> Check {
    let note = match outcome {
        Outcome::Verified => format!("verified generic: {text}"),
        Outcome::Unverified => format!("not verified to be generic: {text}"),
        Outcome::CountOnly => format!("verified generic for the count only: {text}"),
        Outcome::Special => text,
    };
    Check::new(outcome, note)
}

/// A note of `genericity::check` without its verdict prefix.
fn body(note: &str) -> &str {
    [
        "verified generic: ",
        "not verified to be generic: ",
        "not verified: ",
    ]
    .iter()
    .find_map(|p| note.strip_prefix(p))
    .unwrap_or(note)
}

/// The symmetries whose velocities at q are linearly independent, the
/// simplest first.
fn independent_at<'a>(found: &'a [Symmetry], q: &[Q], state: &StateModel) -> Vec<&'a Symmetry> {
    let n = state.nvars();
    let mut echelon: Vec<Vec<Q>> = Vec::new();
    let mut chosen = Vec::new();
    for g in found {
        let mut row: Vec<Q> = (0..n)
            .map(|v| g.velocity(v).map_or_else(Q::zero, |vel| vel.eval(q)))
            .collect();
        if reduce_into(&mut echelon, &mut row) {
            chosen.push(g);
        }
    }
    chosen
}

/// Reduces `row` by the echelon rows; adds it and returns true when it is
/// independent of them.
fn reduce_into(echelon: &mut Vec<Vec<Q>>, row: &mut Vec<Q>) -> bool {
    for e in echelon.iter() {
        let lead = e.iter().position(|x| !x.is_zero()).expect("non-zero row");
        if !row[lead].is_zero() {
            let f = &row[lead] / &e[lead];
            for (r, x) in row.iter_mut().zip(e) {
                *r -= &f * x;
            }
        }
    }
    if row.iter().all(Zero::is_zero) {
        return false;
    }
    echelon.push(std::mem::take(row));
    true
}

/// The dimension of the tangent space of S(q) at q: the number of solve
/// ring variables minus the rank of the generators' Jacobian at (q, z(q)).
fn tangent_dimension(system: &IdentitySystem, q: &[Q]) -> Option<usize> {
    let n = system.nvars();
    let k = system.nunknowns();
    let mut point: Vec<Q> = system.unknowns.iter().map(|&v| q[v].clone()).collect();
    point.resize(n, Q::zero());
    for (i, a) in system.nonzero.iter().enumerate() {
        let value = a.eval(&point);
        if value.is_zero() {
            return None;
        }
        point[k + i] = Q::from_integer(1.into()) / value;
    }
    let mut echelon: Vec<Vec<Q>> = Vec::new();
    for g in system.generators() {
        if !g.eval(&point).is_zero() {
            return None;
        }
        let mut row: Vec<Q> = (0..n).map(|j| g.derivative(j).eval(&point)).collect();
        reduce_into(&mut echelon, &mut row);
    }
    Some(n - echelon.len())
}

/// Coordinates x_J to slice S(q) by, one per group.
struct Slice {
    vars: Vec<usize>,
    /// Whether the velocities of x_J are constants forming an invertible
    /// matrix and every group leaves the conditions unchanged: then the
    /// slice meets every orbit exactly once, at every q'. Otherwise it
    /// only meets the orbits near q.
    exact: bool,
}

/// A slice for groups independent at q: constant velocity columns when
/// they suffice, else columns independent at q.
fn slice_coordinates(groups: &[&Symmetry], q: &[Q]) -> Slice {
    let mut vars: Vec<usize> = groups
        .iter()
        .flat_map(|g| g.moves.iter().map(|(v, _)| *v))
        .collect();
    vars.sort();
    vars.dedup();
    let pick = |entry: &dyn Fn(&Symmetry, usize) -> Option<Q>| -> Option<Vec<usize>> {
        // Columns of the velocity matrix, taken while they raise its rank.
        let mut echelon: Vec<Vec<Q>> = Vec::new();
        let mut chosen = Vec::new();
        for &v in &vars {
            let Some(mut column) = groups
                .iter()
                .map(|g| entry(g, v))
                .collect::<Option<Vec<Q>>>()
            else {
                continue;
            };
            if reduce_into(&mut echelon, &mut column) {
                chosen.push(v);
            }
        }
        (chosen.len() == groups.len()).then_some(chosen)
    };
    let constant = |g: &Symmetry, v: usize| -> Option<Q> {
        match g.velocity(v) {
            None => Some(Q::zero()),
            Some(vel) if vel.is_constant() => vel.constant_term().cloned(),
            Some(_) => None,
        }
    };
    if groups.iter().all(|g| g.conditions_invariant) {
        if let Some(vars) = pick(&constant) {
            return Slice { vars, exact: true };
        }
    }
    let at_q = |g: &Symmetry, v: usize| Some(g.velocity(v).map_or_else(Q::zero, |vel| vel.eval(q)));
    Slice {
        vars: pick(&at_q).expect("groups independent at q"),
        exact: false,
    }
}

/// Adds x_j = (its value) for each slice coordinate to a system whose
/// unknowns are the state's; `value(j)` gives the right-hand side.
fn sliced(
    system: &IdentitySystem,
    slice: &[usize],
    value: impl Fn(usize) -> QPoly,
) -> IdentitySystem {
    let n = system.nvars();
    let mut out = system.clone();
    for &v in slice {
        let r = system
            .ring_index(v)
            .expect("a moved variable is an unknown");
        out.equations.push(QPoly::q_var(n, r).sub(&value(r)));
    }
    out
}

/// The values of the unmoved parameters from the set sliced by
/// x_J = q_J: verified at every q' when the slice is exact and its family
/// passes Kalkbrener's test, else bounded below by the slice's solutions
/// that are maps from q solving the whole family.
#[allow(clippy::too_many_arguments)]
fn check_on_slice(
    state: &StateModel,
    family: &IdentitySystem,
    values: &[Q],
    q: &[Q],
    solved: &Solved,
    params: &[(Identifiability, Option<u64>)],
    moved: &[usize],
    slice: &Slice,
    note: String,
    findings: &mut Findings,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let names = state.var_names();
    let slice_text = slice
        .vars
        .iter()
        .map(|&v| format!("{} = {}_q", names[v], names[v]))
        .collect::<Vec<_>>()
        .join(", ");
    let unverified = |why: String| {
        finish(
            Outcome::Unverified,
            format!("{note}; on the slice {slice_text}, {why}"),
        )
    };
    let n = solved.system.nvars();
    let at_point = sliced(&solved.system, &slice.vars, |r| {
        QPoly::constant(n, q[solved.system.unknowns[r]].clone())
    });
    let fail = |e: Exceeded| -> Result<Check, Exceeded> {
        if must_stop(&e) {
            Err(e)
        } else {
            let text = format!("the analysis stopped ({e})");
            Ok(Check {
                limit: Some(e),
                ..unverified(text)
            })
        }
    };
    let on_slice = match Solved::solve(at_point, &capped(budget)) {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    if on_slice.dim != Some(0) {
        return Ok(unverified("the set is not finite".into()));
    }
    let mut scratch = Vec::new();
    let (_, _, sliced_params) = match classify(state, &on_slice, q, &capped(budget), &mut scratch) {
        Ok(c) => c,
        Err(e) => return fail(e),
    };
    let unmoved: Vec<usize> = (0..params.len()).filter(|i| !moved.contains(i)).collect();
    if slice.exact {
        // The slice meets each orbit once and the groups keep every
        // condition, so its real values with the signs are S(q)'s.
        let mut adopted = params.to_vec();
        for &i in &unmoved {
            adopted[i] = sliced_params[i];
        }
        if adopted
            .iter()
            .any(|(c, _)| *c == Identifiability::Inconclusive)
        {
            return Ok(unverified("a parameter has no real value".into()));
        }
        findings.params = Some(adopted);
    }
    for &i in &unmoved {
        if !slice.exact && sliced_params[i] != params[i] {
            return Ok(finish(
                Outcome::CountOnly,
                format!(
                    "{note}; on the slice {slice_text}, {} has another number of values",
                    state.params[i].name
                ),
            ));
        }
    }
    findings.attained_on = Some(slice_text.clone());
    let mut note = note;
    if slice.exact {
        // The family's parameters follow its unknowns and z's, in the
        // same order as the unknowns.
        let nf = family.nvars();
        let first = nf - family.parameters;
        let family_on_slice = sliced(family, &slice.vars, |r| QPoly::q_var(nf, first + r));
        let check = crate::analysis::verify::genericity::check(
            &family_on_slice,
            values,
            &on_slice,
            "q",
            budget,
        )?;
        let text = format!(
            "{note}; the slice {slice_text} meets each of their orbits (whole affine subspaces of S(q'), as the groups keep every condition) exactly once, so its solutions carry the other parameters' values; on the slice, {}",
            body(&check.note)
        );
        if check.outcome == Outcome::Verified {
            let check = Check::new(Outcome::Verified, text);
            let check = solutions_persist(&family_on_slice, values, &on_slice, check, budget)?;
            return Ok(finish(check.outcome, check.note));
        }
        note = text;
    }
    lower_bound_on_slice(
        state,
        family,
        values,
        &on_slice,
        &unmoved,
        &slice_text,
        note,
        budget,
    )
}

/// The count on a slice as a lower bound: each solution of the slice is a
/// map from q solving the whole family, so a point of S(q') at every q'
/// near q; else unverified.
#[allow(clippy::too_many_arguments)]
fn lower_bound_on_slice(
    state: &StateModel,
    family: &IdentitySystem,
    values: &[Q],
    on_slice: &Solved,
    unmoved: &[usize],
    slice_text: &str,
    note: String,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    // A lower bound: solutions of the slice that are maps from q solving
    // the whole family are points of S(q') at every q'.
    let k = on_slice.system.nunknowns();
    let Some(Some(points)) = on_slice.points.get() else {
        return Ok(finish(Outcome::Unverified, note));
    };
    if !crate::analysis::verify::persistence::all_persist(family, points, k, values, budget)? {
        return Ok(finish(Outcome::Unverified, note));
    }
    let counted: Vec<String> = unmoved
        .iter()
        .filter(|&&i| state.var_index(&VarKind::Param(i)).is_some())
        .map(|&i| state.params[i].name.clone())
        .collect();
    Ok(finish(
        Outcome::CountOnly,
        format!(
            "{note}; each solution on the slice {slice_text} is a map from q (coordinates ±q_j, ±1 or 0) that solves the system for every q', so {} have at least as many values at every q' near q as at q; that they have no more is taken at q",
            counted.join(", ")
        ),
    ))
}
