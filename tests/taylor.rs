//! The input-output form and the Taylor coefficients against the paper
//! (eq. 15, 16, 19, 20), plus implicit outputs, several outputs and inputs,
//! and properties of the derivatives.

use contact_lint::algebra::ratfunc::RatFunc;
use contact_lint::algebra::QPoly;
use contact_lint::analysis::form::io_form::{input_output_form, render, IoFormError};
use contact_lint::analysis::form::trig_form::TrigPairs;
use contact_lint::model::{
    Equation, EquationKind, Model, Param, StateModel, StateParts, Var, VarKind,
};
use contact_lint::syntax::Span;

// ---------------------------------------------------------------------------
// Building lowered states by hand (until the lowering lands), with a small
// reader of `.contact` expressions over a state's ring.

/// A ring described by its variables: `("p1", Param(0))`, `("theta",
/// Input(0))`, `("cos(theta)", Cos(5))`, ...
struct Ring {
    vars: Vec<Var>,
}

impl Ring {
    fn new(vars: &[(&str, VarKind)]) -> Self {
        Ring {
            vars: vars
                .iter()
                .map(|(n, k)| Var {
                    name: n.to_string(),
                    kind: k.clone(),
                })
                .collect(),
        }
    }
    fn n(&self) -> usize {
        self.vars.len()
    }
    /// A variable by its name, or by its name at the expansion point
    /// (`theta0`, `cos(theta0)`, `ry0`).
    fn lookup(&self, name: &str) -> usize {
        let plain = name.replace("0)", ")");
        let plain = plain.strip_suffix('0').unwrap_or(&plain);
        self.vars
            .iter()
            .position(|v| v.name == name)
            .or_else(|| self.vars.iter().position(|v| v.name == plain))
            .unwrap_or_else(|| panic!("unknown name {name}"))
    }
    /// Reads an expression (`+ - * / ^`, parentheses, numbers, names,
    /// `cos(x)`, `sin(x)`) into a rational function.
    fn rat(&self, text: &str) -> RatFunc {
        let toks = tokenize(text);
        let mut pos = 0;
        let r = self.sum(&toks, &mut pos);
        assert_eq!(pos, toks.len(), "trailing input in {text}");
        r
    }
    fn poly(&self, text: &str) -> QPoly {
        let r = self.rat(text);
        assert!(r.is_polynomial(), "{text} is not a polynomial");
        r.num().scale(&r.den().terms()[0].1.clone().recip())
    }
    fn sum(&self, t: &[String], pos: &mut usize) -> RatFunc {
        let mut acc = self.product(t, pos);
        while *pos < t.len() && (t[*pos] == "+" || t[*pos] == "-") {
            let op = t[*pos].clone();
            *pos += 1;
            let r = self.product(t, pos);
            acc = if op == "+" { acc.add(&r) } else { acc.sub(&r) };
        }
        acc
    }
    fn product(&self, t: &[String], pos: &mut usize) -> RatFunc {
        let mut acc = self.unary(t, pos);
        while *pos < t.len() && (t[*pos] == "*" || t[*pos] == "/") {
            let op = t[*pos].clone();
            *pos += 1;
            let r = self.unary(t, pos);
            acc = if op == "*" {
                acc.mul(&r)
            } else {
                acc.div(&r).expect("division by zero")
            };
        }
        acc
    }
    fn unary(&self, t: &[String], pos: &mut usize) -> RatFunc {
        if t[*pos] == "-" {
            *pos += 1;
            return self.unary(t, pos).neg();
        }
        let base = self.atom(t, pos);
        if *pos < t.len() && t[*pos] == "^" {
            *pos += 1;
            let e: u32 = t[*pos].parse().expect("integer exponent");
            *pos += 1;
            let mut r = RatFunc::one(self.n());
            for _ in 0..e {
                r = r.mul(&base);
            }
            return r;
        }
        base
    }
    fn atom(&self, t: &[String], pos: &mut usize) -> RatFunc {
        let tok = t[*pos].clone();
        *pos += 1;
        if tok == "(" {
            let r = self.sum(t, pos);
            assert_eq!(t[*pos], ")");
            *pos += 1;
            return r;
        }
        if tok.chars().next().unwrap().is_ascii_digit() {
            let q: num_rational::BigRational = tok.parse().unwrap();
            return RatFunc::from_poly(QPoly::constant(self.n(), q));
        }
        if (tok == "cos" || tok == "sin") && *pos < t.len() && t[*pos] == "(" {
            let arg = &t[*pos + 1];
            assert_eq!(t[*pos + 2], ")");
            *pos += 3;
            return RatFunc::var(self.n(), self.lookup(&format!("{tok}({arg})")));
        }
        RatFunc::var(self.n(), self.lookup(&tok))
    }
}

