//! The lowered model: each state as exact polynomials over Q.

use crate::algebra::QPoly;
use crate::syntax::Span;

/// A whole file after checking and lowering.
#[derive(Clone, Debug, Default)]
pub struct Model {
    /// Every declared sensor, in declaration order.
    pub sensors: Vec<String>,
    /// The inputs u1..un in the order of the `input` statement(s).
    pub inputs: Vec<String>,
    /// The outputs y1..ym in the order of the `output` statement(s); an
    /// angle output (see `angles`) is two of them, `cos(phi)` and `sin(phi)`.
    pub outputs: Vec<String>,
    /// The outputs measured as angles: each occurs only under `cos`/`sin`,
    /// and its cosine and sine are two outputs tied by cos² + sin² = 1.
    pub angles: Vec<AngleOutput>,
    /// The states that lowered cleanly, in source order.
    pub states: Vec<StateModel>,
    /// Names of states left out because of errors in them.
    pub skipped: Vec<String>,
    /// The name of each sensor's value at the expansion point (`theta0`),
    /// parallel to `sensors`, chosen to clash with no name of the file
    /// (see `point_names`); empty in hand-built models.
    pub point_names: Vec<String>,
}

/// An output that the file uses only under `cos`/`sin`: the cosine and sine
/// determine the angle's path (and its Taylor coefficients past the first)
/// as the angle determines them, so identifiability and distinguishability
/// from the two are those from the angle.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct AngleOutput {
    /// The sensor's name, `phi`.
    pub name: String,
    /// Its cosine's and its sine's index in `Model::outputs`.
    pub cos: usize,
    pub sin: usize,
}

impl Model {
    /// The name of sensor `sensor`'s value at the expansion point; for the
    /// output `cos(phi)` of an angle, `cos(phi0)`.
    pub fn point_name(&self, sensor: &str) -> String {
        for f in ["cos", "sin"] {
            let angle = sensor
                .strip_prefix(f)
                .and_then(|r| r.strip_prefix('('))
                .and_then(|r| r.strip_suffix(')'));
            if let Some(angle) = angle.filter(|a| self.sensors.iter().any(|s| s == a)) {
                return format!("{f}({})", self.point_name(angle));
            }
        }
        self.sensors
            .iter()
            .position(|s| s == sensor)
            .and_then(|k| self.point_names.get(k))
            .cloned()
            .unwrap_or_else(|| format!("{sensor}0"))
    }
}

/// Expansion-point names for `sensors`: `x0` where that names nothing in
/// the file (`taken`), else `x_0`, `x00`, `x_00`, ...: a parameter `x0`
/// beside the point of sensor `x` would make `k*x0 - k*x0` read as zero.
/// Each name also differs from those chosen before it.
pub fn point_names(sensors: &[String], taken: &std::collections::BTreeSet<String>) -> Vec<String> {
    let mut chosen: Vec<String> = Vec::new();
    for s in sensors {
        let name = (1..)
            .flat_map(|zeros| {
                let z = "0".repeat(zeros);
                [format!("{s}{z}"), format!("{s}_{z}")]
            })
            .find(|n| !taken.contains(n) && !chosen.contains(n))
            .unwrap_or_else(|| format!("{s}0"));
        chosen.push(name);
    }
    chosen
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Param {
    pub name: String,
    /// Where it is declared (in its `param` statement).
    pub span: Span,
}

/// What a polynomial variable stands for.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum VarKind {
    /// The i-th parameter of the state (`StateModel::params[i]`).
    Param(usize),
    /// The i-th input u_i (`Model::inputs[i]`).
    Input(usize),
    /// The i-th output y_i (`Model::outputs[i]`).
    Output(usize),
    /// `cos(x)` of the variable with index `.0` in `StateModel::vars`
    /// (a param or an input/output).
    Cos(usize),
    /// `sin(x)` of the variable with index `.0`.
    Sin(usize),
    /// An angle output `phi` itself: in no polynomial (the file uses it
    /// only under `cos`/`sin`); its cosine and sine are the outputs with
    /// these indices, the variables right after it.
    Angle { cos: usize, sin: usize },
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Var {
    /// A printable name: `p1`, `theta`, `cos(theta)`, `sin(theta)`.
    pub name: String,
    pub kind: VarKind,
}

/// Which part of the paper's eq. (7) an equation belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EquationKind {
    /// Mentions a sensor: part of F(p, s) = 0.
    Sensor,
    /// Parameters only: part of H(p) = 0.
    Param,
}

