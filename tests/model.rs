//! The model layer: checks (exact messages), lowering to polynomials.

mod common;

use contact_lint::algebra::{MonomialOrder, QPoly};
use contact_lint::model::{self, Checked, Diagnostic, EquationKind, Rule, StateModel, VarKind};
use contact_lint::syntax::ast::Relation;
use contact_lint::syntax::{ColumnUnit, LineIndex};

fn check(src: &str) -> Checked {
    let parse = contact_lint::syntax::parse(src);
    assert!(parse.errors.is_empty(), "syntax errors: {:?}", parse.errors);
    model::check(&parse.file)
}

/// `rule: message @ line:col`, 1-based, columns in characters; then the
/// state, labels and help, indented.
fn render(src: &str, issues: &[Diagnostic]) -> String {
    let idx = LineIndex::new(src);
    let pos = |offset: usize| {
        let lc = idx.line_col(src, offset, ColumnUnit::Char);
        format!("{}:{}", lc.line + 1, lc.col + 1)
    };
    let mut out = String::new();
    for i in issues {
        out.push_str(&format!(
            "{}: {} @ {}\n",
            i.rule,
            i.message,
            pos(i.span.start)
        ));
        if let Some(s) = &i.state {
            out.push_str(&format!("    in state {s}\n"));
        }
        for l in &i.labels {
            out.push_str(&format!(
                "    label @ {}: {}\n",
                pos(l.span.start),
                l.message
            ));
        }
        if let Some(h) = &i.help {
            out.push_str(&format!("    help: {h}\n"));
        }
    }
    out
}

fn issues_of(src: &str) -> String {
    render(src, &check(src).issues)
}

fn state<'a>(c: &'a Checked, name: &str) -> &'a StateModel {
    c.model
        .states
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("state {name} not lowered: {:?}", c.issues))
}

fn show(s: &StateModel, p: &QPoly) -> String {
    p.display_with(&s.var_names(), &MonomialOrder::Lex)
}

fn equations(s: &StateModel) -> Vec<String> {
    s.equations
        .iter()
        .map(|e| format!("{:?}: {} = 0", e.kind, show(s, &e.poly)))
        .collect()
}

fn assumptions(s: &StateModel) -> Vec<String> {
    s.assumptions
        .iter()
        .map(|a| {
            format!(
                "{} {} 0{}",
                show(s, &a.poly),
                a.relation.symbol(),
                if a.implicit { " (implicit)" } else { "" }
            )
        })
        .collect()
}

const PEG_IN_HOLE: &str = include_str!("../examples/peg_in_hole.contact");
const SPRING: &str = include_str!("../examples/spring_contact.contact");

// Variables: the ring order params, inputs, outputs, trig pairs.
fn v(n: usize, i: usize) -> QPoly {
    QPoly::q_var(n, i)
}

