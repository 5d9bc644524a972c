//! `contact-lint.toml`: per-rule severities, found by walking up from the
//! checked file's directory.
//!
//! ```toml
//! [rules]
//! unused-param = "error"        # "error" | "warning" | "info" | "hint" | "off"
//! ```
//!
//! Problems in the file (bad TOML, unknown keys or rules, bad values) are
//! `invalid-config` diagnostics on the TOML file; the valid entries still
//! apply.

use super::rules;
use crate::model::diagnostic::{Diagnostic, Rule, Severity};
use crate::syntax::Span;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use toml::Spanned;

pub const FILE_NAME: &str = "contact-lint.toml";

/// What the configuration says about one rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RuleLevel {
    Off,
    At(Severity),
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Config {
    /// The file it was read from (`None`: defaults, no file found).
    pub path: Option<PathBuf>,
    pub levels: BTreeMap<Rule, RuleLevel>,
}

/// A configuration file with what was understood of it and its problems.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    pub config: Config,
    /// The file's text (for rendering `problems`).
    pub text: String,
    /// `invalid-config` diagnostics with spans into `text`.
    pub problems: Vec<Diagnostic>,
}

impl Config {
    /// Applies the configured severities: drops rules that are `off`.
    pub fn apply(&self, diagnostics: Vec<Diagnostic>) -> Vec<Diagnostic> {
        diagnostics
            .into_iter()
            .filter_map(|mut d| match self.levels.get(&d.rule) {
                Some(RuleLevel::Off) => None,
                Some(RuleLevel::At(s)) => {
                    d.severity = *s;
                    Some(d)
                }
                None => Some(d),
            })
            .collect()
    }
}

/// `check --select` and `--ignore`: which rules are reported, applied after
/// the configured severities.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Selection {
    /// Only these rules (`None`: every rule).
    pub select: Option<BTreeSet<Rule>>,
    pub ignore: BTreeSet<Rule>,
}

impl Selection {
    pub fn new(select: &[Rule], ignore: &[Rule]) -> Selection {
        Selection {
            select: (!select.is_empty()).then(|| select.iter().copied().collect()),
            ignore: ignore.iter().copied().collect(),
        }
    }

    pub fn keeps(&self, rule: Rule) -> bool {
        self.select.as_ref().is_none_or(|s| s.contains(&rule)) && !self.ignore.contains(&rule)
    }
}

/// A rule named on the command line, or why the name is not one.
pub fn parse_rule(name: &str) -> Result<Rule, String> {
    rules::rule(name)
        .map(|r| r.rule)
        .ok_or_else(|| format!("unknown rule `{name}`; {}", did_you_mean(name)))
}

/// The nearest `contact-lint.toml` in `dir` or one of its ancestors.
pub fn discover(dir: &Path) -> Option<PathBuf> {
    let mut dir = Some(dir);
    while let Some(d) = dir {
        let candidate = d.join(FILE_NAME);
        if candidate.is_file() {
            return Some(candidate);
        }
        dir = d.parent();
    }
    None
}

/// The directory to start discovery from for a checked file: its own
/// directory (made absolute, so `a.contact` walks up from the working
/// directory).
pub fn start_dir(file: &Path) -> PathBuf {
    let absolute = if file.is_absolute() {
        file.to_path_buf()
    } else {
        std::env::current_dir()
            .unwrap_or_else(|_| PathBuf::from("."))
            .join(file)
    };
    absolute
        .parent()
        .map_or_else(|| PathBuf::from("/"), Path::to_path_buf)
}

/// Reads and parses a configuration file.
pub fn load(path: &Path) -> std::io::Result<Loaded> {
    let text = std::fs::read_to_string(path)?;
    let mut loaded = parse(&text);
    loaded.config.path = Some(path.to_path_buf());
    Ok(loaded)
}

