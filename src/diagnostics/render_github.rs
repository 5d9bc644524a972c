//! `check --format github`: GitHub Actions workflow commands, one line per
//! diagnostic, which GitHub shows as annotations on the pull request.

use super::position::{FileDiagnostics, Located};
use crate::model::diagnostic::Severity;

/// Percent-encodes what would end or corrupt a command's message.
pub fn escape_data(s: &str) -> String {
    s.replace('%', "%25")
        .replace('\r', "%0D")
        .replace('\n', "%0A")
}

/// Property values must also not contain the `:` and `,` separators.
pub fn escape_property(s: &str) -> String {
    escape_data(s).replace(':', "%3A").replace(',', "%2C")
}

pub fn render(files: &[FileDiagnostics]) -> String {
    let mut out = String::new();
    for f in files {
        let at = Located::new(f.text);
        for d in f.diagnostics {
            let command = match d.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
                Severity::Info | Severity::Hint => "notice",
            };
            let (s, e) = at.range(d.span);
            let mut message = d.message.clone();
            if let Some(h) = &d.help {
                message.push_str(&format!("\nhelp: {h}"));
            }
            out.push_str(&format!(
                "::{command} file={},line={},col={},endLine={},endColumn={},title={}::{}\n",
                escape_property(f.path),
                s.line,
                s.column,
                e.line,
                e.column,
                escape_property(d.rule.name()),
                escape_data(&message)
            ));
        }
    }
    out
}
