//! Rational sample points of every open cell of a cylindrical algebraic
//! decomposition of R^d adapted to some polynomials (an open CAD): a point
//! of each connected part of the complement of their zero sets, however
//! thin, without drawing at random.
//!
//! Projection (the last variable first): for the square-free product P of
//! the polynomials that involve x, its leading coefficient in x and an
//! element of the elimination ideal <P, dP/dx> (which vanishes where two of
//! their roots meet), with the contents in x. Over a connected open set of
//! R^(d-1) where none of them vanishes, the real roots of P in x are
//! continuous, distinct and bounded, so they cut the cylinder into the same
//! sectors all along it (the projection of McCallum and Brown, restricted to
//! full-dimensional cells). Lifting: a rational point of every open
//! interval between the real roots above each sample of the cell below.

use crate::algebra::gcd::{exact_division, gcd_all, gcd_within};
use crate::algebra::groebner::groebner_basis;
use crate::algebra::real_roots::{isolate_real_roots, refine, Interval};
use crate::algebra::univariate::UPoly;
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly, Q};
use num_traits::{One, Zero};

/// Rational points of R^d (the polynomials' ring, `d` variables), at least
/// one in every open cell of the CAD adapted to `polys` (`per_gap` in each
/// interval of the last variable); `None` when
/// there would be more than `max_points`, or a projection degenerated.
pub fn open_cell_samples(
    polys: &[QPoly],
    d: usize,
    per_gap: usize,
    max_points: usize,
    budget: &Budget,
) -> Result<Option<Vec<Vec<Q>>>, Exceeded> {
    // levels[k]: the polynomials in the first k + 1 variables whose last
    // variable is k.
    let mut levels: Vec<Vec<QPoly>> = vec![Vec::new(); d];
    let mut current: Vec<QPoly> = polys.iter().filter(|p| !p.is_constant()).cloned().collect();
    for k in (0..d).rev() {
        let (here, below): (Vec<QPoly>, Vec<QPoly>) =
            current.into_iter().partition(|p| p.uses_var(k));
        current = below;
        if k == 0 {
            levels[0] = here;
            break;
        }
        let Some((basis, mut down)) = project(&here, k, budget)? else {
            return Ok(None);
        };
        current.append(&mut down);
        current.retain(|p| !p.is_constant());
        dedupe(&mut current);
        levels[k] = basis;
    }
    let mut points: Vec<Vec<Q>> = vec![vec![Q::zero(); d]];
    for (k, level) in levels.iter().enumerate() {
        let mut next = Vec::new();
        for p in &points {
            budget.check()?;
            let lifted: Vec<UPoly> = level.iter().map(|g| at_point(g, p, k)).collect();
            // Several points per gap at the last level only (one of them
            // may be special for a check the caller makes).
            let here = if k + 1 == d { per_gap } else { 1 };
            for x in gap_points(&lifted, here, budget)? {
                let mut q = p.clone();
                q[k] = x;
                next.push(q);
            }
            if next.len() > max_points {
                return Ok(None);
            }
        }
        points = next;
    }
    Ok(Some(points))
}

/// A level's polynomials (pairwise coprime, square-free, primitive in its
/// variable), and the polynomials it passes to the level below.
type Projected = (Vec<QPoly>, Vec<QPoly>);

/// A square-free basis of the primitive parts in `x` of `here`, and what
/// the level below needs: the contents, each one's leading coefficient
/// and discriminant's elimination element, and each pair's resultant's
/// (pairwise, not of their product: far smaller bases). `None` when an
/// ideal has no element free of `x` (it cannot, for coprime square-free
/// polynomials; a budget that cut the basis short).
fn project(here: &[QPoly], x: usize, budget: &Budget) -> Result<Option<Projected>, Exceeded> {
    let mut down = Vec::new();
    let mut basis: Vec<QPoly> = Vec::new();
    for p in here {
        let content = content_in(p, x);
        let part = if content.is_constant() {
            p.clone()
        } else {
            down.push(content.clone());
            exact_division(p, &content).unwrap_or_else(|| p.clone())
        };
        let common = gcd_within(&part, &part.derivative(x), budget)?;
        basis.push(exact_division(&part, &common).unwrap_or(part));
    }
    let basis = coprime(basis, x, budget)?;
    for (i, p) in basis.iter().enumerate() {
        down.push(coefficient_of_top(p, x));
        match elimination_element(p, &p.derivative(x), x, budget)? {
            Some(d) => down.push(d),
            None => return Ok(None),
        }
        for q in &basis[i + 1..] {
            match elimination_element(p, q, x, budget)? {
                Some(r) => down.push(r),
                None => return Ok(None),
            }
        }
    }
    Ok(Some((basis, down)))
}

