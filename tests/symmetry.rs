//! The translations that keep every output (`analysis::verify::symmetry`),
//! checked apart from their symbolic proof: numerically exact values at
//! random points p of H, random inputs and random s, on the example files
//! and on random models.

mod common;

use contact_lint::algebra::{Budget, QPoly, Q};
use contact_lint::analysis::system::generic::{input_point, Rng};
use contact_lint::analysis::system::param_point::param_point;
use contact_lint::analysis::verify::symmetry::{find, Symmetry};
use contact_lint::model::{EquationKind, Model, StateModel};
use proptest::prelude::*;

fn parse_model(text: &str) -> Model {
    let parsed = contact_lint::syntax::parse(text);
    let checked = contact_lint::model::check(&parsed.file);
    assert!(checked.model.skipped.is_empty(), "{:?}", checked.issues);
    checked.model
}

fn load(path: &str) -> Model {
    let path = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    parse_model(&std::fs::read_to_string(path).unwrap())
}

fn outputs(m: &Model, st: &StateModel) -> Option<Vec<(QPoly, QPoly)>> {
    contact_lint::analysis::system::identity::explicit_outputs(m, st, &Budget::unlimited()).unwrap()
}

/// Checks `g` at `times` random points; false on the first mismatch.
fn keeps_outputs(
    st: &StateModel,
    outputs: &[(QPoly, QPoly)],
    g: &Symmetry,
    rng: &mut Rng,
    times: usize,
) -> bool {
    for _ in 0..times {
        let u = input_point(st, rng);
        let Some(p) = param_point(st, &u, rng) else {
            return true;
        };
        let s = rng.rational();
        let at = |p: &[Q]| -> Vec<Q> {
            (0..st.nvars())
                .map(|v| {
                    if st.is_param_side(v) {
                        p[v].clone()
                    } else {
                        u[v].clone().unwrap_or_default()
                    }
                })
                .collect()
        };
        let mut moved = p.clone();
        for (v, vel) in &g.moves {
            moved[*v] = &p[*v] + &s * vel.eval(&at(&p));
        }
        for e in st
            .equations
            .iter()
            .filter(|e| e.kind == EquationKind::Param)
        {
            if e.poly.eval(&at(&moved)) != Q::default() {
                return false;
            }
        }
        for (num, den) in outputs {
            let (d0, d1) = (den.eval(&at(&p)), den.eval(&at(&moved)));
            if d0 == Q::default() || d1 == Q::default() {
                continue;
            }
            if num.eval(&at(&p)) / d0 != num.eval(&at(&moved)) / d1 {
                return false;
            }
        }
    }
    true
}

#[test]
fn translations_of_the_examples_keep_the_outputs() {
    let mut files: Vec<String> = common::EXAMPLES
        .iter()
        .map(|f| format!("examples/{f}"))
        .collect();
    files.push("benches/models/edge_on_edge.contact".into());
    let mut rng = Rng::new(7);
    let mut checked = 0;
    for f in &files {
        let m = load(f);
        for st in &m.states {
            let Some(outputs) = outputs(&m, st) else {
                continue;
            };
            for g in find(st, &outputs, &Budget::unlimited()).unwrap() {
                assert!(
                    keeps_outputs(st, &outputs, &g, &mut rng, 3),
                    "{f} {}: {}",
                    st.name,
                    g.describe(st)
                );
                checked += 1;
            }
        }
    }
    // spring (one group and its multiples by k), vertex_on_plane_yaw and
    // the three of edge_on_edge, at least.
    assert!(checked >= 5, "only {checked} groups");
}

