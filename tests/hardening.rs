//! Regression tests from the fuzzer's reproducers (issue 13, in
//! `tests/data/repro/`): no panics, panics caught as `internal-error`,
//! CR-only line ends, expansion-point names, follow-on warnings.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_contact-lint");

fn repro(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/repro")
        .join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "contact-lint-hardening-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(BIN);
    cmd.args(args).env_remove("CONTACT_LINT_TEST_PANIC");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().unwrap()
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "{e}: {}\n{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

fn analyze_json(path: &Path, env: &[(&str, &str)]) -> (Option<i32>, serde_json::Value) {
    let o = run(
        &["analyze", "--format", "json", path.to_str().unwrap()],
        env,
    );
    (o.status.code(), json(&o))
}

/// (name, identifiability, solutions, [(param, class, values)]) per state.
fn verdicts(v: &serde_json::Value) -> Vec<String> {
    let file = &v["files"][0];
    let mut out: Vec<String> = file["states"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let params: Vec<String> = s["params"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| format!("{}={}/{}", p["name"], p["identifiability"], p["values"]))
                .collect();
            format!(
                "{} {} {} [{}]",
                s["name"],
                s["identifiability"],
                s["solutions"],
                params.join(", ")
            )
        })
        .collect();
    out.extend(
        file["pairs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| format!("{} {} {}", p["states"], p["verdict"], p["special"])),
    );
    out
}

fn rules(v: &serde_json::Value) -> Vec<String> {
    v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["rule"].as_str().unwrap().to_string())
        .collect()
}

