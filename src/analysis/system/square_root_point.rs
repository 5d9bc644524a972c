//! Rational points of an equation that no variable enters linearly, where
//! one variable v enters to degree 2: `A v^2 + B v + C = 0` has a rational
//! root exactly when its discriminant `D = B^2 - 4AC` is a rational square.
//! With all variables but v and one other, w, drawn at random, `t^2 = D(w)`
//! is a line or a conic in (w, t); a conic with one rational point (at
//! infinity when D's leading coefficient is a square, or at a small w)
//! has a rational point for every slope through it. So curved contacts
//! such as `(x - a)^2 + c^2*(y - b)^2 = r^2` or `y^2 = m^2*x^2` get random
//! points on their output surface, not only those where a symbol enters
//! linearly.

use crate::algebra::{QPoly, Q};
use crate::analysis::system::rng::Rng;
use num_traits::{One, Signed, Zero};

/// A random rational point of `e = 0` (values for each of its variables),
/// or `None` when no pair (v, w) gives a discriminant of degree at most 2
/// in w with a rational point found.
pub(crate) fn square_root_point(e: &QPoly, rng: &mut Rng) -> Option<Vec<(usize, Q)>> {
    let vars = e.vars();
    for &v in vars.iter().filter(|&&v| e.degree_in(v) == 2) {
        let others: Vec<usize> = vars.iter().copied().filter(|&x| x != v).collect();
        let choices: Vec<Option<usize>> = if others.is_empty() {
            vec![None]
        } else {
            others.iter().map(|&w| Some(w)).collect()
        };
        for w in choices {
            for _ in 0..2 {
                if let Some(point) = try_pair(e, v, w, &others, rng) {
                    return Some(vars.iter().map(|&x| (x, point[x].clone())).collect());
                }
            }
        }
    }
    None
}

/// One draw for the pair (v, w): the others at random, then w and v.
fn try_pair(
    e: &QPoly,
    v: usize,
    w: Option<usize>,
    others: &[usize],
    rng: &mut Rng,
) -> Option<Vec<Q>> {
    let mut point = vec![Q::zero(); e.nvars()];
    for &o in others.iter().filter(|&&o| Some(o) != w) {
        point[o] = rng.rational();
    }
    // e = A(w) v^2 + B(w) v + C(w), each dense in w.
    let mut abc: [Vec<Q>; 3] = Default::default();
    for (m, c) in e.terms() {
        let mut value = c.clone();
        for (x, &k) in m.0.iter().enumerate() {
            if x != v && Some(x) != w && k > 0 {
                value *= pow(&point[x], k);
            }
        }
        let dw = w.map_or(0, |w| m.0[w] as usize);
        let slot = &mut abc[m.0[v] as usize];
        if slot.len() <= dw {
            slot.resize(dw + 1, Q::zero());
        }
        slot[dw] += value;
    }
    let [c, b, a] = abc;
    let disc = sub(
        &mul(&b, &b),
        &scale(&mul(&a, &c), &Q::from_integer(4.into())),
    );
    let (w0, t) = square_point(&trim(disc), rng)?;
    if let Some(w) = w {
        point[w] = w0.clone();
    }
    let a0 = horner(&a, &w0);
    if a0.is_zero() {
        return None;
    }
    let t = if rng.below(2) == 0 { t } else { -t };
    point[v] = (-horner(&b, &w0) + t) / (Q::from_integer(2.into()) * a0);
    e.eval(&point).is_zero().then_some(point)
}

/// A random rational point (w, t) of `t^2 = d(w)`, `d` of degree at most 2.
fn square_point(d: &[Q], rng: &mut Rng) -> Option<(Q, Q)> {
    match d.len() {
        0 => Some((rng.rational(), Q::zero())),
        1 => Some((rng.rational(), rational_sqrt(&d[0])?)),
        2 => {
            // t^2 = d1 w + d0: any t gives w.
            let t = rng.rational();
            Some(((&t * &t - &d[0]) / &d[1], t))
        }
        3 => {
            let slope = rng.rational();
            // Through the point at infinity: t = r w + s with r^2 = d2.
            if let Some(r) = rational_sqrt(&d[2]) {
                let s = slope;
                let den = &d[1] - Q::from_integer(2.into()) * &r * &s;
                if den.is_zero() {
                    return None;
                }
                let w = (&s * &s - &d[0]) / den;
                let t = &r * &w + &s;
                return Some((w, t));
            }
            // Through a small rational point (w_b, t_b) with t_b^2 = d(w_b).
            let (wb, tb) = small_points().find_map(|wb| {
                let tb = rational_sqrt(&horner(d, &wb))?;
                Some((wb, tb))
            })?;
            let derivative = &d[1] + Q::from_integer(2.into()) * &d[2] * &wb;
            let den = &slope * &slope - &d[2];
            if den.is_zero() {
                return None;
            }
            let delta = (derivative - Q::from_integer(2.into()) * &tb * &slope) / den;
            Some((&wb + &delta, tb + slope * delta))
        }
        _ => None,
    }
}

