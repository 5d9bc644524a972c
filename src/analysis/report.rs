//! What the analysis reports: plain data, no spans beyond those of the
//! model, no LSP or terminal types.

pub use crate::analysis::note::{Image, Note, OrderLimit};

/// A finding shown as an expression (an identifiable combination, a
/// symmetry), with the names of the parameters it involves.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Expression {
    pub text: String,
    pub params: Vec<String>,
}

impl Expression {
    pub fn involves(&self, name: &str) -> bool {
        self.params.iter().any(|p| p == name)
    }
}

impl std::fmt::Display for Expression {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

/// A verdict class (SPEC §3, §5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Identifiability {
    Global,
    Local,
    Unidentifiable,
    Inconsistent,
    Inconclusive,
}

impl Identifiability {
    pub fn as_str(self) -> &'static str {
        match self {
            Identifiability::Global => "global",
            Identifiability::Local => "local",
            Identifiability::Unidentifiable => "unidentifiable",
            Identifiability::Inconsistent => "inconsistent",
            Identifiability::Inconclusive => "inconclusive",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamReport {
    pub name: String,
    pub identifiability: Identifiability,
    /// Number of values over S(q); `None` when infinite or unknown.
    pub values: Option<u64>,
    /// How this parameter maps in each non-trivial solution, e.g. `-p1`.
    pub images: Vec<Image>,
}

/// One Taylor coefficient `∂^|α| y / ∂u^α` at `u0`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TaylorCoefficient {
    pub output: String,
    /// The multi-index α, one entry per input.
    pub index: Vec<u32>,
    /// The coefficient in the language's own expression syntax.
    pub value: String,
    /// Whether this coefficient's equation is needed for the verdict (see
    /// `verdict::taylor_table::decisive_subset`): for a finite count, the
    /// decisive ones with H give the same real solutions as the whole
    /// table and none of them can be left out; otherwise the coefficients
    /// that depend on the parameters. An order-limited verdict marks
    /// every coefficient of the orders it used.
    pub decisive: bool,
}

#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct TaylorTable {
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    /// The minimum order from the paper's eq. (11) and (14).
    pub min_order: u32,
    /// The order at which the coefficient equations give the verdict.
    pub order_used: u32,
    pub coefficients: Vec<TaylorCoefficient>,
}

/// The input-output form of one output, `y = G(p, u)` (explicit) or the
/// implicit equation when the output enters non-linearly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputForm {
    pub output: String,
    /// E.g. `ry = (p5 - p1*rx - ...)/p2`.
    pub text: String,
    pub explicit: bool,
}

/// Sign assumptions that were checked, together, to make the state global.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SuggestedAssumption {
    /// The lines to add, e.g. `assume p1 > 0` (several when one sign is
    /// not enough: `assume u1 > 0` and `assume R > 0`).
    pub assumptions: Vec<String>,
    /// The parameters it makes global.
    pub fixes: Vec<String>,
}

impl SuggestedAssumption {
    /// The lines as one text: `assume u1 > 0; assume R > 0`.
    pub fn text(&self) -> String {
        self.assumptions.join("; ")
    }
}

/// A coefficient equation named in an explanation: `a_11 = -p1/p2`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CoefficientRef {
    pub output: String,
    pub index: Vec<u32>,
    /// The coefficient in the language's expression syntax (as in the table).
    pub value: String,
}

/// An equation a step of a derivation takes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Given {
    /// The equation a_α(p) = a_α(q) of a decisive coefficient.
    Coefficient(CoefficientRef),
    /// A constraint on the parameters only (H), e.g. `p1^2 + p2^2 - 1 = 0`.
    Constraint(String),
}

/// One step of the paper's argument for a state: the equations it takes,
/// and the parameters that these with every earlier step's fix to finitely
/// many values (empty when they only fix a combination, as `a_11 = -p1/p2`
/// fixes `p1/p2`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DerivationStep {
    pub given: Vec<Given>,
    pub determined: Vec<String>,
}

