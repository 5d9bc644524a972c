//! The exact criterion for one component of an output surface that is
//! linear in its output, C = A(q, u)·y + B(q, u): the graph y = -B/A. A
//! state with parameters p gives that output through a point of it
//! exactly when its sensor equation F(p, u, y) vanishes on all of C:
//!
//! - if F vanishes on C and the point is a smooth point of F = 0
//!   (∂F/∂y ≠ 0 there), F's output through the point is the graph;
//! - conversely, if F's output there is the graph, F vanishes on a real
//!   open piece of C, hence (C irreducible: A and B coprime) on all of it.
//!
//! "F vanishes on C" is the identity F(p, u, -B/A)·A^d ≡ 0 in the inputs
//! (d = deg_y F), modulo the inputs' sin^2 + cos^2 = 1: one equation per
//! monomial of the inputs. No Taylor order is involved. The first
//! direction alone proves "reproduces" for any component; the second
//! needs C irreducible, which `component_is_irreducible` tests.
//!
//! Components come from the sensor equation: itself when of degree 1 in
//! y, its two factors A·y + (b ∓ S)/2 when of degree 2 with a discriminant
//! b^2 - 4·a·c that is the square S^2 of a polynomial (`y^2 = m^2*x^2`:
//! y = m*x and y = -m*x).

use crate::algebra::{Monomial, MonomialOrder, QPoly, Q};
use crate::analysis::form::trig_form::{angle_output_pairs, is_angle_circle, sensor_pairs};
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::system::jets::{sensor_key, SensorKey};
use crate::analysis::system::proportional::{assemble, assumes_of_sensors};
use crate::analysis::system::surface::sensor_equations;
use crate::model::{StateModel, VarKind};
use num_traits::{Signed, Zero};
use std::collections::BTreeMap;

/// A component `a·y + b = 0` of a state's output surface, in its ring.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Component {
    /// The output variable.
    pub y: usize,
    pub a: QPoly,
    pub b: QPoly,
}

impl Component {
    /// Whether the component passes through `point` (a point of the
    /// state's variables) with a finite output there.
    pub fn contains(&self, point: &[Q]) -> bool {
        !self.a.eval(point).is_zero() && {
            let c = self
                .a
                .mul(&QPoly::q_var(self.a.nvars(), self.y))
                .add(&self.b);
            c.eval(point).is_zero()
        }
    }
}

/// The state's single sensor equation and its single output in it, when
/// it has no angle output.
fn single_equation(state: &StateModel) -> Option<(QPoly, usize)> {
    if !angle_output_pairs(state).is_empty() {
        return None;
    }
    let equations: Vec<QPoly> = sensor_equations(state)
        .into_iter()
        .filter(|f| !is_angle_circle(state, f))
        .collect();
    let [f] = equations.as_slice() else {
        return None;
    };
    let outputs: Vec<usize> = f
        .vars()
        .into_iter()
        .filter(|&v| matches!(state.vars[v].kind, VarKind::Output(_)))
        .collect();
    let [y] = outputs.as_slice() else {
        return None;
    };
    // An output under cos or sin is not linear in its variable.
    if f.vars().iter().any(|&v| {
        matches!(
            sensor_key(state, v),
            Some(SensorKey::Cos(VarKind::Output(_)) | SensorKey::Sin(VarKind::Output(_)))
        )
    }) {
        return None;
    }
    Some((f.clone(), *y))
}

/// The coefficients of `f` as a polynomial in `y` (index k: of y^k).
fn in_powers_of(f: &QPoly, y: usize) -> Vec<QPoly> {
    let n = f.nvars();
    let mut out = vec![QPoly::zero(n); f.degree_in(y) as usize + 1];
    for (m, c) in f.terms() {
        let mut rest = m.clone();
        let k = rest.0[y] as usize;
        rest.0[y] = 0;
        out[k] = out[k].add(&QPoly::monomial(rest, c.clone()));
    }
    out
}

/// The square root of a rational number, when it is one.
fn rational_sqrt(c: &Q) -> Option<Q> {
    if c.is_negative() {
        return None;
    }
    let (n, d) = (c.numer().sqrt(), c.denom().sqrt());
    (&n * &n == *c.numer() && &d * &d == *c.denom()).then(|| Q::new(n, d))
}

