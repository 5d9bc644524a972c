//! Greatest common divisors of multivariate polynomials over Q.
//! (Owned by the solving work.)

use super::monomial::Monomial;
use super::poly::QPoly;

/// A common divisor of `a` and `b`.
// TODO(issue 3, solving): the full multivariate gcd. For now only the
// common monomial factor, which keeps results correct but not reduced.
pub fn gcd(a: &QPoly, b: &QPoly) -> QPoly {
    let n = a.nvars();
    if a.is_zero() {
        return b.primitive();
    }
    if b.is_zero() {
        return a.primitive();
    }
    let mut m: Option<Monomial> = None;
    for (t, _) in a.terms().iter().chain(b.terms()) {
        m = Some(match m {
            None => t.clone(),
            Some(g) => g.gcd(t),
        });
    }
    QPoly::monomial(
        m.unwrap_or_else(|| Monomial::one(n)),
        num_rational::BigRational::from_integer(1.into()),
    )
}
