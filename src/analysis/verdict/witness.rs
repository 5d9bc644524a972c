//! The witness of a distinguishable pair: the first Taylor coefficient
//! whose equation a_α(p, u0) = b_α(q, u0) alone (with H and the
//! assumptions of the second state) has no solution — the paper's
//! a21 = b21 (eq. 21) for the two peg-in-hole states.

use crate::algebra::modular::groebner_mod_prime;
use crate::algebra::real_roots::count_real_roots;
use crate::algebra::univariate::UPoly;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::form::io_form::{input_output_form_within, IoFormError};
use crate::analysis::form::taylor::{state_min_order, taylor_values_within, Coefficient};
use crate::analysis::system::generic::Rng;
use crate::analysis::system::identity::{identity_system, IdentitySystem, Side};
use crate::analysis::system::param_point::param_point;
use crate::analysis::system::solved::Solved;
use crate::analysis::system::variables::InputKey;
use crate::analysis::verdict::taylor_table::{at_point, coefficient_name, coefficient_system};
use crate::analysis::Options;
use crate::model::{Model, StateModel};
use num_traits::Zero;
use std::collections::HashMap;

use crate::algebra::Q;

/// A generic input point for every input of the model (plain value and a
/// rational point of the unit circle for its cos/sin).
pub fn model_input_point(model: &Model, rng: &mut Rng) -> HashMap<InputKey, Q> {
    let mut u = HashMap::new();
    for i in 0..model.inputs.len() {
        u.insert(InputKey::Plain(i), rng.rational());
        let (c, s) = crate::analysis::system::generic::circle_point(&rng.rational());
        u.insert(InputKey::Cos(i), c);
        u.insert(InputKey::Sin(i), s);
    }
    u
}

fn state_values(state: &StateModel, u0: &HashMap<InputKey, Q>) -> Vec<Option<Q>> {
    (0..state.nvars())
        .map(|v| {
            crate::analysis::system::variables::input_key(state, v)
                .and_then(|k| u0.get(&k).cloned())
        })
        .collect()
}

/// Whether the system's image modulo a large prime has positive dimension
/// (its solution set over Q then almost surely does too). Only used to skip
/// candidates; a witness is always confirmed over Q.
fn positive_dimensional_mod_p(
    sys: &crate::analysis::system::identity::IdentitySystem,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let order = MonomialOrder::Grevlex;
    let Some(gb) = groebner_mod_prime(&sys.generators(), &order, budget)? else {
        return Ok(false);
    };
    let n = sys.nvars();
    let leads: Vec<Vec<usize>> = gb
        .iter()
        .filter_map(|p| p.leading_term(&order))
        .map(|(m, _)| (0..n).filter(|&v| m.0[v] > 0).collect())
        .collect();
    if leads.iter().any(|s| s.is_empty()) {
        return Ok(false);
    }
    // Positive-dimensional exactly when some variable is independent: no
    // leading monomial is a pure power of it.
    Ok((0..n).any(|v| !leads.iter().any(|s| s.as_slice() == [v])))
}

/// Whether `sys` (at most one coefficient equation, with H and the
/// conditions) has a real solution on an axis line through `q`, a point
/// satisfying H and the conditions: found exactly, it proves the equation
/// can be matched, so the coefficient is no witness. Only lines along an
/// unknown that H and the conditions do not use are tried; a `false` says
/// nothing.
fn real_solution_on_a_line(sys: &IdentitySystem, q: &[Q]) -> bool {
    let k = sys.nunknowns();
    let (coefficient, rest) = sys
        .equations
        .split_at(sys.coefficient_count.min(sys.equations.len()));
    let at_q = |p: &QPoly| p.eval(&q[..k.min(p.nvars())]);
    let holds_at_q = rest.iter().all(|h| at_q(h).is_zero())
        && sys.nonzero.iter().all(|d| !at_q(d).is_zero())
        && sys.positive.iter().all(|d| at_q(d) > Q::zero());
    if q.len() < k || !holds_at_q {
        return false;
    }
    let [e] = coefficient else {
        // No coefficient equation left: q itself is a solution.
        return coefficient.is_empty();
    };
    (0..k).any(|x| {
        let free = rest
            .iter()
            .chain(&sys.nonzero)
            .chain(&sys.positive)
            .all(|p| !p.uses_var(x));
        if !free {
            return false;
        }
        // e on the line q + t * e_x, as a polynomial in t.
        let n = e.nvars();
        let values: Vec<Option<QPoly>> = (0..n)
            .map(|v| (v != x).then(|| QPoly::constant(1, q.get(v).cloned().unwrap_or_default())))
            .collect();
        let keep: Vec<Option<usize>> = (0..n).map(|v| (v == x).then_some(0)).collect();
        let line = e.substitute(&values, &keep, 1);
        UPoly::from_qpoly(&line, 0)
            .is_some_and(|u| !u.is_constant() && (u.deg() % 2 == 1 || count_real_roots(&u) > 0))
    })
}