/// The polynomial S with S^2 = `d`, when there is one: its terms found
/// from the leading ones down (LT(S)^2 = LT(d), then each next term
/// cancels the leading term of d - S^2).
pub fn polynomial_sqrt(d: &QPoly) -> Option<QPoly> {
    let order = MonomialOrder::Grevlex;
    let n = d.nvars();
    if d.is_zero() {
        return Some(QPoly::zero(n));
    }
    let (m0, c0) = d.leading_term(&order)?;
    if m0.0.iter().any(|e| e % 2 == 1) {
        return None;
    }
    let half = Monomial(m0.0.iter().map(|e| e / 2).collect());
    let lead = (half.clone(), rational_sqrt(c0)?);
    let mut s = QPoly::monomial(lead.0.clone(), lead.1.clone());
    let twice = &lead.1 + &lead.1;
    // Each step removes the leading term of the rest, which descends.
    for _ in 0..=2 * d.len() + 2 {
        let rest = d.sub(&s.mul(&s));
        let Some((m, c)) = rest.leading_term(&order) else {
            return Some(s);
        };
        let exps: Option<Vec<u32>> =
            m.0.iter()
                .zip(&lead.0 .0)
                .map(|(a, b)| a.checked_sub(*b))
                .collect();
        let t = Monomial(exps?);
        s = s.add(&QPoly::monomial(t, c / &twice));
    }
    None
}

/// The components of `state`'s output surface that are linear in its
/// output (see the module's comment); `None` when its sensor equation is
/// of another kind.
pub fn linear_components(state: &StateModel) -> Option<Vec<Component>> {
    let (f, y) = single_equation(state)?;
    let c = in_powers_of(&f, y);
    match c.as_slice() {
        [b, a] => Some(vec![Component {
            y,
            a: a.clone(),
            b: b.clone(),
        }]),
        [c0, b, a] => {
            let four = Q::from_integer(4.into());
            let disc = b.mul(b).sub(&a.mul(c0).scale(&four));
            let s = polynomial_sqrt(&disc)?;
            if s.is_zero() {
                return None;
            }
            let two = Q::from_integer(2.into());
            Some(
                [s.neg(), s]
                    .into_iter()
                    .map(|s| Component {
                        y,
                        a: a.scale(&two),
                        b: b.add(&s),
                    })
                    .collect(),
            )
        }
        _ => None,
    }
}

/// Whether the component at `point` (its parameter side) is irreducible:
/// `a` and `b` coprime there, as polynomials in plain inputs (with the cos
/// and sin of an input the ring is a quotient, where this test proves
/// nothing).
pub fn component_is_irreducible(state: &StateModel, comp: &Component, point: &[Q]) -> bool {
    if !sensor_pairs(state).is_empty() {
        return false;
    }
    let n = state.nvars();
    let values: Vec<Option<QPoly>> = (0..n)
        .map(|v| {
            state
                .is_param_side(v)
                .then(|| QPoly::constant(n, point[v].clone()))
        })
        .collect();
    let keep: Vec<Option<usize>> = (0..n)
        .map(|v| (!state.is_param_side(v)).then_some(v))
        .collect();
    let (a, b) = (
        comp.a.substitute(&values, &keep, n),
        comp.b.substitute(&values, &keep, n),
    );
    !b.is_zero() && crate::algebra::gcd::gcd(&a, &b).is_constant()
}

/// The system "`unknown`'s sensor equation vanishes on `fixed`'s
/// component `comp` at its point `q`", with `unknown`'s H and assumptions
/// and ∂F/∂y ≠ 0 at the point; `None` when it cannot be built.
pub fn divisibility_system(
    unknown: &StateModel,
    fixed: &StateModel,
    comp: &Component,
    q: &[Q],
) -> Option<IdentitySystem> {
    build(unknown, fixed, comp, q, false).map(|(s, _)| s)
}

/// Its family over `fixed`'s parameters (the ring's last variables, with
/// H(q)), with their values at `q`.
pub fn divisibility_family(
    unknown: &StateModel,
    fixed: &StateModel,
    comp: &Component,
    q: &[Q],
) -> Option<(IdentitySystem, Vec<Q>)> {
    build(unknown, fixed, comp, q, true)
}

