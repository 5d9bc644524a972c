//! Export of a state's identifiability ideal as a script for another
//! computer algebra system (Singular, Macaulay2): the same generators the
//! analysis solves (same generic point q, same random input point u* for
//! the denominators, same Rabinowitsch variables z_k), so users can check
//! the dimension and the number of solutions with a tool they trust.

use crate::algebra::{MonomialOrder, QPoly};
use crate::analysis::verdict::identifiability::decide;
use crate::model::{Model, StateModel};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportTarget {
    Singular,
    Macaulay2,
}

/// What the tool itself found for the exported ideal: its dimension (-1
/// for the unit ideal, as Singular prints it) and, when zero-dimensional,
/// the number of complex solutions with multiplicity (`vdim`; -1 otherwise).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IdealSummary {
    pub dim: i64,
    pub vdim: i64,
}

struct Exported {
    names: Vec<String>,
    generators: Vec<QPoly>,
    summary: IdealSummary,
    comment: Vec<String>,
}

fn build(
    model: &Model,
    state: &StateModel,
    options: &crate::analysis::Options,
) -> Result<Exported, String> {
    let d = decide(model, state, options);
    let Some(solved) = d.solved else {
        return Err(format!(
            "state {}: no identifiability ideal was built ({})",
            state.name,
            crate::analysis::present::note_text::joined(&d.notes, "; ")
        ));
    };
    let summary = IdealSummary {
        dim: solved.dim.map_or(-1, |x| x as i64),
        vdim: solved
            .quotient
            .as_ref()
            .map_or(if solved.dim.is_none() { 0 } else { -1 }, |q| {
                q.vdim() as i64
            }),
    };
    let sys = &solved.system;
    let names = ascii_names(&sys.names);
    let mut comment = vec![
        format!(
            "contact-lint: identifiability ideal of state {}",
            state.name
        ),
        format!(
            "seed {}; {}",
            options.seed,
            d.notes.last().map(ToString::to_string).unwrap_or_default()
        ),
    ];
    for (k, a) in sys.nonzero.iter().enumerate() {
        comment.push(format!(
            "z{} * ({}) - 1: {} != 0",
            k + 1,
            a.display_with(&names, &MonomialOrder::Grevlex),
            a.display_with(&names, &MonomialOrder::Grevlex)
        ));
    }
    for (orig, new) in sys.names.iter().zip(&names) {
        if orig != new {
            comment.push(format!("{new} stands for {orig}"));
        }
    }
    comment.push(format!(
        "contact-lint found: dimension {}, vdim {}, real solutions with the sign assumptions {}",
        summary.dim,
        summary.vdim,
        d.solutions.map_or("-".to_string(), |s| s.to_string())
    ));
    Ok(Exported {
        names,
        generators: sys.generators(),
        summary,
        comment,
    })
}

/// Names a variable may not take in either script: Singular's reserved
/// names (`reservedNameList()`), the global symbols Macaulay2 defines at
/// start-up, and the script's own `R`, `I`, `J`. Sorted; one per line.
const RESERVED: &str = include_str!("reserved_names.txt");

/// Whether `name` is taken by Singular, Macaulay2 or the script.
pub fn is_reserved(name: &str) -> bool {
    RESERVED
        .lines()
        .collect::<Vec<_>>()
        .binary_search(&name)
        .is_ok()
}

/// Variable names both systems accept: ASCII letters and digits, starting
/// with a letter, none of them reserved (`R` becomes `Rv`: a parameter
/// named like the ring would break the script), unique.
fn ascii_names(names: &[String]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for (i, n) in names.iter().enumerate() {
        let mut s: String = n
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { 'X' })
            .collect();
        // `cos(theta)` -> `cosXthetaX` reads badly: spell the trig forms.
        if let Some(inner) = n.strip_prefix("cos(").and_then(|r| r.strip_suffix(')')) {
            s = format!("cos{}", sanitize(inner));
        } else if let Some(inner) = n.strip_prefix("sin(").and_then(|r| r.strip_suffix(')')) {
            s = format!("sin{}", sanitize(inner));
        }
        if !s.starts_with(|c: char| c.is_ascii_alphabetic()) || s.chars().all(|c| c == 'X') {
            s = format!("v{i}{s}");
        }
        while out.contains(&s) || is_reserved(&s) {
            s.push('v');
        }
        out.push(s);
    }
    out
}

fn sanitize(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { 'X' })
        .collect()
}

/// A script that rebuilds the identifiability ideal of `state` at the same
/// generic point the analysis uses and prints its dimension and number of
/// solutions.
pub fn export(
    model: &Model,
    state: &StateModel,
    target: ExportTarget,
    options: &crate::analysis::Options,
) -> Result<String, String> {
    let e = build(model, state, options)?;
    let gens: Vec<String> = e
        .generators
        .iter()
        .map(|g| g.display_with(&e.names, &MonomialOrder::Grevlex))
        .collect();
    let mut s = String::new();
    match target {
        ExportTarget::Singular => {
            for c in &e.comment {
                s.push_str(&format!("// {c}\n"));
            }
            s.push_str(&format!("ring R = 0, ({}), dp;\n", e.names.join(", ")));
            s.push_str(&format!("ideal I = {};\n", gens.join(",\n  ")));
            s.push_str("option(redSB);\nideal J = std(I);\ndim(J);\nvdim(J);\n");
        }
        ExportTarget::Macaulay2 => {
            for c in &e.comment {
                s.push_str(&format!("-- {c}\n"));
            }
            s.push_str(&format!(
                "R = QQ[{}, MonomialOrder => GRevLex];\n",
                e.names.join(", ")
            ));
            s.push_str(&format!("I = ideal({});\n", gens.join(",\n  ")));
            s.push_str("J = gb I;\nprint dim I;\nprint(if dim I == 0 then degree I else -1);\n");
        }
    }
    Ok(s)
}

/// The dimension and vdim the tool found for the exported ideal.
pub fn ideal_summary(
    model: &Model,
    state: &StateModel,
    options: &crate::analysis::Options,
) -> Result<IdealSummary, String> {
    build(model, state, options).map(|e| e.summary)
}
