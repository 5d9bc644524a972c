//! The exact criterion for an output that enters the constraints
//! non-linearly. Let F_q be the reproduced state's sensor equation at its
//! point q, a polynomial in the sensors. When F_q is irreducible over the
//! complex numbers and no sensor equation F_p of the reproducing state has
//! a higher degree, p gives q's output through (u0, y0) exactly when F_p is
//! a non-zero multiple of F_q:
//!
//! - if the outputs agree near (u0, y0), a smooth real point of F_q = 0,
//!   F_p vanishes on a real open piece of that hypersurface, hence (by
//!   analytic continuation) on a complex open piece of the irreducible
//!   V(F_q), hence on all of it, so F_q divides F_p; the quotient has
//!   degree deg F_p − deg F_q ≤ 0, a constant, non-zero as ∂F_p/∂y ≠ 0;
//! - conversely a multiple has the same zero set, so the same output.
//!
//! The parameters that reproduce q's output are then the solutions of the
//! multiples' system (`proportional`), and no Taylor order is involved.
//! Irreducibility and the degree are open conditions on q: they hold at
//! every q' off a proper algebraic subset when they hold at q.
//!
//! An angle output's cosine c and sine s lie on the circle, which
//! t ↦ ((1 − t²)/(1 + t²), 2t/(1 + t²)) parametrises but for one point,
//! a local diffeomorphism elsewhere. With d the degree of F in (c, s),
//! G = (1 + t²)^d·F((1 − t²)/(1 + t²), 2t/(1 + t²)) is a polynomial whose
//! zero set is F's surface in these coordinates, so the criterion applies
//! to G. And G_p = λ·G_q exactly when F_p − λ·F_q vanishes on the circle,
//! i.e. is a multiple of c² + s² − 1 (its ideal is prime): the multiples'
//! system, which compares F modulo the circle, is still the exact one.

use crate::algebra::gcd::gcd;
use crate::algebra::half_angle::{circle_degree, half_angle};
use crate::algebra::matrix::rank;
use crate::algebra::{Monomial, QPoly, Q};
use crate::analysis::form::trig_form::{angle_output_pairs, is_angle_circle};
use crate::analysis::system::jets::{sensor_key, SensorKey};
use crate::analysis::system::surface::sensor_equations;
use crate::model::StateModel;
use num_traits::Zero;

/// The state's single sensor equation and its sensor variables, when it
/// is a polynomial in the sensors (no cos or sin of an input, whose
/// identity would make the ring a quotient).
fn sensor_equation(state: &StateModel) -> Option<(QPoly, Vec<usize>)> {
    let mut equations: Vec<QPoly> = sensor_equations(state)
        .into_iter()
        .filter(|f| !is_angle_circle(state, f))
        .collect();
    if equations.len() != 1 {
        return None;
    }
    let mut f = equations.pop()?;
    for (c, s) in angle_output_pairs(state) {
        f = half_angle(&f, c, s);
    }
    let mut sensors = Vec::new();
    for v in f.vars() {
        if state.is_param_side(v) {
            continue;
        }
        match sensor_key(state, v) {
            Some(SensorKey::Plain(_)) => sensors.push(v),
            _ => return None,
        }
    }
    Some((f, sensors))
}

/// The total degree of `f` in the `sensors`, whatever its parameters.
fn sensor_degree(f: &QPoly, sensors: &[usize]) -> u64 {
    f.terms()
        .iter()
        .map(|(m, _)| sensors.iter().map(|&v| u64::from(m.0[v])).sum())
        .max()
        .unwrap_or(0)
}

/// `f` with the parameter side at `point`: a polynomial in the `sensors`
/// alone (variable i of the result is `sensors[i]`).
fn at_point(f: &QPoly, sensors: &[usize], point: &[Q]) -> QPoly {
    let k = sensors.len();
    let mut out = QPoly::zero(k);
    for (m, c) in f.terms() {
        let mut c = c.clone();
        for (v, &e) in m.0.iter().enumerate() {
            if e > 0 && !sensors.contains(&v) {
                c *= num_traits::pow(point[v].clone(), e as usize);
            }
        }
        if c.is_zero() {
            continue;
        }
        let exps: Vec<u32> = sensors.iter().map(|&v| m.0[v]).collect();
        out = out.add(&QPoly::monomial(Monomial(exps), c));
    }
    out
}

