//! Rendering polynomials and fractions in the `.contact` expression
//! syntax for reports (lowest degree first: `f0 - k*x0`).

use crate::algebra::{MonomialOrder, QPoly};

/// Terms by ascending total degree, then descending lex.
pub fn render_poly_ascending(p: &QPoly, names: &[String]) -> String {
    if p.is_zero() {
        return "0".into();
    }
    let mut terms = p.terms().to_vec();
    terms.sort_by(|a, b| {
        a.0.degree()
            .cmp(&b.0.degree())
            .then_with(|| MonomialOrder::Lex.cmp(&b.0, &a.0))
    });
    QPoly::display_terms(&terms, names)
}

fn grouped(p: &QPoly, names: &[String]) -> String {
    let s = render_poly_ascending(p, names);
    if p.len() > 1 || s.starts_with('-') {
        format!("({s})")
    } else {
        s
    }
}

/// `num/den`, simplified when the denominator is a constant.
pub fn render_fraction(num: &QPoly, den: &QPoly, names: &[String]) -> String {
    if den.is_constant() {
        let c = den.constant_term().cloned().expect("non-zero denominator");
        return render_poly_ascending(
            &num.scale(&(num_rational::BigRational::from_integer(1.into()) / c)),
            names,
        );
    }
    // A negative leading denominator reads better moved to the numerator.
    let (num, den) = if den
        .terms()
        .iter()
        .all(|(_, c)| c < &num_rational::BigRational::from_integer(0.into()))
    {
        (num.neg(), den.neg())
    } else {
        (num.clone(), den.clone())
    };
    format!("{}/{}", grouped(&num, names), grouped(&den, names))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascending_order() {
        let names: Vec<String> = ["k", "x0", "f0"].iter().map(|s| s.to_string()).collect();
        let k = QPoly::q_var(3, 0);
        let x0 = QPoly::q_var(3, 1);
        let f0 = QPoly::q_var(3, 2);
        assert_eq!(
            render_poly_ascending(&(&f0 - &k.mul(&x0)), &names),
            "f0 - k*x0"
        );
        assert_eq!(render_fraction(&f0, &k.neg(), &names), "(-f0)/k");
    }
}
