//! Monomials (exponent vectors) and monomial orders.

use std::cmp::Ordering;

/// An exponent vector; its length is the number of variables of the ring.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct Monomial(pub Vec<u32>);

impl Monomial {
    pub fn one(nvars: usize) -> Self {
        Monomial(vec![0; nvars])
    }
    pub fn var(nvars: usize, i: usize) -> Self {
        let mut e = vec![0; nvars];
        e[i] = 1;
        Monomial(e)
    }
    pub fn nvars(&self) -> usize {
        self.0.len()
    }
    pub fn degree(&self) -> u64 {
        self.0.iter().map(|&e| e as u64).sum()
    }
    pub fn is_one(&self) -> bool {
        self.0.iter().all(|&e| e == 0)
    }
    pub fn mul(&self, other: &Monomial) -> Monomial {
        Monomial(self.0.iter().zip(&other.0).map(|(a, b)| a + b).collect())
    }
    /// `self` divides `other`.
    pub fn divides(&self, other: &Monomial) -> bool {
        self.0.iter().zip(&other.0).all(|(a, b)| a <= b)
    }
    /// `self / other`, if `other` divides `self`.
    pub fn div(&self, other: &Monomial) -> Option<Monomial> {
        if other.divides(self) {
            Some(Monomial(
                self.0.iter().zip(&other.0).map(|(a, b)| a - b).collect(),
            ))
        } else {
            None
        }
    }
    pub fn lcm(&self, other: &Monomial) -> Monomial {
        Monomial(
            self.0
                .iter()
                .zip(&other.0)
                .map(|(a, b)| *a.max(b))
                .collect(),
        )
    }
    pub fn gcd(&self, other: &Monomial) -> Monomial {
        Monomial(
            self.0
                .iter()
                .zip(&other.0)
                .map(|(a, b)| *a.min(b))
                .collect(),
        )
    }
    /// No variable in common.
    pub fn coprime(&self, other: &Monomial) -> bool {
        self.0.iter().zip(&other.0).all(|(a, b)| *a == 0 || *b == 0)
    }
}

/// A monomial order. Variables are numbered 0..n, and variable 0 is the
/// largest (`x0 > x1 > ...`), as in Singular's `ring r = 0, (x0, x1), dp`.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum MonomialOrder {
    Lex,
    /// Degree reverse lexicographic (Singular's `dp`).
    Grevlex,
    /// Blocks of consecutive variables, each ordered by grevlex, compared
    /// block by block: an elimination order for the earlier blocks
    /// (Singular's `(dp(k1), dp(k2), ...)`). The sizes must sum to n.
    Blocks(Vec<usize>),
}

impl MonomialOrder {
    /// An elimination order for the first `k` of `n` variables.
    pub fn elimination(k: usize, n: usize) -> Self {
        MonomialOrder::Blocks(vec![k, n - k])
    }

    pub fn cmp(&self, a: &Monomial, b: &Monomial) -> Ordering {
        self.cmp_exponents(&a.0, &b.0)
    }

    /// The same comparison on raw exponent vectors (the Gröbner engines'
    /// inner loops keep exponents as slices).
    pub fn cmp_exponents(&self, a: &[u32], b: &[u32]) -> Ordering {
        match self {
            MonomialOrder::Lex => a.cmp(b),
            MonomialOrder::Grevlex => grevlex(a, b),
            MonomialOrder::Blocks(sizes) => {
                let mut start = 0;
                for &s in sizes {
                    let end = (start + s).min(a.len());
                    let o = grevlex(&a[start..end], &b[start..end]);
                    if o != Ordering::Equal {
                        return o;
                    }
                    start = end;
                }
                Ordering::Equal
            }
        }
    }
}

fn grevlex(a: &[u32], b: &[u32]) -> Ordering {
    let da: u64 = a.iter().map(|&e| e as u64).sum();
    let db: u64 = b.iter().map(|&e| e as u64).sum();
    match da.cmp(&db) {
        Ordering::Equal => {}
        o => return o,
    }
    // Equal degree: the smaller is the one with the larger exponent in the
    // last variable where they differ.
    for (x, y) in a.iter().zip(b).rev() {
        if x != y {
            return y.cmp(x);
        }
    }
    Ordering::Equal
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orders() {
        let m = |v: &[u32]| Monomial(v.to_vec());
        // x > y > z; grevlex: x*z^2 vs y^3 (deg 3): last var z: 2 vs 0 => y^3 > x z^2
        assert_eq!(
            MonomialOrder::Grevlex.cmp(&m(&[1, 0, 2]), &m(&[0, 3, 0])),
            Ordering::Less
        );
        assert_eq!(
            MonomialOrder::Lex.cmp(&m(&[1, 0, 2]), &m(&[0, 3, 0])),
            Ordering::Greater
        );
        let e = MonomialOrder::elimination(1, 3);
        assert_eq!(e.cmp(&m(&[1, 0, 0]), &m(&[0, 5, 5])), Ordering::Greater);
        assert_eq!(e.cmp(&m(&[0, 1, 1]), &m(&[0, 2, 0])), Ordering::Less);
    }
}
