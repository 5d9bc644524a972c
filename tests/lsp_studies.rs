//! The design studies in the editor (issue 20), in scripted LSP sessions:
//! the hover on the `input` line (the excitation study, in the background,
//! per version) and the checked role change offered on an
//! indistinguishable pair.

#[path = "lsp/harness.rs"]
mod harness;

use harness::{doc_position, find, Client};
use serde_json::{json, Value};
use std::time::Duration;

/// A study is many analyses, each with the server's own limits; on a
/// shared machine in a debug build the whole can take minutes.
const STUDY_WAIT: Duration = Duration::from_secs(600);

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

async fn opened(uri: &str, text: &str) -> Client {
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    c.open(uri, 1, text).await;
    c.analysis_finished(1).await;
    c
}

async fn hover(c: &mut Client, uri: &str, line: u32, col: u32) -> String {
    let h = c
        .request("textDocument/hover", doc_position(uri, line, col))
        .await
        .unwrap();
    h["contents"]["value"].as_str().unwrap_or("").to_string()
}

async fn study_finished(c: &mut Client, version: i32, study: &str) {
    c.wait_for_within("contactLint/studyFinished", STUDY_WAIT, |p| {
        p["version"] == json!(version) && p["study"] == study
    })
    .await;
}

/// The line of `text` that starts with `start`, in the section of `block`.
fn line_in<'a>(text: &'a str, block: &str, start: &str) -> &'a str {
    let from = text
        .find(block)
        .unwrap_or_else(|| panic!("no `{block}` in {text}"));
    text[from..]
        .lines()
        .skip(1)
        .take_while(|l| !l.is_empty())
        .find(|l| l.starts_with(start))
        .unwrap_or_else(|| panic!("no `{start}` under `{block}` in {text}"))
}

const PEG_URI: &str = "file:///tmp/studies/peg_in_hole.contact";

/// The paper's file, inputs theta and rx (as in tests/study.rs, with
/// A = p1*p3 + p2*p4, B = p2*p3 - p1*p4, p1^2 + p2^2 = 1):
/// - vertex_on_edge, theta held at c, only rx moving: ry = K - (p1/p2)*rx
///   with K = (p5 - A*cos(c) - B*sin(c))/p2: p1/p2 and K, two numbers for
///   a four-dimensional parameter set: unidentifiable, so theta must be
///   excited to keep the paper's two solutions (local).
/// - vertex_on_edge, rx held at c, only theta moving: ry = K0 -
///   (A/p2)*cos(theta) - (B/p2)*sin(theta), K0 = (p5 - p1*c)/p2: three
///   numbers, and for every (p1, p2) on the circle p3, p4, p5 follow: a
///   curve of solutions, unidentifiable: rx must be excited too. That cell
///   is positive-dimensional and takes the analysis tens of seconds, more
///   than the server's per-state limit, so the hover may say it is
///   inconclusive (with the limit) but never that rx may be held.
/// - the pair, rx held (only theta moving): vertex_on_edge's output is a
///   sinusoid plus a constant, edge_on_vertex's N/D with D = q1*sin(theta)
///   + q2*cos(theta), a sinusoid only where D divides N (q5 = 0):
///   distinguishable, so rx need not be excited for the pair; theta held,
///   both outputs are lines in rx with free slope and intercept:
///   indistinguishable, so theta must be excited.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_input_hover_says_which_inputs_must_be_excited_in_the_papers_file() {
    let text = read("examples/peg_in_hole.contact");
    let mut c = opened(PEG_URI, &text).await;
    let (line, col) = find(&text, "input theta", 0);
    // The study starts with the first hover and the hover does not wait.
    let first = hover(&mut c, PEG_URI, line, col).await;
    assert!(first.contains("excitation study running…"), "{first}");
    study_finished(&mut c, 1, "excitation").await;

    let value = hover(&mut c, PEG_URI, line, col).await;
    eprintln!("{value}");
    assert!(!value.contains("running…"), "{value}");
    let state = "*state `vertex_on_edge`* (local)";
    assert_eq!(
        line_in(&value, state, "- `theta`"),
        "- `theta`: must be excited — held, the state is unidentifiable"
    );
    let rx = line_in(&value, state, "- `rx`");
    assert!(
        rx == "- `rx`: must be excited — held, the state is unidentifiable"
            || (rx.starts_with("- `rx`: inconclusive — held: ") && rx.contains("limit")),
        "{rx}"
    );
    let pair = "*pair `vertex_on_edge` / `edge_on_vertex`* (distinguishable)";
    // Its verification (the reproducing point generic) may run out of
    // time in a debug build, and with theta held the solutions are not
    // finitely many over a region of five free coordinates, whose parts
    // are not all visited: inconclusive then, never "may be held".
    let theta_pair = line_in(&value, pair, "- `theta`");
    assert!(
        theta_pair == "- `theta`: must be excited — held, the pair is indistinguishable"
            || (theta_pair.starts_with("- `theta`: inconclusive — held: ")
                && (theta_pair.contains("limit") || theta_pair.contains("not all visited"))),
        "{theta_pair}"
    );
    let rx_pair = line_in(&value, pair, "- `rx`");
    assert!(
        rx_pair.starts_with("- `rx`: need not be excited (held, still distinguishable")
            || (rx_pair.starts_with("- `rx`: inconclusive — held: ") && rx_pair.contains("limit")),
        "{rx_pair}"
    );

    // On one input's name: its Taylor table, then its row of the study.
    let (line, col) = find(&text, "rx", 2);
    assert_eq!(line, find(&text, "input theta", 0).0);
    let on_rx = hover(&mut c, PEG_URI, line, col).await;
    assert!(on_rx.starts_with("**input `rx`**"), "{on_rx}");
    assert!(
        on_rx.contains("- `rx`:") && !on_rx.contains("- `theta`:"),
        "{on_rx}"
    );

    // Kept for the version: the same answer without a second study; an
    // edit starts over (the new version's study runs on the next hover).
    assert_eq!(hover(&mut c, PEG_URI, line, 0).await, value);
    c.edit(PEG_URI, 2, [0, 0, 0, 0], "// edited\n").await;
    let again = hover(&mut c, PEG_URI, line + 1, 0).await;
    assert!(again.contains("excitation study running…"), "{again}");
}

