//! The built binary: exit codes, inputs (files, directories, stdin, bad
//! paths, bad bytes, hostile input), formats, configuration and allow
//! comments end to end.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_contact-lint");

const CLEAN: &str =
    "sensor x, f\ninput x\noutput f\nstate spring {\n    param k\n    constraint f = k*x\n}\n";
const UNUSED: &str =
    "sensor x, f\ninput x\noutput f\nstate spring {\n    param k, c\n    constraint f = k*x\n}\n";
const UNDEFINED: &str = "sensor x, f\ninput x\noutput f\nstate spring {\n    param k\n    constraint f = k*(x - z)\n}\n";

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("contact-lint-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, text: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).unwrap();
    }
    std::fs::write(&path, text).unwrap();
    path
}

fn run_in(dir: &Path, args: &[&str], stdin: Option<&[u8]>) -> Output {
    run_env(dir, args, stdin, &[])
}

/// `run_in` with these environment variables set (`None`: removed).
fn run_env(
    dir: &Path,
    args: &[&str],
    stdin: Option<&[u8]>,
    env: &[(&str, Option<&str>)],
) -> Output {
    let mut command = Command::new(BIN);
    // The colour and width of human output depend on these.
    for var in ["NO_COLOR", "FORCE_COLOR", "CLICOLOR_FORCE", "COLUMNS"] {
        command.env_remove(var);
    }
    for (var, value) in env {
        match value {
            Some(v) => command.env(var, v),
            None => command.env_remove(var),
        };
    }
    let mut child = command
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    input.write_all(stdin.unwrap_or_default()).unwrap();
    drop(input);
    child.wait_with_output().unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", stdout(o)))
}

/// (rule, severity, line, column) of every diagnostic of the first file.
fn rules_of(v: &serde_json::Value) -> Vec<(String, String, u64, u64)> {
    v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            (
                d["rule"].as_str().unwrap().to_string(),
                d["severity"].as_str().unwrap().to_string(),
                d["start"]["line"].as_u64().unwrap(),
                d["start"]["column"].as_u64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn clean_file_exits_0_with_a_summary() {
    let dir = scratch("clean");
    write(&dir, "a.contact", CLEAN);
    let o = run_in(&dir, &["check", "a.contact"], None);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), "0 warnings, 0 errors in 1 file\n");
}

#[test]
fn a_path_first_implies_check() {
    let dir = scratch("implied");
    write(&dir, "a.contact", UNUSED);
    let o = run_in(&dir, &["a.contact", "--format", "json"], None);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(
        rules_of(&json(&o)),
        vec![("unused-param".into(), "warning".into(), 5, 14)]
    );
}

#[test]
fn error_diagnostics_exit_1() {
    let dir = scratch("errors");
    write(&dir, "a.contact", UNDEFINED);
    let o = run_in(&dir, &["check", "a.contact"], None);
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(out.contains("undefined-name"), "{out}");
    assert!(out.contains("a.contact:6:"), "{out}");
    assert!(out.ends_with("0 warnings, 1 error in 1 file\n"), "{out}");
    // No colour codes when stdout is not a terminal.
    assert!(!out.contains('\u{1b}'), "{out}");
}

#[test]
fn usage_errors_exit_2() {
    let dir = scratch("usage");
    write(&dir, "a.contact", CLEAN);
    let o = run_in(&dir, &["check", "--format", "yaml", "a.contact"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("yaml"), "{}", stderr(&o));
    let o = run_in(&dir, &["check", "--timeout", "-1", "a.contact"], None);
    assert_eq!(o.status.code(), Some(2));
    let o = run_in(&dir, &["check"], None);
    assert_eq!(o.status.code(), Some(2));
    let o = run_in(&dir, &["--help"], None);
    assert_eq!(o.status.code(), Some(0));
    assert!(stdout(&o).contains("analyze"));
}

#[test]
fn missing_path_exits_2_and_still_checks_the_rest() {
    let dir = scratch("missing");
    write(&dir, "a.contact", UNDEFINED);
    let o = run_in(&dir, &["check", "nope.contact", "a.contact"], None);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o),
        "contact-lint: nope.contact: no such file or directory\n"
    );
    assert!(stdout(&o).contains("undefined-name"));
}

