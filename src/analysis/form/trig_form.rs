//! The trig normal form: polynomials modulo `cos(x)^2 + sin(x)^2 - 1`.
//!
//! Every `sin(x)^2` is replaced by `1 - cos(x)^2`, so that each monomial has
//! degree at most 1 in each `sin(x)`. The pairs use disjoint variables, so
//! the identities form a Gröbner basis (for any order with `sin(x)` above
//! `cos(x)`) and the form is canonical: `a ≡ b` modulo the identities iff
//! their normal forms are equal. The quotient ring is a domain (the circle
//! is geometrically irreducible), so rational functions over it make sense,
//! and `a/b ≡ c/d` iff `a*d - c*b` has normal form 0.

use crate::algebra::monomial::Monomial;
use crate::algebra::poly::QPoly;
use crate::algebra::ratfunc::RatFunc;
use crate::model::{StateModel, VarKind};
use std::collections::HashMap;

/// The `(cos(x), sin(x))` variable pairs of a ring.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TrigPairs {
    /// `(cos var, sin var, var of x)` indices.
    pairs: Vec<(usize, usize, usize)>,
}

/// A `cos(x)` without its `sin(x)` (or the reverse) in the ring: the state
/// breaks the lowering's contract and cannot be differentiated in its ring.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnpairedTrig {
    /// The index in `StateModel::vars` of the lone trig variable.
    pub var: usize,
}

impl TrigPairs {
    /// Pairs given directly as `(cos var, sin var, var of x)`.
    pub fn new(pairs: Vec<(usize, usize, usize)>) -> Self {
        TrigPairs { pairs }
    }

    /// The pairs of a state's ring, from the kinds of its variables.
    pub fn of(state: &StateModel) -> Result<Self, UnpairedTrig> {
        let mut pairs = Vec::new();
        for (v, var) in state.vars.iter().enumerate() {
            match var.kind {
                VarKind::Cos(x) => match state.var_index(&VarKind::Sin(x)) {
                    Some(s) => pairs.push((v, s, x)),
                    None => return Err(UnpairedTrig { var: v }),
                },
                VarKind::Sin(x) if state.var_index(&VarKind::Cos(x)).is_none() => {
                    return Err(UnpairedTrig { var: v });
                }
                _ => {}
            }
        }
        Ok(TrigPairs { pairs })
    }

    /// `(cos var, sin var, var of x)` for each pair.
    pub fn pairs(&self) -> &[(usize, usize, usize)] {
        &self.pairs
    }

    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// The normal form of `p`: no `sin(x)^2` left.
    pub fn normal_form(&self, p: &QPoly) -> QPoly {
        let cs: Vec<(usize, usize)> = self.pairs.iter().map(|&(c, s, _)| (c, s)).collect();
        reduce_sin_squares(p, &cs)
    }

    /// Whether `p ≡ 0` modulo the identities.
    pub fn is_zero(&self, p: &QPoly) -> bool {
        self.normal_form(p).is_zero()
    }

    /// `a ≡ b`: `num(a)*den(b) - num(b)*den(a)` has normal form 0.
    pub fn equiv(&self, a: &RatFunc, b: &RatFunc) -> bool {
        self.is_zero(&a.num().mul(b.den()).sub(&b.num().mul(a.den())))
    }
}

/// The `(cos var, sin var)` pairs of a state's sensor-side angles (inputs,
/// outputs), for `reduce_sin_squares`.
pub fn sensor_pairs(state: &StateModel) -> Vec<(usize, usize)> {
    (0..state.nvars())
        .filter_map(|c| match state.vars[c].kind {
            VarKind::Cos(j) if !matches!(state.vars[j].kind, VarKind::Param(_)) => {
                state.var_index(&VarKind::Sin(j)).map(|s| (c, s))
            }
            _ => None,
        })
        .collect()
}

