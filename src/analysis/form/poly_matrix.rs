//! Small polynomial matrices: exact determinants (Bareiss) and ranks
//! modulo the trig identities, for the linear systems of the
//! input-output form and of implicit differentiation.

use crate::algebra::poly::QPoly;
use crate::algebra::ratfunc::exact_div;
use crate::analysis::form::trig_form::TrigPairs;

/// The determinant of a square matrix over Q[x], by fraction-free (Bareiss)
/// elimination: every division is exact in Q[x], so no fractions appear.
/// `nvars` is the ring's size (for the 0×0 case).
pub fn det(m: &[Vec<QPoly>], nvars: usize) -> QPoly {
    let n = m.len();
    if n == 0 {
        return QPoly::from_i64(nvars, 1);
    }
    let mut a: Vec<Vec<QPoly>> = m.to_vec();
    let mut prev = QPoly::from_i64(nvars, 1);
    let mut negate = false;
    for k in 0..n {
        if a[k][k].is_zero() {
            let Some(i) = (k + 1..n).find(|&i| !a[i][k].is_zero()) else {
                return QPoly::zero(nvars);
            };
            a.swap(k, i);
            negate = !negate;
        }
        for i in k + 1..n {
            for j in k + 1..n {
                let t = a[k][k].mul(&a[i][j]).sub(&a[i][k].mul(&a[k][j]));
                a[i][j] = exact_div(&t, &prev);
            }
        }
        prev = a[k][k].clone();
    }
    let d = a[n - 1][n - 1].clone();
    if negate {
        d.neg()
    } else {
        d
    }
}

/// The rank of a matrix over the fraction field of Q[x] modulo the trig
/// identities (a domain, so elimination by cross-multiplication is exact).
pub fn rank_mod_trig(m: &[Vec<QPoly>], trig: &TrigPairs) -> usize {
    let mut rows: Vec<Vec<QPoly>> = m
        .iter()
        .map(|r| r.iter().map(|e| trig.normal_form(e)).collect())
        .collect();
    let ncols = rows.first().map_or(0, |r| r.len());
    let mut rank = 0;
    for col in 0..ncols {
        let Some(p) = (rank..rows.len()).find(|&i| !rows[i][col].is_zero()) else {
            continue;
        };
        rows.swap(rank, p);
        let pivot_row = rows[rank].clone();
        for row in rows.iter_mut().skip(rank + 1) {
            if row[col].is_zero() {
                continue;
            }
            let f = row[col].clone();
            for (j, e) in row.iter_mut().enumerate() {
                let t = pivot_row[col].mul(e).sub(&f.mul(&pivot_row[j]));
                *e = trig.normal_form(&t).primitive();
            }
        }
        rank += 1;
    }
    rank
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(i: usize) -> QPoly {
        QPoly::q_var(3, i)
    }

    #[test]
    fn determinants() {
        // [[x, y], [z, x]] -> x^2 - y z
        let m = vec![vec![v(0), v(1)], vec![v(2), v(0)]];
        assert_eq!(det(&m, 3), v(0).pow(2).sub(&v(1).mul(&v(2))));
        // A zero pivot forces a row swap: [[0, x], [y, 0]] -> -x y
        let z = QPoly::zero(3);
        let m = vec![vec![z.clone(), v(0)], vec![v(1), z.clone()]];
        assert_eq!(det(&m, 3), v(0).mul(&v(1)).neg());
        // 3x3 with a dependent row.
        let m = vec![
            vec![v(0), v(1), v(2)],
            vec![v(1), v(2), v(0)],
            vec![v(0).add(&v(1)), v(1).add(&v(2)), v(2).add(&v(0))],
        ];
        assert!(det(&m, 3).is_zero());
        assert_eq!(det(&[], 3), QPoly::from_i64(3, 1));
    }

    #[test]
    fn rank_uses_the_trig_identity() {
        // Ring (x, c, s): rows [c, s] and [-s, c]... det = c^2 + s^2 = 1.
        let t = TrigPairs::new(vec![(1, 2, 0)]);
        let m = vec![vec![v(1), v(2)], vec![v(2).neg(), v(1)]];
        assert_eq!(rank_mod_trig(&m, &t), 2);
        // [s^2, 1] and [1 - c^2, 1] are the same row modulo the identity.
        let one = QPoly::from_i64(3, 1);
        let m = vec![
            vec![v(2).pow(2), one.clone()],
            vec![one.sub(&v(1).pow(2)), one.clone()],
        ];
        assert_eq!(rank_mod_trig(&m, &t), 1);
    }
}
