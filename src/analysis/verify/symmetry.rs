//! Symmetries of a state's outputs: translations p -> p + s·v(p) of some
//! parameters, along velocities v that involve only parameters no
//! symmetry moves, under which every output is the same function of the
//! inputs for every s (modulo the constraints H). Such a group maps each
//! S(q) into itself, so each parameter it moves takes a line of values
//! wherever its velocity is non-zero: an exact certificate of
//! unidentifiability that holds at every point, not only the one drawn.
//!
//! Candidates come from the linear conditions on velocities of degree at
//! most 1 (L_v G ≡ 0 and L_v H ∈ (H)), solved modulo a prime and lifted by
//! rational reconstruction. Each candidate kept is then checked exactly,
//! with s symbolic, so the lifting needs no proof.

use crate::algebra::buchberger::remainder_within;
use crate::algebra::groebner::groebner_basis;
use crate::algebra::modular::rational_reconstruction;
use crate::algebra::{Budget, Exceeded, Monomial, MonomialOrder, QPoly};
use crate::model::{EquationKind, StateModel, VarKind};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{ToPrimitive, Zero};
use std::collections::BTreeMap;

use crate::algebra::Q;

/// The prime of the candidate search (2^31 - 1).
const PRIME: u64 = 2_147_483_647;
/// Candidates searched at most: past this the linear system is not built.
const MAX_COLUMNS: usize = 600;

/// One group p -> p + s·v(p).
#[derive(Clone, Debug, PartialEq)]
pub struct Symmetry {
    /// The moved state variables and their velocities, in the state's
    /// ring; no velocity involves a moved variable.
    pub moves: Vec<(usize, QPoly)>,
    /// Whether every assumption and every output's denominator is
    /// unchanged along the group, so that each orbit through S(q) lies in
    /// it as a whole line.
    pub conditions_invariant: bool,
}

impl Symmetry {
    /// The velocity of state variable `v` (zero if it is not moved).
    pub fn velocity(&self, v: usize) -> Option<&QPoly> {
        self.moves.iter().find(|(w, _)| *w == v).map(|(_, p)| p)
    }

    /// The group as shown, with the variables it moves.
    pub fn expression(&self, state: &StateModel) -> crate::analysis::report::Expression {
        let names = state.var_names();
        crate::analysis::report::Expression {
            text: self.describe(state),
            params: self.moves.iter().map(|(v, _)| names[*v].clone()).collect(),
        }
    }