/// The `(cos var, sin var)` of each angle output in a state's ring: the
/// two output variables right after the angle's own.
pub fn angle_output_pairs(state: &StateModel) -> Vec<(usize, usize)> {
    (0..state.nvars())
        .filter(|&x| matches!(state.vars[x].kind, VarKind::Angle { .. }))
        .map(|x| (x + 1, x + 2))
        .collect()
}

/// Whether `p` is (a multiple of) the circle cos^2 + sin^2 - 1 of one of
/// the state's angle outputs.
pub fn is_angle_circle(state: &StateModel, p: &QPoly) -> bool {
    // The lowering adds it as `trig::identity`: compare with that.
    angle_output_pairs(state).into_iter().any(|(c, s)| {
        p.primitive() == crate::model::trig::identity(state.nvars(), c, s).primitive()
    })
}

/// The normal form of `p` modulo cos^2 + sin^2 = 1 for each `(cos var,
/// sin var)` pair: every sin^2 replaced by 1 - cos^2, so no sin^2 is left.
pub fn reduce_sin_squares(p: &QPoly, pairs: &[(usize, usize)]) -> QPoly {
    let needs = p
        .terms()
        .iter()
        .any(|(m, _)| pairs.iter().any(|&(_, s)| m.0[s] >= 2));
    if !needs {
        return p.clone();
    }
    let n = p.nvars();
    // (1 - cos^2)^k, cached per pair and k.
    let mut powers: HashMap<(usize, u32), QPoly> = HashMap::new();
    let mut out = QPoly::zero(n);
    for (m, c) in p.terms() {
        let mut e = m.0.clone();
        let mut t = QPoly::monomial(Monomial::one(n), c.clone());
        for (i, &(cv, sv)) in pairs.iter().enumerate() {
            let k = e[sv] / 2;
            if k == 0 {
                continue;
            }
            e[sv] %= 2;
            let f = powers
                .entry((i, k))
                .or_insert_with(|| {
                    QPoly::from_i64(n, 1)
                        .sub(&QPoly::q_var(n, cv).pow(2))
                        .pow(k)
                })
                .clone();
            t = t.mul(&f);
        }
        out = out.add(&t.mul_term(&Monomial(e), &num_traits::One::one()));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    // Ring (x, c, s) with c = cos(x), s = sin(x).
    fn v(i: usize) -> QPoly {
        QPoly::q_var(3, i)
    }
    fn trig() -> TrigPairs {
        TrigPairs::new(vec![(1, 2, 0)])
    }

    #[test]
    fn sin_squared_becomes_one_minus_cos_squared() {
        let t = trig();
        let one = QPoly::from_i64(3, 1);
        assert_eq!(t.normal_form(&v(2).pow(2)), one.sub(&v(1).pow(2)));
        // s^3 = s - c^2 s
        assert_eq!(
            t.normal_form(&v(2).pow(3)),
            v(2).sub(&v(1).pow(2).mul(&v(2)))
        );
        // c^2 + s^2 - 1 ≡ 0, but c^2 - s^2 is not.
        assert!(t.is_zero(&v(1).pow(2).add(&v(2).pow(2)).sub(&one)));
        assert!(!t.is_zero(&v(1).pow(2).sub(&v(2).pow(2))));
        // Idempotent.
        let p = v(0).mul(&v(2).pow(4)).add(&v(1));
        assert_eq!(t.normal_form(&t.normal_form(&p)), t.normal_form(&p));
    }

    #[test]
    fn rational_functions_compare_modulo_the_identity() {
        let t = trig();
        let one = QPoly::from_i64(3, 1);
        // s/(1 - c) ≡ (1 + c)/s
        let a = RatFunc::new(v(2), one.sub(&v(1)));
        let b = RatFunc::new(one.add(&v(1)), v(2));
        assert!(t.equiv(&a, &b));
        assert!(!t.equiv(&a, &RatFunc::new(v(1), v(2))));
    }
}