fn small_points() -> impl Iterator<Item = Q> {
    let ints = [0i64, 1, -1, 2, -2, 3, -3, 4, -4];
    let halves = [1i64, -1, 3, -3];
    ints.into_iter()
        .map(|k| Q::from_integer(k.into()))
        .chain(halves.into_iter().map(|k| Q::new(k.into(), 2.into())))
}

fn rational_sqrt(x: &Q) -> Option<Q> {
    if x.is_negative() {
        return None;
    }
    let n = x.numer().sqrt();
    let d = x.denom().sqrt();
    (&(&n * &n) == x.numer() && &(&d * &d) == x.denom()).then(|| Q::new(n, d))
}

fn pow(x: &Q, k: u32) -> Q {
    (0..k).fold(Q::one(), |acc, _| acc * x)
}

fn horner(p: &[Q], x: &Q) -> Q {
    p.iter().rev().fold(Q::zero(), |acc, c| acc * x + c)
}

fn mul(p: &[Q], q: &[Q]) -> Vec<Q> {
    if p.is_empty() || q.is_empty() {
        return Vec::new();
    }
    let mut out = vec![Q::zero(); p.len() + q.len() - 1];
    for (i, a) in p.iter().enumerate() {
        for (j, b) in q.iter().enumerate() {
            out[i + j] += a * b;
        }
    }
    out
}

fn scale(p: &[Q], k: &Q) -> Vec<Q> {
    p.iter().map(|c| c * k).collect()
}

fn sub(p: &[Q], q: &[Q]) -> Vec<Q> {
    let mut out = vec![Q::zero(); p.len().max(q.len())];
    for (i, c) in p.iter().enumerate() {
        out[i] += c;
    }
    for (i, c) in q.iter().enumerate() {
        out[i] -= c;
    }
    out
}

/// Drops zero leading coefficients (an all-zero polynomial becomes empty).
fn trim(mut p: Vec<Q>) -> Vec<Q> {
    while p.last().is_some_and(Zero::is_zero) {
        p.pop();
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Q {
        Q::from_integer(n.into())
    }

    /// x^2 + c^2*y^2 - r^2 over vars (x, c, y, r): every variable squared.
    fn ellipse() -> QPoly {
        let v = |i| QPoly::q_var(4, i);
        let (x, c, y, r) = (v(0), v(1), v(2), v(3));
        x.mul(&x).add(&c.mul(&c).mul(&y).mul(&y)).sub(&r.mul(&r))
    }

    #[test]
    fn points_where_no_variable_is_linear() {
        let e = ellipse();
        let mut rng = Rng::new(7);
        let mut seen = Vec::new();
        for _ in 0..10 {
            let values = square_root_point(&e, &mut rng).expect("a point");
            let mut point = vec![Q::zero(); 4];
            for (v, x) in values {
                point[v] = x;
            }
            assert!(e.eval(&point).is_zero(), "{point:?}");
            seen.push(point);
        }
        // Random points, not one point found again and again.
        seen.sort();
        seen.dedup();
        assert!(seen.len() >= 8, "{seen:?}");
    }

    #[test]
    fn a_difference_of_squares() {
        // y^2 - m^2*x^2: two lines through the origin.
        let v = |i| QPoly::q_var(3, i);
        let (y, m, x) = (v(0), v(1), v(2));
        let e = y.mul(&y).sub(&m.mul(&m).mul(&x).mul(&x));
        let mut rng = Rng::new(3);
        let values = square_root_point(&e, &mut rng).expect("a point");
        let mut point = vec![Q::zero(); 3];
        for (v, x) in values {
            point[v] = x;
        }
        assert!(e.eval(&point).is_zero());
        assert!(!point[2].is_zero());
    }

    #[test]
    fn no_point_when_none_is_rational() {
        // v^2 + 1 = 0 has no real root at all.
        let v = QPoly::q_var(1, 0);
        let e = v.mul(&v).add(&QPoly::constant(1, q(1)));
        assert_eq!(square_root_point(&e, &mut Rng::new(1)), None);
    }
}