/// How the decisive coefficient equations determine a state's parameters,
/// in order: the elimination ideals of the coefficient system at the
/// generic point (a triangular, lexicographic reading of its basis), each
/// step adding the equation that involves the fewest parameters not yet
/// fixed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateExplanation {
    pub steps: Vec<DerivationStep>,
    /// Parameters that all the equations together leave free.
    pub undetermined: Vec<String>,
}

impl StateExplanation {
    /// The step that fixes parameter `name`, if any (0-based).
    pub fn step_of(&self, name: &str) -> Option<usize> {
        self.steps
            .iter()
            .position(|s| s.determined.iter().any(|d| d == name))
    }
}

/// Why a distinguishable pair's witness equation cannot hold.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum WitnessReason {
    /// With `constraints` of `state`, the witness equation (cleared of
    /// denominators: `equation` = 0) reduces to the non-zero constant
    /// `reduced`: it would need `reduced = 0` (the paper's eq. 21: with
    /// `q1^2 + q2^2 = 1`, `a21 = b21` would need `1 = 0`).
    Contradiction {
        state: String,
        constraints: Vec<String>,
        equation: String,
        reduced: String,
    },
    /// With `constraints` of `state`, the equation reduces to `reduced`
    /// = 0, a non-zero polynomial in `state`'s parameters alone: it holds
    /// on a proper part of the region only, not at its generic point.
    Forces {
        state: String,
        constraints: Vec<String>,
        equation: String,
        reduced: String,
    },
    /// The value at a generic point of the first state is matched by no
    /// real parameters of the second, as computed exactly; no shorter
    /// reason was derived.
    NoRealSolution,
    /// Only the witness itself is known (found without Taylor
    /// coefficients, e.g. a parameter-free coefficient that differs).
    Known,
}

/// The explanation of a distinguishable pair: its witness and why it
/// cannot hold.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PairExplanation {
    /// The witness, as in `PairReport::witness`.
    pub witness: String,
    /// The state whose generic point gives the left side, and the other,
    /// with the two coefficients' values where the witness is one.
    pub fixed: Option<(String, String)>,
    pub unknown: Option<(String, String)>,
    pub reason: WitnessReason,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateReport {
    pub name: String,
    pub identifiability: Identifiability,
    /// |S(q)|; `None` when infinite or unknown.
    pub solutions: Option<u64>,
    pub params: Vec<ParamReport>,
    /// True when the verdict does not depend on a truncation order.
    pub exact: bool,
    /// Whether the random point q was verified to give the generic answer
    /// (see `genericity`): the count of S(q) with each parameter's number
    /// of values, or its dimension with each parameter's class. For an
    /// order-limited verdict, only once it is confirmed at its point (see
    /// `proportional`); `None` where no point was checked.
    pub generic_point_verified: Option<bool>,
    pub taylor: TaylorTable,
    pub forms: Vec<OutputForm>,
    /// For each non-trivial solution, the map from q, e.g.
    /// `p1 -> -p1, p2 -> -p2, p5 -> -p5` (when recognised).
    pub solution_maps: Vec<String>,
    /// Identifiable combinations of unidentifiable parameters (`f0 - k*x0`).
    pub combinations: Vec<Expression>,
    /// Translations of the parameters that leave every output unchanged
    /// (`x0 -> x0 + s, f0 -> f0 + s*k`), checked exactly for every s.
    pub symmetries: Vec<Expression>,
    pub suggestion: Option<SuggestedAssumption>,
    /// Where parts of the region have other counts, the counts by part
    /// ("2 solutions where q2 < 0, 1 where q2 > 0"); the verdict is that
    /// of the largest.
    pub parts: Option<String>,
    /// Why the verdict is `inconclusive` (which limit was hit), or other
    /// caveats (probability bound of the generic point).
    pub notes: Vec<Note>,
    /// The analysis panicked (a bug): the panic's message. The verdict is
    /// then `inconclusive` (see `guard`).
    pub internal_error: Option<String>,
    /// How the decisive coefficients determine the parameters (explicit
    /// outputs with a finite, exact verdict).
    pub explanation: Option<StateExplanation>,
}

