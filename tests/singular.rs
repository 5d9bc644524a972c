//! Our reduced bases against Singular's (`std` under `option(redSB)`), over
//! Z/32003 and Q. Skips, saying so, when `Singular` is not on PATH.

#[path = "common/singular.rs"]
mod singular;

use contact_lint::algebra::field::Zp;
use contact_lint::algebra::groebner::groebner_basis;
use contact_lint::algebra::reader::{cyclic, katsura, parse_system, System};
use contact_lint::algebra::{Budget, Poly, QPoly};

fn systems() -> Vec<(&'static str, System)> {
    let text = [
        (
            "textbook",
            "vars x, y\nx^3 - 2*x*y, x^2*y - 2*y^2 + x".to_string(),
        ),
        (
            "lex",
            "vars x, y, z\norder lex\nx^2 + y + z - 1, x + y^2 + z - 1, x + y + z^2 - 1"
                .to_string(),
        ),
        (
            "blocks",
            "vars x, y, z, w\norder blocks 2 2\nx^2 - y*w + 3, x*y - z^2, y^3 - 2/3*x*w + z"
                .to_string(),
        ),
        (
            "twisted cubic",
            "vars x, y, z\ny - x^2, z - x^3".to_string(),
        ),
        ("unit", "vars x, y\nx*y - 1, x^2, y + 5".to_string()),
        ("katsura-5", katsura(5)),
        ("cyclic-5", cyclic(5)),
    ];
    text.into_iter()
        .map(|(n, t)| (n, parse_system(&t).unwrap()))
        .collect()
}

fn ours_mod(sys: &System, p: u32) -> Vec<Poly<Zp>> {
    groebner_basis(
        &sys.polys_mod_p(p).unwrap(),
        &sys.order,
        &Budget::unlimited(),
    )
    .unwrap()
}

fn mod_p(g: &[QPoly], p: u32) -> Vec<Poly<Zp>> {
    g.iter()
        .map(|f| f.map_coeffs(|c| Zp::from_rational(c, p)).unwrap())
        .collect()
}

fn sorted(mut v: Vec<String>) -> Vec<String> {
    v.sort();
    v
}

#[test]
fn bases_agree_with_singular() {
    if !singular::available() {
        println!("skipped: Singular is not on PATH");
        return;
    }
    let p = 32003;
    for (name, sys) in systems() {
        let theirs = singular::reduced_basis(&sys, "32003").expect("Singular ran");
        let ours = ours_mod(&sys, p);
        let show = |g: &[Poly<Zp>]| {
            sorted(
                g.iter()
                    .map(|f| f.display_with(&sys.vars, &sys.order))
                    .collect(),
            )
        };
        assert_eq!(show(&ours), show(&mod_p(&theirs, p)), "{name} mod {p}");

        let theirs_q = singular::reduced_basis(&sys, "0").expect("Singular ran");
        let ours_q = groebner_basis(&sys.polys, &sys.order, &Budget::unlimited()).unwrap();
        let show_q = |g: &[QPoly]| {
            sorted(
                g.iter()
                    .map(|f| f.display_with(&sys.vars, &sys.order))
                    .collect(),
            )
        };
        assert_eq!(show_q(&ours_q), show_q(&theirs_q), "{name} over Q");
    }
}

/// The family of each example state's identity system, with q symbolic
/// (`analysis::verify::genericity`), in the block order (p, z) > q: our reduced
/// basis against Singular's over Q.
#[test]
fn family_bases_agree_with_singular() {
    use contact_lint::algebra::reader::SystemField;
    use contact_lint::algebra::MonomialOrder;
    use contact_lint::analysis::system::generic::{input_point, Rng};
    use contact_lint::analysis::system::identity::{
        explicit_outputs, parametric_identity_system, Side,
    };
    if !singular::available() {
        println!("skipped: Singular is not on PATH");
        return;
    }
    let mut compared = 0;
    for file in [
        "peg_in_hole.contact",
        "spring_contact.contact",
        "normal_or_angle.contact",
        "oblique_spring.contact",
        "snap_fit.contact",
        "vertex_on_plane_yaw.contact",
    ] {
        let path = format!("{}/examples/{file}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let model = contact_lint::model::check(&contact_lint::syntax::parse(&text).file).model;
        for state in &model.states {
            let budget = Budget::unlimited();
            let Some(outputs) = explicit_outputs(&model, state, &budget).unwrap() else {
                continue;
            };
            let u_star = input_point(state, &mut Rng::new(7));
            let side = |point| Side {
                state,
                outputs: &outputs,
                point,
            };
            let family = parametric_identity_system(&side(None), &side(None), &u_star);
            let n = family.nvars();
            let sys = System {
                // Plain names: Singular does not take `cos(phi)`.
                vars: (1..=n).map(|i| format!("x{i}")).collect(),
                field: SystemField::Rationals,
                order: MonomialOrder::Blocks(vec![n - family.parameters, family.parameters]),
                polys: family.generators(),
            };
            let theirs = singular::reduced_basis(&sys, "0").expect("Singular ran");
            let ours = groebner_basis(&sys.polys, &sys.order, &budget).unwrap();
            let show = |g: &[QPoly]| {
                sorted(
                    g.iter()
                        .map(|f| f.display_with(&sys.vars, &sys.order))
                        .collect(),
                )
            };
            assert_eq!(show(&ours), show(&theirs), "{file} {}", state.name);
            compared += 1;
        }
    }
    assert_eq!(compared, 11, "every state with explicit outputs compared");
}