    /// The group as text: `v3 -> v3 + s, d -> d + s*n3, a3 -> a3 - s*f3`,
    /// with the group's parameter named by `group_parameter`.
    pub fn describe(&self, state: &StateModel) -> String {
        let names = state.var_names();
        let s = group_parameter(state);
        let one = Q::from_integer(1.into());
        self.moves
            .iter()
            .map(|(v, vel)| {
                let name = &names[*v];
                // A single term ±m reads `+ s*m` or `- s*m`.
                if let [(m, c)] = vel.terms() {
                    if c == &one || c == &-one.clone() {
                        let sign = if c == &one { '+' } else { '-' };
                        let m = QPoly::monomial(m.clone(), one.clone());
                        return if m.is_constant() {
                            format!("{name} -> {name} {sign} {s}")
                        } else {
                            let text = m.display_with(&names, &MonomialOrder::Grevlex);
                            format!("{name} -> {name} {sign} {s}*{text}")
                        };
                    }
                }
                let text = vel.display_with(&names, &MonomialOrder::Grevlex);
                format!("{name} -> {name} + {s}*({text})")
            })
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The name of a group's parameter: `s`, or the first of `t`, `s1`, `s2`,
/// ... that no variable of the state is called (`d1 -> d1 + s` would read
/// as a shift by the parameter `s`).
pub fn group_parameter(state: &StateModel) -> String {
    let taken = |n: &str| state.vars.iter().any(|v| v.name == n);
    ["s", "t"]
        .into_iter()
        .map(String::from)
        .chain((1..).map(|i| format!("s{i}")))
        .find(|n| !taken(n))
        .expect("an unused name")
}

/// Rewrites groups (independent at some point, in that order) into a nicer
/// basis of the same span: each group plus ±m times an earlier one (m 1 or
/// a variable no group moves) when that leaves fewer negative terms (so
/// `b -> b + s*f` rather than a mix with `a3 -> a3 - s*f3`), then fewer
/// variables moved by two groups, then fewer terms. Such sums are translations too
/// (m is unchanged along every group); each is checked exactly all the
/// same, and kept only if it passes.
pub fn tidy(
    groups: &[&Symmetry],
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    budget: &Budget,
) -> Result<Vec<Symmetry>, Exceeded> {
    let rel = relations(state, budget)?;
    let n = state.nvars();
    let mut out: Vec<Symmetry> = groups.iter().map(|g| (*g).clone()).collect();
    let moved: Vec<usize> = out
        .iter()
        .flat_map(|g| g.moves.iter().map(|(v, _)| *v))
        .collect();
    let mut multipliers: Vec<QPoly> = vec![QPoly::from_i64(n, 1)];
    multipliers.extend(
        state
            .unknowns()
            .to_vec()
            .into_iter()
            .filter(|v| !moved.contains(v))
            .map(|v| QPoly::q_var(n, v)),
    );
    let overlap = |gs: &[Symmetry]| -> (usize, usize, usize) {
        let negative = gs
            .iter()
            .flat_map(|g| g.moves.iter().flat_map(|(_, vel)| vel.terms()))
            .filter(|(_, c)| c < &Q::zero())
            .count();
        let mut shared = 0;
        for (i, a) in gs.iter().enumerate() {
            for b in &gs[i + 1..] {
                shared += a
                    .moves
                    .iter()
                    .filter(|(v, _)| b.velocity(*v).is_some())
                    .count();
            }
        }
        let terms = gs
            .iter()
            .flat_map(|g| g.moves.iter().map(|(_, vel)| vel.len()))
            .sum();
        (negative, shared, terms)
    };
    for j in 1..out.len() {
        for i in 0..j {
            let mut best = overlap(&out);
            let mut pick: Option<Symmetry> = None;
            for m in &multipliers {
                for sign in [1i64, -1] {
                    let f = m.scale(&Q::from_integer(sign.into()));
                    let Some(sum) = combine(&out[j], &out[i], &f) else {
                        continue;
                    };
                    let mut trial = out.clone();
                    trial[j] = sum.clone();
                    let score = overlap(&trial);
                    if score < best {
                        best = score;
                        pick = Some(sum);
                    }
                }
            }
            if let Some(mut g) = pick {
                if let Some(invariant) = check_exactly(state, outputs, &rel, &g.moves, budget)? {
                    g.conditions_invariant = invariant;
                    out[j] = g;
                }
            }
        }
    }
    Ok(out)
}

/// a + f·b, or `None` if nothing is left moving.
fn combine(a: &Symmetry, b: &Symmetry, f: &QPoly) -> Option<Symmetry> {
    let mut vars: Vec<usize> = a.moves.iter().chain(&b.moves).map(|(v, _)| *v).collect();
    vars.sort();
    vars.dedup();
    let moves: Vec<(usize, QPoly)> = vars
        .into_iter()
        .filter_map(|v| {
            let n = f.nvars();
            let va = a.velocity(v).cloned().unwrap_or_else(|| QPoly::zero(n));
            let vb = b.velocity(v).cloned().unwrap_or_else(|| QPoly::zero(n));
            let vel = va.add(&f.mul(&vb));
            (!vel.is_zero()).then_some((v, vel))
        })
        .collect();
    let conditions_invariant = a.conditions_invariant && b.conditions_invariant;
    (!moves.is_empty()).then_some(Symmetry {
        moves,
        conditions_invariant,
    })
}

/// Whether a parameter variable also occurs under sin/cos (then it cannot
/// be translated alone).
fn has_trig(state: &StateModel, v: usize) -> bool {
    state
        .vars
        .iter()
        .any(|w| matches!(w.kind, VarKind::Cos(j) | VarKind::Sin(j) if j == v))
}

/// H and every trig identity (of parameters and inputs), as a Gröbner
/// basis of the state's ring.
fn relations(state: &StateModel, budget: &Budget) -> Result<Vec<QPoly>, Exceeded> {
    let mut polys: Vec<QPoly> = state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Param)
        .map(|e| e.poly.clone())
        .collect();
    polys.extend(state.trig_identities.iter().cloned());
    if polys.is_empty() {
        return Ok(Vec::new());
    }
    groebner_basis(&polys, &MonomialOrder::Grevlex, budget)
}

/// The normal form modulo the relations' basis, within the budget (a
/// large output's products may be slow to reduce).
fn normal_form(p: &QPoly, relations: &[QPoly], budget: &Budget) -> Result<QPoly, Exceeded> {
    if relations.is_empty() {
        Ok(p.clone())
    } else {
        remainder_within(p, relations, &MonomialOrder::Grevlex, budget)
    }
}

/// The symmetries of a state whose outputs are `num / den` (the explicit
/// input-output form). The groups returned are checked exactly; together
/// they may be dependent (the caller picks those independent at its
/// point), and they are sorted simplest first.
pub fn find(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    budget: &Budget,
) -> Result<Vec<Symmetry>, Exceeded> {
    let n = state.nvars();
    let unknowns = state.unknowns();
    let movable: Vec<usize> = unknowns
        .iter()
        .copied()
        .filter(|&v| matches!(state.vars[v].kind, VarKind::Param(_)) && !has_trig(state, v))
        .collect();
    let basis: Vec<QPoly> = std::iter::once(QPoly::from_i64(n, 1))
        .chain(unknowns.iter().map(|&v| QPoly::q_var(n, v)))
        .collect();
    let ncols = movable.len() * basis.len();
    if movable.is_empty() || ncols > MAX_COLUMNS {
        return Ok(Vec::new());
    }
    let rel = relations(state, budget)?;
    // Each condition is Σ_i v_i W_i ≡ 0 modulo the relations.
    let mut conditions: Vec<Vec<QPoly>> = Vec::new();
    for (num, den) in outputs {
        conditions.push(
            movable
                .iter()
                .map(|&i| num.derivative(i).mul(den).sub(&num.mul(&den.derivative(i))))
                .collect(),
        );
    }
    for e in state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Param)
    {
        conditions.push(movable.iter().map(|&i| e.poly.derivative(i)).collect());
    }
    // Rows keyed by (condition, monomial): column -> coefficient.
    let mut rows: BTreeMap<(usize, Monomial), Vec<(usize, Q)>> = BTreeMap::new();
    for (c, ws) in conditions.iter().enumerate() {
        for (ii, w) in ws.iter().enumerate() {
            budget.check()?;
            let w = normal_form(w, &rel, budget)?;
            if w.is_zero() {
                continue;
            }
            for (mi, m) in basis.iter().enumerate() {
                let p = normal_form(&w.mul(m), &rel, budget)?;
                budget.check_terms(p.len() as u64)?;
                for (mono, coeff) in p.terms() {
                    rows.entry((c, mono.clone()))
                        .or_default()
                        .push((ii * basis.len() + mi, coeff.clone()));
                }
            }
        }
    }
    let Some(kernel) = kernel_mod_prime(rows.into_values(), ncols) else {
        return Ok(Vec::new());
    };
    let mut candidates: Vec<Vec<(usize, QPoly)>> = Vec::new();
    for vector in kernel {
        let Some(coeffs) = vector.iter().map(|&x| lift(x)).collect::<Option<Vec<Q>>>() else {
            continue;
        };
        let mut moves = Vec::new();
        for (ii, &v) in movable.iter().enumerate() {
            let mut vel = QPoly::zero(n);
            for (mi, m) in basis.iter().enumerate() {
                let c = &coeffs[ii * basis.len() + mi];
                if !c.is_zero() {
                    vel = vel.add(&m.scale(c));
                }
            }
            if !vel.is_zero() {
                moves.push((v, vel));
            }
        }
        if !moves.is_empty() {
            candidates.push(moves);
        }
    }
    // Translations only: no velocity may involve a moved variable (so the
    // velocities are constant along every orbit and the groups commute).
    loop {
        let moved: Vec<usize> = candidates
            .iter()
            .flat_map(|m| m.iter().map(|(v, _)| *v))
            .collect();
        let before = candidates.len();
        candidates.retain(|m| {
            m.iter()
                .all(|(_, vel)| vel.vars().iter().all(|w| !moved.contains(w)))
        });
        if candidates.len() == before {
            break;
        }
    }
    candidates.sort_by_key(|m| m.iter().map(|(_, vel)| vel.len()).sum::<usize>());
    let mut out = Vec::new();
    for moves in candidates {
        budget.check()?;
        if let Some(conditions_invariant) = check_exactly(state, outputs, &rel, &moves, budget)? {
            out.push(Symmetry {
                moves,
                conditions_invariant,
            });
        }
    }
    Ok(out)
}

