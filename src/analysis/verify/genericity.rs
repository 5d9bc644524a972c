//! Whether the random point told the truth (SPEC §3: "state the
//! probability that a random point misled the verdict, or verify it").
//!
//! The identity system at a point q is the fibre over q of the family in
//! which q is left symbolic (`identity::parametric_identity_system`). Let G
//! be a Gröbner basis of the family in a block order (p, z) > q. By
//! Kalkbrener's specialisation theorem (J. Symb. Comp. 24, 1997), for q in
//! V(I ∩ Q[q]) the elements of G whose leading coefficient (a polynomial
//! in q) does not vanish at q specialise to a Gröbner basis of the fibre.
//! When their leading monomials generate those of all of G, the fibre at q
//! has G's staircase, and so does the fibre at every q' of V(I ∩ Q[q]) where
//! the same leading coefficients do not vanish: the same dimension and the
//! same number of complex solutions, counted with multiplicity. The points
//! where one vanishes form a proper algebraic subset of each component
//! through q, so q is verified to be generic rather than assumed to be.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::hermite::TracedQuotient;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::note::Note;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::solved::Solved;
use num_traits::Zero;
use std::time::{Duration, Instant};

use crate::algebra::Q;

/// The longest a verification may take, on top of the analysis's own
/// deadline: it explains a verdict, so it must not hold one up for long.
pub const TIME_CAP: Duration = Duration::from_secs(1);

/// The most critical pairs a verification's Gröbner basis may take: a
/// limit in work, not time. The example files need at most about 550 when
/// Buchberger over Q gives way to the modular path (as it does on a busy
/// machine), so this leaves room for either path and the outcome does not
/// depend on the machine's speed.
pub const MAX_PAIRS: u64 = 1500;

/// What the family says about the fibre at q.
#[derive(Clone, Debug, PartialEq)]
pub enum Fibre {
    /// q is off the exceptional set: the fibre's leading monomials (in the
    /// first block, minimal generators, sorted) are the generic ones.
    Generic { leading: Vec<Vec<u32>> },
    /// An element of I ∩ Q[q] is non-zero at q: every fibre where it does
    /// not vanish is empty. The element is given.
    Empty { witness: QPoly },
    /// A needed leading coefficient vanishes at q: q is special, and the
    /// verdict drawn at q may differ from the generic one.
    Special,
}

/// The budget of a verification: the analysis's, cut to `TIME_CAP` and
/// `MAX_PAIRS`.
pub fn capped(budget: &Budget) -> Budget {
    let mut b = budget.clone();
    let cap = Instant::now() + TIME_CAP;
    if b.deadline.is_none_or(|d| d > cap) {
        b.deadline = Some(cap);
        b.time_limit = Some(TIME_CAP);
    }
    b.max_pairs = b.max_pairs.min(MAX_PAIRS);
    b
}

/// Whether a failed verification must stop the analysis (it was
/// cancelled) rather than only go unverified.
pub fn must_stop(e: &Exceeded) -> bool {
    e.is_fatal()
}

/// The fibre at `q` (values of the system's trailing `parameters`
/// variables) of a parametric system.
pub fn fibre(system: &IdentitySystem, q: &[Q], budget: &Budget) -> Result<Fibre, Exceeded> {
    let m = system.nvars() - system.parameters;
    fibre_in(&system.generators(), &[m], q, budget)
}

