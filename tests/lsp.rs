//! The language server, in process: real JSON-RPC requests through
//! `LspService`, with asserted answers.

#[path = "lsp/harness.rs"]
mod harness;

use harness::{doc_position, find, Client};
use serde_json::{json, Value};

const URI: &str = "file:///tmp/model.contact";

/// A small model with a non-ASCII identifier and an emoji in a comment,
/// two states that both use the parameter name `a`.
const MODEL: &str = "// 😀 a model with θ
sensor x, y, θ
input θ, x
output y
const g = 2
state s1 \"first\" {
    param a, b
    let t = a*θ
    constraint y = t + b*x + g
    assume a > 0
}
state s2 {
    param a
    constraint y = a*x
}
";

async fn opened(capabilities: Value) -> Client {
    let mut c = Client::new();
    c.initialize(capabilities).await;
    c.open(URI, 1, MODEL).await;
    c
}

fn range_of(v: &Value) -> (u64, u64, u64, u64) {
    let r = if v.get("range").is_some() {
        &v["range"]
    } else {
        v
    };
    (
        r["start"]["line"].as_u64().unwrap(),
        r["start"]["character"].as_u64().unwrap(),
        r["end"]["line"].as_u64().unwrap(),
        r["end"]["character"].as_u64().unwrap(),
    )
}

#[tokio::test]
async fn initialize_advertises_features_and_negotiates_the_encoding() {
    let mut c = Client::new();
    let result = c
        .initialize(json!({"general": {"positionEncodings": ["utf-8", "utf-16"]}}))
        .await;
    let caps = &result["capabilities"];
    assert_eq!(caps["positionEncoding"], "utf-8");
    assert_eq!(caps["textDocumentSync"], 2, "incremental sync");
    for feature in [
        "hoverProvider",
        "inlayHintProvider",
        "codeActionProvider",
        "definitionProvider",
        "referencesProvider",
        "renameProvider",
        "documentSymbolProvider",
        "semanticTokensProvider",
        "completionProvider",
    ] {
        assert!(!caps[feature].is_null(), "{feature} missing");
    }
    let legend = &caps["semanticTokensProvider"]["legend"]["tokenTypes"];
    for t in [
        "sensor", "input", "output", "param", "const", "let", "keyword", "number", "comment",
    ] {
        assert!(
            legend.as_array().unwrap().contains(&json!(t)),
            "{t} not in legend"
        );
    }
    let mut d = Client::new();
    let result = d.initialize(json!({})).await;
    assert_eq!(result["capabilities"]["positionEncoding"], "utf-16");
}

#[tokio::test]
async fn definition_resolves_params_in_their_own_state() {
    let mut c = opened(json!({})).await;
    // `a` in s2's constraint goes to s2's `param a`, not s1's.
    let (line, col) = find(MODEL, "a*x", 0);
    let def = c
        .request("textDocument/definition", doc_position(URI, line, col))
        .await
        .unwrap();
    let (dl, dc) = find(MODEL, "param a\n", 0);
    assert_eq!(def["uri"], URI);
    assert_eq!(
        range_of(&def),
        (dl as u64, dc as u64 + 6, dl as u64, dc as u64 + 7)
    );
    // `θ` in the let (after a non-ASCII char on the line) goes to the sensor.
    let (line, col) = find(MODEL, "θ\n", 1);
    let def = c
        .request("textDocument/definition", doc_position(URI, line, col))
        .await
        .unwrap();
    assert_eq!(range_of(&def), (1, 13, 1, 14));
    // Nothing to find on a keyword or past the end of the file.
    let none = c
        .request("textDocument/definition", doc_position(URI, 4, 1))
        .await
        .unwrap();
    assert_eq!(none, Value::Null);
    let none = c
        .request("textDocument/definition", doc_position(URI, 400, 99))
        .await
        .unwrap();
    assert_eq!(none, Value::Null);
}