fn range_of(v: &Value) -> [u64; 4] {
    let r = &v["range"];
    [
        r["start"]["line"].as_u64().unwrap(),
        r["start"]["character"].as_u64().unwrap(),
        r["end"]["line"].as_u64().unwrap(),
        r["end"]["character"].as_u64().unwrap(),
    ]
}

/// `text` with LSP text edits (ASCII text: columns are bytes) applied.
fn applied(text: &str, edits: &[Value]) -> String {
    let offset = |line: u64, col: u64| -> usize {
        let start: usize = text
            .split_inclusive('\n')
            .take(line as usize)
            .map(str::len)
            .sum();
        start + col as usize
    };
    let mut spans: Vec<(usize, usize, &str)> = edits
        .iter()
        .map(|e| {
            let [l0, c0, l1, c1] = range_of(e);
            (
                offset(l0, c0),
                offset(l1, c1),
                e["newText"].as_str().unwrap(),
            )
        })
        .collect();
    spans.sort_by_key(|s| std::cmp::Reverse(s.0));
    let mut out = text.to_string();
    for (a, b, t) in spans {
        out.replace_range(a..b, t);
    }
    out
}

/// The two models of tests/data/study/ (derivations in their headers):
/// with the file's roles (inputs x, y; output z) the pair is
/// indistinguishable; with inputs x, z and output y it is distinguishable
/// (tests/study.rs checks that split in the roles study). The code action
/// on the pair's diagnostic offers that change, its edit rewrites the two
/// lists, and the edited file, analysed by the server, has the pair
/// distinguishable.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_role_change_separating_an_indistinguishable_pair_is_offered_checked() {
    for (file, a, b) in [
        ("ledge_or_wall", "curved_wall", "flat_wall"),
        ("ramp_or_rail", "inclined_rail", "straight_rail"),
    ] {
        let uri = format!("file:///tmp/studies/{file}.contact");
        let text = read(&format!("tests/data/study/{file}.contact"));
        let mut c = opened(&uri, &text).await;
        study_finished(&mut c, 1, "roles").await;
        let (_, diags) = c.latest_diagnostics();
        let pair_diag = diags
            .iter()
            .find(|d| d["code"] == "indistinguishable-states")
            .unwrap_or_else(|| panic!("{file}: no indistinguishable-states in {diags:?}"));
        let [l, col, _, _] = range_of(pair_diag);
        let actions = c
            .request(
                "textDocument/codeAction",
                json!({"textDocument": {"uri": uri},
                       "range": {"start": {"line": l, "character": col},
                                 "end": {"line": l, "character": col}},
                       "context": {"diagnostics": []}}),
            )
            .await
            .unwrap();
        let title = format!("Make `z` an input and `y` an output (separates {a} and {b})");
        let action = actions
            .as_array()
            .unwrap()
            .iter()
            .find(|x| x["title"] == title.as_str())
            .unwrap_or_else(|| panic!("{file}: no `{title}` in {actions:#}"));
        assert_eq!(action["diagnostics"][0]["code"], "indistinguishable-states");
        let edits = action["edit"]["changes"][uri.as_str()]
            .as_array()
            .unwrap()
            .clone();
        let new_text = applied(&text, &edits);
        assert_eq!(
            new_text,
            text.replace("input x, y\noutput z\n", "input x, z\noutput y\n"),
            "{file}"
        );

        c.notify(
            "textDocument/didChange",
            json!({"textDocument": {"uri": uri, "version": 2},
                   "contentChanges": [{"text": new_text}]}),
        )
        .await;
        c.analysis_finished(2).await;
        let (version, diags) = c.latest_diagnostics();
        assert_eq!(version, 2);
        let codes: Vec<&str> = diags.iter().filter_map(|d| d["code"].as_str()).collect();
        assert!(
            !codes.contains(&"indistinguishable-states"),
            "{file}: {codes:?}"
        );
        let (line, col) = find(&new_text, &format!("state {a}"), 0);
        let on_state = hover(&mut c, &uri, line, col + 6).await;
        assert!(
            on_state.contains(&format!("- `{b}`: distinguishable")),
            "{file}: {on_state}"
        );
    }
}

