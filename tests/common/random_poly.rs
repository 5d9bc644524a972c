//! Deterministic pseudo-random polynomials for the gcd tests and bench
//! (included by path from both, so they draw the same cases).

use contact_lint::algebra::field::q;
use contact_lint::algebra::{Monomial, QPoly};

/// A deterministic pseudo-random polynomial: `terms` terms in `n`
/// variables, total degree at most `deg`, non-zero coefficients in [-k, k].
pub fn random_poly(n: usize, terms: usize, deg: u32, k: i64, seed: &mut u64) -> QPoly {
    let mut next = || {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        *seed
    };
    let mut out = std::collections::BTreeMap::new();
    // Distinct monomials with non-zero coefficients, so the size is exact.
    while out.len() < terms {
        let mut left = deg as u64;
        let mut e = vec![0u32; n];
        for x in e.iter_mut() {
            let d = next() % (left + 1);
            *x = d as u32;
            left -= d;
        }
        // Rotate so no variable is favoured by the budget order.
        e.rotate_left((next() % n as u64) as usize);
        let c = (next() % (2 * k as u64) + 1) as i64 - k;
        let c = if c <= 0 { c - 1 } else { c };
        out.insert(e, q(c));
    }
    QPoly::from_terms(n, out.into_iter().map(|(e, c)| (Monomial(e), c)))
}
