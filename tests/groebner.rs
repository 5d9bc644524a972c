//! The Gröbner engines against known answers and against each other.

use contact_lint::algebra::buchberger::{buchberger, is_groebner_basis_of};
use contact_lint::algebra::f4::f4;
use contact_lint::algebra::field::{qq, Field, Zp, Q};
use contact_lint::algebra::gb_pairs::{cmp_exps, divides};
use contact_lint::algebra::groebner::{groebner_basis, reduce};
use contact_lint::algebra::reader::{cyclic, katsura, parse_system, System};
use contact_lint::algebra::{Budget, MonomialOrder, Poly, QPoly};

fn read(text: &str) -> System {
    parse_system(text).expect("a valid system")
}

fn show<F: Field>(g: &[Poly<F>], s: &System) -> Vec<String> {
    g.iter()
        .map(|p| p.display_with(&s.vars, &s.order))
        .collect()
}

fn gb_q(s: &System) -> Vec<QPoly> {
    groebner_basis(&s.polys, &s.order, &Budget::unlimited()).unwrap()
}

fn gb_p(s: &System, p: u32) -> Vec<Poly<Zp>> {
    groebner_basis(&s.polys_mod_p(p).unwrap(), &s.order, &Budget::unlimited()).unwrap()
}

#[test]
fn smoke() {
    let s = read("vars x, y\nx^3 - 2*x*y, x^2*y - 2*y^2 + x");
    assert_eq!(show(&gb_q(&s), &s), vec!["y^2 - 1/2*x", "x*y", "x^2"]);
    assert_eq!(show(&gb_p(&s, 101), &s), vec!["y^2 + 50*x", "x*y", "x^2"]);
    let k = read(&katsura(4));
    let a = gb_p(&k, 32003);
    let b = buchberger(
        &k.polys_mod_p(32003).unwrap(),
        &k.order,
        &Budget::unlimited(),
    )
    .unwrap();
    assert_eq!(a, b);
}
