//! Whether strict linear inequalities `a·x + c > 0` have a common rational
//! solution, decided exactly by Fourier–Motzkin elimination, with the
//! solution built back variable by variable.
//!
//! Eliminating x_j pairs each lower bound `x_j > L` with each upper bound
//! `x_j < U` into `U - L > 0`; the system without x_j is feasible exactly
//! when the original is (for strict inequalities the interval (max L,
//! min U) is then open and non-empty), so a point of the smaller system
//! extends by any x_j in that interval.

use super::budget::{Budget, Exceeded};
use super::field::Q;
use super::poly::QPoly;
use num_traits::{One, Signed, Zero};

/// One inequality: `coeffs · x + constant > 0`.
#[derive(Clone, Debug, PartialEq)]
struct Row {
    coeffs: Vec<Q>,
    constant: Q,
}

/// The most rows an elimination step may produce.
const MAX_ROWS: usize = 4096;

/// `Some(point)` when every polynomial of `positive` (each of total degree
/// at most 1, in `nvars` variables) is positive at `point`; `Some(None)`
/// when no point makes them all positive; `None` when a polynomial is not
/// linear or the elimination grew too large.
pub fn strict_linear_point(
    positive: &[QPoly],
    nvars: usize,
    budget: &Budget,
) -> Result<Option<Option<Vec<Q>>>, Exceeded> {
    let mut rows = Vec::with_capacity(positive.len());
    for p in positive {
        let mut coeffs = vec![Q::zero(); nvars];
        let mut constant = Q::zero();
        for (m, c) in p.terms() {
            match m.0.iter().sum::<u32>() {
                0 => constant = c.clone(),
                1 => coeffs[m.0.iter().position(|&e| e == 1).expect("degree 1")] = c.clone(),
                _ => return Ok(None),
            }
        }
        rows.push(Row { coeffs, constant });
    }
    // levels[j]: the rows before x_j is eliminated.
    let mut levels: Vec<Vec<Row>> = Vec::with_capacity(nvars);
    for j in 0..nvars {
        budget.check()?;
        levels.push(rows.clone());
        let (mut lower, mut upper, mut rest) = (Vec::new(), Vec::new(), Vec::new());
        for r in rows {
            if r.coeffs[j].is_positive() {
                lower.push(r);
            } else if r.coeffs[j].is_negative() {
                upper.push(r);
            } else {
                rest.push(r);
            }
        }
        if rest.len() + lower.len() * upper.len() > MAX_ROWS {
            return Ok(None);
        }
        for l in &lower {
            for u in &upper {
                // l: a x_j + L > 0 (a > 0); u: b x_j + U > 0 (b < 0);
                // (-b)·l + a·u eliminates x_j and keeps the strictness.
                let (a, b) = (l.coeffs[j].clone(), -u.coeffs[j].clone());
                let coeffs = (0..l.coeffs.len())
                    .map(|v| &b * &l.coeffs[v] + &a * &u.coeffs[v])
                    .collect();
                rest.push(Row {
                    coeffs,
                    constant: &b * &l.constant + &a * &u.constant,
                });
            }
        }
        rows = rest;
    }
    // Only constants are left.
    if rows.iter().any(|r| !r.constant.is_positive()) {
        return Ok(Some(None));
    }
    let mut x = vec![Q::zero(); nvars];
    for j in (0..nvars).rev() {
        let (mut lo, mut hi): (Option<Q>, Option<Q>) = (None, None);
        for r in &levels[j] {
            let a = &r.coeffs[j];
            if a.is_zero() {
                continue;
            }
            // a x_j + s > 0 with s the rest at the values chosen so far.
            let s = (0..nvars)
                .filter(|&v| v != j)
                .fold(r.constant.clone(), |acc, v| acc + &r.coeffs[v] * &x[v]);
            let bound = -s / a;
            if a.is_positive() {
                lo = Some(lo.map_or(bound.clone(), |l| if bound > l { bound.clone() } else { l }));
            } else {
                hi = Some(hi.map_or(bound.clone(), |h| if bound < h { bound.clone() } else { h }));
            }
        }
        let two = Q::from_integer(2.into());
        x[j] = match (lo, hi) {
            (Some(l), Some(h)) => (l + h) / two,
            (Some(l), None) => l + Q::one(),
            (None, Some(h)) => h - Q::one(),
            (None, None) => Q::zero(),
        };
    }
    Ok(Some(Some(x)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lin(n: usize, c: &[i64], k: i64) -> QPoly {
        let mut p = QPoly::from_i64(n, k);
        for (v, &a) in c.iter().enumerate() {
            p = &p + &QPoly::q_var(n, v).mul(&QPoly::from_i64(n, a));
        }
        p
    }

    #[test]
    fn a_thin_wedge_has_a_point_and_each_inequality_holds_there() {
        // b > 100|a|: 100a + b > 0 and -100a + b > 0.
        let ps = [lin(2, &[100, 1], 0), lin(2, &[-100, 1], 0)];
        let x = strict_linear_point(&ps, 2, &Budget::unlimited())
            .unwrap()
            .unwrap()
            .unwrap();
        assert!(ps.iter().all(|p| p.eval(&x).is_positive()), "{x:?}");
    }

    #[test]
    fn opposite_strict_inequalities_have_no_point() {
        // a + b > 0, -a - b > 0: empty; a > 0, a < 0 with b free: empty.
        let ps = [lin(2, &[1, 1], 0), lin(2, &[-1, -1], 0)];
        assert_eq!(
            strict_linear_point(&ps, 2, &Budget::unlimited()).unwrap(),
            Some(None)
        );
        // x > 1, y > x, 2 - y > 0 ... and x > 1 then y in (x, 2): feasible.
        let ps = [
            lin(2, &[1, 0], -1),
            lin(2, &[-1, 1], 0),
            lin(2, &[0, -1], 2),
        ];
        let x = strict_linear_point(&ps, 2, &Budget::unlimited())
            .unwrap()
            .unwrap()
            .unwrap();
        assert!(ps.iter().all(|p| p.eval(&x).is_positive()), "{x:?}");
        // ... and with y < 1 as well: empty.
        let mut ps = ps.to_vec();
        ps.push(lin(2, &[0, -1], 1));
        assert_eq!(
            strict_linear_point(&ps, 2, &Budget::unlimited()).unwrap(),
            Some(None)
        );
    }

    #[test]
    fn a_non_linear_polynomial_is_left_to_others() {
        let x = QPoly::q_var(1, 0);
        assert_eq!(
            strict_linear_point(&[x.mul(&x)], 1, &Budget::unlimited()).unwrap(),
            None
        );
    }

    proptest::proptest! {
        /// A point returned satisfies every inequality; "no point" is
        /// never contradicted by a point of the grid of step 1/8 in
        /// [-6, 6]^2.
        #[test]
        fn the_answer_agrees_with_the_inequalities(
            rows in proptest::collection::vec((-3i64..=3, -3i64..=3, -4i64..=4), 1..5)
        ) {
            let ps: Vec<QPoly> = rows.iter().map(|&(a, b, c)| lin(2, &[a, b], c)).collect();
            match strict_linear_point(&ps, 2, &Budget::unlimited()).unwrap() {
                Some(Some(x)) => proptest::prop_assert!(ps.iter().all(|p| p.eval(&x).is_positive())),
                Some(None) => {
                    for i in -48..=48 {
                        for j in -48..=48 {
                            let x = [Q::new(i.into(), 8.into()), Q::new(j.into(), 8.into())];
                            proptest::prop_assert!(!ps.iter().all(|p| p.eval(&x).is_positive()), "{x:?}");
                        }
                    }
                }
                None => proptest::prop_assert!(false, "linear rows are decided"),
            }
        }
    }
}