/// Polynomials in `x` split by their gcds until pairwise coprime (each
/// square-free stays so), without constants or repeats.
fn coprime(mut polys: Vec<QPoly>, x: usize, budget: &Budget) -> Result<Vec<QPoly>, Exceeded> {
    polys.retain(|p| p.degree_in(x) > 0);
    dedupe(&mut polys);
    'again: loop {
        budget.check()?;
        for i in 0..polys.len() {
            for j in i + 1..polys.len() {
                let g = gcd_within(&polys[i], &polys[j], budget)?;
                if g.degree_in(x) == 0 {
                    continue;
                }
                let (a, b) = (polys[i].clone(), polys[j].clone());
                polys.remove(j);
                polys.remove(i);
                for p in [exact_division(&a, &g), exact_division(&b, &g), Some(g)]
                    .into_iter()
                    .flatten()
                {
                    if p.degree_in(x) > 0 {
                        polys.push(p);
                    }
                }
                dedupe(&mut polys);
                continue 'again;
            }
        }
        return Ok(polys);
    }
}

/// The gcd of the coefficients of `p` in `x`.
fn content_in(p: &QPoly, x: usize) -> QPoly {
    let coeffs = coefficients_in(p, x);
    gcd_all(p.nvars(), coeffs.iter())
}

/// The coefficients of `p` as a polynomial in `x` (constant first).
pub fn coefficients_in(p: &QPoly, x: usize) -> Vec<QPoly> {
    let mut out = vec![Vec::new(); p.degree_in(x) as usize + 1];
    for (m, c) in p.terms() {
        let mut e = m.clone();
        let k = e.0[x] as usize;
        e.0[x] = 0;
        out[k].push((e, c.clone()));
    }
    out.into_iter()
        .map(|t| QPoly::from_terms(p.nvars(), t))
        .collect()
}

fn coefficient_of_top(p: &QPoly, x: usize) -> QPoly {
    coefficients_in(p, x)
        .pop()
        .unwrap_or_else(|| QPoly::zero(p.nvars()))
}

/// An element free of `x` of <p, q>, of least total degree: zero wherever
/// p and q share a root in x (for q = dp/dx, where two roots of p meet);
/// with the leading coefficients, where one goes to infinity.
fn elimination_element(
    p: &QPoly,
    q: &QPoly,
    x: usize,
    budget: &Budget,
) -> Result<Option<QPoly>, Exceeded> {
    let n = p.nvars();
    if q.degree_in(x) == 0 {
        // <p, q> holds q itself, free of x (1 for a constant).
        return Ok(Some(if q.is_zero() { p.clone() } else { q.clone() }).filter(|g| !g.uses_var(x)));
    }
    // x first, for the elimination order.
    let to: Vec<usize> = (0..n).map(|v| if v == x { 0 } else { v + 1 }).collect();
    let back: Vec<usize> = (0..n).map(|v| if v == 0 { x } else { v - 1 }).collect();
    let gens = [p.rename_vars(&to, n), q.rename_vars(&to, n)];
    let gb = groebner_basis(&gens, &MonomialOrder::Blocks(vec![1, n - 1]), budget)?;
    Ok(gb
        .iter()
        .filter(|g| !g.is_zero() && !g.uses_var(0))
        .min_by_key(|g| g.total_degree())
        .map(|g| g.rename_vars(&back, n)))
}

