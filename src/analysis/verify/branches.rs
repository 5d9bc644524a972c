//! The components of an output surface that a verdict at one point must
//! cover. A point (q, u0, y0) of a state's output surface lies on one
//! component of it; an answer found there (the jets matched, S(q)
//! counted) holds for the outputs on that component only. When the
//! surface splits — `y^2 = m^2*x^2` is the two lines `y = ±m*x`,
//! `(y - m*x)*(y - x - m) = 0` two unrelated ones — each component is an
//! output of its own, and a state reproduces another only if it
//! reproduces every one of them.
//!
//! Each component of F(q, ·, ·) that carries an output (∂F/∂y ≢ 0 on it)
//! has degree at least 1 in y, and its roots above u0 are among those of
//! F(q, u0, y). When that polynomial keeps F's degree in y (no root goes
//! to infinity) and all its roots are real, simple and rational, every
//! such component has a rational point above u0, a smooth point of the
//! surface on exactly that component: checking each of them checks every
//! component. An angle output is read through t = tan(phi/2) (see
//! `irreducible`), whose map misses only the point (c, s) = (-1, 0),
//! which a full degree in t keeps off the surface.

use crate::algebra::half_angle::{circle_degree, half_angle};
use crate::algebra::real_roots::real_roots;
use crate::algebra::univariate::UPoly;
use crate::algebra::{Budget, Exceeded, QPoly, Q};
use crate::analysis::form::trig_form::{angle_output_pairs, is_angle_circle};
use crate::analysis::system::surface::sensor_equations;
use crate::analysis::verify::irreducible::surface_irreducible;
use crate::model::{Model, StateModel, VarKind};
use num_traits::{One, Zero};

/// The points that stand for every component of a state's output surface.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Cover {
    /// The surface at q is irreducible (why): the point stands for all of it.
    Irreducible(String),
    /// One point on each component that carries an output, the given
    /// point among them (first).
    Points(Vec<Vec<Q>>),
    /// Why no set of points covering every component was found.
    Unknown(String),
}

/// `f` with every variable but `var` at `point`, as a polynomial in `var`.
fn univariate_at(f: &QPoly, var: usize, point: &[Q]) -> UPoly {
    let mut coeffs: Vec<Q> = vec![Q::zero(); f.degree_in(var) as usize + 1];
    for (m, c) in f.terms() {
        let mut c = c.clone();
        for (v, &e) in m.0.iter().enumerate() {
            if e > 0 && v != var {
                c *= num_traits::pow(point[v].clone(), e as usize);
            }
        }
        coeffs[m.0[var] as usize] += c;
    }
    UPoly::from_coeffs(coeffs)
}

/// The roots of `f` when it has `degree` of them, all real, simple and
/// rational; otherwise why not.
fn rational_roots(
    f: &UPoly,
    degree: usize,
    budget: &Budget,
) -> Result<Result<Vec<Q>, String>, Exceeded> {
    if f.deg() != degree || f.is_zero() {
        return Ok(Err(
            "the point lies where a root of the sensor equation goes to infinity".into(),
        ));
    }
    if f.squarefree_part().deg() != degree {
        return Ok(Err("two components meet above the point's input".into()));
    }
    let mut roots = real_roots(f, budget)?;
    if roots.len() != degree {
        return Ok(Err(format!(
            "{} of its {degree} points above the input are not real",
            degree - roots.len()
        )));
    }
    let mut out = Vec::new();
    for r in &mut roots {
        if !r.settle_rational(budget)? {
            return Ok(Err("a point above the input is irrational".into()));
        }
        out.push(r.as_rational().expect("settled").clone());
    }
    Ok(Ok(out))
}

/// The points covering every component of `state`'s output surface, one
/// of them `point` (a point of its variables on the surface).
pub(crate) fn cover(
    model: &Model,
    state: &StateModel,
    point: &[Q],
    budget: &Budget,
) -> Result<Cover, Exceeded> {
    if let Some(why) = surface_irreducible(state, point) {
        return Ok(Cover::Irreducible(why));
    }
    let equations: Vec<QPoly> = sensor_equations(state)
        .into_iter()
        .filter(|f| !is_angle_circle(state, f))
        .collect();
    let [f] = equations.as_slice() else {
        return Ok(Cover::Unknown("it has several sensor equations".into()));
    };
    let outs: Vec<usize> = (0..model.outputs.len())
        .filter_map(|j| state.var_index(&VarKind::Output(j)))
        .filter(|&v| f.degree_in(v) > 0)
        .collect();
    let angles = angle_output_pairs(state);
    let found = match (outs.as_slice(), angles.as_slice()) {
        ([y], []) => {
            let at = univariate_at(f, *y, point);
            rational_roots(&at, f.degree_in(*y) as usize, budget)?.map(|roots| {
                roots
                    .into_iter()
                    .map(|r| {
                        let mut p = point.to_vec();
                        p[*y] = r;
                        p
                    })
                    .collect::<Vec<_>>()
            })
        }
        (_, [(c, s)]) if outs.iter().all(|v| v == c || v == s) => {
            let g = half_angle(f, *c, *s);
            let degree = 2 * circle_degree(f, *c, *s) as usize;
            let at = univariate_at(&g, *c, point);
            rational_roots(&at, degree, budget)?.map(|roots| {
                roots
                    .into_iter()
                    .map(|t| {
                        let mut p = point.to_vec();
                        let t2 = &t * &t;
                        let den = Q::one() + &t2;
                        p[*c] = (Q::one() - &t2) / &den;
                        p[*s] = (&t + &t) / &den;
                        p
                    })
                    .collect::<Vec<_>>()
            })
        }
        _ => Err("it has several outputs".into()),
    };
    Ok(match found {
        Ok(mut points) => {
            // The given point first: its notes and maps are the ones shown.
            let Some(i) = points.iter().position(|p| p == point) else {
                return Ok(Cover::Unknown(
                    "the point is not among the roots found".into(),
                ));
            };
            points.swap(0, i);
            Cover::Points(points)
        }
        Err(why) => Cover::Unknown(why),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rational_roots_are_found_only_when_all_are_rational() {
        let q = |n: i64| Q::from_integer(n.into());
        let b = Budget::unlimited();
        // (y - 2)(y + 3) = y^2 + y - 6.
        let f = UPoly::from_coeffs(vec![q(-6), q(1), q(1)]);
        assert_eq!(rational_roots(&f, 2, &b).unwrap(), Ok(vec![q(-3), q(2)]));
        // y^2 - 2: real, irrational.
        let g = UPoly::from_coeffs(vec![q(-2), q(0), q(1)]);
        assert!(rational_roots(&g, 2, &b).unwrap().is_err());
        // y^2 + 1: not real.
        let h = UPoly::from_coeffs(vec![q(1), q(0), q(1)]);
        assert!(rational_roots(&h, 2, &b).unwrap().is_err());
        // (y - 1)^2: a double root, two components meeting.
        let d = UPoly::from_coeffs(vec![q(1), q(-2), q(1)]);
        assert!(rational_roots(&d, 2, &b).unwrap().is_err());
        // A degree lower than F's: a root at infinity.
        assert!(rational_roots(&f, 3, &b).unwrap().is_err());
    }
}
