//! What a study finds: plain data, rendered only at the edge (`cli::study`).

use crate::analysis::cache::CacheStats;
use crate::analysis::{Identifiability, PairReport, PairVerdict, StateReport};

/// One state's verdict in one changed model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateCell {
    pub name: String,
    /// `None` when the changed model could not be analysed for this state
    /// (then `reason` says why).
    pub class: Option<Identifiability>,
    /// |S(q)| where finite and known.
    pub solutions: Option<u64>,
    /// Why it is inconclusive (the limit) or not analysed.
    pub reason: Option<String>,
    /// The sign assumption the analysis checked to make it global.
    pub suggestion: Option<String>,
}

/// One pair's verdict in one changed model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PairCell {
    pub states: [String; 2],
    /// `None` when one of the states could not be analysed.
    pub verdict: Option<PairVerdict>,
    /// The coefficient that cannot match, or the reproducing map.
    pub witness: Option<String>,
    pub reason: Option<String>,
}

impl StateCell {
    pub fn of(r: &StateReport) -> StateCell {
        StateCell {
            name: r.name.clone(),
            class: Some(r.identifiability),
            solutions: r.solutions,
            reason: (r.identifiability == Identifiability::Inconclusive)
                .then(|| reason(&r.notes, r.internal_error.as_deref())),
            suggestion: r.suggestion.as_ref().map(|s| s.text()),
        }
    }
    pub fn not_analysed(name: &str, why: String) -> StateCell {
        StateCell {
            name: name.to_string(),
            class: None,
            solutions: None,
            reason: Some(why),
            suggestion: None,
        }
    }
    /// A verdict that is not inconclusive (and was reached).
    pub fn definite(&self) -> Option<Identifiability> {
        self.class.filter(|c| *c != Identifiability::Inconclusive)
    }
}

impl PairCell {
    pub fn of(r: &PairReport) -> PairCell {
        PairCell {
            states: r.states.clone(),
            verdict: Some(r.verdict.clone()),
            witness: r.witness.clone(),
            reason: (r.verdict == PairVerdict::Inconclusive)
                .then(|| reason(&r.notes, r.internal_error.as_deref())),
        }
    }
    pub fn not_analysed(states: [String; 2], why: String) -> PairCell {
        PairCell {
            states,
            verdict: None,
            witness: None,
            reason: Some(why),
        }
    }
    pub fn definite(&self) -> Option<&PairVerdict> {
        self.verdict
            .as_ref()
            .filter(|v| **v != PairVerdict::Inconclusive)
    }
}

/// Why a verdict is inconclusive: the notes that name a limit, else all.
fn reason(notes: &[crate::analysis::Note], internal: Option<&str>) -> String {
    if let Some(e) = internal {
        return format!("internal error: {e}");
    }
    let limited: Vec<crate::analysis::Note> = notes
        .iter()
        .filter(|n| n.limit().is_some())
        .cloned()
        .collect();
    let notes = if limited.is_empty() {
        notes
    } else {
        &limited[..]
    };
    crate::analysis::present::note_text::joined(notes, "; ")
}

/// The verdicts of one changed model: every state and every pair.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Verdicts {
    pub states: Vec<StateCell>,
    pub pairs: Vec<PairCell>,
}

impl Verdicts {
    pub fn state(&self, name: &str) -> Option<&StateCell> {
        self.states.iter().find(|s| s.name == name)
    }
    pub fn pair(&self, a: &str, b: &str) -> Option<&PairCell> {
        self.pairs.iter().find(|p| {
            (p.states[0] == a && p.states[1] == b) || (p.states[0] == b && p.states[1] == a)
        })
    }
    /// Every state global and every pair distinguishable, all definite.
    pub fn ideal(&self) -> bool {
        !self.states.is_empty()
            && self
                .states
                .iter()
                .all(|s| s.class == Some(Identifiability::Global))
            && self
                .pairs
                .iter()
                .all(|p| p.verdict == Some(PairVerdict::Distinguishable))
    }
}

/// What became of one changed model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    Analysed(Verdicts),
    /// The split is not admissible: an output is not determined (the
    /// `output-not-determined` rule's message).
    NotAdmissible(String),
    /// The changed model has another error (e.g. an angle output used
    /// algebraically): nothing analysed, the diagnostic's message given.
    Skipped(String),
}

impl Outcome {
    pub fn verdicts(&self) -> Option<&Verdicts> {
        match self {
            Outcome::Analysed(v) => Some(v),
            _ => None,
        }
    }
}

/// One split of the sensors into inputs and outputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Split {
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    /// The file's own split.
    pub own: bool,
    /// Sensors whose role differs from the file's.
    pub changes: usize,
    pub outcome: Outcome,
}

/// `contact-lint study roles`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RolesStudy {
    pub sensors: Vec<String>,
    /// The splits, those that make every state global and every pair
    /// distinguishable first, then the other analysed ones, then the rest;
    /// in enumeration order within each group.
    pub splits: Vec<Split>,
    pub cache: CacheStats,
}

impl RolesStudy {
    pub fn own(&self) -> Option<&Split> {
        self.splits.iter().find(|s| s.own)
    }
}

/// One choice of inputs that vary (the others held constant).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Excitation {
    pub varied: Vec<String>,
    pub held: Vec<String>,
    pub outcome: Outcome,
}

/// Per state: the minimal sets of varied inputs that keep its class.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateNeeds {
    pub state: String,
    /// The class with every input varied.
    pub class: Option<Identifiability>,
    pub minimal: Vec<Vec<String>>,
    /// Sets whose verdict was not reached (inconclusive or not analysed):
    /// a minimal set may hide among them.
    pub undecided: Vec<Vec<String>>,
}

/// Per pair: the minimal sets of varied inputs that keep it
/// distinguishable, each with the coefficient that shows it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PairNeeds {
    pub states: [String; 2],
    pub verdict: Option<PairVerdict>,
    pub minimal: Vec<(Vec<String>, Option<String>)>,
    pub undecided: Vec<Vec<String>>,
}

/// `contact-lint study excitation`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExcitationStudy {
    pub inputs: Vec<String>,
    /// Every non-empty set of varied inputs, all of them first.
    pub cells: Vec<Excitation>,
    pub states: Vec<StateNeeds>,
    pub pairs: Vec<PairNeeds>,
    pub cache: CacheStats,
}

/// Per state that is not global: the minimal sets of parameters whose
/// calibrated values make it global.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Calibration {
    pub state: String,
    pub class: Option<Identifiability>,
    /// The sign assumption `analyze` offers, checked there.
    pub suggestion: Option<String>,
    pub minimal: Vec<Vec<String>>,
    /// Sets whose verdict was not reached.
    pub undecided: Vec<Vec<String>>,
    /// Why nothing was tried (inconclusive, or too many parameters).
    pub reason: Option<String>,
}

/// Per pair that is not distinguishable: the splits that separate it,
/// fewest role changes first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Separation {
    pub states: [String; 2],
    pub verdict: Option<PairVerdict>,
    /// Indices into the roles study's `splits`.
    pub splits: Vec<usize>,
}

/// `contact-lint study calibration`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CalibrationStudy {
    pub states: Vec<Calibration>,
    pub pairs: Vec<Separation>,
    pub roles: RolesStudy,
    pub cache: CacheStats,
}