/// The same file with every constraint written once.
fn with_text(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn a_repeated_non_linear_constraint_gives_the_verdict_of_one() {
    let dir = scratch("repeated");
    let once = with_text(
        &dir,
        "once.contact",
        "sensor x, y\ninput x\noutput y\nstate s {\n    param a\n    constraint y^2 = a*x\n}\n",
    );
    let (code, reference) = analyze_json(&once, &[]);
    assert_eq!(code, Some(0));
    for file in [
        "panic_implicit_575_two_nonlinear_constraints.contact",
        "panic_implicit_589_three_nonlinear_constraints.contact",
    ] {
        let (code, v) = analyze_json(&repro(file), &[]);
        assert_eq!(code, Some(0), "{file}: {v}");
        assert_eq!(verdicts(&v), verdicts(&reference), "{file}");
        assert!(!rules(&v).contains(&"internal-error".to_string()));
    }
}

#[test]
fn a_pair_with_a_repeated_constraint_gives_the_verdict_of_one() {
    let dir = scratch("pair");
    let text = std::fs::read_to_string(repro(
        "panic_implicit_575_pair_with_duplicated_linear_constraint.contact",
    ))
    .unwrap();
    let once = text.replacen("    constraint y = k*x\n", "", 1);
    assert_ne!(once, text);
    let (_, reference) = analyze_json(&with_text(&dir, "once.contact", &once), &[]);
    let (code, v) = analyze_json(
        &repro("panic_implicit_575_pair_with_duplicated_linear_constraint.contact"),
        &[],
    );
    assert_ne!(code, Some(2), "{v}");
    assert_eq!(verdicts(&v), verdicts(&reference));
    assert_eq!(v["files"][0]["pairs"].as_array().unwrap().len(), 1);
}

#[test]
fn more_independent_non_linear_constraints_than_outputs_end_honestly() {
    // y^2 = a*x and y^2 = 2*a*x force a*x = 0: no output for generic a.
    let dir = scratch("overdetermined");
    let p = with_text(
        &dir,
        "over.contact",
        "sensor x, y\ninput x\noutput y\nstate s {\n    param a\n    constraint y^2 = a*x\n    constraint y^2 = 2*a*x\n}\n",
    );
    let (code, v) = analyze_json(&p, &[]);
    assert_ne!(code, Some(2), "{v}");
    let class = v["files"][0]["states"][0]["identifiability"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        class == "inconclusive" || class == "inconsistent",
        "no verdict can be right here, got {class}: {v}"
    );
}

const TWO_STATES: &str = "sensor x, f\ninput x\noutput f\n\
    state first {\n    param k\n    constraint f = k*x\n}\n\
    state second {\n    param k, c\n    constraint f = k*x + c\n}\n\
    state third {\n    param k\n    constraint f = k*x^2\n}\n";

#[test]
fn a_panic_in_a_state_is_an_internal_error_and_the_rest_is_analysed() {
    let dir = scratch("panic-state");
    let p = with_text(&dir, "m.contact", TWO_STATES);
    let (code, v) = analyze_json(&p, &[("CONTACT_LINT_TEST_PANIC", "second")]);
    assert_eq!(code, Some(2), "an internal error exits 2: {v}");
    let file = &v["files"][0];
    let errors: Vec<&serde_json::Value> = file["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["rule"] == "internal-error")
        .collect();
    assert_eq!(errors.len(), 1, "{v}");
    assert_eq!(errors[0]["severity"], "error");
    assert!(errors[0]["message"]
        .as_str()
        .unwrap()
        .contains("state second"));
    // Line 8 holds `state second {`.
    assert_eq!(errors[0]["start"]["line"], 8);
    let states = file["states"].as_array().unwrap();
    assert_eq!(states.len(), 3);
    assert_eq!(states[0]["identifiability"], "global");
    assert_eq!(states[1]["identifiability"], "inconclusive");
    assert_eq!(states[2]["identifiability"], "global");
    // Its pairs still ran (they do not depend on the state's report).
    for pair in file["pairs"].as_array().unwrap() {
        assert_ne!(pair["verdict"], "inconclusive", "{pair}");
    }
    // Without the hook the same file is clean of internal errors.
    let (code, v) = analyze_json(&p, &[]);
    assert_ne!(code, Some(2));
    assert!(!rules(&v).contains(&"internal-error".to_string()));
}

#[test]
fn a_panic_in_a_pair_is_an_internal_error_naming_both_states() {
    let dir = scratch("panic-pair");
    let p = with_text(&dir, "m.contact", TWO_STATES);
    let o = run(
        &["check", "--format", "json", p.to_str().unwrap()],
        &[("CONTACT_LINT_TEST_PANIC", "first,third")],
    );
    assert_eq!(o.status.code(), Some(2));
    let v = json(&o);
    let messages: Vec<String> = v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["rule"] == "internal-error")
        .map(|d| d["message"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(messages.len(), 1, "{v}");
    assert!(messages[0].contains("pair first, third"), "{}", messages[0]);
    // The other pairs were decided: first and second are nested.
    assert!(rules(&v).contains(&"nested-states".to_string()), "{v}");
}

#[test]
fn internal_error_is_explained() {
    let o = run(&["explain", "internal-error"], &[]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.starts_with("internal-error (error by default)"),
        "{text}"
    );
    assert!(text.contains("bug"));
}

/// (rule, line, column, end line, end column) of every diagnostic.
fn positions(v: &serde_json::Value) -> Vec<(String, u64, u64, u64, u64)> {
    v["files"][0]["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            (
                d["rule"].as_str().unwrap().to_string(),
                d["start"]["line"].as_u64().unwrap(),
                d["start"]["column"].as_u64().unwrap(),
                d["end"]["line"].as_u64().unwrap(),
                d["end"]["column"].as_u64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn cr_only_line_ends_are_line_breaks() {
    let dir = scratch("cr");
    let cr = std::fs::read_to_string(repro("cr_only_line_endings.contact")).unwrap();
    assert!(cr.contains('\r') && !cr.contains('\n'));
    let lf = with_text(&dir, "lf.contact", &cr.replace('\r', "\n"));
    let check = |p: &Path| {
        json(&run(
            &["check", "--format", "json", p.to_str().unwrap()],
            &[],
        ))
    };
    let (at_cr, at_lf) = (
        positions(&check(&repro("cr_only_line_endings.contact"))),
        positions(&check(&lf)),
    );
    assert!(!at_cr.is_empty());
    assert_eq!(at_cr, at_lf);
    assert!(at_cr.iter().all(|d| d.1 > 1), "{at_cr:?}");
    // The terminal report points at the same line as for LF.
    let human = |p: &Path| {
        let o = run(&["check", "--format", "github", p.to_str().unwrap()], &[]);
        String::from_utf8(o.stdout).unwrap()
    };
    let lines = |s: String| -> Vec<String> {
        s.lines()
            .filter_map(|l| l.split(",line=").nth(1))
            .map(|l| l.split(',').next().unwrap().to_string())
            .collect()
    };
    let cr_lines = lines(human(&repro("cr_only_line_endings.contact")));
    assert!(!cr_lines.is_empty());
    assert_eq!(cr_lines, lines(human(&lf)));
}

#[test]
fn expansion_points_are_named_apart_from_the_files_names() {
    let file = repro("taylor_name_clash_x0_spring_contact.contact");
    let o = run(&["analyze", file.to_str().unwrap()], &[]);
    let text = String::from_utf8(o.stdout).unwrap();
    // The parameter x0 stays x0; the point of sensor x is x_0.
    assert!(text.contains("f[0] = -k*x0 + k*x_0"), "{text}");
    assert!(!text.contains("k*x0 + k*x0"), "{text}");
    let (_, v) = analyze_json(&file, &[]);
    for s in v["files"][0]["states"].as_array().unwrap() {
        let zeroth = s["taylor"]["coefficients"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["index"] == serde_json::json!([0]))
            .unwrap();
        let value = zeroth["value"].as_str().unwrap();
        assert!(value.contains("k*x_0"), "{value}");
    }
    // Where nothing clashes, the point keeps its usual name.
    let o = run(
        &[
            "analyze",
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("examples/peg_in_hole.contact")
                .to_str()
                .unwrap(),
        ],
        &[],
    );
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("cos(theta0)"), "{text}");
}

#[test]
fn point_names_avoid_every_taken_name_and_each_other() {
    use contact_lint::model::lowered::point_names;
    let taken = |names: &[&str]| names.iter().map(|s| s.to_string()).collect();
    let sensors: Vec<String> = ["x", "x_", "theta"].iter().map(|s| s.to_string()).collect();
    assert_eq!(
        point_names(&sensors, &taken(&["x", "x_", "theta"])),
        ["x0", "x_0", "theta0"]
    );
    // x0 taken: x gets x_0, and x_ must then move on to x__0.
    assert_eq!(
        point_names(&sensors, &taken(&["x", "x_", "theta", "x0"])),
        ["x_0", "x__0", "theta0"]
    );
    assert_eq!(
        point_names(&sensors, &taken(&["x0", "x_0", "theta0", "theta_0"])),
        ["x00", "x__0", "theta00"]
    );
}

#[test]
fn no_unused_warnings_for_names_used_where_parsing_failed() {
    let o = run(
        &[
            "check",
            "--format",
            "json",
            repro("spurious_unused_after_nesting_limit.contact")
                .to_str()
                .unwrap(),
        ],
        &[],
    );
    let v = json(&o);
    assert_eq!(rules(&v), ["syntax-error"], "{v}");
    // A name that is unused in the unreadable part too is still reported.
    let dir = scratch("unused");
    let p = with_text(
        &dir,
        "m.contact",
        "sensor x, f, g\ninput x\noutput f\nstate s {\n    param k, c\n    constraint f = k * * x\n}\n",
    );
    let v = json(&run(
        &["check", "--format", "json", p.to_str().unwrap()],
        &[],
    ));
    let mut found = rules(&v);
    found.sort();
    assert_eq!(
        found,
        [
            "missing-io",
            "syntax-error",
            "unused-param",
            "unused-sensor"
        ],
        "{v}"
    );
    let messages = v.to_string();
    assert!(messages.contains("parameter `c`") && messages.contains("sensor `g`"));
    assert!(!messages.contains("parameter `k`") && !messages.contains("sensor `x`"));
}
