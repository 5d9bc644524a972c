//! Derivations of a state's ring: total derivatives with respect to an
//! input, through `cos`/`sin` (d cos x = -sin x dx, d sin x = cos x dx) and
//! through implicitly defined outputs (dy/du given as a fraction).
//!
//! Values are kept as fractions whose denominator is a product of powers
//! of a few fixed factors, so that differentiating `n / d^k` gives
//! `(...) / d^(k+1)` instead of squaring the denominator each time: the
//! cost of a high-order coefficient then grows with its size, not
//! exponentially, even without a multivariate gcd.

use crate::algebra::gcd::gcd_within;
use crate::algebra::poly::QPoly;
use crate::algebra::ratfunc::{try_div, RatFunc};
use crate::algebra::{Budget, Exceeded};
use crate::analysis::form::trig_form::TrigPairs;

/// `num / ∏ f_i^{k_i}`, each `f_i` primitive, non-constant and distinct.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frac {
    num: QPoly,
    den: Vec<(QPoly, u32)>,
}

impl Frac {
    pub fn from_poly(p: QPoly) -> Self {
        Frac {
            num: p,
            den: Vec::new(),
        }
    }

    /// `num / d` for a non-zero polynomial `d`.
    pub fn over(num: QPoly, d: &QPoly) -> Self {
        let content = d.content();
        let num = num.scale(&content.recip());
        if d.is_constant() {
            return Frac::from_poly(num);
        }
        Frac {
            num,
            den: vec![(d.primitive(), 1)],
        }
    }

    pub fn num(&self) -> &QPoly {
        &self.num
    }

    /// The denominator's factors and their exponents.
    pub fn den_factors(&self) -> &[(QPoly, u32)] {
        &self.den
    }

    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    pub fn neg(&self) -> Self {
        Frac {
            num: self.num.neg(),
            den: self.den.clone(),
        }
    }

    pub fn mul_poly(&self, p: &QPoly) -> Self {
        Frac {
            num: self.num.mul(p),
            den: self.den.clone(),
        }
    }

    pub fn mul(&self, o: &Frac) -> Self {
        if self.is_zero() || o.is_zero() {
            return Frac::from_poly(QPoly::zero(self.num.nvars()));
        }
        let mut den = self.den.clone();
        for (f, k) in &o.den {
            match den.iter_mut().find(|(g, _)| g == f) {
                Some((_, e)) => *e += k,
                None => den.push((f.clone(), *k)),
            }
        }
        Frac {
            num: self.num.mul(&o.num),
            den,
        }
    }

    pub fn add(&self, o: &Frac) -> Self {
        if o.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return o.clone();
        }
        let exp =
            |d: &[(QPoly, u32)], f: &QPoly| d.iter().find(|(g, _)| g == f).map_or(0, |(_, k)| *k);
        let mut den = self.den.clone();
        for (f, k) in &o.den {
            match den.iter_mut().find(|(g, _)| g == f) {
                Some((_, e)) => *e = (*e).max(*k),
                None => den.push((f.clone(), *k)),
            }
        }
        let lift = |fr: &Frac| {
            den.iter().fold(fr.num.clone(), |acc, (f, k)| {
                let missing = k - exp(&fr.den, f);
                if missing == 0 {
                    acc
                } else {
                    acc.mul(&f.pow(missing))
                }
            })
        };
        Frac {
            num: lift(self).add(&lift(o)),
            den,
        }
    }

    /// The numerator in trig normal form, with every denominator factor
    /// that divides it cancelled.
    pub fn normalize(&self, trig: &TrigPairs) -> Self {
        let mut num = trig.normal_form(&self.num);
        if num.is_zero() {
            return Frac::from_poly(num);
        }
        let mut den = Vec::new();
        for (f, k) in &self.den {
            let mut k = *k;
            while k > 0 {
                match try_div(&num, f) {
                    Some(q) => {
                        num = q;
                        k -= 1;
                    }
                    None => break,
                }
            }
            if k > 0 {
                den.push((f.clone(), k));
            }
        }
        Frac { num, den }
    }

    /// As a reduced rational function (numerator in trig normal form; the
    /// denominator stays a product of its factors). Each factor is split
    /// by its gcd with the numerator, so only gcds with the (small)
    /// factors are computed, never one with the whole denominator.
    pub fn to_ratfunc(&self, trig: &TrigPairs) -> RatFunc {
        self.to_ratfunc_within(trig, &Budget::unlimited())
            .expect("an unlimited budget")
    }

    /// `to_ratfunc` within a budget (the gcds are the costly steps).
    pub fn to_ratfunc_within(
        &self,
        trig: &TrigPairs,
        budget: &Budget,
    ) -> Result<RatFunc, Exceeded> {
        let f = self.normalize(trig);
        let nvars = f.num.nvars();
        if f.num.is_zero() {
            return Ok(RatFunc::zero(nvars));
        }
        let mut num = f.num;
        let mut work = f.den;
        let mut done: Vec<(QPoly, u32)> = Vec::new();
        while let Some((fi, k)) = work.pop() {
            let g = gcd_within(&num, &fi, budget)?.primitive();
            if g.is_constant() {
                done.push((fi, k));
                continue;
            }
            // fi = g·h; num / fi^k = (num / c^k) / (g^k · h'^k), h = c·h'.
            let h = try_div(&fi, &g).expect("a gcd divides");
            let c = h.content();
            num = num.scale(&c.pow(-(k as i32)));
            let mut left = k;
            while left > 0 {
                match try_div(&num, &g) {
                    Some(q) => {
                        num = q;
                        left -= 1;
                    }
                    None => break,
                }
            }
            if left > 0 {
                work.push((g, left));
            }
            if !h.is_constant() {
                work.push((h.primitive(), k));
            }
        }
        let den = done
            .iter()
            .fold(QPoly::from_i64(nvars, 1), |acc, (f, k)| acc.mul(&f.pow(*k)));
        Ok(RatFunc::from_coprime(num, den))
    }
}

