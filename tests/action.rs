//! `action.yml`, the composite GitHub Action: its shell steps run with bash
//! as the runner would run them (inputs substituted, `GITHUB_*` files and
//! variables set), against the built binary on PATH.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_contact-lint");

/// One step of `runs.steps`: its name, shell, `env` and `run` script.
#[derive(Debug, Default)]
struct Step {
    name: String,
    shell: String,
    env: BTreeMap<String, String>,
    run: String,
}

/// The action's inputs (name to default) and steps, read from the layout
/// `action.yml` keeps (two-space indents, `run: |` blocks): a small reader
/// for this one file, not a YAML parser.
fn read_action(text: &str) -> (BTreeMap<String, String>, Vec<Step>) {
    let unquote = |v: &str| v.trim().trim_matches('"').to_string();
    let mut inputs = BTreeMap::new();
    let mut steps: Vec<Step> = Vec::new();
    let mut section = "";
    let mut input = String::new();
    let mut in_env = false;
    let mut in_run = false;
    for line in text.lines() {
        let indent = line.len() - line.trim_start().len();
        let t = line.trim();
        if in_run {
            if indent >= 8 || t.is_empty() {
                let step = steps.last_mut().unwrap();
                step.run.push_str(line.get(8..).unwrap_or(""));
                step.run.push('\n');
                continue;
            }
            in_run = false;
        }
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        if indent == 0 {
            section = if t == "inputs:" {
                "inputs"
            } else if t == "runs:" {
                "runs"
            } else {
                ""
            };
            continue;
        }
        match section {
            "inputs" if indent == 2 => input = t.trim_end_matches(':').to_string(),
            "inputs" if indent == 4 => {
                if let Some(v) = t.strip_prefix("default:") {
                    inputs.insert(input.clone(), unquote(v));
                }
            }
            "runs" if indent == 4 && t.starts_with("- ") => {
                in_env = false;
                let mut step = Step::default();
                if let Some(n) = t.strip_prefix("- name:") {
                    step.name = n.trim().to_string();
                }
                steps.push(step);
            }
            "runs" if indent == 6 => {
                in_env = t == "env:";
                let step = steps.last_mut().unwrap();
                if let Some(s) = t.strip_prefix("shell:") {
                    step.shell = s.trim().to_string();
                } else if t == "run: |" {
                    in_run = true;
                }
            }
            "runs" if indent == 8 && in_env => {
                let (k, v) = t.split_once(':').unwrap();
                let step = steps.last_mut().unwrap();
                step.env.insert(k.to_string(), unquote(v));
            }
            _ => {}
        }
    }
    (inputs, steps)
}

/// `${{ inputs.NAME }}` replaced as the runner does, before the shell runs.
fn substitute(text: &str, inputs: &BTreeMap<String, String>) -> String {
    let mut out = text.to_string();
    for (name, value) in inputs {
        out = out.replace(&format!("${{{{ inputs.{name} }}}}"), value);
    }
    assert!(!out.contains("${{"), "unsubstituted expression in {out}");
    out
}

struct Ran {
    code: i32,
    stdout: String,
    stderr: String,
}

