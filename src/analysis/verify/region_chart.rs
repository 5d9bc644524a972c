//! A state's region as the image of free coordinates, when its parameter
//! equations allow it: each unit sphere (a circle `c^2 + s^2 = 1` of an
//! angle, a unit normal) through its stereographic projection, c =
//! (1 - t^2)/(1 + t^2), s = 2t/(1 + t^2), and each equation solved for
//! a variable it has linearly and no other equation has, its coefficient
//! a constant (`z^4 - z^2 = k` gives k) or a polynomial in the others
//! (`a*b = 1` gives b = a/a^2, off a = 0). A sign condition pulled back through the
//! chart keeps its sign, so the parts of the region are the parts of the
//! free coordinates' space (all of the sphere but one point).

use crate::algebra::{Monomial, QPoly, Q};
use crate::analysis::verify::region_maps::power;
use crate::model::StateModel;
use num_traits::Zero;

/// Each variable's value as `num / den` in the free coordinates (in the
/// state's ring, a circle's t at its cosine's index), `den > 0` off the
/// zeros of `nonzero`.
pub struct Chart {
    /// The free coordinates, in the state's ring.
    pub free: Vec<usize>,
    values: Vec<(QPoly, QPoly)>,
    nonzero: Vec<QPoly>,
}

impl Chart {
    /// The chart of `state`'s region; `None` when an equation is neither a
    /// sphere of its own variables nor solvable as above.
    pub fn of(state: &StateModel) -> Option<Chart> {
        let n = state.nvars();
        let unknowns = state.unknowns();
        let one = QPoly::from_i64(n, 1);
        let mut values: Vec<(QPoly, QPoly)> =
            (0..n).map(|v| (QPoly::q_var(n, v), one.clone())).collect();
        let mut fixed = vec![false; n];
        let mut rest: Vec<QPoly> = Vec::new();
        let mut spheres: Vec<Vec<usize>> = Vec::new();
        for e in state.param_equations() {
            match unit_sphere(e) {
                Some(vars) if !spheres.iter().any(|s| vars.iter().any(|v| s.contains(v))) => {
                    spheres.push(vars);
                }
                _ => rest.push(e.clone()),
            }
        }
        // Stereographic: x0 = (1 - T)/(1 + T), xi = 2 ti/(1 + T), T = sum of
        // ti^2, ti at xi's index (a circle: c = (1 - t^2)/(1 + t^2)).
        for vars in &spheres {
            let t: QPoly = vars[1..]
                .iter()
                .fold(QPoly::zero(n), |acc, &v| &acc + &QPoly::q_var(n, v).pow(2));
            let den = &one + &t;
            values[vars[0]] = (&one - &t, den.clone());
            for &v in &vars[1..] {
                values[v] = (
                    QPoly::q_var(n, v).scale(&Q::from_integer(2.into())),
                    den.clone(),
                );
            }
            fixed[vars[0]] = true;
        }
        // Solved in turn; a later one never uses an earlier one's variable.
        // A constant coefficient first, then one in other variables.
        let mut solved: Vec<(usize, QPoly, QPoly)> = Vec::new();
        while !rest.is_empty() {
            let solvable = |i: usize, v: usize| {
                let alone = rest
                    .iter()
                    .enumerate()
                    .all(|(j, f)| j == i || !f.uses_var(v));
                alone
                    && unknowns.contains(&v)
                    && !fixed[v]
                    && !spheres.iter().any(|s| s.contains(&v))
            };
            let find = |constant: bool| {
                rest.iter().enumerate().find_map(|(i, e)| {
                    e.vars().into_iter().find_map(|v| {
                        let c = linear_coefficient(e, v)?;
                        (c.is_constant() == constant && solvable(i, v)).then_some((i, v, c))
                    })
                })
            };
            let (i, v, c) = find(true).or_else(|| find(false))?;
            let e = rest.remove(i);
            let r = (&e - &QPoly::q_var(n, v).mul(&c)).neg();
            solved.push((v, r, c));
            fixed[v] = true;
        }
        // v = r/c = (r c)/c^2: a positive denominator off c = 0, which the
        // chart's points avoid (`nonzero`).
        let mut nonzero = Vec::new();
        for (v, r, c) in solved.iter().rev() {
            let (num_r, den_r) = pull_with(&values, r);
            let (num_c, den_c) = pull_with(&values, c);
            values[*v] = match num_c.constant_term().filter(|_| num_c.is_constant()) {
                Some(k) => (
                    num_r.mul(&den_c).scale(&(Q::from_integer(1.into()) / k)),
                    den_r,
                ),
                None => {
                    let value = (num_r.mul(&den_c).mul(&num_c), den_r.mul(&num_c.mul(&num_c)));
                    nonzero.push(num_c);
                    value
                }
            };
        }
        let free = unknowns.iter().copied().filter(|&v| !fixed[v]).collect();
        Some(Chart {
            free,
            values,
            nonzero,
        })
    }

    /// Polynomials in the free coordinates (in the state's ring) whose zeros
    /// the chart's points must avoid: its denominators vanish there.
    pub fn nonzero(&self) -> &[QPoly] {
        &self.nonzero
    }