fn tokenize(s: &str) -> Vec<String> {
    let mut out = Vec::new();
    let cs: Vec<char> = s.chars().collect();
    let mut i = 0;
    while i < cs.len() {
        let c = cs[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_alphanumeric() || c == '_' || c == '.' {
            let start = i;
            while i < cs.len() && (cs[i].is_alphanumeric() || cs[i] == '_' || cs[i] == '.') {
                i += 1;
            }
            out.push(cs[start..i].iter().collect());
        } else {
            out.push(c.to_string());
            i += 1;
        }
    }
    out
}

fn state_from(
    ring: &Ring,
    name: &str,
    params: &[&str],
    sensor: &[&str],
    param_eqs: &[&str],
) -> StateModel {
    let eq = |t: &&str, kind| Equation {
        poly: ring.poly(t),
        kind,
        span: Span::default(),
    };
    let mut equations: Vec<Equation> = sensor.iter().map(|t| eq(t, EquationKind::Sensor)).collect();
    equations.extend(param_eqs.iter().map(|t| eq(t, EquationKind::Param)));
    let trig_identities = ring
        .vars
        .iter()
        .filter_map(|v| match v.kind {
            VarKind::Cos(x) => {
                let base = &ring.vars[x].name;
                Some(ring.poly(&format!("cos({base})^2 + sin({base})^2 - 1")))
            }
            _ => None,
        })
        .collect();
    StateModel::new(StateParts {
        name: name.into(),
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
        vars: ring.vars.clone(),
        equations,
        assumptions: Vec::new(),
        trig_identities,
    })
}

fn model(inputs: &[&str], outputs: &[&str], states: Vec<StateModel>) -> Model {
    let mut sensors: Vec<String> = inputs.iter().map(|s| s.to_string()).collect();
    sensors.extend(outputs.iter().map(|s| s.to_string()));
    Model {
        sensors,
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        outputs: outputs.iter().map(|s| s.to_string()).collect(),
        angles: vec![],
        states,
        skipped: Vec::new(),
        point_names: Vec::new(),
    }
}

/// The ring of the paper's states: five parameters, inputs theta and rx,
/// output ry, cos(theta) and sin(theta).
fn paper_ring(p: &str) -> Ring {
    use VarKind::*;
    let names: Vec<String> = (1..=5).map(|i| format!("{p}{i}")).collect();
    let mut vars: Vec<(&str, VarKind)> = names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.as_str(), Param(i)))
        .collect();
    vars.extend([
        ("theta", Input(0)),
        ("rx", Input(1)),
        ("ry", Output(0)),
        ("cos(theta)", Cos(5)),
        ("sin(theta)", Sin(5)),
    ]);
    Ring::new(&vars)
}

/// Contact state 1, the paper's eq. (1).
fn state1() -> (Ring, StateModel) {
    let r = paper_ring("p");
    let s = state_from(
        &r,
        "vertex_on_edge",
        &["p1", "p2", "p3", "p4", "p5"],
        &["p5 - (p1*p3 + p2*p4)*cos(theta) - (p2*p3 - p1*p4)*sin(theta) - p1*rx - p2*ry"],
        &["p1^2 + p2^2 - 1"],
    );
    (r, s)
}

/// Contact state 2, the paper's eq. (2).
fn state2() -> (Ring, StateModel) {
    let r = paper_ring("q");
    let s = state_from(
        &r,
        "edge_on_vertex",
        &["q1", "q2", "q3", "q4", "q5"],
        &[
            "-q5 + (q1*q3 + q2*q4)*cos(theta) - (q2*q3 - q1*q4)*sin(theta) \
           - (q1*cos(theta) - q2*sin(theta))*rx - (q1*sin(theta) + q2*cos(theta))*ry",
        ],
        &["q1^2 + q2^2 - 1"],
    );
    (r, s)
}

fn paper_model() -> Model {
    model(&["theta", "rx"], &["ry"], vec![state1().1, state2().1])
}

/// `a ≡ b` as rational functions modulo cos^2 + sin^2 = 1.
fn assert_equiv(state: &StateModel, got: &RatFunc, want: &RatFunc, what: &str) {
    let trig = TrigPairs::of(state).unwrap();
    assert!(
        trig.equiv(got, want),
        "{what}: got {:?}, want {:?}",
        got.display_with(&state.var_names()),
        want.display_with(&state.var_names())
    );
}

// ---------------------------------------------------------------------------
// The input-output form.

