//! Hand-built lowered states for tests that must not depend on the parser:
//! a tiny reader of polynomials written with + - * ^, integers and the
//! ring's variable names (`cos(theta)` is one name).
#![allow(dead_code)]

use contact_lint::algebra::{QPoly, Q};
use contact_lint::model::{
    Assumption, Equation, EquationKind, Model, Param, StateModel, StateParts, Var, VarKind,
};
use contact_lint::syntax::ast::Relation;
use contact_lint::syntax::Span;

pub fn poly(text: &str, names: &[String]) -> QPoly {
    let toks = tokenize(text, names);
    let mut pos = 0;
    let p = sum(&toks, &mut pos, names.len());
    assert_eq!(pos, toks.len(), "trailing input in {text}");
    p
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(i64),
    Var(usize),
    Op(char),
}

fn tokenize(text: &str, names: &[String]) -> Vec<Tok> {
    let mut out = Vec::new();
    let s: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < s.len() {
        let c = s[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() {
            let mut j = i;
            while j < s.len() && s[j].is_ascii_digit() {
                j += 1;
            }
            out.push(Tok::Num(
                s[i..j].iter().collect::<String>().parse().unwrap(),
            ));
            i = j;
        } else if "+-*^()".contains(c) {
            // `cos(` / `sin(` begin a name
            out.push(Tok::Op(c));
            i += 1;
        } else {
            // Longest matching name.
            let rest: String = s[i..].iter().collect();
            let (k, name) = names
                .iter()
                .enumerate()
                .filter(|(_, n)| rest.starts_with(n.as_str()))
                .max_by_key(|(_, n)| n.len())
                .unwrap_or_else(|| panic!("unknown name at {rest}"));
            out.push(Tok::Var(k));
            i += name.chars().count();
        }
    }
    out
}

fn sum(t: &[Tok], pos: &mut usize, n: usize) -> QPoly {
    let mut acc = product(t, pos, n);
    while *pos < t.len() {
        match t[*pos] {
            Tok::Op('+') => {
                *pos += 1;
                acc = &acc + &product(t, pos, n);
            }
            Tok::Op('-') => {
                *pos += 1;
                acc = &acc - &product(t, pos, n);
            }
            _ => break,
        }
    }
    acc
}

fn product(t: &[Tok], pos: &mut usize, n: usize) -> QPoly {
    let mut acc = power(t, pos, n);
    while *pos < t.len() && t[*pos] == Tok::Op('*') {
        *pos += 1;
        acc = &acc * &power(t, pos, n);
    }
    acc
}

fn power(t: &[Tok], pos: &mut usize, n: usize) -> QPoly {
    let base = atom(t, pos, n);
    if *pos < t.len() && t[*pos] == Tok::Op('^') {
        *pos += 1;
        let Tok::Num(e) = t[*pos] else {
            panic!("exponent")
        };
        *pos += 1;
        return base.pow(e as u32);
    }
    base
}

fn atom(t: &[Tok], pos: &mut usize, n: usize) -> QPoly {
    let tok = t[*pos].clone();
    *pos += 1;
    match tok {
        Tok::Num(k) => QPoly::from_i64(n, k),
        Tok::Var(v) => QPoly::q_var(n, v),
        Tok::Op('-') => atom(t, pos, n).neg(),
        Tok::Op('(') => {
            let p = sum(t, pos, n);
            assert_eq!(t[*pos], Tok::Op(')'));
            *pos += 1;
            p
        }
        other => panic!("unexpected {other:?}"),
    }
}

/// A state: parameters, the model's inputs and outputs, and the names of
/// trig'd variables (each gets `cos(x)`, `sin(x)` and its identity).
pub struct Builder {
    pub model: Model,
    pub state: StateModel,
}

pub fn model(inputs: &[&str], outputs: &[&str]) -> Model {
    Model {
        sensors: inputs
            .iter()
            .chain(outputs)
            .map(|s| s.to_string())
            .collect(),
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        outputs: outputs.iter().map(|s| s.to_string()).collect(),
        angles: vec![],
        states: vec![],
        skipped: vec![],
        point_names: vec![],
    }
}

/// A model whose one output is the angle `angle`: its outputs are
/// `cos(angle)` and `sin(angle)`.
pub fn angle_model(inputs: &[&str], angle: &str) -> Model {
    let (c, s) = (format!("cos({angle})"), format!("sin({angle})"));
    let mut m = model(inputs, &[&c, &s]);
    m.sensors = inputs.iter().map(|s| s.to_string()).collect();
    m.sensors.push(angle.to_string());
    m.angles = vec![contact_lint::model::AngleOutput {
        name: angle.to_string(),
        cos: 0,
        sin: 1,
    }];
    m
}

/// `sensor_eqs` and `param_eqs` are `lhs - rhs` texts; `assume` pairs of
/// (text, relation).
pub fn state(
    model: &Model,
    name: &str,
    params: &[&str],
    trig: &[&str],
    sensor_eqs: &[&str],
    param_eqs: &[&str],
    assume: &[(&str, Relation)],
) -> StateModel {
    let mut vars: Vec<Var> = Vec::new();
    for (i, p) in params.iter().enumerate() {
        vars.push(Var {
            name: p.to_string(),
            kind: VarKind::Param(i),
        });
    }
    for (i, u) in model.inputs.iter().enumerate() {
        vars.push(Var {
            name: u.clone(),
            kind: VarKind::Input(i),
        });
    }
    for (i, y) in model.outputs.iter().enumerate() {
        // An angle output's own variable comes right before its cosine.
        if let Some(a) = model.angles.iter().find(|a| a.cos == i) {
            vars.push(Var {
                name: a.name.clone(),
                kind: VarKind::Angle {
                    cos: a.cos,
                    sin: a.sin,
                },
            });
        }
        vars.push(Var {
            name: y.clone(),
            kind: VarKind::Output(i),
        });
    }
    for x in trig {
        let j = vars.iter().position(|v| v.name == *x).expect("trig var");
        vars.push(Var {
            name: format!("cos({x})"),
            kind: VarKind::Cos(j),
        });
        vars.push(Var {
            name: format!("sin({x})"),
            kind: VarKind::Sin(j),
        });
    }
    let names: Vec<String> = vars.iter().map(|v| v.name.clone()).collect();
    let n = names.len();
    let trig_identities = trig
        .iter()
        .map(|x| poly(&format!("cos({x})^2 + sin({x})^2 - 1"), &names))
        .collect();
    let mut equations = Vec::new();
    for e in sensor_eqs {
        equations.push(Equation {
            poly: poly(e, &names),
            kind: EquationKind::Sensor,
            span: Span::default(),
        });
    }
    for e in param_eqs {
        equations.push(Equation {
            poly: poly(e, &names),
            kind: EquationKind::Param,
            span: Span::default(),
        });
    }
    let assumptions = assume
        .iter()
        .map(|(t, r)| Assumption {
            poly: poly(t, &names),
            relation: *r,
            span: Span::default(),
            implicit: false,
        })
        .collect();
    let _ = (n, Q::default());
    StateModel::new(StateParts {
        name: name.to_string(),
        doc: None,
        name_span: Span::default(),
        span: Span::default(),
        params: params
            .iter()
            .map(|p| Param {
                name: p.to_string(),
                span: Span::default(),
            })
            .collect(),
        vars,
        equations,
        assumptions,
        trig_identities,
    })
}

/// The paper's two states (peg_in_hole.contact), built by hand.
pub fn peg_in_hole() -> Model {
    let mut m = model(&["theta", "rx"], &["ry"]);
    let s1 = state(
        &m,
        "vertex_on_edge",
        &["p1", "p2", "p3", "p4", "p5"],
        &["theta"],
        &["p5 - (p1*p3 + p2*p4)*cos(theta) - (p2*p3 - p1*p4)*sin(theta) - p1*rx - p2*ry"],
        &["p1^2 + p2^2 - 1"],
        &[("p2", Relation::NonZero)],
    );
    let s2 = state(
        &m,
        "edge_on_vertex",
        &["q1", "q2", "q3", "q4", "q5"],
        &["theta"],
        &["-q5 + (q1*q3 + q2*q4)*cos(theta) - (q2*q3 - q1*q4)*sin(theta) - (q1*cos(theta) - q2*sin(theta))*rx - (q1*sin(theta) + q2*cos(theta))*ry"],
        &["q1^2 + q2^2 - 1"],
        &[],
    );
    m.states = vec![s1, s2];
    m
}

pub fn spring_contact() -> Model {
    let mut m = model(&["x"], &["f"]);
    let s1 = state(
        &m,
        "spring",
        &["k", "x0"],
        &[],
        &["f - k*(x - x0)"],
        &[],
        &[],
    );
    let s2 = state(
        &m,
        "preloaded_spring",
        &["k", "x0", "f0"],
        &[],
        &["f - k*(x - x0) - f0"],
        &[],
        &[],
    );
    m.states = vec![s1, s2];
    m
}

use contact_lint::analysis::{FileReport, PairVerdict};

/// Differences between a report and an entry of `examples/expected.json`.
pub fn mismatches(report: &FileReport, expected: &serde_json::Value) -> Vec<String> {
    let mut out = Vec::new();
    let num = |v: Option<u64>| v.map_or(serde_json::Value::Null, |n| n.into());
    for (name, want) in expected["states"].as_object().unwrap() {
        let Some(s) = report.states.iter().find(|s| &s.name == name) else {
            out.push(format!("state {name} missing"));
            continue;
        };
        let got_state = serde_json::json!([s.identifiability.as_str(), num(s.solutions)]);
        let want_state = serde_json::json!([want[0], want[1]]);
        if got_state != want_state {
            out.push(format!(
                "state {name}: got {got_state}, want {want_state}; notes {:?}",
                s.notes
            ));
        }
        for (p, wp) in want[2].as_object().unwrap() {
            let Some(gp) = s.params.iter().find(|x| &x.name == p) else {
                out.push(format!("param {name}.{p} missing"));
                continue;
            };
            let g = serde_json::json!([gp.identifiability.as_str(), num(gp.values)]);
            if &g != wp {
                out.push(format!("param {name}.{p}: got {g}, want {wp}"));
            }
        }
    }
    for want in expected["pairs"].as_array().unwrap() {
        let a = want[0].as_str().unwrap();
        let b = want[1].as_str().unwrap();
        let Some(pr) = report.pairs.iter().find(|p| {
            (p.states[0] == a && p.states[1] == b) || (p.states[0] == b && p.states[1] == a)
        }) else {
            out.push(format!("pair {a}/{b} missing"));
            continue;
        };
        let mut got = vec![
            serde_json::json!(a),
            serde_json::json!(b),
            serde_json::json!(pr.verdict.as_str()),
        ];
        if let PairVerdict::Nested { special, general } = &pr.verdict {
            got.push(serde_json::json!(special));
            got.push(serde_json::json!(general));
        }
        if &serde_json::Value::Array(got.clone()) != want {
            out.push(format!(
                "pair {a}/{b}: got {got:?}, want {want}; notes {:?}",
                pr.notes
            ));
        }
    }
    out
}

pub fn expected(file: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/expected.json"
    ))
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v[file].clone()
}