/// `poly = 0`, from `constraint lhs = rhs` with denominators cleared.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Equation {
    pub poly: QPoly,
    pub kind: EquationKind,
    /// The `constraint` statement it came from.
    pub span: Span,
}

/// A sign condition on a polynomial in the parameters (denominators cleared
/// with their sign taken into account, or recorded as `nonzero`).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Assumption {
    pub poly: QPoly,
    pub relation: crate::syntax::ast::Relation,
    /// The `assume` statement, or the division it came from.
    pub span: Span,
    /// True for the implicit `den != 0` of a division.
    pub implicit: bool,
}

/// One contact state, lowered. Every polynomial of the state lives in the
/// ring whose variables are `vars` (same indices). Built by
/// `StateModel::new` (or `with_assumption`, `with_param_equations`), which
/// derive its `StateFacts`; the public fields are for reading.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct StateModel {
    pub name: String,
    pub doc: Option<String>,
    pub name_span: Span,
    /// From `state` to `}`.
    pub span: Span,
    pub params: Vec<Param>,
    /// The ring's variables: every param, every input and output, and
    /// `cos(x)`, `sin(x)` for each `x` that appears under a trig function.
    pub vars: Vec<Var>,
    /// Sensor equations (F) and parameter-only equations (H).
    pub equations: Vec<Equation>,
    /// `assume` conditions and the implicit non-zero denominators.
    pub assumptions: Vec<Assumption>,
    /// `cos(x)^2 + sin(x)^2 - 1` for each trig pair.
    pub trig_identities: Vec<QPoly>,
    facts: StateFacts,
}

/// The parts of a state, from which `StateModel::new` derives the rest.
#[derive(Clone, Debug, Default)]
pub struct StateParts {
    pub name: String,
    pub doc: Option<String>,
    pub name_span: Span,
    pub span: Span,
    pub params: Vec<Param>,
    pub vars: Vec<Var>,
    pub equations: Vec<Equation>,
    pub assumptions: Vec<Assumption>,
    pub trig_identities: Vec<QPoly>,
}

