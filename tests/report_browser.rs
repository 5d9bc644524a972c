//! The report page in a real browser: the page of every example and of a
//! generated 40-state file, loaded in Debian's headless Chromium through
//! the DevTools protocol (`tests/report_browser/cdp.mjs`, run by Node),
//! must show one matrix cell per ordered pair with the verdict of
//! `analyze --format json`, every state's card, no console error and no
//! request leaving the page; a PNG screenshot is taken of each. The load
//! time of the 40-state page is printed (measured, not asserted).

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_contact-lint");

/// Chromium and Node with a WebSocket (Node 20 behind a flag), or a skip
/// with a message, unless `CI_REQUIRE_TOOLS` is set.
fn tools() -> bool {
    let chromium = Path::new("/usr/bin/chromium").exists();
    let node = Command::new("node")
        .args([
            "--experimental-websocket",
            "-e",
            "if (typeof WebSocket !== 'function') process.exit(1)",
        ])
        .status()
        .is_ok_and(|s| s.success());
    if chromium && node {
        return true;
    }
    assert!(
        std::env::var_os("CI_REQUIRE_TOOLS").is_none(),
        "chromium ({chromium}) and node with WebSocket ({node}) are required: CI_REQUIRE_TOOLS is set"
    );
    eprintln!("skipped: needs /usr/bin/chromium (apt-get install -y chromium) and Node 20+");
    false
}

/// 40 states, four per degree d of `f = k*x^d + ...`: the general line,
/// one through the origin (nested in it), one with a squared gain (nested,
/// local), one with a split gain (indistinguishable from the general one,
/// unidentifiable); states of different degrees are distinguishable.
pub fn forty_states() -> String {
    let mut s = String::from("sensor x, f\ninput x\noutput f\n");
    for i in 0..40 {
        let d = i / 4 + 1;
        let (kind, params, rhs) = match i % 4 {
            0 => (
                "general",
                format!("k{i}, c{i}"),
                format!("k{i}*x^{d} + c{i}"),
            ),
            1 => ("through_origin", format!("k{i}"), format!("k{i}*x^{d}")),
            2 => (
                "squared_gain",
                format!("k{i}, c{i}"),
                format!("k{i}^2*x^{d} + c{i}"),
            ),
            _ => (
                "split_gain",
                format!("a{i}, b{i}, c{i}"),
                format!("(a{i} + b{i})*x^{d} + c{i}"),
            ),
        };
        s += &format!("state s{i}_{kind} {{\n    param {params}\n    constraint f = {rhs}\n}}\n");
    }
    s
}

fn run(args: &[&str]) -> std::process::Output {
    let out = Command::new(BIN).args(args).output().unwrap();
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The JSON's verdict of `a` against `b` as the page spells it: the
/// verdict, and for a nested pair whether `a` is the special state.
fn expected(pairs: &[Value], a: &str, b: &str) -> (String, Option<&'static str>) {
    let p = pairs
        .iter()
        .find(|p| {
            let s = &p["states"];
            (s[0] == a && s[1] == b) || (s[0] == b && s[1] == a)
        })
        .unwrap_or_else(|| panic!("no pair {a} / {b} in the JSON"));
    let verdict = p["verdict"].as_str().unwrap().to_string();
    let role = (verdict == "nested").then(|| {
        if p["special"] == a {
            "special"
        } else {
            "general"
        }
    });
    (verdict, role)
}

#[test]
fn every_examples_page_shows_the_jsons_verdicts_in_chromium() {
    if !tools() {
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("contact-lint-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut models: Vec<PathBuf> = std::fs::read_dir(root.join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "contact"))
        .collect();
    models.sort();
    let forty = dir.join("forty_states.contact");
    std::fs::write(&forty, forty_states()).unwrap();
    models.push(forty);
    let mut pages = Vec::new();
    let mut analyses = Vec::new();
    for model in &models {
        let m = model.to_str().unwrap();
        let page = dir.join(model.file_stem().unwrap()).with_extension("html");
        run(&["report", m, "-o", page.to_str().unwrap()]);
        let json: Value =
            serde_json::from_slice(&run(&["analyze", m, "--format", "json"]).stdout).unwrap();
        pages.push(page.to_str().unwrap().to_string());
        analyses.push(json);
    }
    let status = Command::new("node")
        .arg("--experimental-websocket")
        .arg(root.join("tests/report_browser/cdp.mjs"))
        .arg(&dir)
        .args(&pages)
        .status()
        .unwrap();
    assert!(status.success(), "the DevTools script failed");
    let results: Vec<Value> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    assert_eq!(results.len(), pages.len());
    for (result, json) in results.iter().zip(&analyses) {
        let page = result["page"].as_str().unwrap();
        assert_eq!(
            result["errors"],
            Value::Array(vec![]),
            "{page}: console errors"
        );
        assert_eq!(
            result["requests"],
            Value::Array(vec![]),
            "{page}: requests left the page"
        );
        let png = std::fs::read(result["png"].as_str().unwrap()).unwrap();
        assert!(
            png.starts_with(b"\x89PNG") && png.len() > 1000,
            "{page}: screenshot"
        );
        let file = &json["files"][0];
        let shown = &result["files"][0];
        let states: Vec<&str> = file["states"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["name"].as_str().unwrap())
            .collect();
        let pairs = file["pairs"].as_array().unwrap();
        let n = states.len();
        let cells = shown["cells"].as_array().unwrap();
        assert_eq!(
            cells.len(),
            n * (n - 1),
            "{page}: one cell per ordered pair"
        );
        for c in cells {
            let (a, b) = (c["row"].as_str().unwrap(), c["col"].as_str().unwrap());
            assert_ne!(a, b);
            let (verdict, role) = expected(pairs, a, b);
            assert_eq!(c["verdict"], verdict.as_str(), "{page}: {a} / {b}");
            assert_eq!(c["role"].as_str(), role, "{page}: {a} / {b}");
            // The cell links to its pair's evidence, which is on the page.
            let link = c["link"].as_str().unwrap().trim_start_matches('#');
            assert!(
                shown["evidence"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .any(|e| e == link),
                "{page}: {link}"
            );
        }
        let cards: Vec<(&str, &str)> = shown["cards"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| (c[0].as_str().unwrap(), c[1].as_str().unwrap()))
            .collect();
        let classes: Vec<(&str, &str)> = file["states"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| {
                (
                    s["name"].as_str().unwrap(),
                    s["identifiability"].as_str().unwrap(),
                )
            })
            .collect();
        assert_eq!(cards, classes, "{page}: a card per state, with its class");
        assert_eq!(
            shown["diagonal"], shown["cards"],
            "{page}: the diagonal shows each class"
        );
    }
    let last = results.last().unwrap();
    eprintln!(
        "40 states: the browser loaded the page in {} ms (navigation start to load event end)",
        last["loadMs"]
    );
    let _ = std::fs::remove_dir_all(&dir);
}