#[test]
fn version() {
    let o = run_in(&std::env::temp_dir(), &["--version"], None);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(
        stdout(&o),
        format!("contact-lint {}\n", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn stdin_is_dash() {
    let dir = scratch("stdin");
    let o = run_in(
        &dir,
        &["check", "--format", "github", "-"],
        Some(UNDEFINED.as_bytes()),
    );
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(
        out.starts_with(
            "::error file=<stdin>,line=6,col=27,endLine=6,endColumn=28,title=undefined-name::"
        ),
        "{out}"
    );
}

#[test]
fn directories_expand_to_sorted_contact_files() {
    let dir = scratch("dirs");
    write(&dir, "models/b.contact", CLEAN);
    write(&dir, "models/a/z.contact", UNUSED);
    write(&dir, "models/a.contact", CLEAN);
    write(&dir, "models/notes.txt", "not a model");
    write(&dir, "models/.hidden/x.contact", UNDEFINED);
    let o = run_in(
        &dir,
        &["check", "--format", "json", "models", "-"],
        Some(CLEAN.as_bytes()),
    );
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let v = json(&o);
    let paths: Vec<&str> = v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["path"].as_str().unwrap())
        .collect();
    assert_eq!(
        paths,
        // Sorted by path components: a directory's files stay together.
        vec![
            "models/a/z.contact",
            "models/a.contact",
            "models/b.contact",
            "<stdin>"
        ]
    );
    assert_eq!(v["summary"]["warnings"], 1);
    assert_eq!(v["summary"]["files"], 4);
}

#[test]
fn invalid_utf8_is_a_syntax_error_at_the_first_bad_byte() {
    let dir = scratch("utf8");
    let mut bytes = b"sensor x, f\ninput x\noutput f\n// caf".to_vec();
    bytes.extend([0xC3, 0x28, b'\n']);
    write(&dir, "bad.contact", &bytes);
    let o = run_in(&dir, &["check", "--format", "json", "bad.contact"], None);
    assert_eq!(o.status.code(), Some(1));
    let v = json(&o);
    let first = v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["rule"] == "syntax-error")
        .expect("a syntax error");
    assert_eq!(first["message"], "invalid UTF-8 at byte 35");
    assert_eq!(first["start"], serde_json::json!({"line": 4, "column": 7}));
}

#[test]
fn an_empty_file_reports_nothing_in_json_either() {
    let dir = scratch("empty");
    write(&dir, "empty.contact", "");
    let o = run_in(&dir, &["check", "--format", "json", "empty.contact"], None);
    assert_eq!(o.status.code(), Some(0));
    assert!(rules_of(&json(&o)).is_empty());
}

#[test]
fn deeply_nested_parentheses_end_in_a_diagnostic() {
    let dir = scratch("nested");
    let depth = 100_000;
    let text = format!(
        "sensor x, f\ninput x\noutput f\nstate s {{\n    param k\n    constraint f = {}k{}\n}}\n",
        "(".repeat(depth),
        ")".repeat(depth)
    );
    write(&dir, "deep.contact", text);
    let o = run_in(&dir, &["check", "--format", "json", "deep.contact"], None);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v = json(&o);
    assert!(v["summary"]["errors"].as_u64().unwrap() >= 1);
}

#[test]
fn two_megabytes_of_random_tokens_end_in_diagnostics() {
    let dir = scratch("random");
    const TOKENS: &[&str] = &[
        "state",
        "param",
        "constraint",
        "assume",
        "sensor",
        "input",
        "output",
        "let",
        "const",
        "{",
        "}",
        "(",
        ")",
        "=",
        "!=",
        ">",
        "<",
        "+",
        "-",
        "*",
        "/",
        "^",
        ",",
        "x",
        "θ",
        "p1",
        "1.5e3",
        "\"doc\"",
        "// c\n",
        "\n",
        "sin",
        "#",
        "@",
    ];
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut text = String::new();
    while text.len() < 2_000_000 {
        // xorshift64: a fixed, reproducible token stream.
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        text.push_str(TOKENS[(state % TOKENS.len() as u64) as usize]);
        text.push(' ');
    }
    write(&dir, "random.contact", text);
    let o = run_in(
        &dir,
        &["check", "--format", "github", "random.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stdout(&o).contains("title=syntax-error"));
}

#[test]
fn config_is_found_by_walking_up_and_overrides_severities() {
    let dir = scratch("config");
    write(
        &dir,
        "contact-lint.toml",
        "[rules]\nunused-param = \"error\"\n",
    );
    write(&dir, "deep/er/a.contact", UNUSED);
    let o = run_in(
        &dir.join("deep"),
        &["check", "--format", "json", "er/a.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        rules_of(&json(&o)),
        vec![("unused-param".into(), "error".into(), 5, 14)]
    );

    write(
        &dir,
        "deep/contact-lint.toml",
        "[rules]\nunused-param = \"off\"\n",
    );
    let o = run_in(
        &dir,
        &["check", "--format", "json", "deep/er/a.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(rules_of(&json(&o)), vec![]);
}

#[test]
fn config_problems_are_diagnostics_on_the_toml_file() {
    let dir = scratch("badconfig");
    write(
        &dir,
        "contact-lint.toml",
        "[rules]\nunused-parm = \"error\"\nunused-sensor = \"loud\"\n",
    );
    write(&dir, "a.contact", CLEAN);
    let o = run_in(&dir, &["check", "--format", "github", "a.contact"], None);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stdout(&o),
        "::error file=contact-lint.toml,line=2,col=1,endLine=2,endColumn=12,title=invalid-config::unknown rule `unused-parm`%0Ahelp: did you mean `unused-param`?\n\
         ::error file=contact-lint.toml,line=3,col=17,endLine=3,endColumn=23,title=invalid-config::invalid level \"loud\" for rule `unused-sensor`%0Ahelp: use one of \"error\", \"warning\", \"info\", \"hint\", \"off\"\n"
    );
}

#[test]
fn allow_comments_end_to_end() {
    let dir = scratch("allow");
    let text = "sensor x, f\ninput x\noutput f\n// contact-lint: allow(unused-param, unused-params)\nstate spring {\n    param k, c\n    constraint f = k*x\n}\nstate other {\n    param k, c\n    constraint f = k*x\n}\n";
    write(&dir, "a.contact", text);
    let o = run_in(&dir, &["check", "--format", "json", "a.contact"], None);
    let got: Vec<(String, u64)> = rules_of(&json(&o))
        .into_iter()
        .map(|r| (r.0, r.2))
        .collect();
    assert!(got.contains(&("unknown-rule".to_string(), 4)), "{got:?}");
    assert!(got.contains(&("unused-param".to_string(), 10)), "{got:?}");
    assert!(!got.iter().any(|(_, line)| *line == 6), "{got:?}");
}

#[test]
fn sarif_output_is_sarif() {
    let dir = scratch("sarif");
    write(&dir, "a.contact", UNDEFINED);
    let o = run_in(&dir, &["check", "--format", "sarif", "a.contact"], None);
    assert_eq!(o.status.code(), Some(1));
    let v = json(&o);
    assert_eq!(v["version"], "2.1.0");
    let run = &v["runs"][0];
    assert_eq!(run["tool"]["driver"]["name"], "contact-lint");
    let result = &run["results"][0];
    assert_eq!(result["ruleId"], "undefined-name");
    assert_eq!(result["level"], "error");
    assert_eq!(
        result["locations"][0]["physicalLocation"]["region"],
        serde_json::json!({"startLine": 6, "startColumn": 27, "endLine": 6, "endColumn": 28})
    );
    // A relative path: a relative URI against %SRCROOT%, the working
    // directory, given as an absolute file:// URI ending in `/`.
    assert_eq!(
        result["locations"][0]["physicalLocation"]["artifactLocation"],
        serde_json::json!({"uri": "a.contact", "uriBaseId": "%SRCROOT%"})
    );
    let root = run["originalUriBaseIds"]["%SRCROOT%"]["uri"]
        .as_str()
        .unwrap();
    assert!(
        root.starts_with("file:///") && root.ends_with("/"),
        "{root}"
    );
    assert_eq!(run["invocations"][0]["executionSuccessful"], true);
    // Every rule carries its metadata.
    for rule in run["tool"]["driver"]["rules"].as_array().unwrap() {
        assert!(
            rule["helpUri"].as_str().unwrap().starts_with("https://"),
            "{rule}"
        );
        assert!(rule["fullDescription"]["text"].is_string(), "{rule}");
        assert!(rule["defaultConfiguration"]["level"].is_string(), "{rule}");
    }
    // An absolute path: a file:// URI, its characters percent-encoded.
    let abs = dir.join("b c.contact");
    std::fs::write(&abs, UNDEFINED).unwrap();
    let o = run_in(
        &dir,
        &["check", "--format", "sarif", abs.to_str().unwrap()],
        None,
    );
    let v = json(&o);
    let location =
        &v["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"];
    let uri = location["uri"].as_str().unwrap();
    assert!(
        uri.starts_with("file:///") && uri.ends_with("/b%20c.contact"),
        "{uri}"
    );
    assert!(location.get("uriBaseId").is_none(), "{location}");
    // A missing file: the run failed, and says why, so that an upload does
    // not take the empty result list for "no alerts".
    let o = run_in(
        &dir,
        &["check", "--format", "sarif", "missing.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    let v = json(&o);
    let invocation = &v["runs"][0]["invocations"][0];
    assert_eq!(invocation["executionSuccessful"], false);
    let note = invocation["toolExecutionNotifications"][0]["message"]["text"]
        .as_str()
        .unwrap();
    assert!(note.contains("missing.contact"), "{note}");
}

#[test]
fn analyze_json_has_the_spec_shape() {
    let dir = scratch("analyze");
    write(&dir, "a.contact", CLEAN);
    let o = run_in(&dir, &["analyze", "--format", "json", "a.contact"], None);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["schema"], "contact-lint/analysis/v1");
    let file = &v["files"][0];
    assert_eq!(file["path"], "a.contact");
    let state = &file["states"][0];
    assert_eq!(state["name"], "spring");
    assert_eq!(state["identifiability"], "global");
    assert_eq!(state["solutions"], 1);
    assert_eq!(state["params"][0]["name"], "k");
    assert_eq!(state["params"][0]["identifiability"], "global");
    assert_eq!(state["params"][0]["values"], 1);
    assert!(state["exact"].is_boolean());
    assert_eq!(state["taylor"]["inputs"], serde_json::json!(["x"]));
    assert_eq!(state["taylor"]["outputs"], serde_json::json!(["f"]));
    assert_eq!(file["pairs"], serde_json::json!([]));
    assert_eq!(file["diagnostics"], serde_json::json!([]));
}

#[test]
fn an_undecided_state_is_not_headed_order_limited() {
    // A state stopped by the time limit was never analysed to any order;
    // an order-limited one (compliant_wrist's tilt, sin(phi - beta) = 0)
    // still says so.
    let dir = scratch("undecided-heading");
    // Curved states take far longer than 1 ms to decide.
    write(
        &dir,
        "a.contact",
        include_str!("../examples/arc_ellipse_line.contact"),
    );
    let o = run_in(&dir, &["analyze", "--timeout", "0.001", "a.contact"], None);
    let out = stdout(&o);
    let headings: Vec<&str> = out.lines().filter(|l| l.starts_with("  state ")).collect();
    assert!(
        headings.iter().any(|l| l.contains(": inconclusive (")),
        "{out}"
    );
    // A state that finished within the limit may be order-limited; one
    // that did not must not say so.
    assert!(
        headings
            .iter()
            .all(|l| !(l.contains(": inconclusive (") && l.contains("order-limited"))),
        "{out}"
    );
    write(
        &dir,
        "b.contact",
        include_str!("../examples/compliant_wrist.contact"),
    );
    let o = run_in(&dir, &["analyze", "b.contact"], None);
    assert!(
        stdout(&o).contains("local (2 solutions, order-limited)"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn analyze_reports_errors_with_exit_1() {
    let dir = scratch("analyze-errors");
    write(&dir, "a.contact", UNDEFINED);
    let o = run_in(&dir, &["analyze", "a.contact"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("undefined-name"));
}

#[test]
fn explain_known_and_unknown_rules() {
    let dir = std::env::temp_dir();
    let o = run_in(&dir, &["explain", "local-identifiability"], None);
    assert_eq!(o.status.code(), Some(0));
    let out = stdout(&o);
    assert!(
        out.starts_with("local-identifiability (warning by default)\n"),
        "{out}"
    );
    assert!(out.contains("assume p1 > 0"));
    let o = run_in(&dir, &["explain", "no-such-rule"], None);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(err.contains("unknown rule `no-such-rule`"));
    assert!(err.contains("nested-states"));
}

#[test]
fn export_prints_a_script_or_explains_why_not() {
    let dir = scratch("export");
    write(&dir, "a.contact", CLEAN);
    let o = run_in(
        &dir,
        &[
            "export",
            "a.contact",
            "--state",
            "spring",
            "--to",
            "singular",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("ring"), "{}", stdout(&o));
    let o = run_in(
        &dir,
        &[
            "export",
            "a.contact",
            "--state",
            "nope",
            "--to",
            "macaulay2",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o), "contact-lint: no state `nope` in a.contact\n");
    write(&dir, "b.contact", UNDEFINED);
    let o = run_in(
        &dir,
        &[
            "export",
            "b.contact",
            "--state",
            "spring",
            "--to",
            "singular",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("has errors"));
}

/// No real point satisfies the unit circle with `c > 3/2`: inconsistent
/// (an error), decided exactly although no rational point can be drawn.
#[test]
fn constraints_without_a_real_point_are_inconsistent() {
    let dir = scratch("no-real-point");
    write(
        &dir,
        "a.contact",
        "sensor x, y\ninput x\noutput y\nstate s {\n    param c, sn, k\n    constraint y = k*x\n    \
         constraint c^2 + sn^2 = 1\n    assume c - 3/2 > 0\n}\n",
    );
    let o = run_in(&dir, &["analyze", "--format", "json", "a.contact"], None);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    let v = json(&o);
    assert_eq!(
        v["files"][0]["states"][0]["identifiability"],
        "inconsistent"
    );
    let rules = rules_of(&v);
    assert!(
        rules
            .iter()
            .any(|(r, s, _, _)| r == "inconsistent-constraints" && s == "error"),
        "{rules:?}"
    );
    // With c > 1/2 there are real points (none rational need be found for
    // the verdict): not inconsistent.
    write(
        &dir,
        "b.contact",
        "sensor x, y\ninput x\noutput y\nstate s {\n    param c, sn, k\n    constraint y = k*x\n    \
         constraint c^2 + sn^2 = 1\n    assume c - 1/2 > 0\n}\n",
    );
    let o = run_in(&dir, &["analyze", "--format", "json", "b.contact"], None);
    let v = json(&o);
    assert_ne!(
        v["files"][0]["states"][0]["identifiability"],
        "inconsistent"
    );
}

/// `shared/repro/wrong_*` (issue 12, item 6): a parameter under `sin` and
/// outside it gets no verdict (it was `unidentifiable` / `local, 2`), only
/// an `unsupported-expression` error on the trig call.
#[test]
fn parameter_both_angle_and_coefficient_gets_no_verdict() {
    let dir = scratch("angle-and-coefficient");
    for (name, body) in [
        (
            "verdict.contact",
            "param k, b\n    constraint f = k*x + b + sin(k)",
        ),
        ("count.contact", "param k\n    constraint f = k*x + sin(k)"),
        (
            "double.contact",
            "param k\n    constraint f = k*x + sin(2*k)",
        ),
    ] {
        let src = format!("sensor x, f\ninput x\noutput f\nstate s {{\n    {body}\n}}\n");
        write(&dir, name, &src);
        let o = run_in(&dir, &["analyze", "--format", "json", name], None);
        assert_eq!(o.status.code(), Some(1), "{name}: {}", stdout(&o));
        let v = json(&o);
        let states = v["files"][0]["states"].as_array().unwrap();
        assert!(
            states
                .iter()
                .all(|s| s["name"] != "s" || s["identifiability"] == "inconclusive"),
            "{name}: {states:?}"
        );
        let col = src.lines().nth(5).unwrap().find("sin").unwrap() as u64 + 1;
        assert_eq!(
            rules_of(&v),
            vec![("unsupported-expression".into(), "error".into(), 6, col)],
            "{name}"
        );
    }
}

/// The text report gives each verification in one line and says once per
/// file what "verified generic" means; `--verbose` gives every argument.
#[test]
fn verifications_are_one_line_unless_verbose() {
    let dir = scratch("brief-notes");
    write(
        &dir,
        "a.contact",
        include_str!("../examples/peg_in_hole.contact"),
    );
    let brief = stdout(&run_in(&dir, &["analyze", "a.contact"], None));
    let lines: Vec<&str> = brief
        .lines()
        .filter(|l| l.contains("drawn with seed") || l.contains("of seed"))
        .collect();
    assert_eq!(lines.len(), 4, "two states and two directions: {brief}");
    assert!(
        lines.iter().all(|l| l.ends_with("verified generic")),
        "{brief}"
    );
    assert_eq!(brief.matches("Kalkbrener").count(), 1, "{brief}");
    let full = stdout(&run_in(&dir, &["analyze", "--verbose", "a.contact"], None));
    // The states' checks cite Kalkbrener; the pairs' found no solution.
    assert_eq!(
        full.matches("Kalkbrener's specialisation theorem").count(),
        2,
        "{full}"
    );
    assert_eq!(
        full.matches("the system has no solution for any p").count(),
        2,
        "{full}"
    );
    // The JSON keeps the whole argument.
    let json = stdout(&run_in(
        &dir,
        &["analyze", "--format", "json", "a.contact"],
        None,
    ));
    assert_eq!(
        json.matches("Kalkbrener's specialisation theorem").count(),
        2
    );
}

/// A mistyped subcommand is not taken for a path: no run of `check`, a
/// "did you mean" on stderr, exit 2. A file of that name is still a path.
#[test]
fn a_mistyped_subcommand_gets_a_suggestion() {
    let dir = scratch("did-you-mean");
    write(&dir, "a.contact", CLEAN);
    let o = run_in(&dir, &["anlyze", "a.contact"], None);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "", "nothing was checked");
    assert!(
        stderr(&o).contains(
            "`anlyze` is neither a command nor a file or directory; did you mean `analyze`?"
        ),
        "{}",
        stderr(&o)
    );
    write(&dir, "chek", CLEAN);
    let o = run_in(&dir, &["chek"], None);
    assert!(!stderr(&o).contains("did you mean"), "{}", stderr(&o));
    // Far from every command: a missing path, as before.
    let o = run_in(&dir, &["nonexistent.contact"], None);
    assert!(!stderr(&o).contains("did you mean"), "{}", stderr(&o));
}

#[test]
fn no_file_checked_prints_no_summary_and_warns_of_an_empty_directory() {
    let dir = scratch("nothing-checked");
    // A missing path: the error on stderr, exit 2, and no "0 files".
    let o = run_in(&dir, &["check", "nonexist.contact"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("nonexist.contact: no such file or directory"));
    assert_eq!(stdout(&o), "", "no summary beside the error");
    // A directory without `.contact` files: a warning, exit 0.
    std::fs::create_dir_all(dir.join("empty")).unwrap();
    let o = run_in(&dir, &["check", "empty"], None);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        stderr(&o).contains("warning: no `.contact` files found"),
        "{}",
        stderr(&o)
    );
    assert_eq!(stdout(&o), "");
}

#[test]
fn an_empty_or_comment_only_file_has_no_diagnostics() {
    // A new file in an editor is not red before anything is typed.
    let dir = scratch("empty-file");
    write(&dir, "new.contact", "");
    write(&dir, "notes.contact", "// to be written\n");
    for name in ["new.contact", "notes.contact"] {
        let o = run_in(&dir, &["check", name], None);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stdout(&o));
        assert_eq!(stdout(&o), "0 warnings, 0 errors in 1 file\n", "{name}");
    }
    // Once something is written, a missing `input` is reported as before.
    write(&dir, "half.contact", "sensor a\n");
    let o = run_in(&dir, &["check", "half.contact"], None);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("no `input` statement"));
}

// ------------------------------------------------------------------ format

/// Every `*.contact` file of examples/: (file name, text).
fn examples() -> Vec<(String, String)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "contact"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    out.sort();
    assert!(out.len() >= 10, "{} examples", out.len());
    out
}

/// The text of every `//` comment of a file, trimmed.
fn comments(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.find("//").map(|i| l[i..].trim_end().to_string()))
        .collect()
}

/// Per file name: each state's identifiability and each pair's verdict.
fn verdicts(v: &serde_json::Value) -> Vec<(String, Vec<String>)> {
    v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            let path = f["path"].as_str().unwrap();
            let name = Path::new(path).file_name().unwrap().to_string_lossy();
            let states = f["states"]
                .as_array()
                .unwrap()
                .iter()
                .map(|s| format!("{}: {}", s["name"], s["identifiability"]));
            let pairs = f["pairs"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| format!("{}: {}", p["states"], p["verdict"]));
            (name.into_owned(), states.chain(pairs).collect())
        })
        .collect()
}

#[test]
fn format_on_every_example_is_idempotent_keeps_comments_and_verdicts() {
    let dir = scratch("format-examples");
    let originals = examples();
    // Without its indentation, every example surely has something to fix.
    for (name, text) in &originals {
        let flat: String = text
            .lines()
            .map(|l| format!("{}\n", l.trim_start()))
            .collect();
        write(&dir, &format!("models/{name}"), flat);
    }
    let o = run_in(&dir, &["format", "models"], None);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let n = originals.len();
    assert_eq!(
        stderr(&o),
        format!("{n} files reformatted, 0 files left unchanged\n")
    );
    // Formatting twice is formatting once.
    let o = run_in(&dir, &["format", "--check", "models"], None);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert_eq!(stdout(&o), "");
    assert_eq!(
        stderr(&o),
        format!("0 files would be reformatted, {n} files already formatted\n")
    );
    for (name, text) in &originals {
        let formatted = std::fs::read_to_string(dir.join("models").join(name)).unwrap();
        for c in comments(text) {
            assert!(formatted.contains(&c), "{name} lost {c:?}:\n{formatted}");
        }
        // The originals format to the same fixed point as their flattened copies.
        let o = run_in(&dir, &["format", "-"], Some(text.as_bytes()));
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert_eq!(stdout(&o), formatted, "{name}");
    }
    let examples_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let before = run_in(
        &dir,
        &[
            "analyze",
            "--format",
            "json",
            examples_dir.to_str().unwrap(),
        ],
        None,
    );
    let after = run_in(&dir, &["analyze", "--format", "json", "models"], None);
    assert_eq!(before.status.code(), after.status.code());
    let (before, after) = (verdicts(&json(&before)), verdicts(&json(&after)));
    assert_eq!(before.len(), n);
    assert!(before.iter().all(|(_, v)| !v.is_empty()));
    assert_eq!(before, after);
}

#[test]
fn format_check_exit_codes() {
    let dir = scratch("format-check");
    write(&dir, "good.contact", CLEAN);
    write(
        &dir,
        "bad.contact",
        CLEAN.replace("    param k", "param   k"),
    );
    let o = run_in(&dir, &["format", "--check", "good.contact"], None);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), "");
    let o = run_in(
        &dir,
        &["format", "--check", "good.contact", "bad.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stdout(&o), "Would reformat: bad.contact\n");
    assert_eq!(
        stderr(&o),
        "1 file would be reformatted, 1 file already formatted\n"
    );
    // --check writes nothing; without it the file is rewritten.
    assert!(std::fs::read_to_string(dir.join("bad.contact"))
        .unwrap()
        .contains("param   k"));
    let o = run_in(&dir, &["format", "bad.contact"], None);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(stderr(&o), "1 file reformatted, 0 files left unchanged\n");
    assert_eq!(
        std::fs::read_to_string(dir.join("bad.contact")).unwrap(),
        CLEAN
    );
}

#[test]
fn format_diff_is_a_unified_diff() {
    let dir = scratch("format-diff");
    let text = "// a spring\nsensor x,f\ninput x\noutput f\nstate spring {\nparam k  // stiffness\n    constraint f=k*x\n}\n";
    write(&dir, "a.contact", text);
    let o = run_in(&dir, &["format", "--diff", "a.contact"], None);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    insta::assert_snapshot!("format_diff", stdout(&o));
    // Nothing written.
    assert_eq!(
        std::fs::read_to_string(dir.join("a.contact")).unwrap(),
        text
    );
    write(&dir, "a.contact", CLEAN);
    let o = run_in(&dir, &["format", "--diff", "a.contact"], None);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(stdout(&o), "");
}

#[test]
fn format_leaves_a_file_with_syntax_errors_and_exits_2() {
    let dir = scratch("format-syntax");
    write(
        &dir,
        "broken.contact",
        "sensor x, f\nstate s {\n    param k\n    constraint f = k*\n}\n",
    );
    write(&dir, "ok.contact", CLEAN.replace("    param k", "param k"));
    let o = run_in(&dir, &["format", "broken.contact", "ok.contact"], None);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.starts_with("contact-lint: error: cannot format broken.contact:5:1: "),
        "{err}"
    );
    assert!(
        err.ends_with("1 file reformatted, 0 files left unchanged\n"),
        "{err}"
    );
    // The other file is still formatted, the broken one untouched.
    assert_eq!(
        std::fs::read_to_string(dir.join("ok.contact")).unwrap(),
        CLEAN
    );
    let o = run_in(&dir, &["format", "-"], Some(b"state {"));
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("cannot format <stdin>:1:"),
        "{}",
        stderr(&o)
    );
    assert_eq!(stdout(&o), "");
}

// ------------------------------------------------------------ check options

/// A file with two unused parameters (warnings) and one with an undefined
/// name (an error).
const TWO_UNUSED: &str =
    "sensor x, f\ninput x\noutput f\nstate spring {\n    param k, c, d\n    constraint f = k*x\n}\n";

#[test]
fn exit_zero_only_forgives_error_diagnostics() {
    let dir = scratch("exit-zero");
    write(&dir, "a.contact", UNDEFINED);
    let o = run_in(&dir, &["check", "--exit-zero", "a.contact"], None);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        stdout(&o).ends_with("0 warnings, 1 error in 1 file\n"),
        "{}",
        stdout(&o)
    );
    let o = run_in(
        &dir,
        &["check", "--exit-zero", "a.contact", "nope.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn quiet_drops_the_summary_line_and_statistics_count_each_rule() {
    let dir = scratch("quiet-statistics");
    write(&dir, "a.contact", UNUSED);
    write(&dir, "b.contact", UNDEFINED);
    write(&dir, "c.contact", TWO_UNUSED);
    let o = run_in(&dir, &["check", "--quiet", "a.contact"], None);
    assert_eq!(o.status.code(), Some(0));
    let quiet = stdout(&o);
    let o = run_in(&dir, &["check", "a.contact"], None);
    assert_eq!(
        stdout(&o),
        format!("{quiet}1 warning, 0 errors in 1 file\n")
    );
    assert!(quiet.contains("unused-param"), "{quiet}");
    let o = run_in(
        &dir,
        &[
            "check",
            "--statistics",
            "a.contact",
            "b.contact",
            "c.contact",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    insta::assert_snapshot!("check_statistics", stdout(&o));
    // Most first, then by name; beside a JSON document, on stderr.
    let o = run_in(
        &dir,
        &[
            "check",
            "--statistics",
            "--format",
            "json",
            "a.contact",
            "b.contact",
        ],
        None,
    );
    json(&o);
    assert_eq!(stderr(&o), "   1  undefined-name\n   1  unused-param\n");
    let o = run_in(
        &dir,
        &[
            "check",
            "-q",
            "--statistics",
            "--format",
            "github",
            "a.contact",
            "c.contact",
        ],
        None,
    );
    assert!(
        stdout(&o).ends_with("\n   3  unused-param\n"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn output_file_takes_the_report_of_every_format() {
    let dir = scratch("output-file");
    write(&dir, "a.contact", UNDEFINED);
    for format in ["human", "json", "sarif", "github"] {
        let plain = run_in(&dir, &["check", "--format", format, "a.contact"], None);
        let o = run_in(
            &dir,
            &[
                "check",
                "--format",
                format,
                "--output-file",
                "report.out",
                "a.contact",
            ],
            None,
        );
        assert_eq!(o.status.code(), Some(1), "{format}");
        assert_eq!(stdout(&o), "", "{format}");
        let written = std::fs::read_to_string(dir.join("report.out")).unwrap();
        assert_eq!(written, stdout(&plain), "{format}");
    }
    let o = run_in(
        &dir,
        &["check", "--output-file", "no/such/dir/r.out", "a.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("contact-lint: cannot write no/such/dir/r.out: "),
        "{}",
        stderr(&o)
    );
}

#[test]
fn select_and_ignore_rules_after_the_configured_severities() {
    let dir = scratch("select-ignore");
    write(&dir, "a.contact", UNUSED);
    write(&dir, "b.contact", UNDEFINED);
    let rules = |args: &[&str]| {
        let mut all = vec!["check", "--format", "json"];
        all.extend(args);
        all.extend(["a.contact", "b.contact"]);
        let o = run_in(&dir, &all, None);
        let v = json(&o);
        let found: Vec<String> = v["files"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|f| f["diagnostics"].as_array().unwrap().clone())
            .map(|d| {
                format!(
                    "{} {}",
                    d["rule"].as_str().unwrap(),
                    d["severity"].as_str().unwrap()
                )
            })
            .collect();
        (o.status.code(), found)
    };
    assert_eq!(
        rules(&[]),
        (
            Some(1),
            vec![
                "unused-param warning".to_string(),
                "undefined-name error".to_string()
            ]
        )
    );
    // The error is not selected: exit 0.
    assert_eq!(
        rules(&["--select", "unused-param"]),
        (Some(0), vec!["unused-param warning".to_string()])
    );
    assert_eq!(
        rules(&["--ignore", "unused-param"]),
        (Some(1), vec!["undefined-name error".to_string()])
    );
    assert_eq!(
        rules(&[
            "--select",
            "unused-param,undefined-name",
            "--ignore",
            "undefined-name"
        ]),
        (Some(0), vec!["unused-param warning".to_string()])
    );
    write(
        &dir,
        "contact-lint.toml",
        "[rules]\nunused-param = \"error\"\n",
    );
    assert_eq!(
        rules(&["--select", "unused-param"]),
        (Some(1), vec!["unused-param error".to_string()])
    );
    let o = run_in(
        &dir,
        &["check", "--select", "unused-parm", "a.contact"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stdout(&o), "");
    assert!(
        stderr(&o).contains("unknown rule `unused-parm`; did you mean `unused-param`?"),
        "{}",
        stderr(&o)
    );
    let o = run_in(
        &dir,
        &[
            "check",
            "--ignore",
            "local-identifiability,bogus",
            "a.contact",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("unknown rule `bogus`; known rules: syntax-error,"),
        "{}",
        stderr(&o)
    );
}

// ------------------------------------------------------------------- colour

#[test]
fn color_follows_the_flag_then_the_environment() {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let coloured = |args: &[&str], env: &[(&str, Option<&str>)]| {
        let mut all = vec!["check"];
        all.extend(args);
        all.push("peg_in_hole.contact");
        let o = run_env(&examples, &all, None, env);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        stdout(&o).contains("\u{1b}[")
    };
    let term = ("TERM", Some("xterm-256color"));
    // Piped output is no terminal: no colour unless forced.
    assert!(!coloured(&[], &[term]));
    assert!(coloured(&[], &[("FORCE_COLOR", Some("1")), term]));
    assert!(coloured(&[], &[("CLICOLOR_FORCE", Some("1")), term]));
    assert!(!coloured(&[], &[("FORCE_COLOR", Some("0")), term]));
    assert!(coloured(&["--color", "always"], &[term]));
    assert!(!coloured(
        &[],
        &[("FORCE_COLOR", Some("1")), ("NO_COLOR", Some("1"))]
    ));
    assert!(!coloured(
        &["--color", "never"],
        &[("FORCE_COLOR", Some("1"))]
    ));
    assert!(coloured(&["--color", "always"], &[("NO_COLOR", Some("1"))]));
    // A forced colour beats a dumb terminal; without it, dumb means none.
    assert!(!coloured(&["--color", "auto"], &[("TERM", Some("dumb"))]));
    let o = run_env(
        &examples,
        &["analyze", "--color", "always", "peg_in_hole.contact"],
        None,
        &[],
    );
    assert!(stdout(&o).contains("\u{1b}["), "{}", stdout(&o));
}

// -------------------------------------------------------------------- help

#[test]
fn help_states_defaults_and_the_readme_names_every_option() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let help = |command: &str| {
        let o = run_in(&std::env::temp_dir(), &[command, "--help"], None);
        assert_eq!(o.status.code(), Some(0));
        stdout(&o)
    };
    let check = help("check");
    for default in [
        "[default: human]",
        "[default: auto]",
        "[default: all]",
        "[default: none]",
        "[default: 10]",
        "[default: 60]",
        "[default: 1G]",
    ] {
        assert!(check.contains(default), "{default} missing:\n{check}");
    }
    let analyze = help("analyze");
    assert!(analyze.contains("[default: text]") && analyze.contains("[default: auto]"));
    let report = help("report");
    assert!(report.contains("[default: html]"), "{report}");
    for command in ["check", "analyze", "study", "report", "format", "export"] {
        let text = help(command);
        let options = text
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|w| w.starts_with("--") && w.len() > 2 && *w != "--help");
        let mut seen = 0;
        for option in options {
            let option = option.split(['=', '[', '`', ')']).next().unwrap();
            assert!(readme.contains(option), "README lacks `{command} {option}`");
            seen += 1;
        }
        assert!(seen >= 2, "{command}: {seen} options read");
    }
}

/// The pre-commit hooks, run as pre-commit runs them: the `entry` (with
/// `contact-lint` the binary on PATH, here the one built) and the staged
/// files appended. Each check hook passes a good file and fails a broken
/// one, showing its diagnostic; each format hook passes a formatted file
/// and fails another. The rust hooks' entries are the system ones'.
#[test]
fn the_pre_commit_hooks_pass_good_files_and_fail_bad_ones() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/.pre-commit-hooks.yaml"
    ))
    .unwrap();
    let mut hooks: Vec<(String, String, String)> = Vec::new();
    for block in text.split("\n- id: ").skip(1) {
        let id = block.lines().next().unwrap().trim().to_string();
        let field = |k: &str| {
            block
                .lines()
                .find_map(|l| l.trim().strip_prefix(&format!("{k}: ")))
                .unwrap_or_else(|| panic!("hook {id} has no {k}"))
                .to_string()
        };
        assert_eq!(field("files"), "\\.contact$", "{id}");
        hooks.push((id.clone(), field("language"), field("entry")));
    }
    let ids: Vec<&str> = hooks.iter().map(|h| h.0.as_str()).collect();
    assert_eq!(
        ids,
        [
            "contact-lint",
            "contact-lint-format",
            "contact-lint-system",
            "contact-lint-format-system"
        ]
    );
    let dir = scratch("pre-commit");
    write(&dir, "good.contact", CLEAN);
    write(&dir, "broken.contact", UNDEFINED);
    write(
        &dir,
        "messy.contact",
        CLEAN.replace("    param k", "  param   k"),
    );
    for (id, language, entry) in &hooks {
        assert!(
            language == "rust" || language == "system",
            "{id}: {language}"
        );
        let words: Vec<&str> = entry.split_whitespace().collect();
        assert_eq!(words[0], "contact-lint", "{id}");
        let (good, bad, shown) = if words.contains(&"format") {
            (
                "good.contact",
                "messy.contact",
                "Would reformat: messy.contact",
            )
        } else {
            ("good.contact", "broken.contact", "undefined-name")
        };
        let pass = run_in(&dir, &[&words[1..], &[good]].concat(), None);
        assert_eq!(pass.status.code(), Some(0), "{id}: {}", stderr(&pass));
        let fail = run_in(&dir, &[&words[1..], &[good, bad]].concat(), None);
        assert_eq!(fail.status.code(), Some(1), "{id}");
        let all = format!("{}{}", String::from_utf8_lossy(&fail.stdout), stderr(&fail));
        assert!(all.contains(shown), "{id}: {all}");
    }
}

/// Shell completions for bash, zsh and fish name every subcommand and the
/// options of `check`; an unknown shell is a usage error.
#[test]
fn completions_cover_every_subcommand() {
    let dir = scratch("completions");
    for shell in ["bash", "zsh", "fish"] {
        let o = run_in(&dir, &["completions", shell], None);
        assert_eq!(o.status.code(), Some(0), "{shell}: {}", stderr(&o));
        let script = String::from_utf8_lossy(&o.stdout);
        // fish spells long options `-l statistics`.
        let words = ["contact-lint", "statistics", "select"];
        for word in contact_lint::cli::args::SUBCOMMANDS.iter().chain(&words) {
            assert!(script.contains(word), "{shell} lacks {word}");
        }
    }
    let o = run_in(&dir, &["completions", "tcsh"], None);
    assert_eq!(o.status.code(), Some(2));
}

/// `--stdin-filename`: the text piped to `-` is reported under that name
/// and configured from that file's directory, as an editor or hook that
/// pipes a buffer expects; without it, `<stdin>` and the working directory.
#[test]
fn stdin_takes_its_name_and_configuration_from_stdin_filename() {
    let dir = scratch("stdin-filename");
    write(
        &dir,
        "models/contact-lint.toml",
        "[rules]\nunused-param = \"error\"\n",
    );
    let named = run_in(
        &dir,
        &[
            "check",
            "--format",
            "json",
            "--stdin-filename",
            "models/a.contact",
            "-",
        ],
        Some(UNUSED.as_bytes()),
    );
    assert_eq!(named.status.code(), Some(1), "{}", stderr(&named));
    let v = json(&named);
    assert_eq!(v["files"][0]["path"], "models/a.contact", "{v}");
    assert_eq!(
        rules_of(&v),
        vec![("unused-param".into(), "error".into(), 5, 14)]
    );
    let plain = run_in(
        &dir,
        &["check", "--format", "json", "-"],
        Some(UNUSED.as_bytes()),
    );
    assert_eq!(plain.status.code(), Some(0));
    let v = json(&plain);
    assert_eq!(v["files"][0]["path"], "<stdin>", "{v}");
    assert_eq!(
        rules_of(&v),
        vec![("unused-param".into(), "warning".into(), 5, 14)]
    );
}

/// `--config FILE` is used for every input instead of the nearest
/// `contact-lint.toml`; a missing one is an I/O failure (exit 2).
#[test]
fn an_explicit_config_replaces_the_search() {
    let dir = scratch("explicit-config");
    write(
        &dir,
        "contact-lint.toml",
        "[rules]\nunused-param = \"off\"\n",
    );
    write(&dir, "strict.toml", "[rules]\nunused-param = \"error\"\n");
    write(&dir, "a.contact", UNUSED);
    let found = run_in(&dir, &["check", "--format", "json", "a.contact"], None);
    assert_eq!(rules_of(&json(&found)), vec![]);
    let given = run_in(
        &dir,
        &[
            "check",
            "--format",
            "json",
            "--config",
            "strict.toml",
            "a.contact",
        ],
        None,
    );
    assert_eq!(given.status.code(), Some(1));
    assert_eq!(
        rules_of(&json(&given)),
        vec![("unused-param".into(), "error".into(), 5, 14)]
    );
    let missing = run_in(&dir, &["check", "--config", "none.toml", "a.contact"], None);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        stderr(&missing).contains("none.toml"),
        "{}",
        stderr(&missing)
    );
}

/// Whether a test may skip for want of `tool`: only outside CI
/// (`.ci/run` sets `CI_REQUIRE_TOOLS`, so there it fails instead).
fn may_skip_without(tool: &str) -> bool {
    let found = Command::new("sh")
        .args(["-c", &format!("command -v {tool}")])
        .output()
        .is_ok_and(|o| o.status.success());
    if found {
        return false;
    }
    assert!(
        std::env::var_os("CI_REQUIRE_TOOLS").is_none(),
        "{tool} is required (CI_REQUIRE_TOOLS is set)"
    );
    eprintln!("{tool} not found: test skipped");
    true
}

/// Long enough a run that a terminal gets the progress bar: the examples
/// three times (1.4 s once with this binary, here).
fn slow_run() -> Vec<String> {
    let examples = format!("{}/examples", env!("CARGO_MANIFEST_DIR"));
    vec!["check".into(), examples.clone(), examples.clone(), examples]
}

/// The number of files `slow_run` checks.
fn example_count() -> usize {
    3 * std::fs::read_dir(format!("{}/examples", env!("CARGO_MANIFEST_DIR")))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "contact"))
        })
        .count()
}

#[test]
fn a_piped_check_draws_no_progress() {
    let dir = scratch("progress-piped");
    let args = slow_run();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let start = std::time::Instant::now();
    let o = run_in(&dir, &args, None);
    // The bar would have been drawn after half a second.
    assert!(start.elapsed() > std::time::Duration::from_secs(1));
    assert_eq!(stderr(&o), "");
    let summary = format!("in {} files", example_count());
    assert!(stdout(&o).contains(&summary), "{}", stdout(&o));
}

#[test]
fn a_terminal_gets_progress_on_stderr_only() {
    // `script` (util-linux) gives the command a terminal for stderr.
    if may_skip_without("script") {
        return;
    }
    let dir = scratch("progress-tty");
    let out = dir.join("out.txt");
    let command = format!("{BIN} {} > {}", slow_run().join(" "), out.display());
    let o = Command::new("script")
        .args(["-q", "-e", "-c", &command, "/dev/null"])
        .env("TERM", "xterm")
        .current_dir(&dir)
        .output()
        .unwrap();
    let terminal = String::from_utf8_lossy(&o.stdout);
    // n of m, the file and the task being analysed, then the bar cleared.
    assert!(terminal.contains("(file "), "{terminal}");
    assert!(
        terminal.contains(&format!(" of {})", example_count())),
        "{terminal}"
    );
    assert!(
        terminal.contains("] state ") || terminal.contains("] pair "),
        "{terminal}"
    );
    assert!(terminal.trim_end().ends_with("\x1b[2K"), "{terminal:?}");
    let piped = std::fs::read_to_string(&out).unwrap();
    assert!(!piped.contains("(file "), "{piped}");
    assert!(
        piped.contains(&format!("in {} files", example_count())),
        "{piped}"
    );
    // TERM=dumb: no bar even on a terminal.
    let o = Command::new("script")
        .args(["-q", "-e", "-c", &command, "/dev/null"])
        .env("TERM", "dumb")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(!String::from_utf8_lossy(&o.stdout).contains("(file "));
}
