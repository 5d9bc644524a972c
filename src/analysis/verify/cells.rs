//! For a family with one parameter q (a state of one free parameter): the
//! points of q where the real count of the fibre can change, and a rational
//! point of every open interval between them, so that the parts of the
//! region are all visited, however thin (SPEC §3).
//!
//! Off the roots of these polynomials in q the admissible real solutions
//! keep their number on each interval:
//! * the leading coefficients of the basis with q symbolic (block order
//!   x > q): where none vanishes, the normal forms, hence the multiplication
//!   matrices, are continuous in q, so the solutions move continuously and
//!   stay bounded, and their number with multiplicity is constant;
//! * the discriminant in t of the eliminant P(t, q) of a separating linear
//!   form t = ℓ(x) (square-free part, leading coefficient too): where it is
//!   non-zero no two solutions meet, so a real one stays real and a pair of
//!   conjugate ones stays non-real;
//! * for each sign condition g, the eliminant of the family with g = 0: off
//!   its roots no solution crosses g = 0, so each keeps its sign.
//!
//! Each polynomial is an element of an elimination ideal (in q alone), so
//! its roots contain every such point. A polynomial that is zero (a
//! condition vanishing on a solution for every q, or no separating form)
//! leaves the family to the points drawn at random: `None`.

use crate::algebra::groebner::groebner_basis;
use crate::algebra::univariate::UPoly;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly, Q};
use crate::analysis::system::identity::IdentitySystem;
use num_traits::{Signed, Zero};

/// Linear forms tried for the eliminant.
const FORMS: usize = 3;

/// The rational points, one per open interval of the real line cut by the
/// polynomials above (three each, in case one is special), that satisfy
/// `region` (polynomials in q that must be positive); `None` when some
/// polynomial was zero. `distinct`: the number of distinct solutions of
/// the fibre at a generic q (the degree a separating form's eliminant has).
pub fn one_parameter_samples(
    family: &IdentitySystem,
    region: &[UPoly],
    distinct: usize,
    budget: &Budget,
) -> Result<Option<Vec<Q>>, Exceeded> {
    if family.parameters != 1 {
        return Ok(None);
    }
    let n = family.nvars();
    let main = n - 1;
    let gens = family.generators();
    let order = MonomialOrder::Blocks(vec![main, 1]);
    let mut border: Vec<UPoly> = region.to_vec();
    // The leading coefficients, and the elements in q alone.
    let gb = groebner_basis(&gens, &order, budget)?;
    for g in &gb {
        border.push(in_q(&leading_coefficient(g, main, &order), n - 1));
    }
    // Each sign condition's crossings.
    for c in &family.positive {
        let mut with = gens.clone();
        with.push(c.clone());
        let gb = groebner_basis(&with, &order, budget)?;
        match gb.iter().find(|g| only_q(g, n - 1)) {
            Some(g) => border.push(in_q(g, n - 1)),
            None => return Ok(None),
        }
    }
    // Collisions.
    match collisions(&gens, main, distinct, budget)? {
        Some(d) => border.extend(d),
        None => return Ok(None),
    }
    Ok(Some(samples(&border, region, budget)?))
}

fn only_q(g: &QPoly, q: usize) -> bool {
    !g.is_zero() && g.vars().iter().all(|&v| v == q)
}

/// A polynomial in variable `q` alone as a univariate one.
fn in_q(g: &QPoly, q: usize) -> UPoly {
    let mut c = vec![Q::zero(); g.degree_in(q) as usize + 1];
    for (m, coeff) in g.terms() {
        c[m.0[q] as usize] = coeff.clone();
    }
    UPoly::from_coeffs(c)
}

/// The coefficient, in the last block, of `g`'s leading monomial in the
/// first `main` variables.
fn leading_coefficient(g: &QPoly, main: usize, order: &MonomialOrder) -> QPoly {
    let Some((lm, _)) = g.leading_term(order) else {
        return QPoly::zero(g.nvars());
    };
    let head = &lm.0[..main];
    QPoly::from_terms(
        g.nvars(),
        g.terms()
            .iter()
            .filter(|(t, _)| &t.0[..main] == head)
            .map(|(t, c)| {
                let mut e = t.0.clone();
                e[..main].fill(0);
                (crate::algebra::Monomial(e), c.clone())
            }),
    )
}

