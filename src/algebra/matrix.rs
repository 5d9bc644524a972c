//! Dense matrices over Q.

use crate::algebra::Q;
use num_traits::Zero;

/// The rank of a matrix over Q (Gaussian elimination). Rows may be empty;
/// all rows must have the first row's length.
pub fn rank(mut m: Vec<Vec<Q>>) -> usize {
    let cols = m.first().map_or(0, |r| r.len());
    let mut r = 0;
    for c in 0..cols {
        let Some(p) = (r..m.len()).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        for i in r + 1..m.len() {
            if m[i][c].is_zero() {
                continue;
            }
            let f = &m[i][c] / &m[r][c];
            let (top, rest) = m.split_at_mut(i);
            for (x, pivot) in rest[0][c..cols].iter_mut().zip(&top[r][c..cols]) {
                *x -= &f * pivot;
            }
        }
        r += 1;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(rows: &[&[i64]]) -> Vec<Vec<Q>> {
        rows.iter()
            .map(|r| r.iter().map(|&x| Q::from_integer(x.into())).collect())
            .collect()
    }

    #[test]
    fn rank_counts_independent_rows() {
        assert_eq!(rank(q(&[&[1, 2], &[2, 4]])), 1);
        assert_eq!(rank(q(&[&[1, 0, 0], &[0, 0, 1], &[1, 0, 1]])), 2);
        assert_eq!(rank(q(&[&[0, 1], &[1, 0]])), 2);
        assert_eq!(rank(Vec::new()), 0);
    }
}
