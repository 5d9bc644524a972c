//! The rule catalogue: every rule's stable name, default severity, summary
//! and explanation (used by `contact-lint explain RULE` and editor hovers).

use crate::model::diagnostic::Rule;

/// Where the project lives; SARIF's `informationUri`.
pub const HOMEPAGE: &str = "https://github.com/contact-lint/contact-lint";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RuleInfo {
    pub rule: Rule,
    /// One line, no final period.
    pub summary: &'static str,
    /// Why it matters and what to do, with an example `.contact` snippet.
    pub explanation: &'static str,
}

pub const RULES: &[RuleInfo] = &[
    RuleInfo {
        rule: Rule::SyntaxError,
        summary: "the text is not valid .contact syntax",
        explanation: "\
The parser could not read this part of the file. Parsing recovers at the next
keyword, so every syntax error of a file is reported at once. Every statement
begins with a keyword (`sensor`, `input`, `output`, `const`, `let`, `state`,
`param`, `constraint`, `assume`); an expression ends where the next keyword
or `}` begins. Files must be UTF-8.

Example:

    state s {
        param p1, p2
        constraint p1 * = 0      // expected an expression after `*`
    }
",
    },
    RuleInfo {
        rule: Rule::UndefinedName,
        summary: "a name is used but never declared",
        explanation: "\
Every name in an expression must be a sensor, a `const`, a `let`, or a
`param` of the enclosing state. The only functions are `sin`, `cos` and `tan`.

Example:

    sensor x, f
    input x
    output f
    state spring {
        param k
        constraint f = k*(x - x0)   // `x0` is not declared: add `param k, x0`
    }
",
    },
    RuleInfo {
        rule: Rule::DuplicateName,
        summary: "a name is declared twice in the same scope",
        explanation: "\
Sensors, consts, top-level lets and states share one namespace; the params and
lets of a state share another. A parameter may not reuse the name of a sensor,
const or top-level `let`; two different states may both use `p1`.

Example:

    sensor x, f
    state spring {
        param k, x      // `x` is already a sensor
    }
",
    },
    RuleInfo {
        rule: Rule::WrongRole,
        summary: "a name is used in a role it cannot play",
        explanation: "\
`input` and `output` list sensors; a parameter, const or state cannot be an
input or output, and a sensor cannot be both.

Example:

    sensor x, f
    const g = 9.81
    input x
    output f, g     // `g` is a const, not a sensor
",
    },
    RuleInfo {
        rule: Rule::UnusedParam,
        summary: "a parameter appears in no constraint",
        explanation: "\
A parameter that no constraint mentions cannot be identified from any data,
and usually means a typo or a forgotten term.

Example:

    state spring {
        param k, x0, c      // `c` is never used
        constraint f = k*(x - x0)
    }
",
    },
    RuleInfo {
        rule: Rule::UnusedSensor,
        summary: "a sensor appears in no state's constraints",
        explanation: "\
A declared sensor that no constraint uses carries no information about any
state. Remove it, or add the constraint that relates it.

Example:

    sensor x, f, temperature    // `temperature` is never used
    input x
    output f
",
    },
    RuleInfo {
        rule: Rule::MissingIo,
        summary: "inputs or outputs are missing, or a sensor is neither",
        explanation: "\
The analysis writes the outputs as functions of the inputs, so the file needs
at least one `output`, and every sensor must be an input or an output.

Example:

    sensor rx, ry, theta
    input theta
    output ry           // `rx` is neither an input nor an output
",
    },
    RuleInfo {
        rule: Rule::OutputNotDetermined,
        summary: "the constraints do not determine an output",
        explanation: "\
Each output must be determined by the state's sensor constraints: the
Jacobian of the constraints with respect to the outputs must be generically
non-singular. A state whose constraints do not involve an output, or involve
it only through a combination that cancels, cannot be analysed.

Example:

    sensor x, f
    input x
    output f
    state s {
        param k
        constraint k*x = 1      // `f` does not occur
    }
",
    },
    RuleInfo {
        rule: Rule::UnsupportedExpression,
        summary: "an expression the analysis cannot handle",
        explanation: "\
Exponents must be non-negative integer literals; `sin`, `cos` and `tan` take an
integer linear combination of symbols; `assume` compares with the literal `0`.

Example:

    state s {
        param a, b
        constraint f = a*sin(x^2)   // the argument is not linear in the symbols
        constraint b^0.5 = 2        // the exponent is not an integer
    }
",
    },
    RuleInfo {
        rule: Rule::LetCycle,
        summary: "a `let` refers to itself, directly or through others",
        explanation: "\
`let` names are expanded before the analysis, so they may not depend on
themselves.

Example:

    let a = b + 1
    let b = 2*a     // `a` -> `b` -> `a`
",
    },
    RuleInfo {
        rule: Rule::InconsistentConstraints,
        summary: "no real parameter values satisfy the constraints and assumptions",
        explanation: "\
The parameter-only constraints H(p) = 0 together with the `assume` conditions
admit no real point, so the state can never occur.

Example:

    state s {
        param p1, p2
        constraint p1^2 + p2^2 = 1
        constraint p1 = 2           // then p2^2 = -3: no real point
    }
",
    },
    RuleInfo {
        rule: Rule::UnidentifiableParam,
        summary: "a parameter cannot be recovered from the sensors",
        explanation: "\
Infinitely many values of this parameter give exactly the same sensor data.
Often only a combination of parameters is identifiable; the diagnostic names it
when it is found. Merge the parameters into that combination, or add a sensor.

Example (the preload and rest position only enter through `f0 - k*x0`):

    sensor x, f
    input x
    output f
    state preloaded_spring {
        param k, x0, f0
        constraint f = k*(x - x0) + f0
    }
",
    },
    RuleInfo {
        rule: Rule::LocalIdentifiability,
        summary: "a parameter is identifiable only up to finitely many values",
        explanation: "\
Finitely many (more than one) values of the parameter give the same sensor
data, typically a sign symmetry such as `p1 -> -p1` for a contact normal.
When a sign assumption provably makes the state globally identifiable, the
diagnostic offers it as a fix.

Example (the normal and the offset are determined up to a common sign):

    state vertex_on_edge {
        param p1, p2, p3, p4, p5
        constraint p5 - (p1*p3 + p2*p4)*cos(theta) - (p2*p3 - p1*p4)*sin(theta)
                   - p1*rx - p2*ry = 0
        constraint p1^2 + p2^2 = 1
        assume p2 != 0
        assume p1 > 0       // the fix: the sign of the normal is known
    }
",
    },
    RuleInfo {
        rule: Rule::IndistinguishableStates,
        summary: "two states can reproduce each other's sensor data",
        explanation: "\
For generic parameters, each of the two states can produce every output of the
other, so no estimator can tell them apart from these sensors.

Example (a preload only shifts the rest position):

    state spring {
        param k, x0
        constraint f = k*(x - x0)
    }
    state preloaded_spring {
        param k, x0, f0
        constraint f = k*(x - x0) + f0
    }
",
    },
    RuleInfo {
        rule: Rule::NestedStates,
        summary: "one state can reproduce every output of the other, not conversely",
        explanation: "\
Every output of the special state can be produced by the general one, so data
that fits the special state never rules out the general one.

Example (a free line through the origin is a special case of a free line):

    state through_origin {
        param a
        constraint f = a*x
    }
    state affine {
        param a, b
        constraint f = a*x + b
    }
",
    },
    RuleInfo {
        rule: Rule::AnalysisInconclusive,
        summary: "the analysis could not reach a verdict it could check",
        explanation: "\
A verdict is stated only when it was computed and checked; otherwise it is
`inconclusive`, and the diagnostic says why. What helps depends on the
reason:

- A limit was hit (the diagnostic names it): the time of one state or pair
  (`--timeout`), of the whole file (`--file-timeout`), the size of one
  polynomial or table, the live memory (`--max-memory`), or a cancelled edit
  in the editor. Raise the limit, or simplify the state (fewer parameters,
  lower degrees, fewer trigonometric terms).
- No generic point was found (\"no rational point ... was found\"): the
  constraints or assumptions leave no rational parameter point the search
  could reach, or an output surface with no rational point near the ones
  tried. A higher limit does not help; writing a constraint so that some
  symbol enters linearly, or stating its sign, usually does.
- Every point drawn was special (a multiple solution, a sign boundary, a
  vanishing leading coefficient): the verdict differs between parts of the
  region, or the region is thin. `--seed` draws other points; an `assume`
  that names the intended part decides it.
- The point drawn could not be verified generic (\"could not be verified
  generic, so the verdict found there (...) is not stated\"): the verdict
  at the point is known, but the check that it holds over the region (the
  system solved with the point symbolic) stopped at its size limit, which
  the note names. The verdict found there is in the note; fewer
  parameters in the state may bring the check within the limit.
- An order-limited analysis did not settle (an output enters non-linearly
  and the Taylor solution set still changed at the last order tried): the
  model is outside what the tool can decide by its coefficients.

Example (a large system that may exceed the default time limit):

    state big {
        param a1, a2, a3, a4, a5, a6
        constraint y = (a1*u^3 + a2*u^2 + a3*u + a4)^3 / (a5*u + a6)
    }
",
    },
    RuleInfo {
        rule: Rule::InternalError,
        summary: "the analysis of a state or a pair failed with a bug in contact-lint",
        explanation: "\
The analysis of this state (or pair of states) stopped on an internal
error: a bug in contact-lint, not in the model. Nothing is concluded for it;
the other states and pairs of the file are still analysed. The command line
exits with code 2. Please report the bug with the file (or the smallest part
of it that still shows the diagnostic).

Example (any state can hit it; the message names the state and the cause):

    state s {
        param a
        constraint y^2 = a*x
    }
",
    },
    RuleInfo {
        rule: Rule::UnknownRule,
        summary: "an `allow(...)` comment names a rule that does not exist",
        explanation: "\
`// contact-lint: allow(rule-name, ...)` on the line before a state silences
those rules for that state. A misspelt rule name silences nothing.

Example:

    // contact-lint: allow(unused-params)     // the rule is `unused-param`
    state s {
        param k, c
        constraint f = k*x
    }
",
    },
    RuleInfo {
        rule: Rule::InvalidConfig,
        summary: "`contact-lint.toml` has an entry that is not understood",
        explanation: "\
`contact-lint.toml` (found by walking up from the checked file's directory)
has one table, `[rules]`, mapping rule names to a level: \"error\",
\"warning\", \"info\", \"hint\" or \"off\". Unknown keys, unknown rule names
and other levels are reported; the valid entries still apply.

Example:

    [rules]
    unused-param = \"error\"
    unused-sensor = \"off\"
",
    },
];

/// The catalogue entry of `rule`.
pub fn info(rule: Rule) -> &'static RuleInfo {
    RULES
        .iter()
        .find(|r| r.rule == rule)
        .expect("every rule is in the catalogue (see the test)")
}

/// The rule with this name.
pub fn rule(name: &str) -> Option<&'static RuleInfo> {
    Rule::from_name(name).map(info)
}