#[test]
fn peg_in_hole_lowers_to_the_papers_equations() {
    let c = check(PEG_IN_HOLE);
    assert!(c.issues.is_empty(), "{}", render(PEG_IN_HOLE, &c.issues));
    assert_eq!(c.model.inputs, ["theta", "rx"]);
    assert_eq!(c.model.outputs, ["ry"]);
    assert!(c.model.skipped.is_empty());

    let s1 = state(&c, "vertex_on_edge");
    assert_eq!(
        s1.var_names(),
        [
            "p1",
            "p2",
            "p3",
            "p4",
            "p5",
            "theta",
            "rx",
            "ry",
            "cos(theta)",
            "sin(theta)"
        ]
    );
    assert_eq!(s1.vars[5].kind, VarKind::Input(0));
    assert_eq!(s1.vars[6].kind, VarKind::Input(1));
    assert_eq!(s1.vars[7].kind, VarKind::Output(0));
    assert_eq!(s1.vars[8].kind, VarKind::Cos(5));
    assert_eq!(s1.vars[9].kind, VarKind::Sin(5));
    let n = 10;
    let (p1, p2, p3, p4, p5) = (v(n, 0), v(n, 1), v(n, 2), v(n, 3), v(n, 4));
    let (rx, ry, cs, sn) = (v(n, 6), v(n, 7), v(n, 8), v(n, 9));
    // Eq. (1): p5 - (p1 p3 + p2 p4) cos - (p2 p3 - p1 p4) sin - p1 rx - p2 ry.
    let f = p5
        .sub(&p1.mul(&p3).add(&p2.mul(&p4)).mul(&cs))
        .sub(&p2.mul(&p3).sub(&p1.mul(&p4)).mul(&sn))
        .sub(&p1.mul(&rx))
        .sub(&p2.mul(&ry));
    let h = p1.mul(&p1).add(&p2.mul(&p2)).sub(&QPoly::from_i64(n, 1));
    assert_eq!(s1.equations.len(), 2);
    // Primitive with a positive leading lex term: the paper's F negated.
    assert_eq!(s1.equations[0].poly, f.neg());
    assert_eq!(s1.equations[0].kind, EquationKind::Sensor);
    assert_eq!(s1.equations[1].poly, h);
    assert_eq!(s1.equations[1].kind, EquationKind::Param);
    assert_eq!(s1.assumptions.len(), 1);
    assert_eq!(s1.assumptions[0].poly, p2);
    assert_eq!(s1.assumptions[0].relation, Relation::NonZero);
    assert!(!s1.assumptions[0].implicit);
    assert_eq!(
        s1.trig_identities,
        vec![cs.mul(&cs).add(&sn.mul(&sn)).sub(&QPoly::from_i64(n, 1))]
    );

    let s2 = state(&c, "edge_on_vertex");
    assert_eq!(
        s2.var_names(),
        [
            "q1",
            "q2",
            "q3",
            "q4",
            "q5",
            "theta",
            "rx",
            "ry",
            "cos(theta)",
            "sin(theta)"
        ]
    );
    let (q1, q2, q3, q4, q5) = (v(n, 0), v(n, 1), v(n, 2), v(n, 3), v(n, 4));
    // Eq. (2).
    let g = q5
        .neg()
        .add(&q1.mul(&q3).add(&q2.mul(&q4)).mul(&cs))
        .sub(&q2.mul(&q3).sub(&q1.mul(&q4)).mul(&sn))
        .sub(&q1.mul(&cs).sub(&q2.mul(&sn)).mul(&rx))
        .sub(&q1.mul(&sn).add(&q2.mul(&cs)).mul(&ry));
    assert_eq!(s2.equations[0].poly, g);
    assert_eq!(s2.equations[0].kind, EquationKind::Sensor);
    assert_eq!(
        s2.equations[1].poly,
        q1.mul(&q1).add(&q2.mul(&q2)).sub(&QPoly::from_i64(n, 1))
    );
    assert!(s2.assumptions.is_empty());
}

#[test]
fn every_example_checks_cleanly() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/examples");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "contact"))
        .collect();
    files.sort();
    assert!(files.len() >= 2);
    for path in files {
        let src = std::fs::read_to_string(&path).unwrap();
        let c = check(&src);
        assert_eq!(render(&src, &c.issues), "", "{}", path.display());
        assert!(c.model.skipped.is_empty(), "{}", path.display());
        for s in &c.model.states {
            assert!(
                s.equations.iter().any(|e| e.kind == EquationKind::Sensor),
                "{}: {}",
                path.display(),
                s.name
            );
        }
    }
}

#[test]
fn spring_contact_lowers() {
    let c = check(SPRING);
    assert!(c.issues.is_empty(), "{}", render(SPRING, &c.issues));
    let s = state(&c, "spring");
    assert_eq!(s.var_names(), ["k", "x0", "x", "f"]);
    assert_eq!(equations(s), ["Sensor: k*x0 - k*x + f = 0"]);
    let s = state(&c, "preloaded_spring");
    assert_eq!(s.var_names(), ["k", "x0", "f0", "x", "f"]);
    assert_eq!(equations(s), ["Sensor: k*x0 - k*x - f0 + f = 0"]);
    assert!(s.trig_identities.is_empty());
}

const IO: &str = "sensor theta, y\ninput theta\noutput y\n";

fn lowered(body: &str) -> (Checked, String) {
    let src = format!("{IO}{body}");
    let c = check(&src);
    let r = render(&src, &c.issues);
    (c, r)
}