/// `fibre` for generators whose last `q.len()` variables are the
/// parameters, the others ordered by the blocks `main` (an elimination
/// order among them, when there are several).
pub fn fibre_in(
    generators: &[QPoly],
    main: &[usize],
    q: &[Q],
    budget: &Budget,
) -> Result<Fibre, Exceeded> {
    let m: usize = main.iter().sum();
    let n = m + q.len();
    let mut blocks = main.to_vec();
    blocks.push(q.len());
    let order = MonomialOrder::Blocks(blocks);
    let gb = groebner_basis(generators, &order, budget)?;
    let mut at_q: Vec<Q> = vec![Q::zero(); m];
    at_q.extend_from_slice(q);
    let mut all: Vec<Vec<u32>> = Vec::new();
    let mut good: Vec<Vec<u32>> = Vec::new();
    for g in &gb {
        budget.check()?;
        let Some((lm, _)) = g.leading_term(&order) else {
            continue;
        };
        let main = lm.0[..m].to_vec();
        if main.iter().all(|&e| e == 0) {
            // g ∈ I ∩ Q[q].
            if !g.eval(&at_q).is_zero() {
                return Ok(Fibre::Empty { witness: g.clone() });
            }
            continue;
        }
        // The coefficient of the main block's leading monomial, in Q[q].
        let lc = QPoly::from_terms(
            n,
            g.terms()
                .iter()
                .filter(|(t, _)| t.0[..m] == main[..])
                .map(|(t, c)| {
                    let mut e = t.0.clone();
                    e[..m].fill(0);
                    (crate::algebra::Monomial(e), c.clone())
                }),
        );
        if !lc.eval(&at_q).is_zero() {
            good.push(main.clone());
        }
        all.push(main);
    }
    if !all.iter().all(|a| good.iter().any(|g| divides(g, a))) {
        return Ok(Fibre::Special);
    }
    Ok(Fibre::Generic {
        leading: minimal(good),
    })
}

/// Whether the monomial with exponents `a` divides that with `b`.
fn divides(a: &[u32], b: &[u32]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y)
}

/// The minimal generators of the monomial ideal of `monomials`, sorted.
pub fn minimal(mut monomials: Vec<Vec<u32>>) -> Vec<Vec<u32>> {
    monomials.sort();
    monomials.dedup();
    let keep: Vec<Vec<u32>> = monomials
        .iter()
        .filter(|b| !monomials.iter().any(|a| a != *b && divides(a, b)))
        .cloned()
        .collect();
    keep
}

/// The minimal leading monomials of a grevlex basis in `n` variables.
pub fn leading_of(gb: &[QPoly], n: usize) -> Vec<Vec<u32>> {
    minimal(
        gb.iter()
            .filter_map(|g| g.leading_term(&MonomialOrder::Grevlex))
            .map(|(lm, _)| {
                let mut e = lm.0.clone();
                e.resize(n, 0);
                e
            })
            .collect(),
    )
}

/// Whether the real solutions satisfying `positive` are as many at every
/// point near q as at q, given that the fibres near q have q's number of
/// complex solutions (a `Fibre::Generic`). True when every solution at q is
/// simple and no sign condition vanishes at any: the solutions then move
/// continuously, a simple real one stays real (its conjugate is itself),
/// a non-real one stays non-real, and strict signs persist.
pub fn real_count_is_stable(
    quotient: &TracedQuotient,
    positive: &[QPoly],
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let d = quotient.vdim();
    if quotient.distinct_where_nonzero(None, budget)? != d {
        return Ok(false);
    }
    for g in positive {
        if quotient.distinct_where_nonzero(Some(g), budget)? != d {
            return Ok(false);
        }
    }
    Ok(true)
}

/// What the check of a random point found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The verdict drawn at the point holds for every point off a proper
    /// algebraic subset (complex counts) and near it (real counts).
    Verified,
    /// The check did not finish, or its last step does not apply.
    Unverified,
    /// The point lies on the exceptional set: its verdict may be wrong.
    Special,
    /// The count of S(q) holds off a proper algebraic subset, but the
    /// parameters' numbers of values were found at q only: the point may
    /// be special for them, so it is drawn again.
    CountOnly,
}

/// A check and what to tell the user about it.
#[derive(Clone, Debug)]
pub struct Check {
    pub outcome: Outcome,
    pub note: String,
    /// The limit that stopped the check, when one did.
    pub limit: Option<Exceeded>,
}

impl Check {
    pub(crate) fn new(outcome: Outcome, note: String) -> Self {
        Check {
            outcome,
            note,
            limit: None,
        }
    }

    pub(crate) fn unverified(note: String) -> Self {
        Check::new(Outcome::Unverified, note)
    }

    /// Unverified because `limit` stopped it; `note` says where.
    pub(crate) fn stopped(note: String, limit: Exceeded) -> Self {
        Check {
            limit: Some(limit),
            ..Check::unverified(note)
        }
    }