#[tokio::test]
async fn references_and_rename_in_utf8_columns() {
    let mut c = opened(json!({"general": {"positionEncodings": ["utf-8"]}})).await;
    // θ: declared on line 1, used by `input` and in the let of s1.
    let refs = c
        .request(
            "textDocument/references",
            json!({"textDocument": {"uri": URI}, "position": {"line": 2, "character": 6},
                   "context": {"includeDeclaration": true}}),
        )
        .await
        .unwrap();
    let ranges: Vec<_> = refs.as_array().unwrap().iter().map(range_of).collect();
    // Byte columns: `sensor x, y, ` is 13 bytes, `θ` is 2.
    let (let_line, _) = find(MODEL, "let t", 0);
    let let_col = "    let t = a*".len() as u64;
    assert_eq!(
        ranges,
        vec![
            (1, 13, 1, 15),
            (2, 6, 2, 8),
            (let_line as u64, let_col, let_line as u64, let_col + 2)
        ]
    );
    let edit = c
        .request(
            "textDocument/rename",
            json!({"textDocument": {"uri": URI}, "position": {"line": 1, "character": 13},
                   "newName": "theta"}),
        )
        .await
        .unwrap();
    let edits = edit["changes"][URI].as_array().unwrap();
    assert_eq!(edits.len(), 3);
    assert!(edits.iter().all(|e| e["newText"] == "theta"));
    // Renaming s1's `a` leaves s2's `a` alone.
    let (line, col) = find(MODEL, "a, b", 0);
    let edit = c
        .request(
            "textDocument/rename",
            json!({"textDocument": {"uri": URI}, "position": {"line": line, "character": col},
                   "newName": "alpha"}),
        )
        .await
        .unwrap();
    let lines: Vec<u64> = edit["changes"][URI]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| range_of(e).0)
        .collect();
    assert_eq!(lines, vec![6, 7, 9]);
    // A clash or a keyword is refused with an error, not a broken edit.
    let err = c
        .request(
            "textDocument/rename",
            json!({"textDocument": {"uri": URI}, "position": {"line": line, "character": col},
                   "newName": "b"}),
        )
        .await
        .unwrap_err();
    assert!(
        err["message"].as_str().unwrap().contains("already a param"),
        "{err}"
    );
    let err = c
        .request(
            "textDocument/rename",
            json!({"textDocument": {"uri": URI}, "position": {"line": line, "character": col},
                   "newName": "state"}),
        )
        .await
        .unwrap_err();
    assert!(err["message"]
        .as_str()
        .unwrap()
        .contains("not an identifier"));
}

#[tokio::test]
async fn document_symbols_list_states_with_their_params() {
    let mut c = opened(json!({})).await;
    let syms = c
        .request(
            "textDocument/documentSymbol",
            json!({"textDocument": {"uri": URI}}),
        )
        .await
        .unwrap();
    let outline: Vec<String> = syms
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let children: Vec<&str> = s["children"]
                .as_array()
                .map(|c| c.iter().map(|c| c["name"].as_str().unwrap()).collect())
                .unwrap_or_default();
            format!("{} {}", s["name"].as_str().unwrap(), children.join(","))
        })
        .collect();
    assert_eq!(outline, ["x ", "y ", "θ ", "g ", "s1 a,b,t", "s2 a"]);
}

/// Decodes semantic tokens into (line, start, length, type name).
fn decode(data: &[Value], legend: &[Value]) -> Vec<(u64, u64, u64, String)> {
    let mut out = Vec::new();
    let (mut line, mut col) = (0, 0);
    for t in data.chunks(5) {
        let dl = t[0].as_u64().unwrap();
        let ds = t[1].as_u64().unwrap();
        line += dl;
        col = if dl == 0 { col + ds } else { ds };
        let ty = legend[t[3].as_u64().unwrap() as usize].as_str().unwrap();
        out.push((line, col, t[2].as_u64().unwrap(), ty.to_string()));
    }
    out
}

