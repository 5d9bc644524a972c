//! The exported identifiability ideal, run through Singular, must have the
//! dimension and vdim the tool found. Skipped (with a message) when
//! Singular is not installed.

mod common;

use contact_lint::analysis::present::export::{export, ideal_summary, ExportTarget};
use contact_lint::analysis::Options;
use contact_lint::model::Model;
use std::io::Write;
use std::process::{Command, Stdio};

fn singular_available() -> bool {
    Command::new("Singular")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok()
}

fn run_singular(script: &str) -> Vec<i64> {
    let mut child = Command::new("Singular")
        .arg("-q")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("Singular starts");
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(script.as_bytes()).unwrap();
    stdin.write_all(b"quit;\n").unwrap();
    drop(stdin);
    let out = child.wait_with_output().unwrap();
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| l.trim().parse().ok())
        .collect()
}

fn load(file: &str) -> Model {
    let path = format!("{}/examples/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    contact_lint::model::check(&contact_lint::syntax::parse(&text).file).model
}

fn check_model(m: &Model) {
    let o = Options::default();
    for s in &m.states {
        let script = export(m, s, ExportTarget::Singular, &o).expect("exportable");
        let tool = ideal_summary(m, s, &o).unwrap();
        let got = run_singular(&script);
        assert_eq!(
            got,
            vec![tool.dim, tool.vdim],
            "state {}:\n{script}",
            s.name
        );
    }
}

#[test]
fn exported_ideals_agree_with_singular() {
    if !singular_available() {
        eprintln!("Singular not installed: skipping (apt-get install singular)");
        return;
    }
    for f in common::EXAMPLES {
        check_model(&load(f));
    }
}

#[test]
fn paper_state_1_exports_the_known_ideal() {
    let m = common::peg_in_hole();
    let o = Options::default();
    let s = export(&m, &m.states[0], ExportTarget::Singular, &o).unwrap();
    assert!(
        s.contains("ring R = 0, (p1, p2, p3, p4, p5, z1), dp;"),
        "{s}"
    );
    assert!(s.contains("p2*z1 - 1"), "{s}");
    let s = export(&m, &m.states[0], ExportTarget::Macaulay2, &o).unwrap();
    assert!(
        s.contains("R = QQ[p1, p2, p3, p4, p5, z1, MonomialOrder => GRevLex];"),
        "{s}"
    );
}
