//! The wording of the typed explanations (`analysis::StateExplanation`,
//! `analysis::PairExplanation`) in the paper's style, as pieces of text and
//! code, so that Markdown, HTML, the hover and the terminal all say the
//! same (each renders a code piece its own way).

use crate::analysis::{
    CoefficientRef, DerivationStep, Given, PairExplanation, StateExplanation, WitnessReason,
};

/// A piece of an explanation line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Piece {
    Text(String),
    /// A formula or a name, in the `.contact` syntax.
    Code(String),
}

fn text(s: impl Into<String>) -> Piece {
    Piece::Text(s.into())
}

fn code(s: impl Into<String>) -> Piece {
    Piece::Code(s.into())
}

/// The paper's name of a coefficient: `a_11` for α = (0, 1) of two inputs
/// (a_nk, n = |α|, k = α_2), `a_3` for one input, `a_[1,0,2]` otherwise;
/// the output is named when there are several.
pub fn coefficient_label(c: &CoefficientRef, outputs: usize) -> String {
    let n: u32 = c.index.iter().sum();
    let base = match c.index.as_slice() {
        [_, k] => format!("a_{n}{k}"),
        [_] => format!("a_{n}"),
        _ => {
            let parts: Vec<String> = c.index.iter().map(u32::to_string).collect();
            format!("a_[{}]", parts.join(","))
        }
    };
    if outputs > 1 {
        format!("{base}({})", c.output)
    } else {
        base
    }
}

/// `2 values`, `1 value`.
fn values(n: Option<u64>) -> String {
    match n {
        Some(1) => "1 value".into(),
        Some(n) => format!("{n} values"),
        None => "finitely many values".into(),
    }
}

/// One line per step: `a_11 = -p1/p2` with `p1^2 + p2^2 - 1 = 0` fix `p1`
/// (2 values), `p2` (2 values). `counts` gives each parameter's number of
/// values as the verdict states it.
pub fn state_lines(
    e: &StateExplanation,
    counts: &[(String, Option<u64>)],
    outputs: usize,
) -> Vec<Vec<Piece>> {
    let mut lines: Vec<Vec<Piece>> = e
        .steps
        .iter()
        .enumerate()
        .map(|(i, s)| step_line(i, s, counts, outputs))
        .collect();
    if !e.undetermined.is_empty() {
        let mut line = vec![text("left free by every equation: ")];
        line.extend(names(&e.undetermined));
        lines.push(line);
    }
    lines
}

fn names(list: &[String]) -> Vec<Piece> {
    let mut out = Vec::new();
    for (i, n) in list.iter().enumerate() {
        if i > 0 {
            out.push(text(", "));
        }
        out.push(code(n.clone()));
    }
    out
}

fn step_line(
    i: usize,
    s: &DerivationStep,
    counts: &[(String, Option<u64>)],
    outputs: usize,
) -> Vec<Piece> {
    let mut line = vec![text(if i == 0 { "" } else { "then " })];
    for (j, g) in s.given.iter().enumerate() {
        let sep = match (j, g) {
            (0, Given::Constraint(_)) => "with ",
            (0, _) => "",
            (_, Given::Constraint(_)) => " with ",
            _ => " and ",
        };
        if !sep.is_empty() {
            line.push(text(sep));
        }
        match g {
            Given::Coefficient(c) => line.push(code(format!(
                "{} = {}",
                coefficient_label(c, outputs),
                c.value
            ))),
            Given::Constraint(h) => line.push(code(h.clone())),
        }
    }
    if s.determined.is_empty() {
        line.push(text(" narrow the values down to the solutions counted"));
        return line;
    }
    line.push(text(if s.given.len() == 1 {
        " gives "
    } else {
        " give "
    }));
    for (j, p) in s.determined.iter().enumerate() {
        if j > 0 {
            line.push(text(", "));
        }
        line.push(code(p.clone()));
        let n = counts.iter().find(|(q, _)| q == p).and_then(|(_, n)| *n);
        line.push(text(format!(" ({})", values(n))));
    }
    line
}

/// The derivation of a pair's witness: `a21 = b21` reads `0 = ...`; with
/// `q1^2 + q2^2 - 1 = 0` it would need `1 = 0`.
pub fn pair_line(e: &PairExplanation) -> Vec<Piece> {
    let mut line = Vec::new();
    let (Some((fixed, lhs)), Some((unknown, rhs))) = (&e.fixed, &e.unknown) else {
        line.push(text("witness: "));
        line.push(text(e.witness.clone()));
        return line;
    };
    line.push(code(e.witness.clone()));
    line.push(text(" reads "));
    line.push(code(format!("{lhs} = {rhs}")));
    match &e.reason {
        WitnessReason::Contradiction {
            state,
            constraints,
            equation,
            reduced,
        } => {
            line.push(text(format!(", so the parameters of {state} would need ")));
            line.push(code(format!("{equation} = 0")));
            with_constraints(&mut line, constraints);
            line.push(text(", which reduces to "));
            line.push(code(format!("{reduced} = 0")));
            line.push(text(": it cannot hold"));
        }
        WitnessReason::Forces {
            state,
            constraints,
            equation,
            reduced,
        } => {
            line.push(text(format!(", so the parameters of {state} would need ")));
            line.push(code(format!("{equation} = 0")));
            with_constraints(&mut line, constraints);
            if reduced != equation {
                line.push(text(", which reduces to "));
                line.push(code(format!("{reduced} = 0")));
            }
            line.push(text(format!(
                ", no identity of {state}'s constraints: it fails at a generic point of {state}"
            )));
        }
        WitnessReason::NoRealSolution | WitnessReason::Known => {
            line.push(text(format!(
                ": at a generic point of {fixed}, no real parameters of {unknown} satisfy it (solved exactly)"
            )));
        }
    }
    line
}

fn with_constraints(line: &mut Vec<Piece>, constraints: &[String]) {
    for (i, c) in constraints.iter().enumerate() {
        line.push(text(if i == 0 { " with " } else { " and " }));
        line.push(code(c.clone()));
    }
}

/// The pieces as Markdown (code in backticks).
pub fn markdown(pieces: &[Piece]) -> String {
    pieces
        .iter()
        .map(|p| match p {
            Piece::Text(t) => super::escape::markdown(t),
            Piece::Code(c) => format!("`{}`", c.replace('`', "'")),
        })
        .collect()
}

/// The pieces as plain text for a terminal (code in backticks too).
pub fn plain(pieces: &[Piece]) -> String {
    pieces
        .iter()
        .map(|p| match p {
            Piece::Text(t) => t.clone(),
            Piece::Code(c) => format!("`{c}`"),
        })
        .collect()
}