/// Checks p -> p + s·v(p) with s symbolic: every output unchanged and H
/// kept, modulo the relations. `Some(whether the conditions are
/// unchanged too)` when it is a symmetry.
fn check_exactly(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    rel: &[QPoly],
    moves: &[(usize, QPoly)],
    budget: &Budget,
) -> Result<Option<bool>, Exceeded> {
    let n = state.nvars();
    let big = n + 1;
    let s = QPoly::q_var(big, n);
    let lift_vars: Vec<usize> = (0..n).collect();
    let up = |p: &QPoly| p.rename_vars(&lift_vars, big);
    let mut values: Vec<Option<QPoly>> = vec![None; n];
    let keep: Vec<Option<usize>> = (0..n).map(Some).collect();
    for (v, vel) in moves {
        values[*v] = Some(QPoly::q_var(big, *v).add(&s.mul(&up(vel))));
    }
    let moved = |p: &QPoly| p.substitute(&values, &keep, big);
    // The relations are a Gröbner basis of the larger ring too.
    let rel: Vec<QPoly> = rel.iter().map(&up).collect();
    let zero = |p: &QPoly| normal_form(p, &rel, budget).map(|r| r.is_zero());
    for (num, den) in outputs {
        let e = moved(num).mul(&up(den)).sub(&up(num).mul(&moved(den)));
        if !zero(&e)? {
            return Ok(None);
        }
    }
    for e in state
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Param)
    {
        if !zero(&moved(&e.poly))? {
            return Ok(None);
        }
    }
    let conditions = state
        .assumptions
        .iter()
        .map(|a| &a.poly)
        .chain(outputs.iter().map(|(_, den)| den));
    for g in conditions {
        if !zero(&moved(g).sub(&up(g)))? {
            return Ok(Some(false));
        }
    }
    Ok(Some(true))
}