#[test]
fn io_form_of_state1_is_eq15() {
    let (r, s) = state1();
    let m = paper_model();
    let form = input_output_form(&m, &s).unwrap();
    let g = &form.explicit.as_ref().expect("explicit")[0];
    let want = r.rat("(p5 - (p1*p3 + p2*p4)*cos(theta) - (p2*p3 - p1*p4)*sin(theta) - p1*rx)/p2");
    assert_equiv(&s, g, &want, "G");
    // Exactly, not only modulo the identity.
    assert_eq!(g, &want);
    assert_eq!(form.chosen, vec![0]);
    assert_eq!(form.jacobian_det, r.poly("-p2"));
    assert_eq!(
        render(&m, &s, &form),
        vec!["ry = (p5 - p1*rx - (p1*p3 + p2*p4)*cos(theta) - (p2*p3 - p1*p4)*sin(theta))/p2"]
    );
}

#[test]
fn io_form_of_state2_is_eq19() {
    let (r, s) = state2();
    let m = paper_model();
    let form = input_output_form(&m, &s).unwrap();
    let g = &form.explicit.as_ref().expect("explicit")[0];
    let want = r.rat(
        "(-q5 + (q1*q3 + q2*q4)*cos(theta) - (q2*q3 - q1*q4)*sin(theta) \
          - (q1*cos(theta) - q2*sin(theta))*rx) / (q1*sin(theta) + q2*cos(theta))",
    );
    assert_equiv(&s, g, &want, "G");
    assert_eq!(form.jacobian_det, r.poly("-q1*sin(theta) - q2*cos(theta)"));
    let text = render(&m, &s, &form);
    assert_eq!(
        text,
        vec![
            "ry = (-q5 + (q1*q3 + q2*q4)*cos(theta) - (q2*q3 - q1*q4)*sin(theta) \
             - q1*rx*cos(theta) + q2*rx*sin(theta))/(q2*cos(theta) + q1*sin(theta))"
        ]
    );
    // The text reads back as the same rational function.
    let back = r.rat(text[0].strip_prefix("ry = ").unwrap());
    assert_equiv(&s, &back, g, "read back");
}

#[test]
fn output_missing_from_the_equations_is_not_determined() {
    let r = paper_ring("p");
    let s = state_from(
        &r,
        "no_ry",
        &["p1", "p2", "p3", "p4", "p5"],
        &["p1*rx - p2*cos(theta)"],
        &[],
    );
    let m = paper_model();
    assert_eq!(
        input_output_form(&m, &s),
        Err(IoFormError::OutputNotDetermined { output: 0 })
    );
    // Too few sensor equations.
    let s = state_from(
        &r,
        "none",
        &["p1", "p2", "p3", "p4", "p5"],
        &[],
        &["p1 - 1"],
    );
    assert_eq!(
        input_output_form(&m, &s),
        Err(IoFormError::EquationCount {
            equations: 0,
            outputs: 1
        })
    );
}

#[test]
fn jacobian_vanishing_only_modulo_the_identity_is_not_determined() {
    // (cos^2 + sin^2 - 1)*ry + rx = 0: ∂F/∂ry ≡ 0 though it is not 0 in Q[x].
    let r = paper_ring("p");
    let s = state_from(
        &r,
        "degenerate",
        &["p1", "p2", "p3", "p4", "p5"],
        &["(cos(theta)^2 + sin(theta)^2 - 1)*ry + rx - p1"],
        &[],
    );
    assert_eq!(
        input_output_form(&paper_model(), &s),
        Err(IoFormError::OutputNotDetermined { output: 0 })
    );
}

/// Two outputs `y1, y2` of two inputs `u1, u2`, with params `a, b`.
fn two_output_state() -> (Ring, StateModel, Model) {
    use VarKind::*;
    let r = Ring::new(&[
        ("a", Param(0)),
        ("b", Param(1)),
        ("u1", Input(0)),
        ("u2", Input(1)),
        ("y1", Output(0)),
        ("y2", Output(1)),
    ]);
    let s = state_from(
        &r,
        "two",
        &["a", "b"],
        // y1 + y2 = a*u1, y1 - b*y2 = u2 (and a redundant equation first
        // that does not determine y2 alone).
        &["2*y1 + 2*y2 - 2*a*u1", "y1 + y2 - a*u1", "y1 - b*y2 - u2"],
        &[],
    );
    let m = model(&["u1", "u2"], &["y1", "y2"], vec![s.clone()]);
    (r, s, m)
}

