//! A cheap and sound test that runs before a pair's full analysis: two
//! states whose explicit outputs have, for some monomial in the inputs,
//! parameter-free coefficients that differ (`f = k*x + 1` beside
//! `f = k*x + 2`) are distinguishable — no parameter values of either give
//! the other's output, so neither direction needs a Gröbner basis. A file
//! of many such states costs one comparison per pair instead of two
//! analyses.
//!
//! Sound because the input side is in normal form (no `sin(u)^2`), where
//! the monomials in the inputs and their cos/sin are linearly independent
//! functions: equal outputs need equal coefficients. It applies only to
//! states without parameter constraints and assumptions and with one
//! sensor equation per output, whose region is all of parameter space (so
//! never empty); anything else goes to the full analysis.

use crate::algebra::Budget;
use crate::analysis::note::Note;
use crate::analysis::system::identity::explicit_outputs;
use crate::model::{Model, StateModel, VarKind};
use num_rational::BigRational;
use num_traits::Zero;
use std::collections::{BTreeMap, HashMap};
use {crate::analysis::Options, crate::analysis::PairReport, crate::analysis::PairVerdict};

/// One input-side factor: (0 = u_j, 1 = cos(u_j), 2 = sin(u_j), j, exponent).
type Factor = (u8, usize, u32);

/// The coefficients of a state's outputs by monomial in the inputs:
/// `Some(c)` a constant, `None` one that depends on the parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Fingerprint {
    coefficients: BTreeMap<(usize, Vec<Factor>), Option<BigRational>>,
    /// A printable name of each input-side factor.
    names: BTreeMap<(u8, usize), String>,
}

/// The fingerprint of `state`, or `None` where the test does not apply.
pub fn fingerprint(model: &Model, state: &StateModel, budget: &Budget) -> Option<Fingerprint> {
    use crate::model::EquationKind;
    let kinds = |k: EquationKind| state.equations.iter().filter(|e| e.kind == k).count();
    // One sensor equation per output: an extra one would restrict the
    // region (even to nothing) beyond what the explicit form says.
    if !state.assumptions.is_empty()
        || kinds(EquationKind::Param) > 0
        || kinds(EquationKind::Sensor) != model.outputs.len()
    {
        return None;
    }
    let outputs = explicit_outputs(model, state, budget).ok()??;
    let mut fp = Fingerprint::default();
    for (k, (num, den)) in outputs.iter().enumerate() {
        if !den.is_constant() {
            return None;
        }
        let d = den.constant_term()?.clone();
        for (m, c) in num.terms() {
            let mut key = Vec::new();
            let mut constant = true;
            for (v, &e) in m.0.iter().enumerate() {
                if e == 0 {
                    continue;
                }
                if state.is_param_side(v) {
                    constant = false;
                } else if state.is_input_side(v) {
                    let (side, j) = match state.vars[v].kind {
                        VarKind::Input(j) => (0, j),
                        VarKind::Cos(x) => (1, input_of(state, x)?),
                        VarKind::Sin(x) if e < 2 => (2, input_of(state, x)?),
                        // Not in normal form: the monomials would not be
                        // independent functions.
                        _ => return None,
                    };
                    fp.names.insert((side, j), state.vars[v].name.clone());
                    key.push((side, j, e));
                } else {
                    return None;
                }
            }
            key.sort_unstable();
            let slot = fp
                .coefficients
                .entry((k, key))
                .or_insert(Some(BigRational::zero()));
            *slot = match (slot.take(), constant) {
                (Some(acc), true) => Some(acc + c / &d),
                _ => None,
            };
        }
    }
    Some(fp)
}

fn input_of(state: &StateModel, x: usize) -> Option<usize> {
    match state.vars.get(x)?.kind {
        VarKind::Input(j) => Some(j),
        _ => None,
    }
}

/// The first input monomial whose coefficients are constants that differ,
/// described, or `None`.
pub fn differ(model: &Model, a: &Fingerprint, b: &Fingerprint) -> Option<String> {
    let zero = Some(BigRational::zero());
    let keys = a.coefficients.keys().chain(b.coefficients.keys());
    for key in keys {
        let ca = a.coefficients.get(key).unwrap_or(&zero);
        let cb = b.coefficients.get(key).unwrap_or(&zero);
        if let (Some(x), Some(y)) = (ca, cb) {
            if x != y {
                let (k, factors) = key;
                let monomial = if factors.is_empty() {
                    "the constant term".to_string()
                } else {
                    let names = factors.iter().map(|&(side, j, e)| {
                        let name = a.names.get(&(side, j)).or_else(|| b.names.get(&(side, j)));
                        let name = name.cloned().unwrap_or_default();
                        if e == 1 {
                            name
                        } else {
                            format!("{name}^{e}")
                        }
                    });
                    format!("the coefficient of {}", names.collect::<Vec<_>>().join("*"))
                };
                let output = model.outputs.get(*k).map_or("?", |o| o.as_str());
                return Some(format!("{monomial} in {output} is {x} in one state and {y} in the other, whatever the parameters"));
            }
        }
    }
    None
}

/// The fingerprint of every state of a file, by name (computed once, used
/// by each of its n(n-1)/2 pairs).
pub struct Prints(HashMap<String, Option<Fingerprint>>);

impl Prints {
    pub fn of(model: &Model, budget: &Budget) -> Prints {
        let budget = budget.restart_task();
        Prints(
            model
                .states
                .iter()
                .map(|s| (s.name.clone(), fingerprint(model, s, &budget)))
                .collect(),
        )
    }
}

/// The pair's report when the test decides it.
pub fn pair_report(
    model: &Model,
    a: &StateModel,
    b: &StateModel,
    options: &Options,
) -> Option<PairReport> {
    let budget = crate::analysis::fresh_budget(&options.budget);
    let (fa, fb) = (
        fingerprint(model, a, &budget)?,
        fingerprint(model, b, &budget)?,
    );
    decided(model, a, b, &fa, &fb)
}

fn decided(
    model: &Model,
    a: &StateModel,
    b: &StateModel,
    fa: &Fingerprint,
    fb: &Fingerprint,
) -> Option<PairReport> {
    let why = differ(model, fa, fb)?;
    Some(PairReport {
        order_limits: Vec::new(),
        states: [a.name.clone(), b.name.clone()],
        verdict: PairVerdict::Distinguishable,
        witness: Some(why.clone()),
        exact: true,
        generic_point_verified: None,
        notes: vec![Note::text(format!(
            "{} and {} cannot reproduce each other for any parameter values: {why}",
            a.name, b.name
        ))],
        internal_error: None,
        explanation: Some(crate::analysis::report::PairExplanation {
            witness: why.clone(),
            fixed: None,
            unknown: None,
            reason: crate::analysis::report::WitnessReason::Known,
        }),
        correspondence: None,
        derived_from: None,
    })
}

/// `pair_report` with the file's fingerprints computed before.
pub fn pair_report_with(
    prints: &Prints,
    model: &Model,
    a: &StateModel,
    b: &StateModel,
) -> Option<PairReport> {
    let print = |s: &StateModel| prints.0.get(&s.name).and_then(|f| f.as_ref());
    decided(model, a, b, print(a)?, print(b)?)
}