/// A rational number modulo PRIME, or `None` if PRIME divides its
/// denominator.
fn image(x: &Q) -> Option<u64> {
    let p = BigInt::from(PRIME);
    let num = x.numer().mod_floor(&p).to_u64()?;
    let den = x.denom().mod_floor(&p).to_u64()?;
    Some(num * inverse(den)? % PRIME)
}

fn inverse(a: u64) -> Option<u64> {
    if a.is_multiple_of(PRIME) {
        return None;
    }
    // Fermat: a^(p-2).
    let (mut base, mut e, mut acc) = (a % PRIME, PRIME - 2, 1u64);
    while e > 0 {
        if e & 1 == 1 {
            acc = acc * base % PRIME;
        }
        base = base * base % PRIME;
        e >>= 1;
    }
    Some(acc)
}

/// The small fraction with this image, if any.
fn lift(x: u64) -> Option<Q> {
    let m = BigInt::from(PRIME);
    let bound = BigInt::from(32_000);
    rational_reconstruction(&BigInt::from(x), &m, &bound)
}

/// A basis of the kernel modulo PRIME of the sparse rows (one vector per
/// free column, that column 1, in reduced echelon form); `None` when a
/// coefficient has no image.
fn kernel_mod_prime(
    rows: impl Iterator<Item = Vec<(usize, Q)>>,
    ncols: usize,
) -> Option<Vec<Vec<u64>>> {
    // pivots[c] = a row with leading column c, normalised to 1 there.
    let mut pivots: Vec<Option<Vec<u64>>> = vec![None; ncols];
    for sparse in rows {
        let mut row = vec![0u64; ncols];
        for (c, x) in sparse {
            row[c] = (row[c] + image(&x)?) % PRIME;
        }
        for c in 0..ncols {
            if row[c] == 0 {
                continue;
            }
            match &pivots[c] {
                Some(p) => {
                    let f = row[c];
                    for (r, &pv) in row.iter_mut().zip(p.iter()).skip(c) {
                        *r = (*r + PRIME - f * pv % PRIME) % PRIME;
                    }
                }
                None => {
                    let inv = inverse(row[c])?;
                    for r in row.iter_mut().skip(c) {
                        *r = *r * inv % PRIME;
                    }
                    pivots[c] = Some(row);
                    break;
                }
            }
        }
    }
    // Back-substitute to reduced form, from the last pivot up.
    for c in (0..ncols).rev() {
        let Some(p) = pivots[c].clone() else { continue };
        for q in pivots[..c].iter_mut().flatten() {
            let f = q[c];
            if f != 0 {
                for (r, &pv) in q.iter_mut().zip(p.iter()).skip(c) {
                    *r = (*r + PRIME - f * pv % PRIME) % PRIME;
                }
            }
        }
    }
    let mut kernel = Vec::new();
    for free in (0..ncols).filter(|&c| pivots[c].is_none()) {
        let mut v = vec![0u64; ncols];
        v[free] = 1;
        for (c, p) in pivots.iter().enumerate() {
            if let Some(p) = p {
                v[c] = (PRIME - p[free]) % PRIME;
            }
        }
        kernel.push(v);
    }
    Some(kernel)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;

    fn model(text: &str) -> Model {
        let parsed = crate::syntax::parse(text);
        let checked = crate::model::check(&parsed.file);
        assert!(checked.model.skipped.is_empty(), "{:?}", checked.issues);
        checked.model
    }

    fn outputs(m: &Model) -> Vec<(QPoly, QPoly)> {
        crate::analysis::system::identity::explicit_outputs(m, &m.states[0], &Budget::unlimited())
            .unwrap()
            .expect("explicit outputs")
    }

    const SPRING: &str = "sensor x, f\ninput x\noutput f\nstate s {\n    param k, x0, f0\n    constraint f = k*(x - x0) + f0\n    assume k != 0\n}\n";

    #[test]
    fn the_preload_and_the_rest_position_move_together() {
        let m = model(SPRING);
        let found = find(&m.states[0], &outputs(&m), &Budget::unlimited()).unwrap();
        let texts: Vec<String> = found.iter().map(|g| g.describe(&m.states[0])).collect();
        // k is the only unmoved parameter, so the multiples k·v come too.
        assert_eq!(texts[0], "x0 -> x0 + s, f0 -> f0 + s*k", "{texts:?}");
        assert!(found.iter().all(|g| g.conditions_invariant));
    }

    #[test]
    fn the_exact_check_rejects_a_group_that_changes_the_output() {
        let m = model(SPRING);
        let st = &m.states[0];
        let rel = relations(st, &Budget::unlimited()).unwrap();
        let x0 = st.var_index(&VarKind::Param(1)).unwrap();
        let f0 = st.var_index(&VarKind::Param(2)).unwrap();
        let k = st.var_index(&VarKind::Param(0)).unwrap();
        let n = st.nvars();
        let out = outputs(&m);
        let alone = vec![(x0, QPoly::from_i64(n, 1))];
        let b = Budget::unlimited();
        assert_eq!(check_exactly(st, &out, &rel, &alone, &b).unwrap(), None);
        let together = vec![(x0, QPoly::from_i64(n, 1)), (f0, QPoly::q_var(n, k))];
        assert_eq!(
            check_exactly(st, &out, &rel, &together, &b).unwrap(),
            Some(true)
        );
    }

    #[test]
    fn a_condition_on_a_moved_parameter_is_not_kept() {
        let m = model(&SPRING.replace("assume k != 0", "assume x0 != 0"));
        let found = find(&m.states[0], &outputs(&m), &Budget::unlimited()).unwrap();
        assert!(!found.is_empty());
        assert!(found.iter().all(|g| !g.conditions_invariant));
    }

    #[test]
    fn a_scaling_is_not_a_translation() {
        // a -> a·e^s, b -> b·e^-s keeps a*b, but its velocity (a, -b)
        // involves the moved variables.
        let m = model("sensor x, y\ninput x\noutput y\nstate s {\n    param a, b\n    constraint y = a*b*x\n}\n");
        let found = find(&m.states[0], &outputs(&m), &Budget::unlimited()).unwrap();
        assert!(found.is_empty(), "{found:?}");
    }

    #[test]
    fn the_kernel_of_a_small_system() {
        // x + y = 0 and y - 2z = 0: kernel (-2, 2, 1).
        let one = || Q::from_integer(1.into());
        let rows = vec![
            vec![(0, one()), (1, one())],
            vec![(1, one()), (2, Q::from_integer((-2).into()))],
        ];
        let k = kernel_mod_prime(rows.into_iter(), 3).unwrap();
        assert_eq!(k.len(), 1);
        let v: Vec<Q> = k[0].iter().map(|&x| lift(x).unwrap()).collect();
        assert_eq!(
            v,
            vec![
                Q::from_integer((-2).into()),
                Q::from_integer(2.into()),
                Q::from_integer(1.into())
            ]
        );
    }
}
