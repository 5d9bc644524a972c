//! The half-angle substitution of an angle's cosine and sine: t ↦
//! ((1 − t²)/(1 + t²), 2t/(1 + t²)) parametrises the unit circle but for
//! one point, and a polynomial in (c, s) times a power of 1 + t² > 0 is
//! one in t with the same signs.

use crate::algebra::{QPoly, Q};

/// The degree of `f` in an angle's cosine and sine together.
pub fn circle_degree(f: &QPoly, c: usize, s: usize) -> u32 {
    f.terms()
        .iter()
        .map(|(m, _)| m.0[c] + m.0[s])
        .max()
        .unwrap_or(0)
}

/// `(1 + t²)^d·f((1 − t²)/(1 + t²), 2t/(1 + t²))` for the cosine `c` and
/// sine `s` of an angle, `t` taking `c`'s variable and `s` left out, `d`
/// the degree of `f` in them.
pub fn half_angle(f: &QPoly, c: usize, s: usize) -> QPoly {
    let n = f.nvars();
    let d = circle_degree(f, c, s);
    let t = QPoly::q_var(n, c);
    let one = QPoly::from_i64(n, 1);
    let t2 = t.mul(&t);
    let (cos_num, sin_num, den) = (
        one.sub(&t2),
        t.scale(&Q::from_integer(2.into())),
        one.add(&t2),
    );
    let mut out = QPoly::zero(n);
    for (m, coef) in f.terms() {
        let (i, j) = (m.0[c], m.0[s]);
        let mut rest = m.clone();
        rest.0[c] = 0;
        rest.0[s] = 0;
        let term = QPoly::monomial(rest, coef.clone())
            .mul(&cos_num.pow(i))
            .mul(&sin_num.pow(j))
            .mul(&den.pow(d - i - j));
        out = out.add(&term);
    }
    out
}
