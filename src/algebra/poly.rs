//! Sparse multivariate polynomials over a field.
//!
//! Terms are kept sorted by descending exponent vector (lex) with no zero
//! coefficients, so equal polynomials are structurally equal and hash alike.
//! Algorithms that need another order ask for `leading_term(order)` or sort
//! the terms themselves; the Gröbner engines use their own representations.

use super::field::{Field, Q};
use super::monomial::{Monomial, MonomialOrder};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::collections::HashMap;
use std::fmt::Write as _;

#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Poly<F: Field> {
    nvars: usize,
    terms: Vec<(Monomial, F)>,
}

/// Polynomials over the rationals: what the model and the analysis use.
pub type QPoly = Poly<Q>;

impl<F: Field> Poly<F> {
    pub fn zero(nvars: usize) -> Self {
        Poly {
            nvars,
            terms: Vec::new(),
        }
    }

    pub fn constant(nvars: usize, c: F) -> Self {
        Self::monomial(Monomial::one(nvars), c)
    }

    pub fn monomial(m: Monomial, c: F) -> Self {
        let nvars = m.nvars();
        if c.is_zero() {
            Self::zero(nvars)
        } else {
            Poly {
                nvars,
                terms: vec![(m, c)],
            }
        }
    }

    /// The variable `x_i` with coefficient `one` (pass the field's one).
    pub fn var(nvars: usize, i: usize, one: F) -> Self {
        Self::monomial(Monomial::var(nvars, i), one)
    }

    /// Builds a polynomial from arbitrary terms (merging equal monomials,
    /// dropping zeros).
    pub fn from_terms(nvars: usize, terms: impl IntoIterator<Item = (Monomial, F)>) -> Self {
        let mut map: HashMap<Monomial, F> = HashMap::new();
        for (m, c) in terms {
            debug_assert_eq!(m.nvars(), nvars);
            accumulate(&mut map, m, c);
        }
        Self::from_map(nvars, map)
    }

    /// The polynomial of summed terms: zeros dropped, sorted.
    fn from_map(nvars: usize, map: HashMap<Monomial, F>) -> Self {
        let mut terms: Vec<(Monomial, F)> = map.into_iter().filter(|(_, c)| !c.is_zero()).collect();
        terms.sort_by(|a, b| b.0.cmp(&a.0));
        Poly { nvars, terms }
    }