/// Runs every step in `workspace` as a GitHub runner would, stopping at
/// the first that fails: each step's result, and the step outputs written.
fn run_action(workspace: &Path, with: &[(&str, &str)]) -> (Vec<Ran>, String) {
    let text = std::fs::read_to_string(repo().join("action.yml")).unwrap();
    let (mut inputs, steps) = read_action(&text);
    for (k, v) in with {
        assert!(inputs.contains_key(*k), "no input {k}");
        inputs.insert(k.to_string(), v.to_string());
    }
    // A fresh runner each time: its output and path files start empty.
    let temp = workspace.join(".runner");
    let _ = std::fs::remove_dir_all(&temp);
    std::fs::create_dir_all(&temp).unwrap();
    let output_file = temp.join("output");
    let path_file = temp.join("path");
    let bin_dir = Path::new(BIN).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut ran = Vec::new();
    for (k, step) in steps.iter().enumerate() {
        assert_eq!(step.shell, "bash", "step {}", step.name);
        let script = temp.join(format!("step{k}.sh"));
        std::fs::write(&script, substitute(&step.run, &inputs)).unwrap();
        let mut command = Command::new("bash");
        // What `shell: bash` runs on GitHub's runners.
        command
            .args(["--noprofile", "--norc", "-eo", "pipefail"])
            .arg(&script)
            .current_dir(workspace)
            .env("PATH", &path)
            .env("GITHUB_ACTIONS", "true")
            .env("GITHUB_WORKSPACE", workspace)
            .env("GITHUB_ACTION_PATH", repo())
            .env("GITHUB_OUTPUT", &output_file)
            .env("GITHUB_PATH", &path_file)
            .env("RUNNER_TEMP", &temp);
        for var in ["NO_COLOR", "FORCE_COLOR", "CLICOLOR_FORCE"] {
            command.env_remove(var);
        }
        for (var, value) in &step.env {
            command.env(var, substitute(value, &inputs));
        }
        let o = command.output().unwrap();
        let r = Ran {
            code: o.status.code().unwrap_or(-1),
            stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
        };
        let failed = r.code != 0;
        ran.push(r);
        if failed {
            break;
        }
    }
    let outputs = std::fs::read_to_string(&output_file).unwrap_or_default();
    (ran, outputs)
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn workspace(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("contact-lint-action-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("models")).unwrap();
    dir
}

const GOOD: &str =
    "sensor x, f\ninput x\noutput f\nstate spring {\n    param k\n    constraint f = k*x\n}\n";
const BROKEN: &str = "sensor x, f\ninput x\noutput f\nstate spring {\n    param k, c\n    constraint f = k*(x - z)\n}\n";

fn sarif(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap();
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: {text}"))
}

#[test]
fn the_action_reads_as_expected() {
    let text = std::fs::read_to_string(repo().join("action.yml")).unwrap();
    let (inputs, steps) = read_action(&text);
    assert_eq!(
        inputs.keys().collect::<Vec<_>>(),
        ["args", "paths", "sarif-file"]
    );
    assert_eq!(inputs["paths"], ".");
    assert_eq!(inputs["sarif-file"], "contact-lint.sarif");
    assert_eq!(steps.len(), 2, "{steps:?}");
    assert!(steps[1].run.contains("--format github"), "{steps:?}");
    assert!(steps[1].run.contains("--format sarif"), "{steps:?}");
    assert!(text.contains("using: composite"));
}

#[test]
fn a_broken_model_fails_with_annotations_and_a_sarif_log() {
    let ws = workspace("broken");
    std::fs::write(ws.join("models/good.contact"), GOOD).unwrap();
    std::fs::write(ws.join("models/broken.contact"), BROKEN).unwrap();
    let (ran, outputs) = run_action(&ws, &[("paths", "models")]);
    assert_eq!(ran.len(), 2);
    assert_eq!(ran[0].code, 0, "{}", ran[0].stderr);
    assert!(ran[0].stdout.starts_with("using "), "{}", ran[0].stdout);
    let check = &ran[1];
    assert_eq!(check.code, 1, "{}{}", check.stdout, check.stderr);
    let annotations: Vec<&str> = check.stdout.lines().collect();
    assert!(
        annotations.iter().any(
            |l| l.starts_with("::error file=models/broken.contact,line=6,")
                && l.contains("title=undefined-name")
        ),
        "{}",
        check.stdout
    );
    assert!(
        annotations
            .iter()
            .any(|l| l.starts_with("::warning file=models/broken.contact,line=5,")),
        "{}",
        check.stdout
    );
    assert!(
        annotations.iter().all(|l| l.starts_with("::")),
        "{}",
        check.stdout
    );
    assert_eq!(outputs, "sarif-file=contact-lint.sarif\n");
    let log = sarif(&ws.join("contact-lint.sarif"));
    assert_eq!(log["version"], "2.1.0");
    let run = &log["runs"][0];
    assert_eq!(run["tool"]["driver"]["name"], "contact-lint");
    assert_eq!(run["invocations"][0]["executionSuccessful"], true);
    let results = run["results"].as_array().unwrap();
    // The same findings as the annotations, against the workspace.
    assert_eq!(results.len(), annotations.len());
    for r in results {
        let location = &r["locations"][0]["physicalLocation"]["artifactLocation"];
        assert_eq!(location["uri"], "models/broken.contact");
        assert_eq!(location["uriBaseId"], "%SRCROOT%");
    }
}

#[test]
fn a_clean_run_passes_and_the_inputs_are_honoured() {
    let ws = workspace("clean");
    std::fs::write(ws.join("models/good.contact"), GOOD).unwrap();
    std::fs::write(ws.join("models/broken.contact"), BROKEN).unwrap();
    let (ran, outputs) = run_action(
        &ws,
        &[
            ("paths", "models/good.contact"),
            ("sarif-file", "out/lint.sarif"),
            ("args", "--select undefined-name,unused-param"),
        ],
    );
    // No directory `out/`: the log cannot be written, the run still checks.
    assert_eq!(ran[1].code, 0, "{}{}", ran[1].stdout, ran[1].stderr);
    assert!(
        ran[1].stderr.contains("cannot write out/lint.sarif"),
        "{}",
        ran[1].stderr
    );
    assert_eq!(outputs, "sarif-file=out/lint.sarif\n");
    std::fs::create_dir_all(ws.join("out")).unwrap();
    let (ran, _) = run_action(
        &ws,
        &[
            ("paths", "models/good.contact models/broken.contact"),
            ("sarif-file", "out/lint.sarif"),
            ("args", "--select unused-param"),
        ],
    );
    // Only the selected rule: a warning, so the step passes.
    assert_eq!(ran[1].code, 0, "{}{}", ran[1].stdout, ran[1].stderr);
    assert_eq!(ran[1].stdout.lines().count(), 1, "{}", ran[1].stdout);
    assert!(
        ran[1].stdout.contains("title=unused-param"),
        "{}",
        ran[1].stdout
    );
    let log = sarif(&ws.join("out/lint.sarif"));
    assert_eq!(log["runs"][0]["results"].as_array().unwrap().len(), 1);
    // No SARIF asked for: none written, the output empty.
    let (ran, outputs) = run_action(&ws, &[("paths", "models"), ("sarif-file", "")]);
    assert_eq!(ran[1].code, 1);
    assert_eq!(outputs, "sarif-file=\n");
    assert!(!ws.join("contact-lint.sarif").exists());
}