/// The discriminant and leading coefficient of the eliminant of a
/// separating linear form, in q; `None` when no form tried separates.
fn collisions(
    gens: &[QPoly],
    main: usize,
    distinct: usize,
    budget: &Budget,
) -> Result<Option<Vec<UPoly>>, Exceeded> {
    let n = main + 1;
    // Ring (x, t, q): x keep their indices, t = main, q = main + 1.
    let lift: Vec<usize> = (0..n)
        .map(|v| if v < main { v } else { main + 1 })
        .collect();
    let lifted: Vec<QPoly> = gens.iter().map(|g| g.rename_vars(&lift, n + 1)).collect();
    let t = QPoly::q_var(n + 1, main);
    for form in 0..FORMS {
        budget.check()?;
        let mut ell = QPoly::zero(n + 1);
        for v in 0..main {
            let c = ((v + 2) as i64).pow(form as u32 + 1);
            ell = &ell + &QPoly::q_var(n + 1, v).scale(&Q::from_integer(c.into()));
        }
        let mut with = lifted.clone();
        with.push(&t - &ell);
        let order = MonomialOrder::Blocks(vec![main, 2]);
        let gb = groebner_basis(&with, &order, budget)?;
        // Eliminants in (t, q), the one of least degree in t.
        let Some(p) = gb
            .iter()
            .filter(|g| g.vars().iter().all(|&v| v >= main) && g.degree_in(main) > 0)
            .min_by_key(|g| g.degree_in(main))
        else {
            return Ok(None);
        };
        // To the ring (t, q).
        let down: Vec<usize> = (0..=n).map(|v| v.saturating_sub(main)).collect();
        let p = p.rename_vars(&down, 2);
        let dp = p.derivative(0);
        let common = crate::algebra::gcd::gcd_within(&p, &dp, budget)?;
        let p = crate::algebra::gcd::exact_division(&p, &common).unwrap_or(p);
        if p.degree_in(0) as usize != distinct {
            continue;
        }
        let gb2 = groebner_basis(
            &[p.clone(), p.derivative(0)],
            &MonomialOrder::Blocks(vec![1, 1]),
            budget,
        )?;
        let Some(disc) = gb2.iter().find(|g| only_q(g, 1)) else {
            continue;
        };
        let top = leading_coefficient(&p, 1, &MonomialOrder::Blocks(vec![1, 1]));
        return Ok(Some(vec![in_q(disc, 1), in_q(&top, 1)]));
    }
    Ok(None)
}

/// Three rational points of each open interval between the real roots of
/// the non-zero `polys` (and beyond them) where every `region` polynomial
/// is positive.
fn samples(polys: &[UPoly], region: &[UPoly], budget: &Budget) -> Result<Vec<Q>, Exceeded> {
    let roots = crate::analysis::verify::open_sets::separated_roots(polys, budget)?;
    let fractions = [(37, 101), (61, 97), (13, 29)];
    let mut out: Vec<Q> = Vec::new();
    let mut gaps: Vec<(Q, Q)> = roots
        .windows(2)
        .map(|w| (w[0].hi.clone(), w[1].lo.clone()))
        .collect();
    let (lo, hi) = match (roots.first(), roots.last()) {
        (Some(f), Some(l)) => (f.lo.clone(), l.hi.clone()),
        _ => (Q::zero(), Q::zero()),
    };
    gaps.push((&lo - &Q::from_integer(2.into()), lo));
    gaps.push((hi.clone(), &hi + &Q::from_integer(2.into())));
    for (a, b) in gaps {
        if a >= b {
            continue;
        }
        for (num, den) in fractions {
            let x = &a + &(&b - &a) * Q::new(num.into(), den.into());
            if region.iter().all(|r| r.eval(&x).is_positive()) {
                out.push(x);
            }
        }
    }
    Ok(out)
}

/// Parameter points of `state` (one free parameter, no parameter
/// equations) in every interval of `one_parameter_samples` for `family`
/// (whose parameter is the state's), `solved` the fibre at a generic
/// point; none when that does not apply or did not finish.
pub fn state_points(
    state: &crate::model::StateModel,
    family: &IdentitySystem,
    solved: &crate::analysis::system::solved::Solved,
    budget: &Budget,
) -> Result<Vec<Vec<Q>>, Exceeded> {
    use crate::analysis::verify::genericity::{capped, must_stop};
    let [v] = state.unknowns()[..] else {
        return Ok(Vec::new());
    };
    let Some(quotient) = solved.quotient.as_ref().filter(|_| solved.dim == Some(0)) else {
        return Ok(Vec::new());
    };
    if !state.param_equations().is_empty() {
        return Ok(Vec::new());
    }
    let conds = crate::analysis::system::generic::Conditions::of_state(state);
    let region: Vec<UPoly> = conds
        .positive
        .iter()
        .filter(|p| p.vars().iter().all(|&w| w == v))
        .map(|p| in_q(p, v))
        .collect();
    let step = capped(budget);
    let found = quotient
        .distinct_where_nonzero(None, &step)
        .and_then(|distinct| one_parameter_samples(family, &region, distinct, &step));
    match found {
        Ok(Some(xs)) => Ok(xs
            .into_iter()
            .map(|x| {
                let mut p = vec![Q::zero(); state.nvars()];
                p[v] = x;
                p
            })
            .collect()),
        Ok(None) => Ok(Vec::new()),
        Err(e) if must_stop(&e) => Err(e),
        Err(_) => Ok(Vec::new()),
    }
}