/// A polynomial in two named expressions, with coefficients in -3..=3 for
/// 1, w, c, w^2, w*c, c^2.
fn poly_text(coeffs: &[i32], w: &str, c: &str) -> String {
    let monomials = [
        "1".to_string(),
        w.to_string(),
        c.to_string(),
        format!("{w}^2"),
        format!("{w}*{c}"),
        format!("{c}^2"),
    ];
    let terms: Vec<String> = coeffs
        .iter()
        .zip(&monomials)
        .filter(|(k, _)| **k != 0)
        .map(|(k, m)| format!("({k})*{m}"))
        .collect();
    if terms.is_empty() {
        "0".into()
    } else {
        terms.join(" + ")
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// y = f0(a - b, c) + f1(a - b, c)*x + f2(a - b, c)*x^2: a and b can
    /// slide together, and whatever is found keeps the output.
    #[test]
    fn a_planted_translation_is_found(coeffs in proptest::collection::vec(-3i32..=3, 18)) {
        let f: Vec<String> = coeffs.chunks(6).map(|c| poly_text(c, "(a - b)", "c")).collect();
        let text = format!(
            "sensor x, y\ninput x\noutput y\nstate s {{\n    param a, b, c\n    constraint y = {} + ({})*x + ({})*x^2\n}}\n",
            f[0], f[1], f[2]
        );
        let m = parse_model(&text);
        let st = &m.states[0];
        let outputs = outputs(&m, st).expect("explicit");
        let found = find(st, &outputs, &Budget::unlimited()).unwrap();
        let mut rng = Rng::new(11);
        for g in &found {
            prop_assert!(keeps_outputs(st, &outputs, g, &mut rng, 2), "{text}: {}", g.describe(st));
        }
        // Some group moves a, with a and b at the same speed unless a
        // does not occur at all.
        let a = st.var_index(&contact_lint::model::VarKind::Param(0)).unwrap();
        let b = st.var_index(&contact_lint::model::VarKind::Param(1)).unwrap();
        let together = found.iter().any(|g| {
            g.velocity(a).is_some() && g.velocity(a) == g.velocity(b)
        });
        let a_occurs = outputs.iter().any(|(n, d)| n.uses_var(a) || d.uses_var(a));
        prop_assert!(together || !a_occurs, "{text}: {:?}", found.iter().map(|g| g.describe(st)).collect::<Vec<_>>());
    }

    /// Random outputs (with an angle input and a unit-circle constraint):
    /// every group found keeps the output.
    #[test]
    fn whatever_is_found_keeps_a_random_output(coeffs in proptest::collection::vec(-3i32..=3, 18)) {
        let f: Vec<String> = coeffs.chunks(6).map(|c| poly_text(c, "a", "n1*b")).collect();
        let text = format!(
            "sensor t, x, y\ninput t, x\noutput y\nstate s {{\n    param a, b, n1, n2\n    constraint y = {} + ({})*cos(t) + ({})*x*sin(t) + n2*x\n    constraint n1^2 + n2^2 = 1\n}}\n",
            f[0], f[1], f[2]
        );
        let m = parse_model(&text);
        let st = &m.states[0];
        let outputs = outputs(&m, st).expect("explicit");
        let found = find(st, &outputs, &Budget::unlimited()).unwrap();
        let mut rng = Rng::new(13);
        for g in &found {
            prop_assert!(keeps_outputs(st, &outputs, g, &mut rng, 2), "{text}: {}", g.describe(st));
        }
    }
}

/// A parameter named `s` (and one named `t`): the group's own parameter
/// takes the next free name, so the shift cannot read as one by the
/// parameter `s`.
#[test]
fn the_group_parameter_is_not_named_like_a_model_symbol() {
    let m = parse_model(
        "sensor x, f\ninput x\noutput f\nstate spring {\n    param s, x0, t\n    constraint f = s*(x - x0) + t\n    assume s != 0\n}\n",
    );
    let st = &m.states[0];
    let out = outputs(&m, st).expect("explicit outputs");
    let found = find(st, &out, &Budget::unlimited()).unwrap();
    let texts: Vec<String> = found.iter().map(|g| g.describe(st)).collect();
    assert_eq!(texts[0], "x0 -> x0 + s1, t -> t + s1*s", "{texts:?}");
}