/// Why `g` (a polynomial with rational coefficients) is irreducible over
/// the complex numbers, when one of these sufficient tests shows it:
/// degree 1; degree 1 in some variable with coprime coefficients (Gauss's
/// lemma over C[other variables], the gcd being the same over Q and C);
/// degree 2 with a quadric of rank at least 3 (a quadratic form splits
/// into two linear forms exactly when its rank is at most 2).
fn irreducible(g: &QPoly, names: &[String]) -> Option<String> {
    let k = g.nvars();
    match g.total_degree() {
        0 => return None,
        1 => return Some("it is linear in the sensors".into()),
        _ => {}
    }
    for (v, name) in names.iter().enumerate().take(k) {
        if g.degree_in(v) != 1 {
            continue;
        }
        let (mut a, mut b) = (QPoly::zero(k), QPoly::zero(k));
        for (m, c) in g.terms() {
            let mut e = m.clone();
            if e.0[v] == 1 {
                e.0[v] = 0;
                a = a.add(&QPoly::monomial(e, c.clone()));
            } else {
                b = b.add(&QPoly::monomial(e, c.clone()));
            }
        }
        if !b.is_zero() && gcd(&a, &b).is_constant() {
            return Some(format!(
                "it is of degree 1 in {name} with coprime coefficients"
            ));
        }
    }
    if g.total_degree() == 2 {
        let r = rank(quadric_matrix(g));
        if r >= 3 {
            return Some(format!("its quadric has rank {r}"));
        }
    }
    None
}

/// The symmetric matrix of a quadratic polynomial homogenised with one
/// more variable (last row and column).
fn quadric_matrix(g: &QPoly) -> Vec<Vec<Q>> {
    let k = g.nvars();
    let half = Q::new(1.into(), 2.into());
    let mut m = vec![vec![Q::zero(); k + 1]; k + 1];
    for (mono, c) in g.terms() {
        let vars: Vec<usize> = (0..k)
            .flat_map(|v| std::iter::repeat_n(v, mono.0[v] as usize))
            .collect();
        let (i, j) = match vars.as_slice() {
            [] => (k, k),
            [i] => (*i, k),
            [i, j] => (*i, *j),
            _ => unreachable!("a quadric has terms of degree at most 2"),
        };
        if i == j {
            m[i][i] += c;
        } else {
            m[i][j] += c * &half;
            m[j][i] += c * &half;
        }
    }
    m
}

/// Why `state`'s output surface at `point` is irreducible over the
/// complex numbers, when a test shows it (see `irreducible`): then a
/// point of it stands for the whole surface.
pub(crate) fn surface_irreducible(state: &StateModel, point: &[Q]) -> Option<String> {
    let (f, sensors) = sensor_equation(state)?;
    let at_q = at_point(&f, &sensors, point);
    let names: Vec<String> = sensors
        .iter()
        .map(|&v| state.vars[v].name.clone())
        .collect();
    irreducible(&at_q, &names)
}