    pub fn nvars(&self) -> usize {
        self.nvars
    }
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// Terms in descending lex order of their exponent vectors.
    pub fn terms(&self) -> &[(Monomial, F)] {
        &self.terms
    }
    pub fn len(&self) -> usize {
        self.terms.len()
    }
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }
    pub fn is_constant(&self) -> bool {
        self.terms.iter().all(|(m, _)| m.is_one())
    }
    /// The constant term's coefficient, if non-zero.
    pub fn constant_term(&self) -> Option<&F> {
        self.terms
            .last()
            .filter(|(m, _)| m.is_one())
            .map(|(_, c)| c)
    }
    pub fn total_degree(&self) -> u64 {
        self.terms
            .iter()
            .map(|(m, _)| m.degree())
            .max()
            .unwrap_or(0)
    }
    pub fn degree_in(&self, var: usize) -> u32 {
        self.terms.iter().map(|(m, _)| m.0[var]).max().unwrap_or(0)
    }
    /// Whether variable `var` occurs.
    pub fn uses_var(&self, var: usize) -> bool {
        self.terms.iter().any(|(m, _)| m.0[var] > 0)
    }
    /// The variables that occur, ascending.
    pub fn vars(&self) -> Vec<usize> {
        (0..self.nvars).filter(|&v| self.uses_var(v)).collect()
    }

    /// The leading monomial and coefficient for `order`.
    pub fn leading_term(&self, order: &MonomialOrder) -> Option<(&Monomial, &F)> {
        self.terms
            .iter()
            .max_by(|a, b| order.cmp(&a.0, &b.0))
            .map(|(m, c)| (m, c))
    }

    /// Terms sorted descending in `order`.
    pub fn sorted_terms(&self, order: &MonomialOrder) -> Vec<(Monomial, F)> {
        let mut t = self.terms.clone();
        t.sort_by(|a, b| order.cmp(&b.0, &a.0));
        t
    }

    pub fn neg(&self) -> Self {
        Poly {
            nvars: self.nvars,
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), c.neg()))
                .collect(),
        }
    }

    pub fn add(&self, other: &Self) -> Self {
        self.merge(other, false)
    }

    pub fn sub(&self, other: &Self) -> Self {
        self.merge(other, true)
    }

    fn merge(&self, other: &Self, negate: bool) -> Self {
        debug_assert_eq!(self.nvars, other.nvars);
        let mut out = Vec::with_capacity(self.terms.len() + other.terms.len());
        let (mut i, mut j) = (0, 0);
        let (a, b) = (&self.terms, &other.terms);
        while i < a.len() || j < b.len() {
            let ord = if i == a.len() {
                std::cmp::Ordering::Less
            } else if j == b.len() {
                std::cmp::Ordering::Greater
            } else {
                a[i].0.cmp(&b[j].0)
            };
            match ord {
                std::cmp::Ordering::Greater => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Less => {
                    let c = if negate { b[j].1.neg() } else { b[j].1.clone() };
                    out.push((b[j].0.clone(), c));
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let c = if negate {
                        a[i].1.sub(&b[j].1)
                    } else {
                        a[i].1.add(&b[j].1)
                    };
                    if !c.is_zero() {
                        out.push((a[i].0.clone(), c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        Poly {
            nvars: self.nvars,
            terms: out,
        }
    }

    pub fn mul(&self, other: &Self) -> Self {
        debug_assert_eq!(self.nvars, other.nvars);
        if self.is_zero() || other.is_zero() {
            return Self::zero(self.nvars);
        }
        let mut map: HashMap<Monomial, F> = HashMap::with_capacity(self.len() * other.len());
        for (ma, ca) in &self.terms {
            for (mb, cb) in &other.terms {
                accumulate(&mut map, ma.mul(mb), ca.mul(cb));
            }
        }
        Self::from_map(self.nvars, map)
    }

    pub fn mul_term(&self, m: &Monomial, c: &F) -> Self {
        if c.is_zero() {
            return Self::zero(self.nvars);
        }
        // Multiplying by a monomial keeps lex order.
        Poly {
            nvars: self.nvars,
            terms: self
                .terms
                .iter()
                .map(|(mm, cc)| (mm.mul(m), cc.mul(c)))
                .collect(),
        }
    }

    pub fn scale(&self, c: &F) -> Self {
        if c.is_zero() {
            return Self::zero(self.nvars);
        }
        Poly {
            nvars: self.nvars,
            terms: self
                .terms
                .iter()
                .map(|(m, cc)| (m.clone(), cc.mul(c)))
                .collect(),
        }
    }

    pub fn pow(&self, mut e: u32) -> Self {
        let one = match self.terms.first() {
            Some((_, c)) => c.one_like(),
            None => {
                return if e == 0 {
                    panic!("0^0 of an untyped zero")
                } else {
                    self.clone()
                }
            }
        };
        let mut acc = Self::constant(self.nvars, one);
        let mut base = self.clone();
        while e > 0 {
            if e & 1 == 1 {
                acc = acc.mul(&base);
            }
            e >>= 1;
            if e > 0 {
                base = base.mul(&base);
            }
        }
        acc
    }

    /// Divides by the leading coefficient for `order`.
    pub fn monic(&self, order: &MonomialOrder) -> Self {
        match self.leading_term(order) {
            Some((_, c)) => self.scale(&c.inv().expect("non-zero leading coefficient")),
            None => self.clone(),
        }
    }

    /// ∂/∂x_var.
    pub fn derivative(&self, var: usize) -> Self {
        let terms = self
            .terms
            .iter()
            .filter(|(m, _)| m.0[var] > 0)
            .map(|(m, c)| {
                let mut e = m.0.clone();
                let k = e[var];
                e[var] -= 1;
                (Monomial(e), c.mul(&c.from_i64_like(k as i64)))
            });
        Self::from_terms(self.nvars, terms)
    }

    /// Substitutes `values[i]` for each variable `i` that has `Some` value;
    /// the result lives in a ring of `target_nvars` variables, and every
    /// value must too. Variables without a value map to `keep[i]` (an index
    /// in the target ring) — pass `None` there for variables that must all
    /// be substituted.
    pub fn substitute(
        &self,
        values: &[Option<Poly<F>>],
        keep: &[Option<usize>],
        target_nvars: usize,
    ) -> Self {
        self.substitute_within(values, keep, target_nvars, &super::Budget::unlimited())
            .expect("an unlimited budget is never exceeded")
    }

    /// `substitute` within a budget (checked once per term, and on the
    /// size of the result).
    pub fn substitute_within(
        &self,
        values: &[Option<Poly<F>>],
        keep: &[Option<usize>],
        target_nvars: usize,
        budget: &super::Budget,
    ) -> Result<Self, super::Exceeded> {
        // The terms of all products are gathered and merged once at the
        // end: adding term by term is quadratic in the result's size.
        let mut out: Vec<(Monomial, F)> = Vec::new();
        let mut pow_cache: HashMap<(usize, u32), Poly<F>> = HashMap::new();
        for (m, c) in &self.terms {
            budget.check()?;
            let mut kept = vec![0u32; target_nvars];
            let mut t = Self::constant(target_nvars, c.clone());
            for (v, &e) in m.0.iter().enumerate() {
                if e == 0 {
                    continue;
                }
                match &values[v] {
                    Some(val) => {
                        let p = pow_cache.entry((v, e)).or_insert_with(|| val.pow(e));
                        t = t.mul(p);
                        budget.check_size(t.len(), t.total_degree())?;
                    }
                    None => {
                        let tv = keep[v].expect("variable neither substituted nor kept");
                        kept[tv] += e;
                    }
                }
            }
            let kept = Monomial(kept);
            out.extend(t.terms.into_iter().map(|(tm, tc)| (tm.mul(&kept), tc)));
            budget.check_terms(out.len() as u64)?;
        }
        Ok(Self::from_terms(target_nvars, out))
    }

    /// Maps the coefficients into another field (terms whose image is zero
    /// vanish); `None` if a coefficient has no image.
    pub fn map_coeffs<G: Field>(&self, f: impl Fn(&F) -> Option<G>) -> Option<Poly<G>> {
        let mut terms = Vec::with_capacity(self.terms.len());
        for (m, c) in &self.terms {
            let g = f(c)?;
            if !g.is_zero() {
                terms.push((m.clone(), g));
            }
        }
        Some(Poly {
            nvars: self.nvars,
            terms,
        })
    }

    /// Renames variables into a ring of `target_nvars` variables:
    /// variable `i` becomes `map[i]`.
    pub fn rename_vars(&self, map: &[usize], target_nvars: usize) -> Self {
        Self::from_terms(
            target_nvars,
            self.terms.iter().map(|(m, c)| {
                let mut e = vec![0u32; target_nvars];
                for (i, &k) in m.0.iter().enumerate() {
                    if k > 0 {
                        e[map[i]] += k;
                    }
                }
                (Monomial(e), c.clone())
            }),
        )
    }

    /// Formats with the given variable names (`x^2*y - 3/2*z + 1`), in the
    /// `.contact` expression syntax, terms in descending `order`.
    pub fn display_with(&self, names: &[String], order: &MonomialOrder) -> String {
        Self::display_terms(&self.sorted_terms(order), names)
    }

    /// Formats terms in the given order (the caller chooses it).
    pub fn display_terms(terms: &[(Monomial, F)], names: &[String]) -> String {
        if terms.is_empty() {
            return "0".into();
        }
        let mut s = String::new();
        for (k, (m, c)) in terms.iter().enumerate() {
            let cs = c.to_string();
            let negative = cs.starts_with('-');
            let mag = cs.trim_start_matches('-');
            if k == 0 {
                if negative {
                    s.push('-');
                }
            } else {
                s.push_str(if negative { " - " } else { " + " });
            }
            let mut factors: Vec<String> = Vec::new();
            if m.is_one() || mag != "1" {
                factors.push(mag.to_string());
            }
            for (v, &e) in m.0.iter().enumerate() {
                match e {
                    0 => {}
                    1 => factors.push(names[v].clone()),
                    _ => factors.push(format!("{}^{}", names[v], e)),
                }
            }
            let _ = write!(s, "{}", factors.join("*"));
        }
        s
    }
}

impl Poly<BigRational> {
    /// Integer content times sign of the leading lex term, so that
    /// `self = content * primitive` with an integer primitive polynomial.
    pub fn content(&self) -> BigRational {
        if self.is_zero() {
            return BigRational::zero();
        }
        let (num, den) = self.integer_content();
        let content = BigRational::new_raw(num, den);
        if self.terms[0].1.is_negative() {
            -content
        } else {
            content
        }
    }

    /// gcd of the numerators and lcm of the denominators.
    fn integer_content(&self) -> (BigInt, BigInt) {
        let num = super::rational::gcd_all(self.terms.iter().map(|(_, c)| c.numer()));
        let mut den = BigInt::one();
        for (_, c) in &self.terms {
            den = super::rational::lcm(&den, c.denom());
        }
        (num, den)
    }

    /// The primitive integer polynomial with positive leading lex coefficient.
    pub fn primitive(&self) -> Self {
        if self.is_zero() {
            return self.clone();
        }
        // Integer arithmetic throughout: each coefficient times den/num is
        // an integer, built without normalising a fraction.
        let (num, den) = self.integer_content();
        let negate = self.terms[0].1.is_negative();
        let terms = self
            .terms
            .iter()
            .map(|(m, c)| {
                let mut k = c.numer() * (&den / c.denom());
                if !num.is_one() {
                    k /= &num;
                }
                if negate {
                    k = -k;
                }
                (m.clone(), BigRational::new_raw(k, BigInt::one()))
            })
            .collect();
        Poly {
            nvars: self.nvars,
            terms,
        }
    }

    /// Whether the polynomial vanishes at a rational point, in integer
    /// arithmetic (much faster than `eval`).
    pub fn vanishes_at(&self, point: &[BigRational]) -> bool {
        self.scaled_value(point).0.is_zero()
    }

    /// Evaluates at a rational point (one value per variable).
    pub fn eval(&self, point: &[BigRational]) -> BigRational {
        let (num, den) = self.scaled_value(point);
        super::rational::fraction(num, den)
    }

    /// The value at a rational point as an unreduced fraction: with
    /// x_v = a_v/b_v, the value times lcm(coefficient denominators) *
    /// prod b_v^(deg_v) is a sum of integer terms, so no fraction is
    /// normalised on the way.
    fn scaled_value(&self, point: &[BigRational]) -> (BigInt, BigInt) {
        let nvars = point.len().min(self.nvars);
        debug_assert!(self
            .terms
            .iter()
            .all(|(m, _)| m.0[nvars..].iter().all(|&e| e == 0)));
        let mut degs = vec![0u32; nvars];
        let mut l = BigInt::one();
        for (m, c) in &self.terms {
            for (d, &e) in degs.iter_mut().zip(&m.0) {
                *d = (*d).max(e);
            }
            l = super::rational::lcm(&l, c.denom());
        }
        let powers = |x: &BigInt, top: u32| {
            let mut v = Vec::with_capacity(top as usize + 1);
            v.push(BigInt::one());
            for i in 0..top as usize {
                let next = &v[i] * x;
                v.push(next);
            }
            v
        };
        let nums: Vec<Vec<BigInt>> = (0..nvars)
            .map(|v| powers(point[v].numer(), degs[v]))
            .collect();
        let dens: Vec<Vec<BigInt>> = (0..nvars)
            .map(|v| powers(point[v].denom(), degs[v]))
            .collect();
        let mut acc = BigInt::zero();
        for (m, c) in &self.terms {
            let mut t = if c.denom().is_one() && l.is_one() {
                c.numer().clone()
            } else {
                c.numer() * (&l / c.denom())
            };
            for v in 0..nvars {
                let e = m.0[v];
                if degs[v] > 0 {
                    if e > 0 {
                        t *= &nums[v][e as usize];
                    }
                    if degs[v] > e {
                        t *= &dens[v][(degs[v] - e) as usize];
                    }
                }
            }
            acc += t;
        }
        let mut den = l;
        for v in 0..nvars {
            if degs[v] > 0 {
                den *= &dens[v][degs[v] as usize];
            }
        }
        (acc, den)
    }

    pub fn from_i64(nvars: usize, c: i64) -> Self {
        Self::constant(nvars, BigRational::from_integer(BigInt::from(c)))
    }

    pub fn q_var(nvars: usize, i: usize) -> Self {
        Self::var(nvars, i, BigRational::one())
    }
}

impl<F: Field> std::ops::Add for &Poly<F> {
    type Output = Poly<F>;
    fn add(self, o: Self) -> Poly<F> {
        Poly::add(self, o)
    }
}
impl<F: Field> std::ops::Sub for &Poly<F> {
    type Output = Poly<F>;
    fn sub(self, o: Self) -> Poly<F> {
        Poly::sub(self, o)
    }
}
impl<F: Field> std::ops::Mul for &Poly<F> {
    type Output = Poly<F>;
    fn mul(self, o: Self) -> Poly<F> {
        Poly::mul(self, o)
    }
}
impl<F: Field> std::ops::Neg for &Poly<F> {
    type Output = Poly<F>;
    fn neg(self) -> Poly<F> {
        Poly::neg(self)
    }
}

/// Adds `c` to the coefficient of `m` in `map`.
fn accumulate<F: Field>(map: &mut HashMap<Monomial, F>, m: Monomial, c: F) {
    match map.get_mut(&m) {
        Some(acc) => *acc = acc.add(&c),
        None => {
            map.insert(m, c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::field::{q, qq};

    fn x(i: usize) -> QPoly {
        QPoly::q_var(3, i)
    }

    #[test]
    fn arithmetic_and_display() {
        let names: Vec<String> = ["x", "y", "z"].iter().map(|s| s.to_string()).collect();
        let p = &(&x(0) + &x(1)) * &(&x(0) - &x(1));
        assert_eq!(p.display_with(&names, &MonomialOrder::Grevlex), "x^2 - y^2");
        let r = p.scale(&qq(-3, 2)).add(&QPoly::from_i64(3, 1));
        assert_eq!(
            r.display_with(&names, &MonomialOrder::Lex),
            "-3/2*x^2 + 3/2*y^2 + 1"
        );
        assert_eq!(p.derivative(0), x(0).scale(&q(2)));
        assert!((&p - &p).is_zero());
        assert_eq!((&x(0) + &x(2)).pow(2).len(), 3);
        assert_eq!(
            r.primitive().display_with(&names, &MonomialOrder::Lex),
            "3*x^2 - 3*y^2 - 2"
        );
    }

    #[test]
    fn substitution() {
        // x -> y + z, keep y, z
        let p = x(0).pow(2);
        let vals = vec![Some(&x(1) + &x(2)), None, None];
        let keep = vec![None, Some(1), Some(2)];
        let s = p.substitute(&vals, &keep, 3);
        assert_eq!(s, (&x(1) + &x(2)).pow(2));
        assert_eq!(p.eval(&[q(3), q(0), q(0)]), q(9));
    }
}