impl StateModel {
    pub fn new(parts: StateParts) -> StateModel {
        let facts = StateFacts::of(
            &parts.vars,
            &parts.equations,
            &parts.assumptions,
            &parts.trig_identities,
        );
        StateModel {
            name: parts.name,
            doc: parts.doc,
            name_span: parts.name_span,
            span: parts.span,
            params: parts.params,
            vars: parts.vars,
            equations: parts.equations,
            assumptions: parts.assumptions,
            trig_identities: parts.trig_identities,
            facts,
        }
    }
    /// The same state with one more assumption.
    pub fn with_assumption(&self, assumption: Assumption) -> StateModel {
        let mut s = self.clone();
        s.assumptions.push(assumption);
        s.refreshed()
    }
    /// The same state with more parameter-only equations.
    pub fn with_equations(&self, equations: impl IntoIterator<Item = Equation>) -> StateModel {
        let mut s = self.clone();
        s.equations.extend(equations);
        s.refreshed()
    }
    fn refreshed(mut self) -> StateModel {
        self.facts = StateFacts::of(
            &self.vars,
            &self.equations,
            &self.assumptions,
            &self.trig_identities,
        );
        self
    }
    /// The facts, checked against the fields in debug builds: a field
    /// changed in place (not through the constructors) would leave them
    /// stale.
    fn facts(&self) -> &StateFacts {
        debug_assert!(
            self.facts
                == StateFacts::of(
                    &self.vars,
                    &self.equations,
                    &self.assumptions,
                    &self.trig_identities
                ),
            "state {}: facts stale after an in-place change",
            self.name
        );
        &self.facts
    }
    /// Whether variable `v` is on the parameter side (a parameter or a trig
    /// function of one).
    pub fn is_param_side(&self, v: usize) -> bool {
        self.facts().param_side[v]
    }
    /// Whether variable `v` is on the input side (an input or a trig
    /// function of one).
    pub fn is_input_side(&self, v: usize) -> bool {
        self.facts().input_side[v]
    }
    /// The unknowns of the state: its parameter-side variables, leaving out
    /// the plain variable of a parameter that only occurs under sin/cos.
    pub fn unknowns(&self) -> &[usize] {
        &self.facts().unknowns
    }
    /// The parameter-only equations: H and the trig identities of
    /// parameter angles.
    pub fn param_equations(&self) -> &[QPoly] {
        &self.facts().param_equations
    }
    pub fn nvars(&self) -> usize {
        self.vars.len()
    }
    /// The variable index of a kind, if present.
    pub fn var_index(&self, kind: &VarKind) -> Option<usize> {
        self.vars.iter().position(|v| &v.kind == kind)
    }
    pub fn var_names(&self) -> Vec<String> {
        self.vars.iter().map(|v| v.name.clone()).collect()
    }
    /// A canonical text of the lowered state (for caching): equal for states
    /// that differ only in comments, whitespace or spans.
    pub fn canonical_key(&self) -> String {
        use crate::algebra::MonomialOrder;
        use std::fmt::Write;
        let names = self.var_names();
        let mut s = String::new();
        let _ = write!(s, "state {} vars [{}]", self.name, names.join(","));
        for p in &self.params {
            let _ = write!(s, " param {}", p.name);
        }
        for e in &self.equations {
            let _ = write!(
                s,
                " eq{:?} {}",
                e.kind,
                e.poly.display_with(&names, &MonomialOrder::Lex)
            );
        }
        for a in &self.assumptions {
            let _ = write!(
                s,
                " assume {} {:?}",
                a.poly.display_with(&names, &MonomialOrder::Lex),
                a.relation
            );
        }
        s
    }
}

/// Facts about a state's variables that every stage asks for, derived
/// once when the state is built instead of on each visit.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct StateFacts {
    /// Per variable: a parameter, or `cos`/`sin` of one.
    pub(crate) param_side: Vec<bool>,
    /// Per variable: an input, or `cos`/`sin` of one.
    pub(crate) input_side: Vec<bool>,
    /// The parameter-side variables, leaving out the plain variable of a
    /// parameter that occurs only under sin/cos.
    pub(crate) unknowns: Vec<usize>,
    /// H and the trig identities of parameter angles.
    pub(crate) param_equations: Vec<QPoly>,
}

impl StateFacts {
    pub(crate) fn of(
        vars: &[Var],
        equations: &[Equation],
        assumptions: &[Assumption],
        trig_identities: &[QPoly],
    ) -> StateFacts {
        let side = |v: usize, of: fn(&VarKind) -> bool| match &vars[v].kind {
            VarKind::Cos(j) | VarKind::Sin(j) => of(&vars[*j].kind),
            k => of(k),
        };
        let param_side: Vec<bool> = (0..vars.len())
            .map(|v| side(v, |k| matches!(k, VarKind::Param(_))))
            .collect();
        let input_side: Vec<bool> = (0..vars.len())
            .map(|v| side(v, |k| matches!(k, VarKind::Input(_))))
            .collect();
        let used = |v: usize| {
            equations.iter().any(|e| e.poly.uses_var(v))
                || assumptions.iter().any(|a| a.poly.uses_var(v))
        };
        let has_trig = |v: usize| {
            vars.iter()
                .any(|w| matches!(w.kind, VarKind::Cos(j) | VarKind::Sin(j) if j == v))
        };
        let unknowns = (0..vars.len())
            .filter(|&v| param_side[v] && (used(v) || !has_trig(v)))
            .collect();
        let mut param_equations: Vec<QPoly> = equations
            .iter()
            .filter(|e| e.kind == EquationKind::Param)
            .map(|e| e.poly.clone())
            .collect();
        param_equations.extend(
            trig_identities
                .iter()
                .filter(|t| t.vars().iter().all(|&v| param_side[v]))
                .cloned(),
        );
        StateFacts {
            param_side,
            input_side,
            unknowns,
            param_equations,
        }
    }
}
