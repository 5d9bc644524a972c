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

// ---------------------------------------------------------------------
// With the analysis: the paper's example and a generated 20-state file.

const PAPER_URI: &str = "file:///tmp/paper/peg_in_hole.contact";

fn paper() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/peg_in_hole.contact"
    ))
    .unwrap()
}

/// Opens the paper's example and waits for the end of its analysis.
async fn paper_analysed() -> (Client, String) {
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    let text = paper();
    c.open(PAPER_URI, 1, &text).await;
    c.analysis_finished(1).await;
    (c, text)
}

fn rules_of(diags: &[Value]) -> Vec<String> {
    diags
        .iter()
        .map(|d| d["code"].as_str().unwrap().to_string())
        .collect()
}

#[tokio::test]
async fn syntax_diagnostics_come_at_once_and_analysis_ones_as_they_arrive() {
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    let text = paper();
    c.open(PAPER_URI, 1, &text).await;
    // The first publication is the front end's: nothing to report.
    let first = c.diagnostics(1, |_| true).await;
    assert_eq!(first, Vec::<Value>::new());
    // Then the warnings of the analysis, state by state.
    let diags = c
        .diagnostics(1, |d| {
            rules_of(d)
                .iter()
                .filter(|r| *r == "local-identifiability")
                .count()
                >= 6
        })
        .await;
    let p1 = diags
        .iter()
        .find(|d| d["message"].as_str().unwrap().contains("p1"))
        .expect("a warning about p1");
    assert_eq!(p1["source"], "contact-lint");
    assert_eq!(p1["severity"], 2);
    let (line, col) = find(&text, "p1, p2", 0);
    assert_eq!(
        range_of(p1),
        (line as u64, col as u64, line as u64, col as u64 + 2)
    );
    c.analysis_finished(1).await;

    // A syntax error is reported at once for the new version.
    let (line, _) = find(&text, "constraint p1^2", 0);
    c.edit(PAPER_URI, 2, [line, 4, line, 14], "constraint *")
        .await;
    let diags = c.diagnostics(2, |d| !d.is_empty()).await;
    assert!(
        rules_of(&diags).contains(&"syntax-error".to_string()),
        "{diags:?}"
    );
}

#[tokio::test]
async fn hovers_explain_params_states_outputs_constraints_and_rules() {
    let (mut c, text) = paper_analysed().await;
    let hover = |v: Value| v["contents"]["value"].as_str().unwrap_or("").to_string();

    let (line, col) = find(&text, "p1, p2", 0);
    let h = hover(
        c.request("textDocument/hover", doc_position(PAPER_URI, line, col))
            .await
            .unwrap(),
    );
    assert!(
        h.starts_with("**param `p1`** of state `vertex_on_edge`"),
        "{h}"
    );
    assert!(h.contains("locally identifiable: 2 values"), "{h}");
    assert!(h.contains("-p1"), "solution map missing: {h}");
    // The cursor is also on the warning: its rule is explained.
    assert!(h.contains("**local-identifiability** (warning)"), "{h}");

    let (line, col) = find(&text, "vertex_on_edge", 0);
    let h = hover(
        c.request("textDocument/hover", doc_position(PAPER_URI, line, col + 3))
            .await
            .unwrap(),
    );
    assert!(h.contains("locally identifiable (2 solutions)"), "{h}");
    assert!(h.contains("| `p3` | global |"), "{h}");
    assert!(h.contains("- `edge_on_vertex`: distinguishable"), "{h}");

    let (line, col) = find(&text, "output ry", 0);
    let h = hover(
        c.request("textDocument/hover", doc_position(PAPER_URI, line, col + 7))
            .await
            .unwrap(),
    );
    assert!(h.starts_with("**output `ry`**"), "{h}");
    assert!(h.contains("*state `vertex_on_edge`*") && h.contains("*state `edge_on_vertex`*"));
    assert!(h.contains("minimum order m = 2"), "{h}");
    assert!(h.contains("| `a_10` | `ry` |"), "{h}");

    let (line, col) = find(&text, "constraint p5", 0);
    let h = hover(
        c.request("textDocument/hover", doc_position(PAPER_URI, line, col + 2))
            .await
            .unwrap(),
    );
    assert!(h.contains("with sensors (part of F(p, s) = 0)"), "{h}");
    assert!(h.contains("input-output form") && h.contains("ry ="), "{h}");

    let (line, col) = find(&text, "constraint p1^2", 0);
    let h = hover(
        c.request("textDocument/hover", doc_position(PAPER_URI, line, col + 2))
            .await
            .unwrap(),
    );
    assert!(h.contains("on the parameters only"), "{h}");
}