    /// The check as a note of the verdict, after `prefix`.
    pub(crate) fn to_note(&self, prefix: &str) -> Note {
        let brief = match (&self.outcome, &self.limit) {
            (Outcome::Verified, _) => "verified generic".to_string(),
            (Outcome::CountOnly, _) => {
                "the count verified generic, the parameters' values found at the point only"
                    .to_string()
            }
            (Outcome::Special, _) => "the point is special (`--verbose` says why)".to_string(),
            (Outcome::Unverified, Some(limit)) => format!("not verified: {limit}"),
            (Outcome::Unverified, None) => "not verified (`--verbose` says why)".to_string(),
        };
        Note::Verification {
            brief: format!("{prefix}{brief}"),
            text: format!("{prefix}{}", self.note),
            limit: self.limit.clone(),
        }
    }
}

/// Checks the point `values` of the family `family` (whose fibre there
/// is `solved`) for the verdict drawn from it. `point` names the point in
/// the notes ("q").
pub fn check(
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    point: &str,
    budget: &Budget,
) -> Result<Check, Exceeded> {
    let budget = capped(budget);
    let found = match fibre(family, values, &budget) {
        Ok(f) => f,
        Err(e) if must_stop(&e) => return Err(e),
        Err(e) => {
            return Ok(Check::stopped(
                format!(
                "not verified to be generic: the Gröbner basis with {point} symbolic stopped ({e})"
            ),
                e,
            ))
        }
    };
    let generic = format!(
        "verified generic: in the Gröbner basis with {point} symbolic, block order (p, z) > {point}, no leading coefficient vanishes at {point}, so by Kalkbrener's specialisation theorem every {point}' satisfying the constraints off a proper algebraic subset"
    );
    let leading = match (found, solved.dim) {
        (Fibre::Special, _) => {
            return Ok(Check::new(Outcome::Special, format!(
                    "a leading coefficient of the Gröbner basis with {point} symbolic vanishes at {point}"
                )))
        }
        (Fibre::Empty { witness }, None) => {
            let note = if witness.is_constant() {
                format!("verified generic: the system has no solution for any {point}")
            } else {
                format!(
                    "verified generic: the system with {point} symbolic implies a polynomial in {point} alone, of degree {}, that does not vanish at {point}; every {point}' off its zero set gives no solution either",
                    witness.total_degree()
                )
            };
            return Ok(Check::new(Outcome::Verified, note));
        }
        (Fibre::Generic { leading }, Some(_)) => leading,
        _ => {
            return Ok(Check::unverified(format!(
                "not verified: internal error: the family and the system at {point} disagree"
            )))
        }
    };
    if leading != leading_of(&solved.gb, solved.system.nvars()) {
        return Ok(Check::unverified(format!(
            "not verified: internal error: the fibre at {point} disagrees with the family's basis"
        )));
    }
    let note = match (&solved.quotient, solved.dim) {
        (Some(quotient), _) => {
            let d = quotient.vdim();
            let stable = match real_count_is_stable(quotient, &solved.system.positive, &budget) {
                Ok(s) => s,
                Err(e) if must_stop(&e) => return Err(e),
                Err(e) => return Ok(Check::stopped(format!("not verified: {e}"), e)),
            };
            let solutions = if d == 1 {
                "1 complex solution".to_string()
            } else {
                format!("{d} complex solutions")
            };
            if !stable {
                if let Some(note) = sign_fails_identically(family, point, &budget)? {
                    return Ok(Check::new(Outcome::Verified, note));
                }
                // A multiple solution or one on a sign boundary: the real
                // count can change at every neighbour, so the point is
                // special (SPEC §3), not merely unverified.
                return Ok(Check::new(Outcome::Special, format!(
                        "{generic} has {solutions}, as {point} has, but a solution at {point} is multiple or on a sign boundary"
                    )));
            }
            format!(
                "{generic} has {solutions}, as {point} has; they are simple and no sign condition vanishes on them, so every {point}' near {point} has as many real ones"
            )
        }
        (None, Some(dim)) => {
            format!("{generic} gives a solution set of dimension {dim}, as {point} does")
        }
        (None, None) => unreachable!("matched above"),
    };
    Ok(Check::new(Outcome::Verified, note))
}