#[test]
fn two_outputs_solve_a_linear_system() {
    let (r, s, m) = two_output_state();
    let form = input_output_form(&m, &s).unwrap();
    // Equations 0 and 1 are dependent: the first independent pair is 0, 2.
    assert_eq!(form.chosen, vec![0, 2]);
    let g = form.explicit.as_ref().unwrap();
    assert_equiv(&s, &g[0], &r.rat("(a*b*u1 + u2)/(b + 1)"), "y1");
    assert_equiv(&s, &g[1], &r.rat("(a*u1 - u2)/(b + 1)"), "y2");
    let text = render(&m, &s, &form);
    assert_eq!(text.len(), 2);
    assert!(text[0].starts_with("y1 = "), "{text:?}");
    let back = r.rat(text[1].strip_prefix("y2 = ").unwrap());
    assert_equiv(&s, &back, &g[1], "read back");
}

#[test]
fn two_outputs_with_a_singular_system_name_the_free_output() {
    use VarKind::*;
    let r = Ring::new(&[
        ("a", Param(0)),
        ("u1", Input(0)),
        ("y1", Output(0)),
        ("y2", Output(1)),
    ]);
    // y1 is fixed (twice), y2 appears nowhere.
    let s = state_from(&r, "free", &["a"], &["y1 - a*u1", "2*y1 - 2*a*u1"], &[]);
    let m = model(&["u1"], &["y1", "y2"], vec![s.clone()]);
    assert_eq!(
        input_output_form(&m, &s),
        Err(IoFormError::OutputNotDetermined { output: 1 })
    );
}

/// `y^2 + p1*y = u`: an implicit output.
fn implicit_state() -> (Ring, StateModel, Model) {
    use VarKind::*;
    let r = Ring::new(&[("p1", Param(0)), ("u", Input(0)), ("y", Output(0))]);
    let s = state_from(&r, "quadratic", &["p1"], &["y^2 + p1*y - u"], &[]);
    let m = model(&["u"], &["y"], vec![s.clone()]);
    (r, s, m)
}

#[test]
fn nonlinear_output_gives_an_implicit_form() {
    let (r, s, m) = implicit_state();
    let form = input_output_form(&m, &s).unwrap();
    assert_eq!(form.explicit, None);
    assert_eq!(form.jacobian_det, r.poly("2*y + p1"));
    assert_eq!(render(&m, &s, &form), vec!["-u + p1*y + y^2 = 0"]);
}

// ---------------------------------------------------------------------------
// Taylor coefficients.

use contact_lint::analysis::form::taylor::{min_order, taylor_coefficients, Coefficient};

fn coefficient<'a>(cs: &'a [Coefficient], output: usize, index: &[u32]) -> &'a Coefficient {
    cs.iter()
        .find(|c| c.output == output && c.index == index)
        .unwrap_or_else(|| panic!("no coefficient {output} {index:?}"))
}

/// Every coefficient's text reads back as its value.
fn assert_texts_read_back(ring: &Ring, state: &StateModel, cs: &[Coefficient]) {
    for c in cs {
        let back = ring.rat(&c.text);
        assert_equiv(
            state,
            &back,
            &c.value,
            &format!("text of {:?}: {}", c.index, c.text),
        );
    }
}

#[test]
fn state1_coefficients_are_eq16() {
    let (r, s) = state1();
    let m = paper_model();
    let form = input_output_form(&m, &s).unwrap();
    let cs = taylor_coefficients(&m, &s, &form, 2).unwrap();
    let indices: Vec<Vec<u32>> = cs.iter().map(|c| c.index.clone()).collect();
    assert_eq!(
        indices,
        vec![
            vec![0, 0],
            vec![1, 0],
            vec![0, 1],
            vec![2, 0],
            vec![1, 1],
            vec![0, 2]
        ]
    );
    // u1 = theta, u2 = rx: a_nk has α = (n - k, k).
    let want = [
        (
            [0, 0],
            "(p5 - (p1*p3 + p2*p4)*cos(theta0) - (p2*p3 - p1*p4)*sin(theta0) - p1*rx0)/p2",
        ),
        (
            [1, 0],
            "(-(p2*p3 - p1*p4)*cos(theta0) + (p1*p3 + p2*p4)*sin(theta0))/p2",
        ),
        ([0, 1], "-p1/p2"),
        (
            [2, 0],
            "((p1*p3 + p2*p4)*cos(theta0) + (p2*p3 - p1*p4)*sin(theta0))/p2",
        ),
        ([1, 1], "0"),
        ([0, 2], "0"),
    ];
    for (index, text) in want {
        let c = coefficient(&cs, 0, &index);
        assert_equiv(&s, &c.value, &r.rat(text), &format!("a{index:?}"));
    }
    assert_eq!(coefficient(&cs, 0, &[0, 1]).text, "-p1/p2");
    assert_eq!(coefficient(&cs, 0, &[1, 1]).text, "0");
    assert_texts_read_back(&r, &s, &cs);
    // Cyclic: the third θ-derivative is minus the first.
    let cs3 = taylor_coefficients(&m, &s, &form, 3).unwrap();
    let a30 = &coefficient(&cs3, 0, &[3, 0]).value;
    assert_equiv(&s, a30, &coefficient(&cs, 0, &[1, 0]).value.neg(), "a30");
}