/// Parses the text of a configuration file.
pub fn parse(text: &str) -> Loaded {
    let mut config = Config::default();
    let mut problems = Vec::new();
    let problem = |span: Span, message: String| Diagnostic::new(Rule::InvalidConfig, span, message);

    let top: BTreeMap<Spanned<String>, Spanned<toml::Value>> = match toml::from_str(text) {
        Ok(t) => t,
        Err(e) => {
            let span = e.span().map_or(Span::new(0, 0), Span::from);
            problems.push(problem(span, format!("invalid TOML: {}", e.message())));
            return Loaded {
                config,
                text: text.to_string(),
                problems,
            };
        }
    };
    for (key, value) in &top {
        if key.get_ref() != "rules" {
            problems.push(
                problem(
                    key.span().into(),
                    format!("unknown key `{}`", key.get_ref()),
                )
                .with_help("the only table is `[rules]`"),
            );
            continue;
        }
        if !value.get_ref().is_table() {
            problems.push(problem(
                value.span().into(),
                "`rules` must be a table of rule names to levels".into(),
            ));
        }
    }
    #[derive(serde::Deserialize)]
    struct WithRules {
        #[serde(default)]
        rules: Option<BTreeMap<Spanned<String>, Spanned<toml::Value>>>,
    }
    // A second pass keeps the spans inside `[rules]` (Spanned<Value> above
    // forgets them).
    if let Ok(WithRules { rules: Some(rules) }) = toml::from_str::<WithRules>(text) {
        for (key, value) in &rules {
            let Some(rule) = rules::rule(key.get_ref()) else {
                problems.push(
                    problem(
                        key.span().into(),
                        format!("unknown rule `{}`", key.get_ref()),
                    )
                    .with_help(did_you_mean(key.get_ref())),
                );
                continue;
            };
            let level = match value.get_ref().as_str() {
                Some("off") => Some(RuleLevel::Off),
                Some(s) => Severity::parse(s).map(RuleLevel::At),
                None => None,
            };
            match level {
                Some(level) => {
                    config.levels.insert(rule.rule, level);
                }
                None => problems.push(
                    problem(
                        value.span().into(),
                        format!("invalid level {} for rule `{}`", value.get_ref(), rule.rule),
                    )
                    .with_help("use one of \"error\", \"warning\", \"info\", \"hint\", \"off\""),
                ),
            }
        }
    }
    problems.sort_by_key(|d| d.span.start);
    Loaded {
        config,
        text: text.to_string(),
        problems,
    }
}

/// A help line for a misspelt rule name: the closest known name, or the list.
pub fn did_you_mean(name: &str) -> String {
    let best = rules::names()
        .map(|r| (edit_distance(name, r), r))
        .min()
        .filter(|(d, _)| *d <= 3);
    match best {
        Some((_, r)) => format!("did you mean `{r}`?"),
        None => format!(
            "known rules: {}",
            rules::names().collect::<Vec<_>>().join(", ")
        ),
    }
}

/// Levenshtein distance over characters (for "did you mean").
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = if ca == *cb {
                prev
            } else {
                1 + prev.min(cur).min(row[j])
            };
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_and_off() {
        let l = parse("[rules]\nunused-param = \"error\"\nunused-sensor = \"off\"\n");
        assert!(l.problems.is_empty(), "{:?}", l.problems);
        assert_eq!(
            l.config.levels.get(&Rule::UnusedParam),
            Some(&RuleLevel::At(Severity::Error))
        );
        assert_eq!(
            l.config.levels.get(&Rule::UnusedSensor),
            Some(&RuleLevel::Off)
        );
    }

    #[test]
    fn problems_have_spans() {
        let text =
            "[rules]\nunused-parm = \"error\"\nunused-sensor = \"loud\"\nmissing-io = 3\n[other]\n";
        let l = parse(text);
        let got: Vec<(&str, &str, Option<String>)> = l
            .problems
            .iter()
            .map(|d| (&text[d.span.range()], d.message.as_str(), d.help.clone()))
            .collect();
        assert_eq!(
            got,
            vec![
                (
                    "unused-parm",
                    "unknown rule `unused-parm`",
                    Some("did you mean `unused-param`?".into())
                ),
                (
                    "\"loud\"",
                    "invalid level \"loud\" for rule `unused-sensor`",
                    Some("use one of \"error\", \"warning\", \"info\", \"hint\", \"off\"".into())
                ),
                (
                    "3",
                    "invalid level 3 for rule `missing-io`",
                    Some("use one of \"error\", \"warning\", \"info\", \"hint\", \"off\"".into())
                ),
                (
                    "other",
                    "unknown key `other`",
                    Some("the only table is `[rules]`".into())
                ),
            ]
        );
        assert!(l.config.levels.is_empty());
    }

    #[test]
    fn bad_toml_is_one_problem() {
        let l = parse("[rules\n");
        assert_eq!(l.problems.len(), 1);
        assert!(l.problems[0].message.starts_with("invalid TOML"));
    }

    #[test]
    fn edit_distance_counts() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("same", "same"), 0);
    }
}