/// When a sign condition `g > 0` of the family vanishes on every solution
/// for every value of the point, the note saying so. A solution on that
/// sign's boundary then is not a special point but the rule: g lies in the
/// family's ideal (it reduces to 0 by the block basis), so g = 0 at every
/// solution of every fibre, no fibre has a solution with g > 0, and the
/// count of admissible real solutions, 0, holds everywhere.
fn sign_fails_identically(
    family: &IdentitySystem,
    point: &str,
    budget: &Budget,
) -> Result<Option<String>, Exceeded> {
    if family.positive.is_empty() {
        return Ok(None);
    }
    let m = family.nvars() - family.parameters;
    let order = MonomialOrder::Blocks(vec![m, family.parameters]);
    let gb = match groebner_basis(&family.generators(), &order, budget) {
        Ok(gb) => gb,
        Err(e) if must_stop(&e) => return Err(e),
        Err(_) => return Ok(None),
    };
    let vanishes = family
        .positive
        .iter()
        .any(|g| !g.is_constant() && crate::algebra::groebner::reduce(g, &gb, &order).is_zero());
    Ok(vanishes.then(|| {
        format!(
            "verified: a sign condition (> 0) lies in the ideal of the system with {point} symbolic, so it vanishes on every solution for every {point}' and no {point}' has a solution satisfying it"
        )
    }))
}