#[test]
fn state2_coefficients_are_eq20() {
    let (r, s) = state2();
    let m = paper_model();
    let form = input_output_form(&m, &s).unwrap();
    let cs = taylor_coefficients(&m, &s, &form, 2).unwrap();
    let d = "(q2*cos(theta0) + q1*sin(theta0))";
    // cos(2u) = c^2 - s^2, sin(2u) = 2sc. The paper's printed b20 (as it
    // reached our text copy) lacks the terms 3*q1^2*q5 and 4*q2^3*q3*sin;
    // with them restored it is the second θ-derivative (checked
    // independently with a computer algebra system).
    let c2 = "(cos(theta0)^2 - sin(theta0)^2)";
    let s2 = "(2*sin(theta0)*cos(theta0))";
    let want = [
        (
            [0, 0],
            ("(-q5 + (q1*q3 + q2*q4)*cos(theta0) - (q2*q3 - q1*q4)*sin(theta0) \
                 - (q1*cos(theta0) - q2*sin(theta0))*rx0)/(q1*sin(theta0) + q2*cos(theta0))"
                .to_string()),
        ),
        (
            [1, 0],
            format!("(q1*q5*cos(theta0) - q2*q5*sin(theta0) - (q1^2 + q2^2)*(q3 - rx0))/{d}^2"),
        ),
        ([0, 1], format!("(-q1*cos(theta0) + q2*sin(theta0))/{d}")),
        (
            [2, 0],
            format!(
                "(3*q2^2*q5 + 3*q1^2*q5 + (q1^2 - q2^2)*q5*{c2} + 4*q1^2*q2*q3*sin(theta0) \
                 + 4*q2^3*q3*sin(theta0) - 2*q1*q2*q5*{s2} - 4*q1^2*q2*sin(theta0)*rx0 \
                 - 4*q1*(q1^2 + q2^2)*cos(theta0)*(q3 - rx0) - 4*q2^3*sin(theta0)*rx0) \
                 / (-2*{d}^3)"
            ),
        ),
        ([1, 1], format!("(q1^2 + q2^2)/{d}^2")),
        ([0, 2], "0".to_string()),
    ];
    for (index, text) in &want {
        let c = coefficient(&cs, 0, index);
        assert_equiv(&s, &c.value, &r.rat(text), &format!("b{index:?}"));
    }
    assert_eq!(
        coefficient(&cs, 0, &[1, 1]).text,
        "(q1^2 + q2^2)/(q2*cos(theta0) + q1*sin(theta0))^2"
    );
    assert_texts_read_back(&r, &s, &cs);
}

#[test]
fn paper_states_need_order_two() {
    let m = paper_model();
    for st in &m.states {
        let n = st.params.len();
        let beta = st
            .equations
            .iter()
            .filter(|e| e.kind == EquationKind::Param)
            .count();
        assert_eq!(min_order(m.outputs.len(), m.inputs.len(), n, beta), 2);
    }
}

#[test]
fn implicit_output_by_implicit_differentiation() {
    let (r, s, m) = implicit_state();
    let form = input_output_form(&m, &s).unwrap();
    let cs = taylor_coefficients(&m, &s, &form, 3).unwrap();
    assert_eq!(cs.len(), 4);
    // y^2 + p1 y = u: y' = 1/(2y + p1), y'' = -2/(2y + p1)^3,
    // y''' = 12/(2y + p1)^5.
    let want = [
        "y0",
        "1/(2*y0 + p1)",
        "-2/(2*y0 + p1)^3",
        "12/(2*y0 + p1)^5",
    ];
    for (k, text) in want.iter().enumerate() {
        assert_equiv(&s, &cs[k].value, &r.rat(text), &format!("y^({k})"));
    }
    assert_eq!(cs[0].text, "y0");
    assert_eq!(cs[2].text, "-2/(p1 + 2*y0)^3");
    assert_texts_read_back(&r, &s, &cs);
}