/// A study whose budget runs out says so, and claims nothing for the cells
/// it stopped: they are inconclusive, never "need not be excited".
#[test]
fn an_exhausted_study_budget_leaves_its_cells_inconclusive_in_the_hover() {
    use contact_lint::lsp::results::{Results, Study};
    use contact_lint::lsp::{hover_input, snapshot::Snapshot, studies};
    use std::sync::atomic::AtomicBool;
    use std::sync::Arc;
    let text = read("examples/peg_in_hole.contact");
    let snap = Snapshot::build(1, text.clone(), contact_lint::syntax::LineIndex::new(&text));
    let cancel = Arc::new(AtomicBool::new(false));
    let cache = Arc::new(contact_lint::analysis::cache::Cache::new());
    let e = studies::excitation(&snap, 1, &cancel, cache, Duration::ZERO);
    assert_eq!(e.stopped, Some(Duration::ZERO));
    let mut results = Results::new(1);
    results.excitation = Study::Ready(Arc::new(e));
    let offset = text.find("input theta").unwrap();
    let s = hover_input::section(&snap, &results, offset).unwrap();
    assert!(
        s.contains("the study's budget (0 s) ran out: the cells it stopped are inconclusive"),
        "{s}"
    );
    assert!(
        !s.contains("need not be excited") && !s.contains("must be excited"),
        "{s}"
    );
    // Stopped before or during the lowering or the analysis of each cell:
    // not analysed or inconclusive, either way no verdict.
    let heads: Vec<&str> = s
        .lines()
        .filter(|l| l.starts_with("*state") || l.starts_with("*pair"))
        .collect();
    assert_eq!(heads.len(), 3, "{s}");
    for h in heads {
        assert!(
            (h.contains("* (not analysed)") || h.contains("* (inconclusive)"))
                && h.ends_with(": no verdict with every input varied"),
            "{h}"
        );
    }
}