/// Primitive, without repeats.
fn dedupe(polys: &mut Vec<QPoly>) {
    let mut seen: Vec<QPoly> = Vec::new();
    for p in polys.drain(..) {
        let p = p.primitive();
        if !seen.contains(&p) && !seen.contains(&p.neg()) {
            seen.push(p);
        }
    }
    *polys = seen;
}

/// `g` with the first `k` variables set to `p`'s values, in variable `k`.
fn at_point(g: &QPoly, p: &[Q], k: usize) -> UPoly {
    let mut c = vec![Q::zero(); g.degree_in(k) as usize + 1];
    for (m, coeff) in g.terms() {
        let mut t = coeff.clone();
        for (v, &e) in m.0.iter().enumerate().take(k) {
            if e > 0 {
                t *= num_traits::pow(p[v].clone(), e as usize);
            }
        }
        c[m.0[k] as usize] += t;
    }
    UPoly::from_coeffs(c)
}

/// `per_gap` rational points (at most 3) of every open interval of the
/// line cut by the real roots of the non-zero `polys`, beyond them too.
pub fn gap_points(polys: &[UPoly], per_gap: usize, budget: &Budget) -> Result<Vec<Q>, Exceeded> {
    let roots = separated_roots(polys, budget)?;
    let two = Q::from_integer(2.into());
    let mut gaps: Vec<(Q, Q)> = roots
        .windows(2)
        .map(|w| (w[0].hi.clone(), w[1].lo.clone()))
        .collect();
    let (lo, hi) = match (roots.first(), roots.last()) {
        (Some(f), Some(l)) => (f.lo.clone(), l.hi.clone()),
        _ => (Q::zero(), Q::zero()),
    };
    gaps.push((&lo - &two, lo));
    gaps.push((hi.clone(), &hi + &two));
    let mut out = Vec::new();
    let k = per_gap.clamp(1, 3);
    for (a, b) in gaps {
        if a >= b {
            continue;
        }
        // The simplest rational of each k-th of the gap: small heights keep
        // the lifted polynomials, and every solve at the point, cheap.
        let step = (&b - &a) / Q::from_integer((k as i64).into());
        for i in 0..k {
            let lo = &a + &step * Q::from_integer((i as i64).into());
            let hi = &lo + &step;
            out.push(plain_between(&lo, &hi));
        }
    }
    Ok(out)
}

/// A rational of small height strictly between `a < b`, but no integer or
/// half or quarter where the gap allows: those are often where a model is
/// special (a normal along an axis, a symmetric point), and the caller's
/// checks would then skip the cell's point.
fn plain_between(a: &Q, b: &Q) -> Q {
    let mut x = simplest_between(a, b);
    for _ in 0..4 {
        if x.denom() > &4.into() {
            break;
        }
        let half = (&x + b) / Q::from_integer(2.into());
        x = simplest_between(&x, &half);
    }
    x
}

/// The rational of least denominator (then least numerator) strictly
/// between `a < b`, by their continued fractions.
pub fn simplest_between(a: &Q, b: &Q) -> Q {
    use num_traits::Signed;
    if a.is_negative() && b.is_positive() {
        return Q::zero();
    }
    if !b.is_positive() {
        return -simplest_between(&-b, &-a);
    }
    // 0 <= a < b.
    let next = a.floor() + Q::one();
    if &next < b {
        return next;
    }
    let floor = a.floor();
    let (lo, hi) = (a - &floor, b - &floor);
    // 0 <= lo < hi <= 1: 1/x maps (lo, hi) onto (1/hi, 1/lo).
    let inner = if lo.is_zero() {
        (Q::one() / &hi).floor() + Q::one()
    } else {
        simplest_between(&(Q::one() / &hi), &(Q::one() / &lo))
    };
    floor + Q::one() / inner
}