#[test]
fn implicit_output_under_a_trig_function() {
    use VarKind::*;
    // sin(y) = p1*u: y' = p1/cos(y), y'' = p1^2 sin(y)/cos(y)^3.
    let r = Ring::new(&[
        ("p1", Param(0)),
        ("u", Input(0)),
        ("y", Output(0)),
        ("cos(y)", Cos(2)),
        ("sin(y)", Sin(2)),
    ]);
    let s = state_from(&r, "arc", &["p1"], &["sin(y) - p1*u"], &[]);
    let m = model(&["u"], &["y"], vec![s.clone()]);
    let form = input_output_form(&m, &s).unwrap();
    assert_eq!(form.explicit, None);
    assert_eq!(form.jacobian_det, r.poly("cos(y)"));
    let cs = taylor_coefficients(&m, &s, &form, 2).unwrap();
    assert_equiv(&s, &cs[1].value, &r.rat("p1/cos(y0)"), "y'");
    assert_equiv(&s, &cs[2].value, &r.rat("p1^2*sin(y0)/cos(y0)^3"), "y''");
    assert_texts_read_back(&r, &s, &cs);
}

#[test]
fn three_inputs() {
    use VarKind::*;
    let r = Ring::new(&[
        ("p1", Param(0)),
        ("a", Input(0)),
        ("b", Input(1)),
        ("theta", Input(2)),
        ("y", Output(0)),
        ("cos(theta)", Cos(3)),
        ("sin(theta)", Sin(3)),
    ]);
    // y = a*sin(theta)/(p1 + b)
    let s = state_from(&r, "three", &["p1"], &["y*(p1 + b) - a*sin(theta)"], &[]);
    let m = model(&["a", "b", "theta"], &["y"], vec![s.clone()]);
    let form = input_output_form(&m, &s).unwrap();
    let cs = taylor_coefficients(&m, &s, &form, 2).unwrap();
    let indices: Vec<Vec<u32>> = cs.iter().map(|c| c.index.clone()).collect();
    assert_eq!(
        indices,
        vec![
            vec![0, 0, 0],
            vec![1, 0, 0],
            vec![0, 1, 0],
            vec![0, 0, 1],
            vec![2, 0, 0],
            vec![1, 1, 0],
            vec![1, 0, 1],
            vec![0, 2, 0],
            vec![0, 1, 1],
            vec![0, 0, 2],
        ]
    );
    let want = [
        ([1, 0, 0], "sin(theta0)/(p1 + b0)"),
        ([0, 1, 0], "-a0*sin(theta0)/(p1 + b0)^2"),
        ([0, 0, 1], "a0*cos(theta0)/(p1 + b0)"),
        ([2, 0, 0], "0"),
        ([1, 1, 0], "-sin(theta0)/(p1 + b0)^2"),
        ([1, 0, 1], "cos(theta0)/(p1 + b0)"),
        ([0, 2, 0], "2*a0*sin(theta0)/(p1 + b0)^3"),
        ([0, 1, 1], "-a0*cos(theta0)/(p1 + b0)^2"),
        ([0, 0, 2], "-a0*sin(theta0)/(p1 + b0)"),
    ];
    for (index, text) in want {
        let c = coefficient(&cs, 0, &index);
        assert_equiv(&s, &c.value, &r.rat(text), &format!("{index:?}"));
    }
    assert_texts_read_back(&r, &s, &cs);
    assert_eq!(min_order(1, 3, 1, 0), 0);
    assert_eq!(min_order(1, 3, 4, 0), 1);
    assert_eq!(min_order(1, 3, 5, 0), 2);
}

#[test]
fn two_outputs_coefficients() {
    let (r, s, m) = two_output_state();
    let form = input_output_form(&m, &s).unwrap();
    let cs = taylor_coefficients(&m, &s, &form, 1).unwrap();
    // Output-major: y1's three coefficients, then y2's.
    let keys: Vec<(usize, Vec<u32>)> = cs.iter().map(|c| (c.output, c.index.clone())).collect();
    assert_eq!(
        keys,
        vec![
            (0, vec![0, 0]),
            (0, vec![1, 0]),
            (0, vec![0, 1]),
            (1, vec![0, 0]),
            (1, vec![1, 0]),
            (1, vec![0, 1]),
        ]
    );
    assert_equiv(&s, &cs[1].value, &r.rat("a*b/(b + 1)"), "dy1/du1");
    assert_equiv(&s, &cs[2].value, &r.rat("1/(b + 1)"), "dy1/du2");
    assert_equiv(&s, &cs[4].value, &r.rat("a/(b + 1)"), "dy2/du1");
    assert_equiv(&s, &cs[5].value, &r.rat("-1/(b + 1)"), "dy2/du2");
    assert_texts_read_back(&r, &s, &cs);
    assert_eq!(min_order(2, 2, 2, 0), 0);
    assert_eq!(min_order(2, 2, 5, 0), 1);
}

