//! Trig expansion: `cos` and `sin` of an integer linear combination
//! `k1*x1 + k2*x2 + ...` as polynomials in `c_i = cos(x_i)`, `s_i = sin(x_i)`.
//!
//! `cos(a) + i*sin(a) = e^{ia}`, so the expansion is the product
//! `(c_1 + i*s_1)^k1 * (c_2 + i*s_2)^k2 * ...` of complex numbers whose real
//! and imaginary parts are polynomials (a negative multiple uses the
//! conjugate). That is the angle-addition and multiple-angle formulas at once.

use crate::algebra::QPoly;

/// The largest `|k1| + |k2| + ...` expanded (the expansion of `sin(k*x)`
/// has degree `k`).
pub const MAX_ANGLE_MULTIPLE: u64 = 64;

/// One term `k*x` of an angle: the ring indices of `cos(x)` and `sin(x)`
/// and the integer multiple `k`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AngleTerm {
    pub cos_var: usize,
    pub sin_var: usize,
    pub multiple: i64,
}

/// A complex number with polynomial parts.
#[derive(Clone, Debug)]
struct Complex {
    re: QPoly,
    im: QPoly,
}

/// `(cos(angle), sin(angle))`, multiplying with `mul`, which may refuse
/// (`None`) when a product grows too large.
pub fn cos_sin(
    nvars: usize,
    angle: &[AngleTerm],
    mul: &mut dyn FnMut(&QPoly, &QPoly) -> Option<QPoly>,
) -> Option<(QPoly, QPoly)> {
    let mut acc = Complex {
        re: QPoly::from_i64(nvars, 1),
        im: QPoly::zero(nvars),
    };
    for t in angle {
        let unit = Complex {
            re: QPoly::q_var(nvars, t.cos_var),
            im: if t.multiple < 0 {
                QPoly::q_var(nvars, t.sin_var).neg()
            } else {
                QPoly::q_var(nvars, t.sin_var)
            },
        };
        for _ in 0..t.multiple.unsigned_abs() {
            acc = times(&acc, &unit, mul)?;
        }
    }
    Some((acc.re, acc.im))
}

fn times(
    a: &Complex,
    b: &Complex,
    mul: &mut dyn FnMut(&QPoly, &QPoly) -> Option<QPoly>,
) -> Option<Complex> {
    let re = mul(&a.re, &b.re)?.sub(&mul(&a.im, &b.im)?);
    let im = mul(&a.re, &b.im)?.add(&mul(&a.im, &b.re)?);
    Some(Complex { re, im })
}

/// `cos(x)^2 + sin(x)^2 - 1`.
pub fn identity(nvars: usize, cos_var: usize, sin_var: usize) -> QPoly {
    let c = QPoly::q_var(nvars, cos_var);
    let s = QPoly::q_var(nvars, sin_var);
    c.mul(&c).add(&s.mul(&s)).sub(&QPoly::from_i64(nvars, 1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::MonomialOrder;

    fn show(p: &QPoly) -> String {
        let names: Vec<String> = ["c1", "s1", "c2", "s2"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        p.display_with(&names, &MonomialOrder::Lex)
    }

    fn expand(angle: &[AngleTerm]) -> (String, String) {
        let (c, s) = cos_sin(4, angle, &mut |a, b| Some(a.mul(b))).unwrap();
        (show(&c), show(&s))
    }

    const X: (usize, usize) = (0, 1);
    const Y: (usize, usize) = (2, 3);

    fn term(v: (usize, usize), k: i64) -> AngleTerm {
        AngleTerm {
            cos_var: v.0,
            sin_var: v.1,
            multiple: k,
        }
    }

    #[test]
    fn multiple_angles() {
        assert_eq!(expand(&[]), ("1".into(), "0".into()));
        assert_eq!(expand(&[term(X, 1)]), ("c1".into(), "s1".into()));
        assert_eq!(expand(&[term(X, -1)]), ("c1".into(), "-s1".into()));
        assert_eq!(
            expand(&[term(X, 2)]),
            ("c1^2 - s1^2".into(), "2*c1*s1".into())
        );
        assert_eq!(
            expand(&[term(X, 3)]),
            ("c1^3 - 3*c1*s1^2".into(), "3*c1^2*s1 - s1^3".into())
        );
    }

    #[test]
    fn angle_addition() {
        // cos(x - y) = cx cy + sx sy, sin(x - y) = sx cy - cx sy
        assert_eq!(
            expand(&[term(X, 1), term(Y, -1)]),
            ("c1*c2 + s1*s2".into(), "-c1*s2 + s1*c2".into())
        );
    }

    #[test]
    fn refusal_propagates() {
        let mut calls = 0;
        let r = cos_sin(4, &[term(X, 5)], &mut |a, b| {
            calls += 1;
            (calls < 3).then(|| a.mul(b))
        });
        assert!(r.is_none());
    }
}