#[test]
fn trig_of_a_linear_combination_expands() {
    let (c, r) = lowered("state s { param phi\n constraint y = sin(2*theta + phi) }");
    assert_eq!(r, "");
    let s = state(&c, "s");
    // theta occurs first under the trig function, so its pair comes first.
    assert_eq!(
        s.var_names(),
        [
            "phi",
            "theta",
            "y",
            "cos(theta)",
            "sin(theta)",
            "cos(phi)",
            "sin(phi)"
        ]
    );
    assert_eq!(s.vars[5].kind, VarKind::Cos(0));
    assert_eq!(s.vars[3].kind, VarKind::Cos(1));
    // y - (2 c s cos(phi) + (c^2 - s^2) sin(phi))
    assert_eq!(
        equations(s),
        ["Sensor: y - cos(theta)^2*sin(phi) - 2*cos(theta)*sin(theta)*cos(phi) + sin(theta)^2*sin(phi) = 0"]
    );
    assert_eq!(s.trig_identities.len(), 2);
    assert_eq!(
        show(s, &s.trig_identities[1]),
        "cos(phi)^2 + sin(phi)^2 - 1"
    );
}

#[test]
fn tan_is_sin_over_cos_with_an_implicit_assumption() {
    let (c, r) = lowered("state s { constraint y = tan(theta) }");
    assert_eq!(r, "");
    let s = state(&c, "s");
    assert_eq!(equations(s), ["Sensor: y*cos(theta) - sin(theta) = 0"]);
    assert_eq!(assumptions(s), ["cos(theta) != 0 (implicit)"]);
}

#[test]
fn negative_and_cancelling_multiples() {
    let (c, r) =
        lowered("state s { param p\n constraint y = p*cos(-theta) + sin(3*theta - 2*theta) }");
    assert_eq!(r, "");
    let s = state(&c, "s");
    assert_eq!(equations(s), ["Sensor: p*cos(theta) - y + sin(theta) = 0"]);
}

#[test]
fn lets_and_consts_expand() {
    let src = "sensor x, f\ninput x\noutput f\nconst g = 9.81\nconst half = 1/2\nlet w = m*g\n\
               state s { param m, k\n let spring = k*x^2*half\n constraint f = w + spring }";
    let c = check(src);
    assert_eq!(
        render(src, &c.issues),
        "undefined-name: undefined name `m` @ 6:9\n\
         unused-param: parameter `m` is not used in any constraint @ 7:17\n    \
         in state s\n    help: remove it, or use it in a constraint\n"
    );
    // A top-level let sees only top-level names, so `m` is undefined there.
    assert_eq!(c.model.skipped, ["s"]);

    let src = "sensor x, f\ninput x\noutput f\nconst g = 9.81\nconst half = 1/2\nlet ww = 2*g\n\
               state s { param m, k\n let w = m*ww\n let spring = k*x^2*half\n constraint f = w + spring + 1e-3 }";
    let c = check(src);
    assert_eq!(render(src, &c.issues), "");
    let s = state(&c, "s");
    // f = 981/50 m + k x^2 / 2 + 1/1000, made primitive (times 1000).
    assert_eq!(
        equations(s),
        ["Sensor: 19620*m + 500*k*x^2 - 1000*f + 1 = 0"]
    );
}

#[test]
fn divisions_become_implicit_assumptions() {
    let (c, r) = lowered(
        "state s { param p1, p2\n constraint y = p1/p2 + theta/p2\n constraint p1/(p1 + p2) = 1/2\n \
         assume (p1 - p2)/p2 > 0\n assume -p1 > 0\n assume p1^2/p2^2 < 0\n assume 2*p1/3 != 0 }",
    );
    assert_eq!(r, "");
    let s = state(&c, "s");
    assert_eq!(
        equations(s),
        ["Sensor: p1 - p2*y + theta = 0", "Param: p1 - p2 = 0"]
    );
    assert_eq!(
        assumptions(s),
        [
            "p2 != 0 (implicit)",
            "p1 + p2 != 0 (implicit)",
            // (p1 - p2)/p2 > 0  <=>  (p1 - p2)*p2 > 0
            "p1*p2 - p2^2 > 0",
            "p1 < 0",
            // an even power of the denominator does not change the sign
            "p1^2 < 0",
            "p1 != 0",
        ]
    );
}

#[test]
fn shared_denominators_are_not_multiplied_twice() {
    let (c, r) = lowered("state s { param p\n constraint y = theta/p^2 - 1/p^2 + (1/p)/(1/p) }");
    assert_eq!(r, "");
    let s = state(&c, "s");
    assert_eq!(equations(s), ["Sensor: p^2*y - p^2 - theta + 1 = 0"]);
    assert_eq!(assumptions(s), ["p != 0 (implicit)"]);
}

