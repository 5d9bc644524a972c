//! `check --format sarif`: SARIF 2.1.0, one run, every rule of the
//! catalogue in the driver, 1-based regions with columns in Unicode scalar
//! values. Artifact URIs are absolute `file://` URIs for absolute paths and
//! relative ones against `%SRCROOT%` (the working directory) otherwise; the
//! invocation says whether the run succeeded, with its I/O failures, so a
//! failed run is never read as "no alerts".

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

/// What the run was: where relative paths start (an absolute directory,
/// for `%SRCROOT%`), and the failures that stopped files being checked.
#[derive(Clone, Debug, Default)]
pub struct Invocation {
    pub src_root: Option<String>,
    pub failures: Vec<String>,
    /// False when a file could not be read or an analysis failed.
    pub successful: bool,
}

/// The artifact location of `path`: `file:///abs` for an absolute path,
/// else the relative reference with `uriBaseId` `%SRCROOT%`.
pub fn artifact_location(path: &str) -> Value {
    let unix = path.replace('\\', "/");
    let drive = unix.as_bytes().get(1) == Some(&b':') && unix.as_bytes().get(2) == Some(&b'/');
    if unix.starts_with('/') {
        json!({"uri": format!("file://{}", path_uri(&unix))})
    } else if drive {
        json!({"uri": format!("file:///{}", path_uri(&unix))})
    } else {
        json!({"uri": path_uri(&unix), "uriBaseId": "%SRCROOT%"})
    }
}

fn region(at: &Located, span: Span) -> Value {
    let (s, e) = at.range(span);
    json!({"startLine": s.line, "startColumn": s.column, "endLine": e.line, "endColumn": e.column})
}

fn result(d: &Diagnostic, artifact: &Value, at: &Located) -> Value {
    let location = |span: Span| json!({"physicalLocation": {"artifactLocation": artifact, "region": region(at, span)}});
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
            "artifactChanges": [{"artifactLocation": artifact, "replacements": replacements}],
        }]);
    }
    r
}

pub fn render(files: &[FileDiagnostics], invocation: &Invocation) -> String {
    let driver_rules: Vec<Value> = RULES
        .iter()
        .map(|r| {
            json!({
                "id": r.rule.name(),
                "shortDescription": {"text": r.summary},
                "fullDescription": {"text": r.explanation},
                "help": {"text": rules::explain(r)},
                "helpUri": format!("{}#{}", rules::HOMEPAGE, r.rule.name()),
                "defaultConfiguration": {"level": level(r.rule.default_severity())},
            })
        })
        .collect();
    let mut results = Vec::new();
    let mut artifacts = Vec::new();
    for f in files {
        let artifact = artifact_location(f.path);
        let at = Located::new(f.text);
        artifacts.push(json!({"location": artifact}));
        results.extend(f.diagnostics.iter().map(|d| result(d, &artifact, &at)));
    }
    let notifications: Vec<Value> = invocation
        .failures
        .iter()
        .map(|f| json!({"level": "error", "message": {"text": f}}))
        .collect();
    let mut run = json!({
        "tool": {"driver": {
            "name": "contact-lint",
            "version": env!("CARGO_PKG_VERSION"),
            "informationUri": rules::HOMEPAGE,
            "rules": driver_rules,
        }},
        "invocations": [{
            "executionSuccessful": invocation.successful,
            "toolExecutionNotifications": notifications,
        }],
        "artifacts": artifacts,
        "columnKind": "unicodeCodePoints",
        "results": results,
    });
    if let Some(root) = &invocation.src_root {
        let dir = format!("{}/", root.trim_end_matches(['/', '\\']));
        run["originalUriBaseIds"] = json!({"%SRCROOT%": artifact_location(&dir)});
    }
    let value = json!({
        "$schema": "https://json.schemastore.org/sarif-2.1.0.json",
        "version": "2.1.0",
        "runs": [run],
    });
    super::json_text::pretty(&value)
}