impl ParamReport {
    /// The other values this parameter takes, each once, leaving out the
    /// solutions that keep it (`u1 -> -u1`, not `-u1 | -u1` when two
    /// solutions negate it).
    pub fn distinct_images(&self) -> Vec<&Image> {
        let mut out: Vec<&Image> = Vec::new();
        for im in &self.images {
            if !im.is(&self.name, false) && !out.contains(&im) {
                out.push(im);
            }
        }
        out
    }
}

impl StateReport {
    /// The solution maps that move parameter `param` (`images` of each
    /// parameter are parallel to `solution_maps`).
    pub fn maps_moving(&self, param: &ParamReport) -> Vec<&str> {
        if param.images.len() != self.solution_maps.len() {
            return self.solution_maps.iter().map(String::as_str).collect();
        }
        self.solution_maps
            .iter()
            .zip(&param.images)
            .filter(|(_, im)| !im.is(&param.name, false))
            .map(|(m, _)| m.as_str())
            .collect()
    }
    /// Whether the verdict rests on Taylor coefficients through a finite
    /// order: a decided verdict that is not exact. An undecided state is
    /// not order-limited, whatever stopped it.
    pub fn order_limited(&self) -> bool {
        !self.exact && self.identifiability != Identifiability::Inconclusive
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PairVerdict {
    Distinguishable,
    Indistinguishable,
    Nested { special: String, general: String },
    Inconclusive,
}

impl PairVerdict {
    pub fn as_str(&self) -> &'static str {
        match self {
            PairVerdict::Distinguishable => "distinguishable",
            PairVerdict::Indistinguishable => "indistinguishable",
            PairVerdict::Nested { .. } => "nested",
            PairVerdict::Inconclusive => "inconclusive",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PairReport {
    pub states: [String; 2],
    pub verdict: PairVerdict,
    /// The first coefficient that cannot match, or the parameter map.
    pub witness: Option<String>,
    /// False when the verdict rests on Taylor coefficients through a finite
    /// order only (an output enters non-linearly and a state reproduced
    /// the other's jets as far as they were compared).
    pub exact: bool,
    /// Whether the random points of both directions were verified to give
    /// the generic answer (see `genericity`); `None` where no such point
    /// decided the verdict.
    pub generic_point_verified: Option<bool>,
    /// The reproductions the verdict rests on that were found from
    /// finitely many Taylor coefficients (empty when `exact`).
    pub order_limits: Vec<OrderLimit>,
    pub notes: Vec<Note>,
    /// The analysis panicked (a bug): the panic's message.
    pub internal_error: Option<String>,
    /// For a distinguishable pair, why its witness cannot hold.
    pub explanation: Option<PairExplanation>,
    /// Where one state reproduced the other at a verified point: the
    /// values on both sides, from which `verdict::classes` reads a
    /// candidate parameter map (checked exactly before any use).
    pub correspondence: Option<Correspondence>,
    /// The pair was not decided on its own but derived from a decided one
    /// (see `analysis::classes`).
    pub derived_from: Option<Derivation>,
}

/// The values at which `general` reproduced `special`: `special`'s
/// parameter-side unknowns at its generic point and `general`'s at a real
/// solution of the identity system, by name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Correspondence {
    pub special: String,
    pub general: String,
    pub special_values: Vec<(String, crate::algebra::Q)>,
    pub general_values: Vec<(String, crate::algebra::Q)>,
}

/// Where a derived pair's verdict comes from: the decided pairs it rests
/// on and the exactly verified parameter maps (congruences) that carry it
/// over, each as `state is congruent to other: a1 = a0, ...`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Derivation {
    pub pairs: Vec<[String; 2]>,
    pub maps: Vec<String>,
}

impl PairReport {
    /// An undecided pair with the notes that say why.
    pub fn inconclusive(states: [String; 2], notes: Vec<Note>) -> Self {
        PairReport {
            order_limits: Vec::new(),
            states,
            verdict: PairVerdict::Inconclusive,
            witness: None,
            exact: false,
            generic_point_verified: None,
            notes,
            internal_error: None,
            explanation: None,
            correspondence: None,
            derived_from: None,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct FileReport {
    pub states: Vec<StateReport>,
    pub pairs: Vec<PairReport>,
}