#[tokio::test]
async fn semantic_tokens_classify_every_name_in_utf16() {
    let mut c = Client::new();
    let init = c.initialize(json!({})).await;
    let legend = init["capabilities"]["semanticTokensProvider"]["legend"]["tokenTypes"]
        .as_array()
        .unwrap()
        .clone();
    c.open(URI, 1, MODEL).await;
    let toks = c
        .request(
            "textDocument/semanticTokens/full",
            json!({"textDocument": {"uri": URI}}),
        )
        .await
        .unwrap();
    let toks = decode(toks["data"].as_array().unwrap(), &legend);
    let line = |n: u64| -> Vec<(u64, u64, String)> {
        toks.iter()
            .filter(|t| t.0 == n)
            .map(|t| (t.1, t.2, t.3.clone()))
            .collect()
    };
    // The comment: 2 + 1 + 2 (emoji) + ... UTF-16 units.
    let comment_len = MODEL.lines().next().unwrap().encode_utf16().count() as u64;
    assert_eq!(line(0), vec![(0, comment_len, "comment".into())]);
    let s = |v: &[(u64, u64, &str)]| -> Vec<(u64, u64, String)> {
        v.iter().map(|(a, b, c)| (*a, *b, c.to_string())).collect()
    };
    assert_eq!(
        line(1),
        s(&[
            (0, 6, "keyword"),
            (7, 1, "input"),
            (10, 1, "output"),
            (13, 1, "input")
        ])
    );
    assert_eq!(
        line(4),
        s(&[(0, 5, "keyword"), (6, 1, "const"), (10, 1, "number")])
    );
    assert_eq!(
        line(5),
        s(&[(0, 5, "keyword"), (6, 2, "state"), (9, 7, "string")])
    );
    assert_eq!(
        line(9),
        s(&[(4, 6, "keyword"), (11, 1, "param"), (15, 1, "number")])
    );
}

#[tokio::test]
async fn completion_offers_keywords_and_names_in_scope() {
    let mut c = opened(json!({})).await;
    let labels = |v: &Value| -> Vec<String> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|i| i["label"].as_str().unwrap().to_string())
            .collect()
    };
    // Inside s2: its own params, the globals, the state keywords.
    let (line, col) = find(MODEL, "a*x", 0);
    let items = c
        .request("textDocument/completion", doc_position(URI, line, col))
        .await
        .unwrap();
    let got = labels(&items);
    for want in [
        "param",
        "constraint",
        "assume",
        "let",
        "a",
        "x",
        "y",
        "θ",
        "g",
        "sin",
    ] {
        assert!(
            got.contains(&want.to_string()),
            "{want} missing from {got:?}"
        );
    }
    for not in ["b", "t", "state", "sensor"] {
        assert!(
            !got.contains(&not.to_string()),
            "{not} offered in s2: {got:?}"
        );
    }
    // At the top level: top-level keywords, no params.
    let items = c
        .request("textDocument/completion", doc_position(URI, 4, 0))
        .await
        .unwrap();
    let got = labels(&items);
    assert!(got.contains(&"state".to_string()) && got.contains(&"sensor".to_string()));
    assert!(!got.contains(&"a".to_string()) && !got.contains(&"constraint".to_string()));
}

#[tokio::test]
async fn requests_for_unopened_documents_and_bad_positions_do_not_fail() {
    let mut c = opened(json!({})).await;
    let other = "file:///nowhere.contact";
    for (method, params) in [
        ("textDocument/hover", doc_position(other, 0, 0)),
        ("textDocument/definition", doc_position(other, 0, 0)),
        ("textDocument/completion", doc_position(other, 0, 0)),
        (
            "textDocument/documentSymbol",
            json!({"textDocument": {"uri": other}}),
        ),
        (
            "textDocument/semanticTokens/full",
            json!({"textDocument": {"uri": other}}),
        ),
        (
            "textDocument/inlayHint",
            json!({"textDocument": {"uri": other}, "range": {
                "start": {"line": 0, "character": 0}, "end": {"line": 9, "character": 0}}}),
        ),
    ] {
        let r = c.request(method, params).await;
        assert_eq!(r, Ok(Value::Null), "{method}");
    }
    // Past the end of a line and of the file.
    for (line, col) in [(0, 999), (999, 0), (u32::MAX, u32::MAX)] {
        c.request("textDocument/hover", doc_position(URI, line, col))
            .await
            .unwrap();
        c.request("textDocument/completion", doc_position(URI, line, col))
            .await
            .unwrap();
    }
    // An edit of an unopened document is ignored; an edit past the end of
    // the file appends.
    c.edit(other, 2, [0, 0, 0, 0], "x").await;
    c.edit(URI, 2, [999, 0, 999, 5], "// end").await;
    let syms = c
        .request(
            "textDocument/documentSymbol",
            json!({"textDocument": {"uri": URI}}),
        )
        .await
        .unwrap();
    assert_eq!(syms.as_array().unwrap().len(), 6);
    // An unknown method is an error response, not a crash.
    let err = c
        .request("contactLint/noSuchThing", json!({}))
        .await
        .unwrap_err();
    assert_eq!(err["code"], -32601);
    assert_eq!(c.request("shutdown", Value::Null).await, Ok(Value::Null));
}