fn build(
    unknown: &StateModel,
    fixed: &StateModel,
    comp: &Component,
    q: &[Q],
    symbolic: bool,
) -> Option<(IdentitySystem, Vec<Q>)> {
    if assumes_of_sensors(unknown) {
        return None;
    }
    let (f, y) = single_equation(unknown)?;
    if sensor_key(unknown, y) != sensor_key(fixed, comp.y) {
        return None;
    }
    let nu = unknown.nvars();
    let fixed_unknowns = fixed.unknowns();
    let kq = if symbolic { fixed_unknowns.len() } else { 0 };
    let w = nu + kq;
    let (a, b) = component_in_w(unknown, fixed, comp, q, symbolic)?;
    let into_w: Vec<usize> = (0..nu).collect();
    let fk: Vec<QPoly> = in_powers_of(&f, y)
        .iter()
        .map(|c| c.rename_vars(&into_w, w))
        .collect();
    let d = fk.len() - 1;
    let minus_b = b.neg();
    // N = Σ f_k (-b)^k a^(d-k), and a^(d-1)·∂F/∂y at y = -b/a.
    let (mut num, mut slope) = (QPoly::zero(w), QPoly::zero(w));
    for (k, c) in fk.iter().enumerate() {
        let base = c.mul(&a.pow((d - k) as u32));
        num = num.add(&base.mul(&minus_b.pow(k as u32)));
        if k > 0 {
            let kq = Q::from_integer((k as i64).into());
            slope = slope.add(
                &c.scale(&kq)
                    .mul(&minus_b.pow(k as u32 - 1))
                    .mul(&a.pow((d - k) as u32)),
            );
        }
    }
    let num = crate::analysis::form::trig_form::reduce_sin_squares(&num, &sensor_pairs(unknown));
    // The solve ring: the unknown's unknowns, then q's symbols.
    let unknowns = unknown.unknowns();
    let k = unknowns.len();
    let width = k + kq;
    let to_ring: Vec<Option<usize>> = (0..w)
        .map(|v| match unknowns.iter().position(|&x| x == v) {
            Some(i) => Some(i),
            None if v >= nu => Some(k + v - nu),
            None => None,
        })
        .collect();
    let zeros: Vec<Option<QPoly>> = to_ring
        .iter()
        .map(|t| t.is_none().then(|| QPoly::zero(width)))
        .collect();
    let small = |p: &QPoly| p.substitute(&zeros, &to_ring, width);
    let by_sensors = by_sensor_monomials(unknown, &num);
    let equations: Vec<QPoly> = by_sensors
        .values()
        .filter(|c| !c.is_zero())
        .map(|c| small(c).primitive())
        .collect();
    // ∂F/∂y ≠ 0 and a ≠ 0 at the point.
    let (at_point, identity) = sensors_at(unknown, fixed, q, w);
    let at = |p: &QPoly| small(&p.substitute(&at_point, &identity, w));
    let nonzero = vec![at(&slope), at(&a)];
    if nonzero.iter().any(QPoly::is_zero) {
        return None;
    }
    let extra: Vec<QPoly> = if symbolic {
        let on_q: Vec<Option<usize>> = (0..fixed.nvars())
            .map(|v| fixed_unknowns.iter().position(|&x| x == v).map(|i| k + i))
            .collect();
        let zero_q: Vec<Option<QPoly>> = on_q
            .iter()
            .map(|t| t.is_none().then(|| QPoly::zero(width)))
            .collect();
        fixed
            .param_equations()
            .iter()
            .map(|h| h.substitute(&zero_q, &on_q, width))
            .collect()
    } else {
        Vec::new()
    };
    let mut system = assemble(unknown, width, equations, extra, nonzero);
    if symbolic {
        system.names.truncate(system.nvars() - kq);
        system.names.extend(
            fixed_unknowns
                .iter()
                .map(|&v| format!("{}_q", fixed.vars[v].name)),
        );
    }
    let values: Vec<Q> = fixed_unknowns.iter().map(|&v| q[v].clone()).collect();
    Some((system, values))
}

