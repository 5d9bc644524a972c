//! `check --format json`: every diagnostic with 1-based positions.
//!
//! ```json
//! {"schema": "contact-lint/check/v1",
//!  "files": [{"path": "a.contact", "diagnostics": [{"rule": "unused-param",
//!     "severity": "warning", "message": "...", "state": "s",
//!     "start": {"line": 3, "column": 11}, "end": {"line": 3, "column": 13},
//!     "labels": [], "help": null, "fix": null}]}],
//!  "summary": {"errors": 0, "warnings": 1, "infos": 0, "hints": 0, "files": 1}}
//! ```

use super::position::{FileDiagnostics, Located, Position};
use crate::model::diagnostic::{Counts, Diagnostic};
use serde_json::{json, Value};

pub const SCHEMA: &str = "contact-lint/check/v1";

pub fn position_json(p: Position) -> Value {
    json!({"line": p.line, "column": p.column})
}

/// One diagnostic as JSON (also used by `analyze --format json`).
pub fn diagnostic_json(d: &Diagnostic, at: &Located) -> Value {
    let (start, end) = at.range(d.span);
    let labels: Vec<Value> = d
        .labels
        .iter()
        .map(|l| {
            let (s, e) = at.range(l.span);
            json!({"message": l.message, "start": position_json(s), "end": position_json(e)})
        })
        .collect();
    let fix = d.fix.as_ref().map(|f| {
        let edits: Vec<Value> = f
            .edits
            .iter()
            .map(|e| {
                let (s, en) = at.range(e.span);
                json!({"start": position_json(s), "end": position_json(en), "new_text": e.new_text})
            })
            .collect();
        json!({"title": f.title, "edits": edits})
    });
    json!({
        "rule": d.rule.name(),
        "severity": d.severity.as_str(),
        "message": d.message,
        "state": d.state,
        "start": position_json(start),
        "end": position_json(end),
        "labels": labels,
        "help": d.help,
        "fix": fix,
    })
}

pub fn render(files: &[FileDiagnostics]) -> String {
    let mut counts = Counts::default();
    let files_json: Vec<Value> = files
        .iter()
        .map(|f| {
            counts.merge(Counts::of(f.diagnostics));
            let at = Located::new(f.text);
            let ds: Vec<Value> = f
                .diagnostics
                .iter()
                .map(|d| diagnostic_json(d, &at))
                .collect();
            json!({"path": f.path, "diagnostics": ds})
        })
        .collect();
    let value = json!({
        "schema": SCHEMA,
        "files": files_json,
        "summary": {
            "errors": counts.errors,
            "warnings": counts.warnings,
            "infos": counts.infos,
            "hints": counts.hints,
            "files": files.len(),
        },
    });
    super::json_text::pretty(&value)
}
