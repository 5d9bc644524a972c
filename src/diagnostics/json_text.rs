//! Pretty JSON text with keys in a reading order (`schema` first, `rule`
//! before `message`, `line` before `column`) rather than serde_json's
//! alphabetical maps. Only the text changes: the values are the same.

use serde_json::Value;
use std::fmt::Write;

/// Keys in the order they are printed; other keys follow alphabetically.
const ORDER: &[&str] = &[
    "$schema",
    "schema",
    "version",
    "files",
    "path",
    "analyzed",
    "inputs",
    "outputs",
    "runs",
    "tool",
    "driver",
    "informationUri",
    "id",
    "ruleId",
    "ruleIndex",
    "level",
    "rule",
    "severity",
    "name",
    "states",
    "identifiability",
    "solutions",
    "values",
    "images",
    "params",
    "exact",
    "taylor",
    "min_order",
    "order_used",
    "output",
    "index",
    "value",
    "decisive",
    "coefficients",
    "verdict",
    "special",
    "general",
    "witness",
    "message",
    "text",
    "state",
    "start",
    "end",
    "line",
    "column",
    "startLine",
    "startColumn",
    "endLine",
    "endColumn",
    "locations",
    "physicalLocation",
    "artifactLocation",
    "uri",
    "region",
    "labels",
    "help",
    "fix",
    "title",
    "edits",
    "new_text",
];

fn rank(key: &str) -> usize {
    ORDER.iter().position(|k| *k == key).unwrap_or(ORDER.len())
}

/// `value` as indented JSON text ending in a newline.
pub fn pretty(value: &Value) -> String {
    let mut out = String::new();
    write_value(&mut out, value, 0);
    out.push('\n');
    out
}

fn write_value(out: &mut String, value: &Value, depth: usize) {
    let indent = |out: &mut String, d: usize| {
        out.push('\n');
        for _ in 0..d {
            out.push_str("  ");
        }
    };
    match value {
        Value::Array(items) if !items.is_empty() => {
            out.push('[');
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                indent(out, depth + 1);
                write_value(out, item, depth + 1);
            }
            indent(out, depth);
            out.push(']');
        }
        Value::Object(map) if !map.is_empty() => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort_by(|a, b| (rank(a), a.as_str()).cmp(&(rank(b), b.as_str())));
            out.push('{');
            for (i, key) in keys.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                indent(out, depth + 1);
                let _ = write!(out, "{}: ", Value::String((*key).clone()));
                write_value(out, &map[key.as_str()], depth + 1);
            }
            indent(out, depth);
            out.push('}');
        }
        // Scalars and empty containers: serde_json's own text.
        other => {
            let _ = write!(out, "{other}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn reorders_keys_and_round_trips() {
        let v = json!({"files": [], "schema": "s", "zeta": {"b": 1, "a": "x\"y"}, "e": [1, {}]});
        let text = pretty(&v);
        assert_eq!(
            text,
            "{\n  \"schema\": \"s\",\n  \"files\": [],\n  \"e\": [\n    1,\n    {}\n  ],\n  \"zeta\": {\n    \"a\": \"x\\\"y\",\n    \"b\": 1\n  }\n}\n"
        );
        let back: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back, v);
    }
}