/// `comp`'s `a` and `b` in W = (`unknown`'s variables, q's symbols): its
/// sensors onto the unknown's of the same name, its parameters to their
/// values at `q` (or to the symbols of a family).
fn component_in_w(
    unknown: &StateModel,
    fixed: &StateModel,
    comp: &Component,
    q: &[Q],
    symbolic: bool,
) -> Option<(QPoly, QPoly)> {
    let nu = unknown.nvars();
    let fixed_unknowns = fixed.unknowns();
    let w = nu + if symbolic { fixed_unknowns.len() } else { 0 };
    let mut values: Vec<Option<QPoly>> = Vec::new();
    let mut keep: Vec<Option<usize>> = Vec::new();
    for (v, value) in q.iter().enumerate().take(fixed.nvars()) {
        if fixed.is_param_side(v) {
            match fixed_unknowns.iter().position(|&x| x == v) {
                Some(i) if symbolic => {
                    values.push(None);
                    keep.push(Some(nu + i));
                }
                _ => {
                    values.push(Some(QPoly::constant(w, value.clone())));
                    keep.push(None);
                }
            }
        } else if comp.a.uses_var(v) || comp.b.uses_var(v) {
            let key = sensor_key(fixed, v)?;
            let on = (0..nu).find(|&x| sensor_key(unknown, x).as_ref() == Some(&key))?;
            values.push(None);
            keep.push(Some(on));
        } else {
            values.push(Some(QPoly::zero(w)));
            keep.push(None);
        }
    }
    Some((
        comp.a.substitute(&values, &keep, w),
        comp.b.substitute(&values, &keep, w),
    ))
}

/// The coefficients of `num` (in W) as a polynomial in `unknown`'s sensor
/// variables: one equation per monomial of them.
fn by_sensor_monomials(unknown: &StateModel, num: &QPoly) -> BTreeMap<Vec<u32>, QPoly> {
    let nu = unknown.nvars();
    let mut out: BTreeMap<Vec<u32>, QPoly> = BTreeMap::new();
    for (m, c) in num.terms() {
        let mut key = vec![0u32; nu];
        let mut rest = m.clone();
        for (v, k) in key.iter_mut().enumerate() {
            if !unknown.is_param_side(v) {
                *k = m.0[v];
                rest.0[v] = 0;
            }
        }
        let slot = out.entry(key).or_insert_with(|| QPoly::zero(num.nvars()));
        *slot = slot.add(&QPoly::monomial(rest, c.clone()));
    }
    out
}

/// The substitution (values, kept variables) in W that puts `unknown`'s
/// sensors at the values of `fixed`'s point `q` of the same names.
fn sensors_at(
    unknown: &StateModel,
    fixed: &StateModel,
    q: &[Q],
    w: usize,
) -> (Vec<Option<QPoly>>, Vec<Option<usize>>) {
    let nu = unknown.nvars();
    let values: Vec<Option<QPoly>> = (0..w)
        .map(|v| {
            (v < nu && !unknown.is_param_side(v)).then(|| {
                let key = sensor_key(unknown, v);
                let value = (0..fixed.nvars())
                    .find(|&x| sensor_key(fixed, x) == key)
                    .map_or_else(Q::zero, |x| q[x].clone());
                QPoly::constant(w, value)
            })
        })
        .collect();
    let keep = (0..w).map(|v| values[v].is_none().then_some(v)).collect();
    (values, keep)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::reader::parse_system;

    fn poly(text: &str, names: &[&str]) -> QPoly {
        let system = parse_system(&format!("vars {}\n{text}", names.join(", ")));
        system.expect("a polynomial").polys.remove(0)
    }

    #[test]
    fn square_roots_of_squares_are_found_and_of_others_not() {
        let v = ["m", "x", "y"];
        let s = polynomial_sqrt(&poly("4*m^2*x^2", &v)).unwrap();
        assert_eq!(s.mul(&s), poly("4*m^2*x^2", &v));
        let t = polynomial_sqrt(&poly("m^2*x^2 - 2*m*x^2 - 2*m*x + x^2 + 2*x + 1", &v)).unwrap();
        assert_eq!(t.mul(&t), poly("(m*x - x - 1)^2", &v));
        assert_eq!(polynomial_sqrt(&poly("m^2*x^2 + 1", &v)), None);
        assert_eq!(polynomial_sqrt(&poly("2*x^2", &v)), None);
        assert_eq!(polynomial_sqrt(&poly("-x^2", &v)), None);
    }
}