/// A coefficient that cannot match, with what the explanation of the pair
/// needs (see `present::explain_pair`).
#[derive(Clone, Debug)]
pub struct Witness {
    /// E.g. `a21 = b21`, where `a` is the first state's coefficient.
    pub text: String,
    /// Whether the first state of the pair is the one taken at a generic
    /// point (the left side).
    pub fixed_first: bool,
    /// The output and multi-index of the coefficient.
    pub output: usize,
    pub index: Vec<u32>,
    /// The coefficient of the fixed state and of the other, each in its
    /// own state's ring.
    pub fixed_value: crate::algebra::ratfunc::RatFunc,
    pub unknown_value: crate::algebra::ratfunc::RatFunc,
}

/// E.g. `a21 = b21`, where `a` is the first state's coefficient.
pub fn distinguishing_coefficient(
    model: &Model,
    a: &StateModel,
    b: &StateModel,
    options: &Options,
    budget: &Budget,
) -> Option<String> {
    distinguishing_witness(model, a, b, options, budget).map(|w| w.text)
}

/// The witness of `distinguishing_coefficient` with its coefficients.
pub fn distinguishing_witness(
    model: &Model,
    a: &StateModel,
    b: &StateModel,
    options: &Options,
    budget: &Budget,
) -> Option<Witness> {
    let first = one_way(model, a, b, "a", "b", options, budget)
        .ok()
        .flatten();
    first.or_else(|| {
        one_way(model, b, a, "b", "a", options, budget)
            .ok()
            .flatten()
    })
}

/// A coefficient of `fixed` (at a generic point) that `unknown` cannot
/// match on its own.
fn one_way(
    model: &Model,
    fixed: &StateModel,
    unknown: &StateModel,
    fixed_letter: &str,
    unknown_letter: &str,
    options: &Options,
    budget: &Budget,
) -> Result<Option<Witness>, Exceeded> {
    let forms = (
        input_output_form_within(model, fixed, budget),
        input_output_form_within(model, unknown, budget),
    );
    let (Ok(ff), Ok(fu)) = forms else {
        if let (Err(IoFormError::Exceeded(e)), _) | (_, Err(IoFormError::Exceeded(e))) = forms {
            return Err(e);
        }
        return Ok(None);
    };
    let (Some(gf), Some(gu)) = (&ff.explicit, &fu.explicit) else {
        return Ok(None);
    };
    let mut rng = Rng::for_task(
        options.seed,
        &format!("witness|{}|{}", fixed.name, unknown.name),
    );
    let u0 = model_input_point(model, &mut rng);
    let Some(p) = param_point(fixed, &state_values(fixed, &u0), &mut rng) else {
        return Ok(None);
    };
    let Some(q) = param_point(unknown, &state_values(unknown, &u0), &mut rng) else {
        return Ok(None);
    };
    // The unknown state's conditions and H, in its solve ring.
    let outs = |g: &[crate::algebra::ratfunc::RatFunc]| -> Vec<_> {
        g.iter()
            .map(|r| (r.num().clone(), r.den().clone()))
            .collect()
    };
    let gu = outs(gu);
    let _ = outs(gf);
    let (side_p, side_q) = Side::against_itself(unknown, &gu, &q);
    let base = identity_system(&side_p, &side_q, &state_values(unknown, &u0));
    // q in the order of the solve ring's unknowns.
    let q_unknowns: Vec<Q> = base.unknowns.iter().map(|&v| q[v].clone()).collect();
    let top = search_top(model, fixed, unknown);
    // Order by order, lowest first (the paper's argument stops at the first
    // coefficient that cannot match). The coefficients are expanded once
    // through the minimum order, and through `top` only when those all
    // match.
    let first = top - 1;
    let mut expanded: Option<(u32, Vec<Coefficient>, Vec<Coefficient>)> = None;
    for m in 0..=top {
        if expanded.as_ref().is_none_or(|(upto, _, _)| *upto < m) {
            let upto = if m <= first { first } else { top };
            expanded = Some((
                upto,
                taylor_values_within(model, fixed, &ff, upto, budget)?,
                taylor_values_within(model, unknown, &fu, upto, budget)?,
            ));
        }
        let (_, cf, cu) = expanded.as_ref().expect("expanded above");
        let by_index: HashMap<(usize, Vec<u32>), &Coefficient> = cu
            .iter()
            .map(|c| ((c.output, c.index.clone()), c))
            .collect();
        for c in cf.iter().filter(|c| c.index.iter().sum::<u32>() == m) {
            budget.check()?;
            let Some(value) = at_point(fixed, &c.value, &p, &u0) else {
                continue;
            };
            let Some(other) = by_index.get(&(c.output, c.index.clone())) else {
                continue;
            };
            let sys = coefficient_system(unknown, &[(other, value)], &base, &u0, true);
            if cannot_hold(sys, &q_unknowns, budget)? {
                return Ok(Some(Witness {
                    text: format!(
                        "{} = {}",
                        coefficient_name(fixed_letter, model, c),
                        coefficient_name(unknown_letter, model, other)
                    ),
                    fixed_first: fixed_letter == "a",
                    output: c.output,
                    index: c.index.clone(),
                    fixed_value: c.value.clone(),
                    unknown_value: other.value.clone(),
                }));
            }
        }
    }
    Ok(None)
}

