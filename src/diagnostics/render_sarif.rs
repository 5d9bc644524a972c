//! `check --format sarif`: SARIF 2.1.0, one run, every rule of the
//! catalogue in the driver, 1-based regions with columns in Unicode scalar
//! values.

use super::position::{FileDiagnostics, Located};
use super::rules::{self, RULES};
use crate::model::diagnostic::{Diagnostic, Severity};
use crate::syntax::Span;
use serde_json::{json, Value};

fn level(s: Severity) -> &'static str {
    match s {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Info | Severity::Hint => "note",
    }
}

/// A path as a relative URI reference: `/` separators, and the characters
/// a URI cannot hold percent-encoded.
pub fn path_uri(path: &str) -> String {
    let mut out = String::new();
    for b in path.replace('\\', "/").bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

fn region(at: &Located, span: Span) -> Value {
    let (s, e) = at.range(span);
    json!({"startLine": s.line, "startColumn": s.column, "endLine": e.line, "endColumn": e.column})
}

fn result(d: &Diagnostic, uri: &str, at: &Located) -> Value {
    let location = |span: Span| json!({"physicalLocation": {"artifactLocation": {"uri": uri}, "region": region(at, span)}});
    let mut text = d.message.clone();
    if let Some(h) = &d.help {
        text.push_str(&format!("\nhelp: {h}"));
    }
    let mut r = json!({
        "ruleId": d.rule.name(),
        "level": level(d.severity),
        "message": {"text": text},
        "locations": [location(d.span)],
    });
    if let Some(i) = RULES.iter().position(|rule| rule.rule == d.rule) {
        r["ruleIndex"] = json!(i);
    }
    if !d.labels.is_empty() {
        let related: Vec<Value> = d
            .labels
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let mut loc = location(l.span);
                loc["id"] = json!(i);
                loc["message"] = json!({"text": l.message});
                loc
            })
            .collect();
        r["relatedLocations"] = json!(related);
    }
    if let Some(fix) = &d.fix {
        let replacements: Vec<Value> = fix
            .edits
            .iter()
            .map(|e| json!({"deletedRegion": region(at, e.span), "insertedContent": {"text": e.new_text}}))
            .collect();
        r["fixes"] = json!([{
            "description": {"text": fix.title},
            "artifactChanges": [{"artifactLocation": {"uri": uri}, "replacements": replacements}],
        }]);
    }
    r
}

pub fn render(files: &[FileDiagnostics]) -> String {
    let driver_rules: Vec<Value> = RULES
        .iter()
        .map(|r| {
            json!({
                "id": r.rule.name(),
                "shortDescription": {"text": r.summary},
                "fullDescription": {"text": r.explanation},
                "help": {"text": rules::explain(r)},
                "defaultConfiguration": {"level": level(r.rule.default_severity())},
            })
        })
        .collect();
    let mut results = Vec::new();
    let mut artifacts = Vec::new();
    for f in files {
        let uri = path_uri(f.path);
        let at = Located::new(f.text);
        artifacts.push(json!({"location": {"uri": uri}}));
        results.extend(f.diagnostics.iter().map(|d| result(d, &uri, &at)));
    }
    let value = json!({
        "$schema": "https://json.schemastore.org/sarif-2.1.0.json",
        "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {
                "name": "contact-lint",
                "version": env!("CARGO_PKG_VERSION"),
                "informationUri": rules::HOMEPAGE,
                "rules": driver_rules,
            }},
            "artifacts": artifacts,
            "columnKind": "unicodeCodePoints",
            "results": results,
        }],
    });
    super::json_text::pretty(&value)
}