/// The isolating intervals of the real roots of the product of the
/// non-zero `polys`, in order and refined until no two touch, so that
/// every gap between them holds a point.
pub fn separated_roots(polys: &[UPoly], budget: &Budget) -> Result<Vec<Interval>, Exceeded> {
    let product = polys
        .iter()
        .filter(|p| !p.is_zero())
        .fold(UPoly::one(), |acc, p| acc.mul(p))
        .squarefree_part();
    let mut roots = isolate_real_roots(&product);
    roots.sort_by(|a, b| a.lo.cmp(&b.lo));
    for _ in 0..200 {
        budget.check()?;
        let touching: Vec<usize> = (1..roots.len())
            .filter(|&i| roots[i - 1].hi >= roots[i].lo)
            .collect();
        if touching.is_empty() {
            break;
        }
        for i in touching {
            for j in [i - 1, i] {
                let w = roots[j].width() / Q::from_integer(4.into());
                roots[j] = refine(&product, &roots[j], &w);
            }
        }
    }
    Ok(roots)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::Signed;

    fn polys(text: &str) -> Vec<QPoly> {
        crate::algebra::reader::parse_system(&format!("vars a, b\n{text}"))
            .expect("parses")
            .polys
    }

    fn signs(polys: &[QPoly], x: &[Q]) -> Vec<bool> {
        polys.iter().map(|p| p.eval(x).is_positive()).collect()
    }

    /// Every sign vector of the two discs' complement that a fine grid
    /// meets is met by a sample too (the thin lens between the circles
    /// included).
    #[test]
    fn every_open_cell_of_two_circles_is_sampled() {
        let polys = polys("a^2 + b^2 - 1, (a - 199/100)^2 + b^2 - 1");
        let samples = open_cell_samples(&polys, 2, 1, 1000, &Budget::unlimited())
            .unwrap()
            .expect("small");
        let found: Vec<Vec<bool>> = samples.iter().map(|x| signs(&polys, x)).collect();
        // The lens a in (0.99, 1), |b| small: inside both.
        assert!(found.contains(&vec![false, false]));
        assert!(found.contains(&vec![true, false]));
        assert!(found.contains(&vec![false, true]));
        assert!(found.contains(&vec![true, true]));
        for x in &samples {
            assert!(polys.iter().all(|p| !p.eval(x).is_zero()));
        }
    }

    /// A thin wedge `0 < b - 100*a`, `b < 101*a` with b > 0 is visited.
    #[test]
    fn a_thin_wedge_is_sampled() {
        let polys = polys("b - 100*a, 101*a - b");
        let samples = open_cell_samples(&polys, 2, 1, 1000, &Budget::unlimited())
            .unwrap()
            .expect("small");
        assert!(samples
            .iter()
            .any(|x| polys.iter().all(|p| p.eval(x).is_positive())));
    }

    #[test]
    fn the_simplest_rational_of_an_interval() {
        let q = |n: i64, d: i64| Q::new(n.into(), d.into());
        assert_eq!(simplest_between(&q(1, 3), &q(1, 2)), q(2, 5));
        assert_eq!(simplest_between(&q(-1, 3), &q(1, 2)), q(0, 1));
        assert_eq!(simplest_between(&q(-7, 2), &q(-3, 1)), q(-10, 3));
        assert_eq!(simplest_between(&q(2, 1), &q(3, 1)), q(5, 2));
        assert_eq!(simplest_between(&q(314, 100), &q(315, 100)), q(22, 7));
        assert_eq!(simplest_between(&q(1, 1), &q(5, 1)), q(2, 1));
    }

    /// Three variables: the thin cap of the ball above c = 99/100.
    #[test]
    fn a_thin_cap_of_a_ball_is_sampled() {
        let polys =
            crate::algebra::reader::parse_system("vars a, b, c\n1 - a^2 - b^2 - c^2, c - 99/100")
                .expect("parses")
                .polys;
        let samples = open_cell_samples(&polys, 3, 1, 4000, &Budget::unlimited())
            .unwrap()
            .expect("small");
        assert!(samples
            .iter()
            .any(|x| polys.iter().all(|p| p.eval(x).is_positive())));
        for x in &samples {
            assert!(polys.iter().all(|p| !p.eval(x).is_zero()));
        }
    }

    #[test]
    fn too_many_cells_are_refused() {
        let polys = polys("(a^2 - 1)*(a^2 - 4)*(b^2 - 1)*(b^2 - 9)");
        let samples = open_cell_samples(&polys, 2, 3, 10, &Budget::unlimited()).unwrap();
        assert!(samples.is_none());
    }
}