#[test]
fn canonical_key_ignores_comments_whitespace_and_spans() {
    let a = check(PEG_IN_HOLE);
    let spaced = PEG_IN_HOLE
        .replace("    ", "\t  ")
        .replace("\n", "\r\n // another comment\r\n");
    let b = check(&spaced);
    assert!(b.issues.is_empty(), "{}", render(&spaced, &b.issues));
    assert_eq!(a.model.states.len(), 2);
    for (x, y) in a.model.states.iter().zip(&b.model.states) {
        assert_ne!(x.span, y.span);
        assert_eq!(x.canonical_key(), y.canonical_key());
    }
    assert_ne!(
        a.model.states[0].canonical_key(),
        a.model.states[1].canonical_key()
    );
    // A real change changes the key.
    let changed = check(&PEG_IN_HOLE.replace("p1^2 + p2^2 = 1", "p1^2 + p2^2 = 2"));
    assert_ne!(
        a.model.states[0].canonical_key(),
        changed.model.states[0].canonical_key()
    );
}

#[test]
fn unicode_names_and_crlf() {
    let src = "sensor θ, y\r\ninput θ\r\noutput y\r\nstate s {\r\n  param φ1\r\n  constraint y = φ1*sin(θ) + ψ\r\n}\r\n";
    insta::assert_snapshot!(issues_of(src), @r"
    undefined-name: undefined name `ψ` @ 6:30
        in state s
    ");
    let src = src.replace(" + ψ", "");
    let c = check(&src);
    assert_eq!(render(&src, &c.issues), "");
    let s = state(&c, "s");
    assert_eq!(equations(s), ["Sensor: φ1*sin(θ) - y = 0"]);
}

#[test]
fn undefined_names() {
    insta::assert_snapshot!(issues_of(
        "sensor theta, y\ninput theta, z\noutput y\nlet a = thta\nstate s { param p1\n constraint y = p1 + p2 + a + zzz }"
    ));
}

#[test]
fn duplicate_names() {
    insta::assert_snapshot!(issues_of(
        "sensor theta, y, theta\ninput theta\noutput y, y\nconst g = 1\n\
         state s { param p1, p1, g, theta\n let p1 = 2\n constraint y = p1*theta }\n\
         state s { param q\n constraint y = q*theta }\n\
         state t { param p1\n constraint y = p1*theta }"
    ));
}

#[test]
fn wrong_roles() {
    insta::assert_snapshot!(issues_of(
        "sensor theta, y, r\nconst g = 2\ninput theta, g, r\noutput y, r\n\
         state s { param p\n constraint y = p*theta + s + sin + r }"
    ));
}

#[test]
fn unused_params_and_sensors() {
    let src = "sensor theta, y, extra\ninput theta, extra\noutput y\n\
               state s { param p, q, only_assumed\n let unused = q\n constraint y = p*theta\n assume only_assumed > 0 }";
    let c = check(src);
    insta::assert_snapshot!(render(src, &c.issues));
    // Warnings do not stop lowering.
    assert_eq!(c.model.states.len(), 1);
}

#[test]
fn missing_io() {
    insta::assert_snapshot!(issues_of(
        "sensor a, b\nstate s { param p\n constraint a = p*b }"
    ));
    insta::assert_snapshot!(issues_of(
        "sensor a, b, c\ninput a\noutput b\nstate s { param p\n constraint b = p*a + c }"
    ));
}

#[test]
fn outputs_not_determined() {
    let src = "sensor theta, y, z\ninput theta\noutput y, z\n\
               state s { param p\n constraint y = p*theta }\n\
               state t { param p\n constraint y + z - z = p*theta }\n\
               state u { param p\n constraint y + z = p*theta\n constraint 2*y + 2*z = p }\n\
               state w { param p\n constraint y + z = p*theta\n constraint y - z = p }";
    let c = check(src);
    insta::assert_snapshot!(render(src, &c.issues));
    assert_eq!(c.model.skipped, ["s", "t", "u"]);
    assert_eq!(c.model.states[0].name, "w");
}

#[test]
fn unsupported_expressions() {
    insta::assert_snapshot!(issues_of(
        "sensor theta, y\ninput theta\noutput y\nconst c = theta\n\
         state s { param p\n constraint y = p^0.5 + p^-1 + p^65 + p^p\n\
         constraint y = sin(theta^2) + cos(theta/2) + sin(1) + tan(p*theta) + sqrt(p) + p(theta)\n\
         constraint y = p/0 + p/(p - p) + cos(y) + sin(100*theta) }"
    ));
}

/// An output under `cos`/`sin` is an angle output: its cosine and sine
/// become two outputs of the file, tied by cos^2 + sin^2 = 1 in each state
/// that uses it; written bare in any state, or not at all, it is an error
/// there (a value and its cosine cannot both be outputs).
#[test]
fn an_output_under_sin_or_cos_is_an_angle_output() {
    let src = "sensor x, phi, z\ninput x\noutput phi, z\n\
               state tilt { param w, b\n constraint w*sin(phi - b) = x\n constraint z = w*x }\n\
               state bare { param k\n constraint phi = k*x\n constraint z = x }\n\
               state absent { param k\n constraint z = k*x }\n\
               state twice { param k\n constraint cos(2*phi) = k*x\n constraint z = x }";
    let c = check(src);
    assert_eq!(c.model.outputs, ["cos(phi)", "sin(phi)", "z"]);
    assert_eq!(c.model.angles.len(), 1);
    assert_eq!((c.model.angles[0].cos, c.model.angles[0].sin), (0, 1));
    insta::assert_snapshot!(render(src, &c.issues), @r"
    unsupported-expression: output `phi` is measured as an angle (the file takes its `cos` or `sin`), so it cannot also appear outside `cos`/`sin` @ 8:2
        in state bare
        help: write this constraint with `cos(phi)` and `sin(phi)`; an angle's value and its cosine cannot both be outputs of polynomial constraints
    output-not-determined: output `phi` is not determined by the constraints of state `absent` @ 10:7
        in state absent
        help: add a constraint that involves `phi`
    ");
    assert_eq!(c.model.skipped, ["bare", "absent"]);
    // tilt: its equation and the circle, both sensor equations.
    let tilt = state(&c, "tilt");
    let names = tilt.var_names();
    let texts: Vec<String> = tilt
        .equations
        .iter()
        .map(|e| {
            e.poly
                .display_with(&names, &contact_lint::algebra::MonomialOrder::Lex)
        })
        .collect();
    assert!(
        texts.iter().any(|t| t == "cos(phi)^2 + sin(phi)^2 - 1"),
        "{texts:?}"
    );
    assert_eq!(tilt.equations.len(), 3, "{texts:?}");
    // cos(2*phi) = c^2 - s^2 by the double-angle formula.
    let twice = state(&c, "twice");
    let names = twice.var_names();
    let first = twice.equations[0]
        .poly
        .display_with(&names, &contact_lint::algebra::MonomialOrder::Lex);
    // cos(2*phi) - k*x = 0, made primitive (leading term positive).
    assert_eq!(first, "k*x - cos(phi)^2 + sin(phi)^2");
}

#[test]
fn let_cycles() {
    let src = "sensor theta, y\ninput theta\noutput y\nlet a = b + 1\nlet b = 2*a\nlet c = c\n\
               state s { param p\n let u = v\n let v = w\n let w = u*p\n constraint y = p*theta + a }\n\
               state t { param p\n constraint y = p*theta }";
    let c = check(src);
    insta::assert_snapshot!(render(src, &c.issues));
    // `s` uses a cyclic let; `t` is sound.
    assert_eq!(c.model.skipped, ["s"]);
    assert_eq!(c.model.states[0].name, "t");
}

#[test]
fn expansion_is_capped() {
    let (c, r) = lowered(
        "let a = (theta + 1)^64\nlet b = a^64\nlet d = b^64\nstate s { param p\n constraint y = p*d }",
    );
    assert_eq!(
        r,
        "unsupported-expression: expression too large after expansion (more than 100000 terms or degree above 4096) @ 5:9\n    help: expand less: use fewer nested powers of lets\n"
    );
    assert_eq!(c.model.skipped, ["s"]);
    let (_, r) = lowered(
        "state s { param p, q, r, t\n let a = (p + q + r + t + theta + 1)^64\n constraint y = a }",
    );
    assert!(r.contains("expression too large"), "{r}");
}

#[test]
fn constant_lets_in_exponents_and_zero_powers() {
    let (c, r) = lowered(
        "const two = 2\nstate s { param p\n constraint y = p^two + (p - p)^0 + 0^3*theta }",
    );
    assert_eq!(r, "");
    assert_eq!(equations(state(&c, "s")), ["Sensor: p^2 - y + 1 = 0"]);
}

/// The lowering agrees with the hand-built models the analysis tests use
/// (built independently, from the papers' equations, in `tests/common`).
#[test]
fn lowered_examples_equal_the_hand_built_models() {
    // Spans differ; signs may too (compare primitive forms).
    fn key(s: &StateModel) -> Vec<String> {
        let names = s.var_names();
        let show = |p: &QPoly| p.primitive().display_with(&names, &MonomialOrder::Lex);
        let mut k = vec![format!("vars {names:?}")];
        k.extend(
            s.equations
                .iter()
                .map(|e| format!("{:?} {}", e.kind, show(&e.poly))),
        );
        k.extend(s.assumptions.iter().map(|a| {
            // `b - a > 0` is `a - b < 0`.
            let flip = a.poly.content() < num_rational::BigRational::from_integer(0.into());
            let rel = match (a.relation, flip) {
                (Relation::Positive, true) => Relation::Negative,
                (Relation::Negative, true) => Relation::Positive,
                (r, _) => r,
            };
            format!("assume {} {rel:?} {}", show(&a.poly), a.implicit)
        }));
        k.extend(
            s.trig_identities
                .iter()
                .map(|t| format!("trig {}", show(t))),
        );
        k
    }
    for f in common::EXAMPLES {
        let src = std::fs::read_to_string(format!("{}/examples/{f}", env!("CARGO_MANIFEST_DIR")))
            .unwrap();
        let c = check(&src);
        let hand = common::hand_built(f);
        assert_eq!(c.model.inputs, hand.inputs, "{f}");
        assert_eq!(c.model.outputs, hand.outputs, "{f}");
        assert_eq!(c.model.states.len(), hand.states.len(), "{f}");
        for (a, b) in c.model.states.iter().zip(&hand.states) {
            assert_eq!(a.name, b.name, "{f}");
            assert_eq!(key(a), key(b), "{f}: {}", a.name);
        }
    }
}

mod random_trees {
    use super::*;
    use contact_lint::syntax::ast::*;
    use contact_lint::syntax::Span;
    use num_bigint::BigInt;
    use num_rational::BigRational;
    use proptest::prelude::*;

    fn ident(name: &str) -> Ident {
        Ident {
            name: name.to_string(),
            span: Span::new(0, name.len()),
        }
    }

    fn expr(kind: ExprKind) -> Expr {
        Expr {
            kind,
            span: Span::new(0, 1),
        }
    }

    // Declared and undeclared names, lets (which may form cycles), a state
    // name and a function name.
    const NAMES: [&str; 10] = ["p", "q", "x", "y", "theta", "a", "b", "g", "s", "sin"];
    const FUNCS: [&str; 4] = ["sin", "cos", "tan", "sqrt"];

    fn arb_expr() -> impl Strategy<Value = Expr> {
        let leaf = prop_oneof![
            (-3i64..4, 1i64..4).prop_map(|(n, d)| expr(ExprKind::Number(BigRational::new(
                BigInt::from(n),
                BigInt::from(d)
            )))),
            prop::sample::select(NAMES.to_vec()).prop_map(|n| expr(ExprKind::Name(ident(n)))),
            Just(expr(ExprKind::Error)),
        ];
        leaf.prop_recursive(5, 40, 2, |inner| {
            prop_oneof![
                (inner.clone(), inner.clone(), 0usize..5).prop_map(|(l, r, op)| {
                    let op = [BinOp::Add, BinOp::Sub, BinOp::Mul, BinOp::Div, BinOp::Pow][op];
                    expr(ExprKind::Binary {
                        op,
                        lhs: Box::new(l),
                        rhs: Box::new(r),
                    })
                }),
                inner.clone().prop_map(|e| expr(ExprKind::Neg(Box::new(e)))),
                inner
                    .clone()
                    .prop_map(|e| expr(ExprKind::Paren(Box::new(e)))),
                (prop::sample::select(FUNCS.to_vec()), inner).prop_map(|(f, e)| expr(
                    ExprKind::Call {
                        func: ident(f),
                        arg: Box::new(e)
                    }
                )),
            ]
        })
    }

    fn names(kind: NameListKind, ns: &[&str]) -> Item {
        Item::Names(NameList {
            kind,
            keyword: Span::new(0, 1),
            names: ns.iter().map(|n| ident(n)).collect(),
            span: Span::new(0, 1),
        })
    }

    fn file(a: Expr, b: Expr, lhs: Expr, rhs: Expr, assume: Expr) -> File {
        let let_decl = |n: &str, value: Expr| LetDecl {
            keyword: Span::new(0, 1),
            name: ident(n),
            value,
            span: Span::new(0, 1),
        };
        File {
            items: vec![
                names(NameListKind::Sensor, &["x", "y", "theta"]),
                names(NameListKind::Input, &["x", "theta"]),
                names(NameListKind::Output, &["y"]),
                Item::Const(ConstDecl {
                    keyword: Span::new(0, 1),
                    name: ident("g"),
                    value: expr(ExprKind::Number(BigRational::from_integer(2.into()))),
                    span: Span::new(0, 1),
                }),
                Item::Let(let_decl("a", a)),
                Item::State(StateDecl {
                    keyword: Span::new(0, 1),
                    name: ident("s"),
                    doc: None,
                    members: vec![
                        Member::Param(NameList {
                            kind: NameListKind::Param,
                            keyword: Span::new(0, 1),
                            names: vec![ident("p"), ident("q")],
                            span: Span::new(0, 1),
                        }),
                        Member::Let(let_decl("b", b)),
                        Member::Constraint(ConstraintDecl {
                            keyword: Span::new(0, 1),
                            lhs,
                            rhs,
                            span: Span::new(0, 1),
                        }),
                        Member::Assume(AssumeDecl {
                            keyword: Span::new(0, 1),
                            expr: assume,
                            relation: Relation::Positive,
                            zero: Span::new(0, 1),
                            span: Span::new(0, 1),
                        }),
                    ],
                    span: Span::new(0, 1),
                    close_brace: None,
                }),
            ],
            comments: Vec::new(),
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]
        #[test]
        fn check_never_panics(
            a in arb_expr(), b in arb_expr(), lhs in arb_expr(), rhs in arb_expr(), assume in arb_expr()
        ) {
            let c = model::check(&file(a, b, lhs, rhs, assume));
            // Every state is either lowered or skipped, and a lowered
            // state's polynomials live in its ring.
            prop_assert_eq!(c.model.states.len() + c.model.skipped.len(), 1);
            for s in &c.model.states {
                for e in &s.equations {
                    prop_assert_eq!(e.poly.nvars(), s.nvars());
                    prop_assert!(!e.poly.is_zero());
                }
                for a in &s.assumptions {
                    prop_assert_eq!(a.poly.nvars(), s.nvars());
                }
                prop_assert!(c.issues.iter().all(|i| Rule::from_name(i.rule.name()) == Some(i.rule)));
            }
        }
    }
}

#[test]
fn long_chains_do_not_overflow_the_stack() {
    // The parser allows 5000 operators in one expression: a tree that deep.
    let sum = vec!["p"; 4999].join(" + ");
    let (c, r) = lowered(&format!(
        "state s {{ param p\n constraint y = {sum} * theta }}"
    ));
    assert_eq!(r, "");
    assert_eq!(
        equations(state(&c, "s")),
        ["Sensor: p*theta + 4998*p - y = 0"]
    );
    // A long chain of lets, each using the one before.
    let mut src = String::from("let a0 = theta\n");
    for i in 1..2000 {
        src.push_str(&format!("let a{i} = a{} + 1\n", i - 1));
    }
    src.push_str("state s { param p\n constraint y = p*a1999 }");
    let (c, r) = lowered(&src);
    assert_eq!(r, "");
    assert_eq!(
        equations(state(&c, "s")),
        ["Sensor: p*theta + 1999*p - y = 0"]
    );
}

/// Half the 2 MiB stack of a spawned (or tokio) thread: a margin of two.
const STACK_UNDER_TEST: usize = 1 << 20;

#[test]
fn files_checked_on_the_callers_thread_fit_a_default_stack() {
    // Up to model::SMALL_FILE bytes, `check` runs on the calling thread:
    // the most deeply nested such files must fit well inside the stack of
    // any thread it may run on. (An overflow aborts the test binary.)
    let head = "sensor x, y\ninput x\noutput y\nstate s { param p\n constraint y = ";
    let tail = " * x }";
    let room = model::SMALL_FILE - head.len() - tail.len();
    // Brackets nest at most 256 deep (a syntax error beyond); chains of
    // binary operators make trees as deep as they are long.
    let wrapped = |open: &str, close: &str| {
        let n = ((room - 1) / (open.len() + close.len())).min(255);
        format!("{}p{}", open.repeat(n), close.repeat(n))
    };
    let chain = |op: &str| format!("p{}", format!("{op}p").repeat((room - 1) / (op.len() + 1)));
    let mut shapes = vec![
        wrapped("(", ")"),
        wrapped("-", ""),
        wrapped("cos(x)*(", ")"),
        wrapped("2*(", ")"),
        wrapped("1/(2+", ")"),
        chain("+"),
        chain("-"),
        chain("*"),
        chain("/"),
        format!("{}p{}", "(p+".repeat(255), ")".repeat(255)),
    ];
    // Lets nested through each other, each as short as the syntax allows.
    let mut lets = String::from("sensor x, y\ninput x\noutput y\nlet a0 = x\n");
    let mut i = 1;
    loop {
        let next = format!("let a{i} = -a{}\n", i - 1);
        if lets.len() + next.len() + 60 > model::SMALL_FILE {
            break;
        }
        lets.push_str(&next);
        i += 1;
    }
    lets.push_str(&format!(
        "state s {{ param p\n constraint y = p*a{} }}",
        i - 1
    ));
    assert!(lets.len() <= model::SMALL_FILE);
    let texts: Vec<String> = shapes
        .drain(..)
        .map(|e| format!("{head}{e}{tail}"))
        .chain([lets])
        .collect();
    for text in texts {
        assert!(text.len() <= model::SMALL_FILE, "{}", text.len());
        let parse = contact_lint::syntax::parse(&text);
        assert_eq!(parse.errors, [], "{:.60}...", text);
        let checked = std::thread::Builder::new()
            .stack_size(STACK_UNDER_TEST)
            .spawn(move || model::check(&parse.file).issues)
            .unwrap()
            .join();
        // The file is checked in full: only lints of unused names remain.
        let issues = checked.unwrap_or_else(|_| panic!("check failed on {:.60}...", text));
        assert!(
            issues
                .iter()
                .all(|i| matches!(i.rule, Rule::UnusedParam | Rule::UnusedSensor)),
            "{:?} in {:.200}...",
            issues.iter().map(|i| i.rule).collect::<Vec<_>>(),
            text
        );
    }
}

/// A parameter both under `sin`/`cos` and outside them (issue 12, item 6):
/// its sine and cosine would be unknowns independent of it, so the state is
/// refused with the trig call's span instead of given a wrong verdict. The
/// reproducers of `shared/repro/wrong_*`, and `sin(2*k)`, `tan(k)`.
#[test]
fn parameter_used_as_angle_and_algebraically_is_refused() {
    let io = "sensor x, f\ninput x\noutput f\n";
    let src = format!("{io}state s {{\n    param k, b\n    constraint f = k*x + b + sin(k)\n}}\n");
    let c = check(&src);
    insta::assert_snapshot!(render(&src, &c.issues));
    assert_eq!(c.model.skipped, ["s"]);
    for body in [
        "param k\n constraint f = k*x + sin(k)",
        "param k\n constraint f = k*x + sin(2*k)",
        "param k, b\n let a = cos(k + b)\n constraint f = k*x + a",
        "param k\n constraint f = x*tan(k)\n assume k > 0",
    ] {
        let src = format!("{io}state s {{ {body} }}\n");
        let c = check(&src);
        let r = render(&src, &c.issues);
        assert!(
            r.starts_with("unsupported-expression: parameter `k` is used both as an angle"),
            "{body}: {r}"
        );
        assert_eq!(c.model.skipped, ["s"], "{body}");
    }
    // An angle parameter only under trig, and an input both under trig and
    // outside it, are fine.
    for body in [
        "param k, b\n constraint f = b*x + sin(k)",
        "param k\n constraint f = k*x + x*cos(x)",
    ] {
        let src = format!("{io}state s {{ {body} }}\n");
        let c = check(&src);
        assert!(c.issues.is_empty(), "{body}: {:?}", c.issues);
        assert_eq!(c.model.states.len(), 1);
    }
}