/// The fibre of a parametric system at `values` of its trailing
/// `parameters` variables, as a system of its own in the unknowns and
/// the z's: the same ring as the family's fibre, so the two staircases
/// compare (a system built at the point may drop a condition that is
/// constant there, and with it a z).
pub(crate) fn fibre_system(family: &IdentitySystem, values: &[Q]) -> IdentitySystem {
    let n = family.nvars();
    let m = n - family.parameters;
    let vals: Vec<Option<QPoly>> = (0..n)
        .map(|v| (v >= m).then(|| QPoly::constant(m, values[v - m].clone())))
        .collect();
    let keep: Vec<Option<usize>> = (0..n).map(|v| (v < m).then_some(v)).collect();
    let at = |p: &QPoly| p.substitute(&vals, &keep, m);
    let mut equations: Vec<QPoly> = Vec::new();
    for e in family.equations.iter().map(at) {
        if !e.is_zero() && !equations.contains(&e) {
            equations.push(e);
        }
    }
    IdentitySystem {
        unknowns: family.unknowns.clone(),
        names: family.names[..m].to_vec(),
        equations,
        nonzero: family.nonzero.iter().map(at).collect(),
        positive: family.positive.iter().map(at).collect(),
        notes: family.notes.clone(),
        coefficient_count: family.coefficient_count,
        input_conditions: Vec::new(),
        plain_nonzero: family.plain_nonzero.iter().map(at).collect(),
        parameters: 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::verify::input_conditions::input_point_conditions_hold;
    use crate::analysis::verify::persistence::map_persists;

    /// A family in one unknown p and one parameter q.
    fn family(equations: Vec<QPoly>) -> IdentitySystem {
        IdentitySystem {
            unknowns: vec![0],
            names: vec!["p".into(), "q".into()],
            equations,
            nonzero: vec![],
            positive: vec![],
            notes: vec![],
            coefficient_count: 0,
            input_conditions: vec![],
            plain_nonzero: vec![],
            parameters: 1,
        }
    }

    fn poly(terms: &[(i64, u32, u32)]) -> QPoly {
        QPoly::from_terms(
            2,
            terms.iter().map(|&(c, ep, eq)| {
                (
                    crate::algebra::Monomial(vec![ep, eq]),
                    Q::from_integer(c.into()),
                )
            }),
        )
    }

    fn q(v: i64) -> Vec<Q> {
        vec![Q::from_integer(v.into())]
    }

    #[test]
    fn a_point_off_the_leading_coefficients_has_the_generic_staircase() {
        // q p - q: p = 1 for every q but 0, where every p solves it.
        let f = family(vec![poly(&[(1, 1, 1), (-1, 0, 1)])]);
        let b = Budget::unlimited();
        assert_eq!(
            fibre(&f, &q(2), &b).unwrap(),
            Fibre::Generic {
                leading: vec![vec![1]]
            }
        );
        assert_eq!(fibre(&f, &q(0), &b).unwrap(), Fibre::Special);
    }

    #[test]
    fn an_elimination_ideal_element_non_zero_at_the_point_proves_it_empty() {
        // p q - 1 and q - 2: only q = 2 has a solution.
        let f = family(vec![
            poly(&[(1, 1, 1), (-1, 0, 0)]),
            poly(&[(1, 0, 1), (-2, 0, 0)]),
        ]);
        let b = Budget::unlimited();
        match fibre(&f, &q(5), &b).unwrap() {
            Fibre::Empty { witness } => assert_eq!(witness, poly(&[(1, 0, 1), (-2, 0, 0)])),
            other => panic!("expected an empty fibre, got {other:?}"),
        }
        assert_eq!(
            fibre(&f, &q(2), &b).unwrap(),
            Fibre::Generic {
                leading: vec![vec![1]]
            }
        );
    }

    #[test]
    fn a_map_persists_only_when_it_solves_the_family() {
        let b = Budget::unlimited();
        // p^2 - q^2: p = -q everywhere.
        let f = family(vec![poly(&[(1, 2, 0), (-1, 0, 2)])]);
        assert!(map_persists(&f, &q(-3), &q(3), true, &b).unwrap());
        // (p - q)(p - q^2 + 12) = p^2 - p q^2 + 12 p - p q + q^3 - 12 q:
        // p = -3 at q = 3 looks like p = -q, but is p = q^2 - 12.
        let f = family(vec![poly(&[
            (1, 2, 0),
            (-1, 1, 2),
            (12, 1, 0),
            (-1, 1, 1),
            (1, 0, 3),
            (-12, 0, 1),
        ])]);
        assert!(f.equations[0]
            .eval(&[Q::from_integer((-3).into()), Q::from_integer(3.into())])
            .is_zero());
        assert!(!map_persists(&f, &q(-3), &q(3), true, &b).unwrap());
        assert!(map_persists(&f, &q(3), &q(3), true, &b).unwrap());
    }

    /// The system in one unknown p (no parameters) with one condition
    /// imposed at the input point.
    fn with_condition(
        equations: Vec<QPoly>,
        at_point: QPoly,
        coefficients: Vec<QPoly>,
    ) -> IdentitySystem {
        let one = |p: QPoly| p.rename_vars(&[0, 0], 1);
        IdentitySystem {
            unknowns: vec![0],
            names: vec!["p".into()],
            equations: equations.into_iter().map(one).collect(),
            nonzero: vec![],
            positive: vec![],
            notes: vec![],
            coefficient_count: 0,
            input_conditions: vec![crate::analysis::system::identity::InputCondition {
                what: "c".into(),
                at_point: one(at_point),
                coefficients: coefficients.into_iter().map(one).collect(),
            }],
            plain_nonzero: vec![],
            parameters: 0,
        }
    }

    #[test]
    fn a_condition_at_the_input_point_may_lose_solutions() {
        let b = Budget::unlimited();
        // Every p solves; c = p - u is required non-zero at u* = 2, which
        // loses p = 2, where c is not identically zero.
        let lost = with_condition(
            vec![],
            poly(&[(1, 1, 0), (-2, 0, 0)]),
            vec![poly(&[(1, 1, 0)]), poly(&[(-1, 0, 0)])],
        );
        assert!(!input_point_conditions_hold(&lost, &b).unwrap());
        // p = 1 only, and c = (1 - p) u vanishes there identically: the
        // condition at u* = 2 excludes exactly what c != 0 excludes.
        let kept = with_condition(
            vec![poly(&[(1, 1, 0), (-1, 0, 0)])],
            poly(&[(2, 0, 0), (-2, 1, 0)]),
            vec![poly(&[(1, 0, 0), (-1, 1, 0)])],
        );
        assert!(input_point_conditions_hold(&kept, &b).unwrap());
    }

    #[test]
    fn minimal_generators_drop_multiples() {
        assert_eq!(
            minimal(vec![vec![2, 0], vec![1, 0], vec![0, 3], vec![1, 3]]),
            vec![vec![0, 3], vec![1, 0]]
        );
    }
}