/// A derivation given by the image of each variable (`None`: constant).
#[derive(Clone, Debug)]
pub struct Derivation {
    images: Vec<Option<Frac>>,
}

impl Derivation {
    /// The zero derivation (an input the state's ring does not have).
    pub fn partial_none(n: usize) -> Self {
        Derivation {
            images: vec![None; n],
        }
    }

    /// ∂/∂x_v through trig, for a variable `v` of a ring of `n` variables:
    /// `v ↦ 1`, `cos(v) ↦ -sin(v)`, `sin(v) ↦ cos(v)`, everything else
    /// constant.
    pub fn partial(n: usize, v: usize, trig: &TrigPairs) -> Self {
        let mut d = Derivation {
            images: vec![None; n],
        };
        d.set(v, Frac::from_poly(QPoly::from_i64(n, 1)), trig);
        d
    }

    /// Sets the image of `v` to `dv`, and those of `cos(v)`, `sin(v)` to
    /// `-sin(v)·dv`, `cos(v)·dv`.
    pub fn set(&mut self, v: usize, dv: Frac, trig: &TrigPairs) {
        let n = self.images.len();
        for &(c, s, x) in trig.pairs() {
            if x == v {
                self.images[c] = Some(dv.mul_poly(&QPoly::q_var(n, s).neg()));
                self.images[s] = Some(dv.mul_poly(&QPoly::q_var(n, c)));
            }
        }
        self.images[v] = Some(dv);
    }

    /// `D p = Σ_v ∂p/∂x_v · D x_v`.
    pub fn apply_poly(&self, p: &QPoly) -> Frac {
        let mut acc = Frac::from_poly(QPoly::zero(p.nvars()));
        for (v, img) in self.images.iter().enumerate() {
            let Some(img) = img else { continue };
            if !p.uses_var(v) {
                continue;
            }
            acc = acc.add(&img.mul_poly(&p.derivative(v)));
        }
        acc
    }

    /// `D(n/P) = D(n)/P - n/P · Σ k_i D(f_i)/f_i`.
    pub fn apply(&self, f: &Frac) -> Frac {
        let n = f.num.nvars();
        let inv_den = Frac {
            num: QPoly::from_i64(n, 1),
            den: f.den.clone(),
        };
        let mut acc = self.apply_poly(&f.num).mul(&inv_den);
        for (fi, k) in &f.den {
            let dfi = self.apply_poly(fi);
            if dfi.is_zero() {
                continue;
            }
            let mut den = f.den.clone();
            for (g, e) in den.iter_mut() {
                if g == fi {
                    *e += 1;
                }
            }
            let k = num_rational::BigRational::from_integer((*k).into());
            let term = Frac {
                num: f.num.scale(&k).neg(),
                den,
            };
            acc = acc.add(&term.mul(&dfi));
        }
        acc
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Ring (x, c, s, a): c = cos x, s = sin x, a a constant.
    fn v(i: usize) -> QPoly {
        QPoly::q_var(4, i)
    }
    fn trig() -> TrigPairs {
        TrigPairs::new(vec![(1, 2, 0)])
    }

    #[test]
    fn chain_rule_through_trig() {
        let t = trig();
        let d = Derivation::partial(4, 0, &t);
        // d/dx (a*x*cos x) = a*cos x - a*x*sin x
        let p = v(3).mul(&v(0)).mul(&v(1));
        let want = v(3).mul(&v(1)).sub(&v(3).mul(&v(0)).mul(&v(2)));
        assert_eq!(d.apply_poly(&p), Frac::from_poly(want));
        // d/dx (c^2 + s^2) = 0 exactly.
        assert!(d.apply_poly(&v(1).pow(2).add(&v(2).pow(2))).is_zero());
    }

    #[test]
    fn quotient_rule_raises_the_exponent_once() {
        let t = trig();
        let d = Derivation::partial(4, 0, &t);
        // (1/c)' = s/c^2, (1/c)'' = (c^2 + 2 s^2)/c^3
        let f = Frac::over(QPoly::from_i64(4, 1), &v(1));
        let d1 = d.apply(&f).normalize(&t);
        assert_eq!(d1.den_factors(), &[(v(1), 2)]);
        assert_eq!(d1.num(), &v(2));
        let d2 = d.apply(&d1).normalize(&t);
        assert_eq!(d2.den_factors(), &[(v(1), 3)]);
        let one = QPoly::from_i64(4, 1);
        // c^2 + 2 s^2 ≡ 2 - c^2
        assert_eq!(d2.num(), &one.add(&one).sub(&v(1).pow(2)));
        // Cancelling: (c^2 * x)/c normalises to c*x over nothing.
        let g = Frac::over(v(1).pow(2).mul(&v(0)), &v(1)).normalize(&t);
        assert_eq!(g, Frac::from_poly(v(1).mul(&v(0))));
    }
}