#[test]
fn implicit_system_of_two_outputs() {
    use VarKind::*;
    // y1*y2 = u, y1 + y2 = p1: y1' y2 + y1 y2' = 1 and y1' + y2' = 0, so
    // y1' = 1/(y2 - y1) and y2' = -1/(y2 - y1).
    let r = Ring::new(&[
        ("p1", Param(0)),
        ("u", Input(0)),
        ("y1", Output(0)),
        ("y2", Output(1)),
    ]);
    let s = state_from(&r, "pair", &["p1"], &["y1*y2 - u", "y1 + y2 - p1"], &[]);
    let m = model(&["u"], &["y1", "y2"], vec![s.clone()]);
    let form = input_output_form(&m, &s).unwrap();
    assert_eq!(form.explicit, None);
    let cs = taylor_coefficients(&m, &s, &form, 1).unwrap();
    assert_equiv(&s, &cs[1].value, &r.rat("1/(y2 - y1)"), "y1'");
    assert_equiv(&s, &cs[3].value, &r.rat("-1/(y2 - y1)"), "y2'");
}

// ---------------------------------------------------------------------------
// Properties.

use contact_lint::analysis::form::derivation::{Derivation, Frac};
use proptest::prelude::*;

/// Ring (x, a, c, s) with c = cos(x), s = sin(x) and a constant a.
fn prop_ring() -> Ring {
    use VarKind::*;
    Ring::new(&[
        ("x", Input(0)),
        ("a", Param(0)),
        ("cos(x)", Cos(0)),
        ("sin(x)", Sin(0)),
    ])
}

fn small_poly() -> impl Strategy<Value = QPoly> {
    prop::collection::vec((-3i64..=3, 0u32..=2, 0u32..=1, 0u32..=2, 0u32..=2), 1..4).prop_map(
        |terms| {
            QPoly::from_terms(
                4,
                terms.into_iter().map(|(c, e0, e1, e2, e3)| {
                    (
                        contact_lint::algebra::Monomial(vec![e0, e1, e2, e3]),
                        num_rational::BigRational::from_integer(c.into()),
                    )
                }),
            )
        },
    )
}

fn small_ratfunc() -> impl Strategy<Value = RatFunc> {
    (small_poly(), small_poly())
        .prop_filter("non-zero denominator", |(_, d)| !d.is_zero())
        .prop_map(|(n, d)| RatFunc::new(n, d))
}

fn frac(r: &RatFunc) -> Frac {
    Frac::over(r.num().clone(), r.den())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn derivative_obeys_the_product_rule(a in small_ratfunc(), b in small_ratfunc()) {
        let trig = TrigPairs::new(vec![(2, 3, 0)]);
        let d = Derivation::partial(4, 0, &trig);
        let (fa, fb) = (frac(&a), frac(&b));
        let lhs = d.apply(&fa.mul(&fb)).to_ratfunc(&trig);
        let rhs = d.apply(&fa).mul(&fb).add(&fa.mul(&d.apply(&fb))).to_ratfunc(&trig);
        prop_assert!(trig.equiv(&lhs, &rhs));
        // The derivation agrees with RatFunc's quotient rule plus the chain
        // rule written out by hand.
        let chain = a.derivative(0)
            .sub(&a.derivative(2).mul(&RatFunc::var(4, 3)))
            .add(&a.derivative(3).mul(&RatFunc::var(4, 2)));
        prop_assert!(trig.equiv(&d.apply(&fa).to_ratfunc(&trig), &chain));
    }

    #[test]
    fn ratfunc_arithmetic_round_trips(a in small_ratfunc(), b in small_ratfunc()) {
        let exact = TrigPairs::default();
        prop_assert!(exact.equiv(&a.add(&b).sub(&b), &a));
        prop_assert!(exact.equiv(&a.mul(&b).add(&a.neg().mul(&b)), &RatFunc::zero(4)));
        if !b.is_zero() {
            prop_assert!(exact.equiv(&a.mul(&b).div(&b).unwrap(), &a));
            prop_assert!(exact.equiv(&a.div(&b).unwrap().mul(&b), &a));
        }
        prop_assert!(a.div(&RatFunc::zero(4)).is_none());
        // Printing and reading back.
        let ring = prop_ring();
        let names = ring.vars.iter().map(|v| v.name.clone()).collect::<Vec<_>>();
        prop_assert!(exact.equiv(&ring.rat(&a.display_with(&names)), &a));
    }

    #[test]
    fn trig_normal_form_is_canonical(p in small_poly(), q in small_poly()) {
        let trig = TrigPairs::new(vec![(2, 3, 0)]);
        let ring = prop_ring();
        let id = ring.poly("cos(x)^2 + sin(x)^2 - 1");
        // Adding a multiple of the identity does not change the form.
        let moved = p.add(&q.mul(&id));
        prop_assert_eq!(trig.normal_form(&moved), trig.normal_form(&p));
        prop_assert!(trig.normal_form(&p).degree_in(3) <= 1);
    }
}

