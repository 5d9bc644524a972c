//! Polynomials and rational functions of a state's ring as `.contact`
//! expressions, grouped the way the paper writes them: terms collected by
//! their monomial in the non-parameter variables (inputs, outputs, trig of
//! them), with a parenthesised parameter polynomial in front, e.g.
//! `p5 - p1*rx - (p1*p3 + p2*p4)*cos(theta)`. Every text parses back to
//! the same value (unary minus binds tighter than `*` and `/`).

use crate::algebra::monomial::{Monomial, MonomialOrder};
use crate::algebra::poly::QPoly;
use crate::algebra::ratfunc::{try_div, RatFunc};
use crate::model::{Model, StateModel, VarKind};
use num_traits::{One, Signed};
use std::collections::BTreeMap;

/// Names and the parameter mask of a ring, for printing.
#[derive(Clone, Debug)]
pub struct Names {
    pub names: Vec<String>,
    /// Variables printed inside the parameter coefficients: the parameters
    /// and cos/sin of parameters.
    pub is_param: Vec<bool>,
}

impl Names {
    /// The state's own names: `theta`, `cos(theta)`, `ry`.
    pub fn plain(model: &Model, state: &StateModel) -> Self {
        Self::build(model, state, false)
    }

    /// Names at the expansion point: `theta0`, `cos(theta0)`, and `ry0` for
    /// the value of an output (implicit forms), or another name where that
    /// one is taken in the file (`Model::point_name`).
    pub fn at_point(model: &Model, state: &StateModel) -> Self {
        Self::build(model, state, true)
    }

    fn build(model: &Model, state: &StateModel, at_point: bool) -> Self {
        fn base(model: &Model, state: &StateModel, v: usize, at_point: bool) -> String {
            let var = &state.vars[v];
            let sensor = |n: &String| {
                if at_point {
                    model.point_name(n)
                } else {
                    n.clone()
                }
            };
            match var.kind {
                VarKind::Param(i) => state
                    .params
                    .get(i)
                    .map_or_else(|| var.name.clone(), |p| p.name.clone()),
                VarKind::Input(i) => sensor(model.inputs.get(i).unwrap_or(&var.name)),
                VarKind::Output(i) => sensor(model.outputs.get(i).unwrap_or(&var.name)),
                VarKind::Cos(x) => format!("cos({})", base(model, state, x, at_point)),
                VarKind::Sin(x) => format!("sin({})", base(model, state, x, at_point)),
                VarKind::Angle { .. } => sensor(&var.name),
            }
        }
        let names = (0..state.vars.len())
            .map(|v| base(model, state, v, at_point))
            .collect();
        let is_param = state
            .vars
            .iter()
            .map(|var| match var.kind {
                VarKind::Param(_) => true,
                VarKind::Cos(x) | VarKind::Sin(x) => {
                    matches!(state.vars[x].kind, VarKind::Param(_))
                }
                _ => false,
            })
            .collect();
        Names { names, is_param }
    }
}

/// One summand of a sum: its sign and its text without the sign.
struct Summand {
    negative: bool,
    text: String,
}

fn join(summands: &[Summand]) -> String {
    if summands.is_empty() {
        return "0".into();
    }
    let mut s = String::new();
    for (k, t) in summands.iter().enumerate() {
        if k == 0 {
            if t.negative {
                s.push('-');
            }
        } else {
            s.push_str(if t.negative { " - " } else { " + " });
        }
        s.push_str(&t.text);
    }
    s
}

fn monomial_text(m: &Monomial, names: &[String]) -> Vec<String> {
    m.0.iter()
        .enumerate()
        .filter(|(_, &e)| e > 0)
        .map(|(v, &e)| {
            if e == 1 {
                names[v].clone()
            } else {
                format!("{}^{}", names[v], e)
            }
        })
        .collect()
}