/// The rule names, in catalogue order.
pub fn names() -> impl Iterator<Item = &'static str> {
    RULES.iter().map(|r| r.rule.name())
}

/// The text printed by `contact-lint explain RULE`.
pub fn explain(info: &RuleInfo) -> String {
    let mut summary = info.summary.to_string();
    if let Some(first) = summary.get(..1) {
        summary.replace_range(..1, &first.to_uppercase());
    }
    format!(
        "{} ({} by default)\n\n{summary}.\n\n{}",
        info.rule,
        info.rule.default_severity(),
        info.explanation
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_catalogue_has_every_rule_once_in_order() {
        let listed: Vec<Rule> = RULES.iter().map(|r| r.rule).collect();
        assert_eq!(listed, Rule::ALL);
    }

    #[test]
    fn names_are_kebab_case_and_explained() {
        for r in RULES {
            let name = r.rule.name();
            assert!(name.chars().all(|c| c.is_ascii_lowercase() || c == '-'));
            assert_eq!(Rule::from_name(name), Some(r.rule));
            assert!(!r.summary.ends_with('.'));
            assert!(r.explanation.contains("Example"), "{name} has no example");
        }
    }

    #[test]
    fn default_severities() {
        assert_eq!(
            Rule::UnusedParam.default_severity(),
            crate::model::Severity::Warning
        );
        assert_eq!(
            Rule::SyntaxError.default_severity(),
            crate::model::Severity::Error
        );
        assert_eq!(Rule::from_name("no-such-rule"), None);
    }
}