// ---------------------------------------------------------------------------
// End to end: the example file through the parser and the lowering.

use contact_lint::algebra::Budget;
use contact_lint::analysis::form::taylor::taylor_table;

fn lowered_example(file: &str) -> Model {
    let path = format!("{}/examples/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path)
        .or_else(|_| std::fs::read_to_string(format!("/work/shared/examples/{file}")))
        .expect("example file");
    let parsed = contact_lint::syntax::parse(&text);
    assert!(parsed.errors.is_empty(), "{:?}", parsed.errors);
    let checked = contact_lint::model::check(&parsed.file);
    assert!(checked.model.skipped.is_empty(), "{:?}", checked.issues);
    checked.model
}

/// The reader over a lowered state's own ring.
fn ring_of(state: &StateModel) -> Ring {
    Ring {
        vars: state.vars.clone(),
    }
}

#[test]
fn peg_in_hole_file_gives_the_papers_coefficients() {
    let m = lowered_example("peg_in_hole.contact");
    assert_eq!(m.inputs, vec!["theta", "rx"]);
    let s1 = &m.states[0];
    let f1 = input_output_form(&m, s1).unwrap();
    let r1 = ring_of(s1);
    let g = &f1.explicit.as_ref().unwrap()[0];
    assert_equiv(
        s1,
        g,
        &r1.rat("(p5 - (p1*p3 + p2*p4)*cos(theta) - (p2*p3 - p1*p4)*sin(theta) - p1*rx)/p2"),
        "eq. 15",
    );
    let t1 = taylor_table(&m, s1, &f1, None, &Budget::unlimited()).unwrap();
    assert_eq!((t1.min_order, t1.order_used), (2, 2));
    assert_eq!(t1.coefficients.len(), 6);
    let a11 = &t1.coefficients[2];
    assert_eq!((a11.output.as_str(), &a11.index[..]), ("ry", &[0, 1][..]));
    assert_eq!(a11.value, "-p1/p2");
    assert_eq!(t1.coefficients[4].value, "0");

    let s2 = &m.states[1];
    let f2 = input_output_form(&m, s2).unwrap();
    let r2 = ring_of(s2);
    let cs = taylor_coefficients(&m, s2, &f2, 2).unwrap();
    assert_equiv(
        s2,
        &coefficient(&cs, 0, &[1, 1]).value,
        &r2.rat("(q1^2 + q2^2)/(q2*cos(theta0) + q1*sin(theta0))^2"),
        "b21",
    );
    assert!(coefficient(&cs, 0, &[0, 2]).value.is_zero());
    assert_texts_read_back(&r2, s2, &cs);
}

#[test]
fn spring_file_coefficients() {
    let m = lowered_example("spring_contact.contact");
    for s in &m.states {
        let form = input_output_form(&m, s).unwrap();
        let r = ring_of(s);
        let cs = taylor_coefficients(&m, s, &form, 2).unwrap();
        // f = k*(x - x0) (+ f0): f' = k, f'' = 0.
        assert_equiv(s, &cs[1].value, &r.rat("k"), "f'");
        assert!(cs[2].value.is_zero());
        assert_eq!(cs[1].text, "k");
    }
    let s = &m.states[1];
    let form = input_output_form(&m, s).unwrap();
    assert_eq!(render(&m, s, &form), vec!["f = -k*x0 + f0 + k*x"]);
}

#[test]
fn an_exhausted_budget_stops_the_gcds_of_the_io_form_and_the_coefficients() {
    // Both states need gcds: eq. 19's fraction, and every coefficient's
    // reduction. With the deadline already past, they stop with the limit
    // named instead of running on.
    use contact_lint::algebra::{Budget, Limit};
    use contact_lint::analysis::form::io_form::input_output_form_within;
    let spent = Budget::with_time(std::time::Duration::ZERO);
    let m = paper_model();
    let (_, s) = state2();
    match input_output_form_within(&m, &s, &spent) {
        Err(IoFormError::Exceeded(e)) => assert!(matches!(e.limit, Limit::Time(_)), "{e}"),
        other => panic!("expected the budget to stop the gcd, got {other:?}"),
    }
    let form = input_output_form(&m, &s).unwrap();
    let err =
        contact_lint::analysis::form::taylor::taylor_coefficients_within(&m, &s, &form, 2, &spent)
            .expect_err("the budget is spent");
    assert!(matches!(err.limit, Limit::Time(_)), "{err}");
    // With room, the same calls succeed.
    let room = Budget::with_time(std::time::Duration::from_secs(60));
    assert!(input_output_form_within(&m, &s, &room).is_ok());
}