    /// `g`'s numerator through the chart: `g` times a positive denominator.
    pub fn pull(&self, g: &QPoly) -> QPoly {
        pull_with(&self.values, g).0
    }

    /// The state's point at these values of the free coordinates (in the
    /// state's ring; the others are ignored).
    pub fn point(&self, at: &[Q]) -> Vec<Q> {
        self.values
            .iter()
            .map(|(num, den)| num.eval(at) / den.eval(at))
            .collect()
    }
}

/// The variables of `e` when it is a unit circle `x0^2 + x1^2 - 1` (up to
/// a factor), in their order.
fn unit_sphere(e: &QPoly) -> Option<Vec<usize>> {
    let c = e.constant_term()?.clone();
    if c.is_zero() {
        return None;
    }
    let mut vars = Vec::new();
    for (m, coeff) in e.terms() {
        let degree: u32 = m.0.iter().sum();
        match degree {
            0 => continue,
            2 if coeff == &-c.clone() => {
                let v = m.0.iter().position(|&k| k == 2)?;
                vars.push(v);
            }
            _ => return None,
        }
    }
    vars.sort_unstable();
    // Circles only for now: through a sphere's chart the cells of
    // three-parameter states cost more than a file's time limit.
    (vars.len() == 2).then_some(vars)
}

/// The coefficient of `v` in `e` when `e` is of degree 1 in `v` (a
/// polynomial in the other variables, not zero).
fn linear_coefficient(e: &QPoly, v: usize) -> Option<QPoly> {
    if e.degree_in(v) != 1 {
        return None;
    }
    let terms = e.terms().iter().filter(|(m, _)| m.0[v] == 1).map(|(m, c)| {
        let mut m = m.clone();
        m.0[v] = 0;
        (m, c.clone())
    });
    Some(QPoly::from_terms(e.nvars(), terms)).filter(|c| !c.is_zero())
}

/// `g` at `values` (numerators over positive denominators): the sum over
/// terms of prod num_v^(m_v) * den_v^(deg_v g - m_v), over prod den_v^(deg_v g).
fn pull_with(values: &[(QPoly, QPoly)], g: &QPoly) -> (QPoly, QPoly) {
    let n = g.nvars();
    let degrees: Vec<u32> = (0..n).map(|v| g.degree_in(v)).collect();
    let mut num = QPoly::zero(n);
    for (m, c) in g.terms() {
        let mut term = QPoly::monomial(Monomial(vec![0; n]), c.clone());
        for (v, &e) in m.0.iter().enumerate() {
            if degrees[v] == 0 {
                continue;
            }
            let (nv, dv) = &values[v];
            term = term.mul(&power(nv, e)).mul(&power(dv, degrees[v] - e));
        }
        num = &num + &term;
    }
    let den = (0..n)
        .filter(|&v| degrees[v] > 0)
        .fold(QPoly::from_i64(n, 1), |acc, v| {
            acc.mul(&values[v].1.pow(degrees[v]))
        });
    (num, den)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(text: &str) -> StateModel {
        let parsed = crate::syntax::parse(text);
        let checked = crate::model::check(&parsed.file);
        assert!(checked.model.skipped.is_empty(), "{:?}", checked.issues);
        checked.model.states[0].clone()
    }

    /// `a*b = 1` solved for one of them, e.g. b = a/a^2 (its coefficient
    /// is no constant): a point of the chart lies on the hyperbola, and the
    /// other's zero, where the denominator vanishes, is to be avoided.
    #[test]
    fn a_variable_with_a_polynomial_coefficient_is_solved() {
        let s = state(
            "sensor x, y\ninput x\noutput y\nstate hs {\n    param a, b\n    constraint y = (a + b)*x\n    constraint a*b = 1\n}\n",
        );
        let chart = Chart::of(&s).expect("a chart");
        let (a, b) = (s.unknowns()[0], s.unknowns()[1]);
        assert_eq!(chart.free.len(), 1);
        let (free, solved) = if chart.free[0] == a { (a, b) } else { (b, a) };
        let mut at = vec![Q::zero(); s.nvars()];
        at[free] = Q::new(2.into(), 3.into());
        let p = chart.point(&at);
        assert_eq!(&p[a] * &p[b], Q::from_integer(1.into()));
        assert_eq!(chart.nonzero().len(), 1);
        assert!(!chart.nonzero()[0].eval(&p).is_zero());
        let mut zero = at.clone();
        zero[free] = Q::zero();
        assert!(chart.nonzero()[0].eval(&zero).is_zero());
        // The solved one minus 1/2 (3/2 - 1/2 at this point) pulled back
        // keeps its sign.
        let n = s.nvars();
        let g = &QPoly::q_var(n, solved) - &QPoly::constant(n, Q::new(1.into(), 2.into()));
        assert!(num_traits::Signed::is_positive(&chart.pull(&g).eval(&at)));
        at[free] = Q::new((-2).into(), 3.into());
        assert!(num_traits::Signed::is_negative(&chart.pull(&g).eval(&at)));
    }
}