/// Why the parameters of `general` that reproduce `special`'s output at
/// `point` (a point of `special`'s variables) are exactly those whose
/// sensor equation is a non-zero multiple of `special`'s there; `None`
/// when the criterion does not apply (several sensor equations, a sensor
/// under cos or sin, a higher degree in `general`, or no test proves
/// irreducibility).
pub(crate) fn multiples_are_exact(
    general: &StateModel,
    special: &StateModel,
    point: &[Q],
) -> Option<String> {
    // The half-angle forms compare as the multiples do only with one d.
    let degrees = |st: &StateModel| -> Vec<u32> {
        let eq = sensor_equations(st)
            .into_iter()
            .find(|f| !is_angle_circle(st, f));
        angle_output_pairs(st)
            .into_iter()
            .map(|(c, s)| eq.as_ref().map_or(0, |f| circle_degree(f, c, s)))
            .collect()
    };
    if degrees(special) != degrees(general) {
        return None;
    }
    let (fs, ss) = sensor_equation(special)?;
    let (fg, sg) = sensor_equation(general)?;
    let at_q = at_point(&fs, &ss, point);
    let degree = at_q.total_degree();
    if sensor_degree(&fg, &sg) > degree || degree < sensor_degree(&fs, &ss) {
        return None;
    }
    // An angle's cosine variable stands for t = tan(phi/2) in G.
    let half = |v: usize| {
        angle_output_pairs(special)
            .into_iter()
            .find(|&(c, _)| c == v)
            .map(|_| format!("tan({}/2)", special.vars[v - 1].name))
    };
    let names: Vec<String> = ss
        .iter()
        .map(|&v| half(v).unwrap_or_else(|| special.vars[v].name.clone()))
        .collect();
    let why = irreducible(&at_q, &names)?;
    let why = match ss.iter().find_map(|&v| half(v)) {
        Some(t) => format!("written in {t}: {why}"),
        None => why,
    };
    if general.name == special.name {
        return Some(format!(
            "the sensor equation at the point is irreducible over the complex numbers ({why}), so the parameters that give its output are exactly those whose sensor equation is a non-zero multiple of it, at every order"
        ));
    }
    Some(format!(
        "the sensor equation of {} at the point is irreducible over the complex numbers ({why}) and {}'s is of no higher degree, so {} reproduces its output exactly where its sensor equation is a non-zero multiple of it, at every order",
        special.name, general.name, general.name
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::reader::parse_system;

    fn poly(text: &str, names: &[&str]) -> QPoly {
        let system = parse_system(&format!("vars {}\n{text}", names.join(", ")));
        system.expect("a polynomial").polys.remove(0)
    }

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn circles_and_ellipses_are_irreducible_line_pairs_are_not() {
        let xy = ["x", "y"];
        // (x - 1)^2 + 3*(y - 2)^2 - 5: rank 3.
        let ellipse = poly("x^2 - 2*x + 1 + 3*y^2 - 12*y + 12 - 5", &xy);
        assert_eq!(
            irreducible(&ellipse, &names(&xy)).as_deref(),
            Some("its quadric has rank 3")
        );
        // y^2 - 4*x^2 = (y - 2x)(y + 2x): rank 2, and no variable of degree 1.
        assert_eq!(irreducible(&poly("y^2 - 4*x^2", &xy), &names(&xy)), None);
        // x^2 + y^2 (a point pair over C): rank 2.
        assert_eq!(irreducible(&poly("x^2 + y^2", &xy), &names(&xy)), None);
        // x*y: degree 1 in x, but its coefficients y and 0 are not coprime.
        assert_eq!(irreducible(&poly("x*y", &xy), &names(&xy)), None);
    }

    #[test]
    fn degree_one_in_a_variable_with_coprime_coefficients_is_irreducible() {
        let xy = ["x", "y"];
        // y^3 - 2*x: degree 1 in x, coefficients -2 and y^3.
        assert!(irreducible(&poly("y^3 - 2*x", &xy), &names(&xy))
            .is_some_and(|why| why.contains("degree 1 in x")));
        // (y - 1)*(x - y^2): degree 1 in x, coefficients y - 1 and
        // -(y - 1)*y^2 share y - 1.
        assert_eq!(
            irreducible(&poly("(y - 1)*(x - y^2)", &xy), &names(&xy)),
            None
        );
    }

    #[test]
    fn the_quadric_matrix_halves_mixed_terms() {
        let g = poly("2*x*y + 4*x + 1", &["x", "y"]);
        let m = quadric_matrix(&g);
        let q = |n: i64| Q::from_integer(n.into());
        assert_eq!(m[0][1], q(1));
        assert_eq!(m[1][0], q(1));
        assert_eq!(m[0][2], q(2));
        assert_eq!(m[2][2], q(1));
        assert_eq!(m[0][0], q(0));
    }
}