/// The highest order the search for a witness goes to: one past the larger
/// of the two states' minimum orders (eq. 14, counting their parameters).
fn search_top(model: &Model, fixed: &StateModel, unknown: &StateModel) -> u32 {
    state_min_order(model, fixed).max(state_min_order(model, unknown)) + 1
}

/// Whether one coefficient equation (with H and the unknown state's
/// conditions) has no real solution: cheap tests for a solution first.
fn cannot_hold(sys: IdentitySystem, q_unknowns: &[Q], budget: &Budget) -> Result<bool, Exceeded> {
    if real_solution_on_a_line(&sys, q_unknowns) {
        return Ok(false);
    }
    if positive_dimensional_mod_p(&sys, budget)? {
        // Solvable for all but finitely many primes' worth of bad
        // luck: not a witness, and not worth an exact computation.
        return Ok(false);
    }
    let s = Solved::solve(sys, budget)?;
    Ok(match s.dim {
        None => true,
        Some(0) => s.count_real(budget)? == Some(0),
        Some(_) => false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::q;

    fn x(n: usize, i: usize) -> QPoly {
        QPoly::q_var(n, i)
    }

    /// Unknowns (c, s, d) on the unit circle c^2 + s^2 = 1, with `e` the
    /// coefficient equation and `c != 0`.
    fn system(e: QPoly) -> IdentitySystem {
        let n = 3;
        let h = &(&x(n, 0).pow(2) + &x(n, 1).pow(2)) - &QPoly::from_i64(n, 1);
        IdentitySystem {
            unknowns: vec![0, 1, 2],
            names: vec!["c".into(), "s".into(), "d".into()],
            equations: vec![e, h],
            nonzero: vec![x(n, 0)],
            positive: Vec::new(),
            notes: Vec::new(),
            coefficient_count: 1,
            input_conditions: vec![],
            plain_nonzero: vec![],
            parameters: 0,
        }
    }

    #[test]
    fn a_real_point_on_a_free_line_is_found_exactly() {
        let at = [q(3) / q(5), q(4) / q(5), q(7)];
        // d appears in nothing else: c*d - 5 = 0 has d = 25/3 on the line.
        let e = &x(3, 0).mul(&x(3, 2)) - &QPoly::from_i64(3, 5);
        assert!(real_solution_on_a_line(&system(e), &at));
        // d^2 + 1 = 0 has no real point on any line along d.
        let e = &x(3, 2).pow(2) + &QPoly::from_i64(3, 1);
        assert!(!real_solution_on_a_line(&system(e), &at));
        // d^2 - c = 0: even degree, two real roots (c = 3/5 > 0).
        let e = &x(3, 2).pow(2) - &x(3, 0);
        assert!(real_solution_on_a_line(&system(e), &at));
        // Only c and s, which H uses: nothing is claimed.
        let e = &x(3, 0) - &x(3, 1);
        assert!(!real_solution_on_a_line(&system(e), &at));
        // A point off the circle proves nothing.
        let off = [q(1), q(1), q(7)];
        let e = &x(3, 0).mul(&x(3, 2)) - &QPoly::from_i64(3, 5);
        assert!(!real_solution_on_a_line(&system(e), &off));
    }
}