#[tokio::test]
async fn inlay_hints_show_each_params_class() {
    let (mut c, text) = paper_analysed().await;
    let hints = c
        .request(
            "textDocument/inlayHint",
            json!({"textDocument": {"uri": PAPER_URI}, "range": {
                "start": {"line": 0, "character": 0}, "end": {"line": 15, "character": 0}}}),
        )
        .await
        .unwrap();
    let got: Vec<(u64, u64, String)> = hints
        .as_array()
        .unwrap()
        .iter()
        .map(|h| {
            (
                h["position"]["line"].as_u64().unwrap(),
                h["position"]["character"].as_u64().unwrap(),
                h["label"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let at = |name: &str| {
        let (l, c) = find(&text, name, 0);
        (l as u64, c as u64 + 2)
    };
    let want: Vec<(u64, u64, String)> = [
        ("p1,", "local ×2"),
        ("p2 ", "local ×2"),
        ("p3,", "global"),
        ("p4 ", "global"),
        ("p5 ", "local ×2"),
    ]
    .iter()
    .map(|(n, l)| {
        let (line, col) = at(n);
        (line, col, l.to_string())
    })
    .collect();
    assert_eq!(got, want);
}

#[tokio::test]
async fn code_actions_offer_the_verified_fix_and_the_allow_comment() {
    let (mut c, text) = paper_analysed().await;
    let (line, col) = find(&text, "p1, p2", 0);
    let actions = c
        .request(
            "textDocument/codeAction",
            json!({"textDocument": {"uri": PAPER_URI},
                   "range": {"start": {"line": line, "character": col},
                             "end": {"line": line, "character": col}},
                   "context": {"diagnostics": []}}),
        )
        .await
        .unwrap();
    let actions = actions.as_array().unwrap();
    let titles: Vec<&str> = actions
        .iter()
        .map(|a| a["title"].as_str().unwrap())
        .collect();
    let allow = actions
        .iter()
        .find(|a| a["title"] == "Allow `local-identifiability` in state `vertex_on_edge`")
        .unwrap_or_else(|| panic!("no allow action in {titles:?}"));
    let edit = &allow["edit"]["changes"][PAPER_URI][0];
    let (state_line, _) = find(&text, "state vertex_on_edge", 0);
    assert_eq!(
        edit["newText"],
        "// contact-lint: allow(local-identifiability)\n"
    );
    assert_eq!(range_of(edit), (state_line as u64, 0, state_line as u64, 0));
    assert_eq!(allow["diagnostics"][0]["code"], "local-identifiability");
    // The fix the analysis verified: the sign of the normal.
    let fix = actions
        .iter()
        .find(|a| a["isPreferred"] == true)
        .unwrap_or_else(|| panic!("no verified fix in {titles:?}"));
    let new_text = fix["edit"]["changes"][PAPER_URI][0]["newText"]
        .as_str()
        .unwrap();
    assert!(new_text.contains("assume p"), "{new_text}");

    // Applying the allow edit silences the rule in that state only.
    c.edit(
        PAPER_URI,
        2,
        [state_line, 0, state_line, 0],
        "// contact-lint: allow(local-identifiability)\n",
    )
    .await;
    c.analysis_finished(2).await;
    let (version, diags) = c.latest_diagnostics();
    assert_eq!(version, 2);
    let messages: Vec<&str> = diags
        .iter()
        .map(|d| d["message"].as_str().unwrap())
        .collect();
    assert!(messages.iter().all(|m| !m.contains("p1")), "{messages:?}");
    assert!(messages.iter().any(|m| m.contains("q1")), "{messages:?}");
}

/// `n` states with distinct output functions (so every pair is
/// distinguishable) and a global parameter pair each.
fn generated(n: usize) -> String {
    let mut s = String::from("sensor x, f\ninput x\noutput f\n");
    for i in 0..n {
        s += &format!(
            "state s{i} {{\n    param k{i}, c{i}\n    constraint f = k{i}*x^{} + c{i}\n}}\n",
            i + 1
        );
    }
    s
}

#[tokio::test]
async fn an_edit_reanalyses_only_its_state_and_its_pairs() {
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    let uri = "file:///tmp/gen/twenty.contact";
    let text = generated(20);
    c.open(uri, 1, &text).await;
    let first = c.analysis_finished(1).await;
    assert_eq!(first["cacheMisses"], 20 + 190, "{first}");
    assert_eq!(first["cacheHits"], 0, "{first}");

    // A change to s7's constraint: s7 and its 19 pairs are new.
    let (line, _) = find(&text, "constraint f = k7*", 0);
    c.replace_line(uri, 2, line, "    constraint f = k7*x^8 + c7 + 1")
        .await;
    let second = c.analysis_finished(2).await;
    assert_eq!(second["cacheMisses"], 1 + 19, "{second}");
    assert_eq!(second["cacheHits"], 19 + 171, "{second}");

    // A comment and blank lines: nothing is analysed again.
    c.edit(uri, 3, [0, 0, 0, 0], "// twenty states\n\n").await;
    let third = c.analysis_finished(3).await;
    assert_eq!(third["cacheMisses"], 0, "{third}");
    assert_eq!(third["cacheHits"], 20 + 190, "{third}");
}

#[tokio::test]
async fn after_fifty_rapid_edits_the_last_versions_diagnostics_win() {
    let mut c = Client::new();
    c.initialize_with(
        json!({"window": {"workDoneProgress": true}}),
        json!({"analysisEvents": true}),
    )
    .await;
    let text = paper();
    c.open(PAPER_URI, 1, &text).await;
    let (line, _) = find(&text, "- p1*rx - p2*ry = 0", 0);
    for v in 2..=51 {
        // Each version has another constant: every analysis is new work,
        // cancelled by the next edit.
        c.replace_line(
            PAPER_URI,
            v,
            line,
            &format!("               - p1*rx - p2*ry = {v}"),
        )
        .await;
    }
    c.analysis_finished(51).await;
    // The server may still flush publications queued before the end.
    tokio::time::sleep(std::time::Duration::from_millis(200)).await;
    c.drain();
    let versions: Vec<i64> = c
        .seen
        .iter()
        .filter(|m| m.method == "textDocument/publishDiagnostics")
        .map(|m| m.params["version"].as_i64().unwrap())
        .collect();
    assert!(
        versions.windows(2).all(|w| w[0] <= w[1]),
        "stale after newer: {versions:?}"
    );
    assert_eq!(versions.last(), Some(&51));
    // The last publication carries the analysis of version 51.
    let last = c
        .seen
        .iter()
        .rev()
        .find(|m| m.method == "textDocument/publishDiagnostics")
        .unwrap();
    let rules = rules_of(last.params["diagnostics"].as_array().unwrap());
    assert!(
        rules.contains(&"local-identifiability".to_string()),
        "{rules:?}"
    );
    // Work done progress was created by the server and ended.
    assert!(c
        .seen
        .iter()
        .any(|m| m.method == "window/workDoneProgress/create" && m.is_request));
    assert!(c
        .seen
        .iter()
        .any(|m| m.method == "$/progress" && m.params["value"]["kind"] == "end"));
}

#[tokio::test]
async fn configuration_is_read_per_folder_and_reloaded_when_it_changes() {
    let dir = std::env::temp_dir().join(format!("contact-lint-lsp-config-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("peg.contact");
    let config = dir.join("contact-lint.toml");
    std::fs::write(&config, "[rules]\nlocal-identifiability = \"error\"\n").unwrap();
    let uri = format!("file://{}", file.display());
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    c.open(&uri, 1, &paper()).await;
    c.analysis_finished(1).await;
    let (_, diags) = c.latest_diagnostics();
    let local: Vec<&Value> = diags
        .iter()
        .filter(|d| d["code"] == "local-identifiability")
        .collect();
    assert_eq!(local.len(), 6, "{diags:?}");
    assert!(local.iter().all(|d| d["severity"] == 1), "{diags:?}");
    // Turned off: the reload publishes again without them.
    std::fs::write(&config, "[rules]\nlocal-identifiability = \"off\"\n").unwrap();
    c.notify(
        "workspace/didChangeWatchedFiles",
        json!({"changes": [{"uri": format!("file://{}", config.display()), "type": 2}]}),
    )
    .await;
    let diags = c
        .diagnostics(1, |d| {
            !rules_of(d).contains(&"local-identifiability".to_string())
        })
        .await;
    assert!(diags.is_empty(), "{diags:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[tokio::test]
async fn formatting_replaces_the_document_with_its_canonical_form() {
    let mut c = Client::new();
    c.initialize(json!({})).await;
    let messy = "sensor   x,y\ninput x\noutput y\nstate s {param a constraint y=a*x}\n";
    c.open(URI, 1, messy).await;
    let edits = c
        .request(
            "textDocument/formatting",
            json!({"textDocument": {"uri": URI}, "options": {"tabSize": 4, "insertSpaces": true}}),
        )
        .await
        .unwrap();
    let edits = edits.as_array().unwrap();
    assert_eq!(edits.len(), 1);
    assert_eq!(range_of(&edits[0]), (0, 0, 4, 0));
    let formatted = edits[0]["newText"].as_str().unwrap();
    assert_eq!(
        Some(formatted.to_string()),
        contact_lint::syntax::format::format(messy)
    );
    assert!(formatted.contains("sensor x, y"), "{formatted}");
    // A file with a syntax error is left alone.
    c.edit(URI, 2, [3, 0, 3, 0], "const = \n").await;
    let none = c
        .request(
            "textDocument/formatting",
            json!({"textDocument": {"uri": URI}, "options": {"tabSize": 4, "insertSpaces": true}}),
        )
        .await
        .unwrap();
    assert_eq!(none, Value::Null);
}

#[tokio::test]
async fn a_parameter_hover_names_the_translations_that_move_it() {
    const URI: &str = "file:///tmp/spring/spring_contact.contact";
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/spring_contact.contact"
    ))
    .unwrap();
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    c.open(URI, 1, &text).await;
    c.analysis_finished(1).await;
    let hover = |v: Value| v["contents"]["value"].as_str().unwrap_or("").to_string();
    // preloaded_spring's `param k, x0, f0`: x0 slides with f0, k does not.
    let (line, col) = find(&text, "k, x0, f0", 0);
    let on = |c: u32| doc_position(URI, line, c);
    let x0 = hover(c.request("textDocument/hover", on(col + 3)).await.unwrap());
    assert!(
        x0.contains("outputs unchanged along:\n- `x0 -> x0 + s, f0 -> f0 + s*k`"),
        "{x0}"
    );
    let k = hover(c.request("textDocument/hover", on(col)).await.unwrap());
    assert!(!k.contains("outputs unchanged along"), "{k}");
}

/// The hover at `needle` (+ `offset` characters) of an example file, once
/// its analysis has finished.
async fn example_hover(file: &str, needle: &str, offset: u32) -> String {
    let uri = format!("file:///tmp/hover/{file}");
    let path = format!("{}/examples/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    c.open(&uri, 1, &text).await;
    c.analysis_finished(1).await;
    let (line, col) = find(&text, needle, 0);
    let hover = c
        .request("textDocument/hover", doc_position(&uri, line, col + offset))
        .await
        .unwrap();
    hover["contents"]["value"]
        .as_str()
        .unwrap_or("")
        .to_string()
}

/// The hover of an output shows the Taylor coefficients with the same
/// expansion-point names as the CLI: `x_0` where a parameter is `x0`.
#[tokio::test]
async fn the_output_hover_names_the_expansion_point_apart_from_parameters() {
    // `output f` on line 3.
    let value = example_hover("spring_contact.contact", "output f", 7).await;
    assert!(value.contains("k*x_0"), "{value}");
    assert!(!value.contains("k*x0 + k*x0"), "{value}");
}

/// The hover of an angle output shows the angle's own Taylor coefficients
/// (compliant_wrist.contact: dphi/dtau = 1/(w*cos(phi0 - beta)) by hand).
#[tokio::test]
async fn the_hover_of_an_angle_output_shows_the_angles_coefficients() {
    let value = example_hover("compliant_wrist.contact", "output phi", 7).await;
    assert!(
        value.contains(
            "| `α = (1)` | `phi` | `1/(w*cos(beta)*cos(phi0) + w*sin(beta)*sin(phi0))` | ✓ |"
        ),
        "{value}"
    );
}

#[tokio::test]
async fn show_report_writes_the_page_of_the_open_document() {
    let mut c = Client::new();
    let result = c.initialize(json!({})).await;
    assert_eq!(
        result["capabilities"]["executeCommandProvider"]["commands"],
        json!(["contact-lint.showReport"])
    );
    let text = paper();
    c.open(PAPER_URI, 1, &text).await;
    let path = c
        .request(
            "workspace/executeCommand",
            json!({"command": "contact-lint.showReport", "arguments": [PAPER_URI]}),
        )
        .await
        .expect("the command succeeds");
    let path = path.as_str().expect("a path");
    assert!(path.ends_with(".html"), "{path}");
    let page = std::fs::read_to_string(path).unwrap();
    // The paper's pair, both ways, distinguishable; a card per state.
    assert_eq!(
        page.matches("data-verdict=\"distinguishable\" data-row=")
            .count(),
        2
    );
    assert!(page.contains("data-state=\"vertex_on_edge\" data-class=\"local\""));
    assert!(page.contains("data-state=\"edge_on_vertex\" data-class=\"local\""));
    assert!(page.contains("/tmp/paper/peg_in_hole.contact"));
    // An edit shows in the next report: the second state gone.
    let (line, _) = find(&text, "state edge_on_vertex", 0);
    let end = text.lines().count() as u32;
    c.edit(PAPER_URI, 2, [line, 0, end, 0], "").await;
    let again = c
        .request(
            "workspace/executeCommand",
            json!({"command": "contact-lint.showReport", "arguments": [PAPER_URI]}),
        )
        .await
        .unwrap();
    assert_eq!(again, json!(path), "one file per document");
    let page = std::fs::read_to_string(path).unwrap();
    assert!(!page.contains("edge_on_vertex"));
    assert!(page.contains("data-state=\"vertex_on_edge\""));
    // Unknown commands and documents are errors, not panics.
    let unknown = c
        .request(
            "workspace/executeCommand",
            json!({"command": "nope", "arguments": []}),
        )
        .await;
    assert_eq!(unknown.unwrap_err()["code"], -32602);
    let closed = c
        .request(
            "workspace/executeCommand",
            json!({"command": "contact-lint.showReport", "arguments": ["file:///tmp/none.contact"]}),
        )
        .await;
    assert_eq!(closed.unwrap_err()["code"], -32602);
}