fn summands(p: &QPoly, names: &Names) -> Vec<Summand> {
    let n = p.nvars();
    // Group by the non-parameter part of each monomial.
    let mut groups: BTreeMap<Monomial, Vec<(Monomial, num_rational::BigRational)>> =
        BTreeMap::new();
    for (m, c) in p.terms() {
        let mut outer = vec![0u32; n];
        let mut inner = vec![0u32; n];
        for (v, &e) in m.0.iter().enumerate() {
            if names.is_param[v] {
                inner[v] = e;
            } else {
                outer[v] = e;
            }
        }
        groups
            .entry(Monomial(outer))
            .or_default()
            .push((Monomial(inner), c.clone()));
    }
    let mut keys: Vec<Monomial> = groups.keys().cloned().collect();
    // Constant group first, then by degree, earlier variables first.
    keys.sort_by(|a, b| a.degree().cmp(&b.degree()).then_with(|| b.0.cmp(&a.0)));
    let mut out = Vec::new();
    for key in keys {
        let coef = QPoly::from_terms(n, groups.remove(&key).unwrap_or_default());
        let outer = monomial_text(&key, &names.names);
        let terms = coef.sorted_terms(&MonomialOrder::Grevlex);
        if key.is_one() || terms.len() == 1 {
            for (m, c) in terms {
                let mut factors = Vec::new();
                let mag = c.abs();
                if !mag.is_one() || (m.is_one() && key.is_one()) {
                    factors.push(mag.to_string());
                }
                factors.extend(monomial_text(&m, &names.names));
                factors.extend(outer.iter().cloned());
                out.push(Summand {
                    negative: c.is_negative(),
                    text: factors.join("*"),
                });
            }
        } else {
            let negative = terms[0].1.is_negative();
            let inner = if negative { coef.neg() } else { coef };
            let inner_text = join(&summands(&inner, names));
            out.push(Summand {
                negative,
                text: format!("({inner_text})*{}", outer.join("*")),
            });
        }
    }
    out
}

/// A polynomial as a grouped `.contact` expression.
pub fn poly_text(p: &QPoly, names: &Names) -> String {
    join(&summands(p, names))
}

/// Whether a polynomial's text is a single atom-like product (no sum, no
/// sign), so that it needs no parentheses after `/` when it is one factor.
fn is_single_var(p: &QPoly) -> bool {
    p.len() == 1 && {
        let (m, c) = &p.terms()[0];
        c.is_one() && m.degree() == 1
    }
}

/// Splits `den` into powers of the `hints` (tried in order) and whatever
/// is left; a single-term rest is split into its variables.
fn factor_with_hints(den: &QPoly, hints: &[QPoly]) -> Vec<(QPoly, u32)> {
    let n = den.nvars();
    let mut rest = den.clone();
    let mut out: Vec<(QPoly, u32)> = Vec::new();
    for h in hints {
        let h = &h.primitive();
        if h.is_constant() || out.iter().any(|(f, _)| f == h) {
            continue;
        }
        let mut k = 0;
        while let Some(q) = try_div(&rest, h) {
            rest = q;
            k += 1;
        }
        if k > 0 {
            out.push((h.clone(), k));
        }
    }
    if rest.len() == 1 {
        let (m, _) = &rest.terms()[0];
        for (v, &e) in m.0.iter().enumerate() {
            if e > 0 {
                out.push((QPoly::q_var(n, v), e));
            }
        }
    } else if !rest.is_constant() {
        out.push((rest, 1));
    }
    out
}

/// A rational function as a `.contact` expression, its denominator written
/// as a product of powers of the `hints` where they divide it.
pub fn ratfunc_text(r: &RatFunc, names: &Names, hints: &[QPoly]) -> String {
    let num_summands = summands(r.num(), names);
    let num = join(&num_summands);
    if r.den().is_constant() {
        // A primitive denominator is 1.
        let c = r.den().terms().first().map(|(_, c)| c.clone());
        return match c {
            Some(c) if !c.is_one() => format!("({num})/{c}"),
            _ => num,
        };
    }
    let num = if num_summands.len() > 1 {
        format!("({num})")
    } else {
        num
    };
    let factors = factor_with_hints(r.den(), hints);
    // Any leftover constant of the factorisation (±1 for primitive inputs).
    let product = factors
        .iter()
        .fold(QPoly::from_i64(r.den().nvars(), 1), |acc, (f, k)| {
            acc.mul(&f.pow(*k))
        });
    let scale = try_div(r.den(), &product)
        .and_then(|q| q.terms().first().map(|(_, c)| c.clone()))
        .unwrap_or_else(One::one);
    let mut parts: Vec<String> = factors
        .iter()
        .map(|(f, k)| {
            let t = poly_text(f, names);
            let t = if is_single_var(f) {
                t
            } else {
                format!("({t})")
            };
            if *k == 1 {
                t
            } else {
                format!("{t}^{k}")
            }
        })
        .collect();
    if !scale.is_one() {
        parts.insert(0, format!("({scale})"));
    }
    if parts.len() == 1 {
        format!("{num}/{}", parts[0])
    } else {
        format!("{num}/({})", parts.join("*"))
    }
}
