//! The rules every diagnostic belongs to: their stable names (SPEC §4)
//! and default severities. What each means, with an example, is in
//! `diagnostics::rules`.

use crate::model::severity::Severity;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Rule {
    SyntaxError,
    UndefinedName,
    DuplicateName,
    WrongRole,
    UnusedParam,
    UnusedSensor,
    MissingIo,
    OutputNotDetermined,
    UnsupportedExpression,
    LetCycle,
    InconsistentConstraints,
    UnidentifiableParam,
    LocalIdentifiability,
    IndistinguishableStates,
    NestedStates,
    AnalysisInconclusive,
    InternalError,
    UnknownRule,
    InvalidConfig,
}

impl Rule {
    /// Every rule, in the catalogue's order.
    pub const ALL: [Rule; 19] = [
        Rule::SyntaxError,
        Rule::UndefinedName,
        Rule::DuplicateName,
        Rule::WrongRole,
        Rule::UnusedParam,
        Rule::UnusedSensor,
        Rule::MissingIo,
        Rule::OutputNotDetermined,
        Rule::UnsupportedExpression,
        Rule::LetCycle,
        Rule::InconsistentConstraints,
        Rule::UnidentifiableParam,
        Rule::LocalIdentifiability,
        Rule::IndistinguishableStates,
        Rule::NestedStates,
        Rule::AnalysisInconclusive,
        Rule::InternalError,
        Rule::UnknownRule,
        Rule::InvalidConfig,
    ];

    /// The stable name, as written in `allow(...)` and `contact-lint.toml`.
    pub fn name(self) -> &'static str {
        match self {
            Rule::SyntaxError => "syntax-error",
            Rule::UndefinedName => "undefined-name",
            Rule::DuplicateName => "duplicate-name",
            Rule::WrongRole => "wrong-role",
            Rule::UnusedParam => "unused-param",
            Rule::UnusedSensor => "unused-sensor",
            Rule::MissingIo => "missing-io",
            Rule::OutputNotDetermined => "output-not-determined",
            Rule::UnsupportedExpression => "unsupported-expression",
            Rule::LetCycle => "let-cycle",
            Rule::InconsistentConstraints => "inconsistent-constraints",
            Rule::UnidentifiableParam => "unidentifiable-param",
            Rule::LocalIdentifiability => "local-identifiability",
            Rule::IndistinguishableStates => "indistinguishable-states",
            Rule::NestedStates => "nested-states",
            Rule::AnalysisInconclusive => "analysis-inconclusive",
            Rule::InternalError => "internal-error",
            Rule::UnknownRule => "unknown-rule",
            Rule::InvalidConfig => "invalid-config",
        }
    }

    pub fn from_name(name: &str) -> Option<Rule> {
        Rule::ALL.into_iter().find(|r| r.name() == name)
    }

    pub fn default_severity(self) -> Severity {
        use Rule::*;
        match self {
            SyntaxError
            | UndefinedName
            | DuplicateName
            | WrongRole
            | MissingIo
            | OutputNotDetermined
            | UnsupportedExpression
            | LetCycle
            | InconsistentConstraints
            | InternalError
            | InvalidConfig => Severity::Error,
            UnusedParam
            | UnusedSensor
            | UnidentifiableParam
            | LocalIdentifiability
            | IndistinguishableStates
            | NestedStates
            | AnalysisInconclusive
            | UnknownRule => Severity::Warning,
        }
    }
}

impl std::fmt::Display for Rule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
