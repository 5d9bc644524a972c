//! The staircase of a zero-dimensional ideal: its standard monomials (those
//! no leading monomial divides), a basis of the quotient ring. Any field.

use super::budget::{Budget, Exceeded};
use super::monomial::{Monomial, MonomialOrder};
use super::poly::Poly;

/// The smallest `k` with `x_i^k` a leading monomial, for each variable;
/// `None` if some variable has none (the ideal is not zero-dimensional).
/// Any field: FGLM (`fglm.rs`) reads the staircase of Z/p bases too.
pub fn pure_power_bounds<F: super::field::Field>(
    gb: &[Poly<F>],
    nvars: usize,
    order: &MonomialOrder,
) -> Option<Vec<u32>> {
    let mut bounds: Vec<Option<u32>> = vec![None; nvars];
    for g in gb {
        let Some((lm, _)) = g.leading_term(order) else {
            continue;
        };
        if lm.is_one() {
            return Some(vec![0; nvars]);
        }
        let support: Vec<usize> = (0..nvars).filter(|&v| lm.0[v] > 0).collect();
        if let [v] = support[..] {
            let e = lm.0[v];
            bounds[v] = Some(bounds[v].map_or(e, |b| b.min(e)));
        }
    }
    bounds.into_iter().collect()
}

/// The standard monomials (those no leading monomial divides) of a
/// zero-dimensional ideal, ascending lex; `None` if not zero-dimensional.
pub fn standard_monomials<F: super::field::Field>(
    gb: &[Poly<F>],
    nvars: usize,
    order: &MonomialOrder,
    budget: &Budget,
) -> Result<Option<Vec<Monomial>>, Exceeded> {
    let Some(bounds) = pure_power_bounds(gb, nvars, order) else {
        return Ok(None);
    };
    let leads: Vec<Monomial> = gb
        .iter()
        .filter_map(|g| g.leading_term(order).map(|(m, _)| m.clone()))
        .collect();
    if leads.iter().any(|m| m.is_one()) {
        return Ok(Some(Vec::new()));
    }
    let mut out = Vec::new();
    let mut current = Monomial::one(nvars);
    walk(0, &mut current, &bounds, &leads, &mut out, budget)?;
    Ok(Some(out))
}

/// Depth-first over exponent vectors; a monomial divisible by a leading
/// monomial has only such multiples, so the branch stops there.
fn walk(
    var: usize,
    current: &mut Monomial,
    bounds: &[u32],
    leads: &[Monomial],
    out: &mut Vec<Monomial>,
    budget: &Budget,
) -> Result<(), Exceeded> {
    if var == bounds.len() {
        out.push(current.clone());
        budget.check_terms(out.len() as u64)?;
        if out.len().is_multiple_of(1024) {
            budget.check()?;
        }
        return Ok(());
    }
    for e in 0..bounds[var] {
        current.0[var] = e;
        if leads.iter().any(|l| l.divides(current)) {
            break;
        }
        walk(var + 1, current, bounds, leads, out, budget)?;
    }
    current.0[var] = 0;
    Ok(())
}