/// The examples of `examples/`, built by hand (independent of the parser).
pub fn hand_built(file: &str) -> Model {
    use Relation::*;
    match file {
        "peg_in_hole.contact" => peg_in_hole(),
        "spring_contact.contact" => spring_contact(),
        "vertex_on_plane_yaw.contact" => {
            let mut m = model(&["tx", "ty", "yaw"], &["tz"]);
            m.states = vec![state(
                &m,
                "vertex_on_plane",
                &["n1", "n2", "n3", "v1", "v2", "v3", "d"],
                &["yaw"],
                &["n1*(tx + cos(yaw)*v1 - sin(yaw)*v2) + n2*(ty + sin(yaw)*v1 + cos(yaw)*v2) + n3*(tz + v3) - d"],
                &["n1^2 + n2^2 + n3^2 - 1"],
                &[("n3", NonZero)],
            )];
            m
        }
        "floor_and_slope.contact" => {
            let mut m = model(&["rx"], &["ry"]);
            m.states = vec![
                state(&m, "on_floor", &["h"], &[], &["ry - h"], &[], &[]),
                state(
                    &m,
                    "on_slope",
                    &["a", "b"],
                    &[],
                    &["ry - a*rx - b"],
                    &[],
                    &[],
                ),
            ];
            m
        }
        "normal_or_angle.contact" => {
            let mut m = model(&["rx"], &["ry"]);
            m.states = vec![
                state(
                    &m,
                    "unit_normal",
                    &["n1", "n2", "d"],
                    &[],
                    &["n1*rx + n2*ry - d"],
                    &["n1^2 + n2^2 - 1"],
                    &[("n2", NonZero)],
                ),
                state(
                    &m,
                    "angle",
                    &["phi", "d"],
                    &["phi"],
                    &["cos(phi)*rx + sin(phi)*ry - d"],
                    &[],
                    &[],
                ),
            ];
            m
        }
        // w*sin(phi - beta) = tau by the angle-difference formula, and the
        // circle of phi's cosine and sine (compliant_wrist.contact).
        "compliant_wrist.contact" => {
            let mut m = angle_model(&["tau"], "phi");
            let wrist = "w*cos(beta)*sin(phi) - w*sin(beta)*cos(phi) - tau";
            let circle = "cos(phi)^2 + sin(phi)^2 - 1";
            m.states = vec![
                state(
                    &m,
                    "wrist",
                    &["w", "beta"],
                    &["beta"],
                    &[wrist, circle],
                    &[],
                    &[],
                ),
                state(
                    &m,
                    "wrist_up",
                    &["w", "beta"],
                    &["beta"],
                    &[wrist, circle],
                    &[],
                    &[("w", Positive)],
                ),
                state(
                    &m,
                    "wrist_level",
                    &["w"],
                    &[],
                    &["w*sin(phi) - tau", circle],
                    &[],
                    &[],
                ),
                state(
                    &m,
                    "tilted",
                    &["beta"],
                    &["beta"],
                    &["cos(beta)*sin(phi) - sin(beta)*cos(phi)", circle],
                    &[],
                    &[],
                ),
            ];
            m
        }
        "hinged_link.contact" => {
            let mut m = angle_model(&["x"], "phi");
            let circle = "cos(phi)^2 + sin(phi)^2 - 1";
            m.states = vec![
                state(
                    &m,
                    "link",
                    &["a", "h"],
                    &[],
                    &["h*sin(phi) - (a - x)*cos(phi)", circle],
                    &[],
                    &[],
                ),
                state(
                    &m,
                    "link_at_unit_height",
                    &["a"],
                    &[],
                    &["sin(phi) - (a - x)*cos(phi)", circle],
                    &[],
                    &[],
                ),
                state(
                    &m,
                    "link_over_origin",
                    &["h"],
                    &[],
                    &["h*sin(phi) + x*cos(phi)", circle],
                    &[],
                    &[],
                ),
            ];
            m
        }
        "round_hole.contact" => {
            let mut m = model(&["rx"], &["ry"]);
            m.states = vec![state(
                &m,
                "vertex_on_arc",
                &["a", "b", "r"],
                &[],
                &["(rx - a)^2 + (ry - b)^2 - r^2"],
                &[],
                &[("r", Positive)],
            )];
            m
        }
        "snap_fit.contact" => {
            let mut m = model(&["x"], &["f"]);
            m.states = vec![
                state(
                    &m,
                    "snap_ordered",
                    &["k", "a", "b"],
                    &[],
                    &["f - k*(x - a)*(x - b)"],
                    &[],
                    &[("b - a", Positive)],
                ),
                state(
                    &m,
                    "snap_unordered",
                    &["k", "a", "b"],
                    &[],
                    &["f - k*(x - a)*(x - b)"],
                    &[],
                    &[],
                ),
            ];
            m
        }
        "oblique_spring.contact" => {
            let mut m = model(&["x"], &["fx", "fy"]);
            let eqs = ["fx - k*n1*(x - x0)", "fy - k*n2*(x - x0)"];
            m.states = vec![
                state(
                    &m,
                    "signed",
                    &["k", "x0", "n1", "n2"],
                    &[],
                    &eqs,
                    &["n1^2 + n2^2 - 1"],
                    &[("k", Positive)],
                ),
                state(
                    &m,
                    "unsigned",
                    &["k", "x0", "n1", "n2"],
                    &[],
                    &eqs,
                    &["n1^2 + n2^2 - 1"],
                    &[],
                ),
            ];
            m
        }
        other => panic!("no hand-built model for {other}"),
    }
}

pub const EXAMPLES: &[&str] = &[
    "peg_in_hole.contact",
    "spring_contact.contact",
    "vertex_on_plane_yaw.contact",
    "floor_and_slope.contact",
    "normal_or_angle.contact",
    "round_hole.contact",
    "snap_fit.contact",
    "oblique_spring.contact",
    "compliant_wrist.contact",
    "hinged_link.contact",
];
