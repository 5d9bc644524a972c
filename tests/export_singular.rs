//! The exported identifiability ideal, run through Singular, must have the
//! dimension and vdim the tool found. Skipped (with a message) when
//! Singular is not installed.

mod common;

use contact_lint::analysis::present::export::{export, ideal_summary, ExportTarget};
use contact_lint::analysis::Options;
use contact_lint::model::Model;
use std::io::Write;
use std::process::{Command, Stdio};

fn available(program: &str) -> bool {
    Command::new(program)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok()
}

fn singular_available() -> bool {
    available("Singular")
}

fn macaulay2_available() -> bool {
    available("M2")
}

/// What Singular prints for `script`.
fn singular_stdout(script: &str) -> String {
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
    String::from_utf8(child.wait_with_output().unwrap().stdout).unwrap()
}

/// What Macaulay2 prints for `script`, run from a file by `M2 --script`.
fn macaulay2_stdout(script: &str, name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("contact-lint-m2-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.m2"));
    std::fs::write(&path, format!("{script}exit 0\n")).unwrap();
    let out = Command::new("M2")
        .arg("--script")
        .arg(&path)
        .output()
        .expect("M2 starts");
    let _ = std::fs::remove_file(&path);
    String::from_utf8(out.stdout).unwrap()
}

/// The integers printed, one per line.
fn numbers(out: &str) -> Vec<i64> {
    out.lines().filter_map(|l| l.trim().parse().ok()).collect()
}

fn run_singular(script: &str) -> Vec<i64> {
    numbers(&singular_stdout(script))
}

fn run_macaulay2(script: &str) -> Vec<i64> {
    numbers(&macaulay2_stdout(
        script,
        &format!("export-{}", script.len()),
    ))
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

/// Parameters named like each system's ring, ideals, commands and
/// constants. The ideal of `y = R*I*x + J` ... is the identity system of
/// the state against itself at a generic point: each state below is
/// global (one solution), so both systems must print dimension 0, vdim 1,
/// and the script must run at all (a parameter `R` once broke `ring R`).
const CLASHING: &str = "sensor x, y, z
input x
output y, z
state singular_names {
    param R, I, J, ring, std, dim
    constraint y = R*x^3 + I*x^2 + J*x + ring
    constraint z = std*x + dim
    assume R != 0
}
state macaulay2_names {
    param QQ, ii, pi, gb, degree, e
    constraint y = QQ*x^3 + ii*x^2 + pi*x + gb
    constraint z = degree*x + e
}
";

fn clashing() -> Model {
    let parsed = contact_lint::syntax::parse(CLASHING);
    let checked = contact_lint::model::check(&parsed.file);
    assert_eq!(checked.model.states.len(), 2, "{:?}", checked.issues);
    checked.model
}

#[test]
fn names_that_clash_with_singular_are_renamed() {
    if !singular_available() {
        eprintln!("Singular not installed: skipping (apt-get install singular)");
        return;
    }
    let m = clashing();
    let o = Options::default();
    for s in &m.states {
        let tool = ideal_summary(&m, s, &o).unwrap();
        assert_eq!((tool.dim, tool.vdim), (0, 1), "state {}", s.name);
        let script = export(&m, s, ExportTarget::Singular, &o).unwrap();
        assert_eq!(run_singular(&script), vec![0, 1], "{script}");
    }
    let script = export(&m, &m.states[0], ExportTarget::Singular, &o).unwrap();
    assert!(script.contains("// Rv stands for R\n"), "{script}");
    assert!(
        script.contains("ring R = 0, (Rv, Iv, Jv, ringv, stdv, dimv, "),
        "{script}"
    );
}

#[test]
fn names_that_clash_with_macaulay2_are_renamed() {
    if !macaulay2_available() {
        eprintln!("Macaulay2 not installed: skipping (apt-get install macaulay2)");
        return;
    }
    let m = clashing();
    let o = Options::default();
    for s in &m.states {
        let script = export(&m, s, ExportTarget::Macaulay2, &o).unwrap();
        assert_eq!(run_macaulay2(&script), vec![0, 1], "{script}");
    }
}

/// The embedded list holds every name the installed systems reserve, so a
/// new release that adds one fails here rather than in a user's script.
#[test]
fn the_reserved_names_cover_the_installed_systems() {
    use contact_lint::analysis::present::export::is_reserved;
    if singular_available() {
        let script =
            "list L = reservedNameList(); int k; for (k = 1; k <= size(L); k++) { print(L[k]); }\n";
        let out = singular_stdout(script);
        let names: Vec<&str> = out.lines().map(str::trim).collect();
        assert!(names.len() > 200, "{out}");
        let missing: Vec<&&str> = names.iter().filter(|n| !is_reserved(n)).collect();
        assert!(missing.is_empty(), "Singular reserves {missing:?}");
    }
    if macaulay2_available() {
        let script = "scan(sort select(flatten apply(dictionaryPath, d -> keys d), s -> match(\"^[A-Za-z][A-Za-z0-9]*$\", s)), s -> print s)\n";
        let out = macaulay2_stdout(script, "symbols");
        let names: Vec<&str> = out.lines().map(str::trim).collect();
        assert!(names.len() > 1000, "{out}");
        let missing: Vec<&&str> = names.iter().filter(|n| !is_reserved(n)).collect();
        assert!(missing.is_empty(), "Macaulay2 defines {missing:?}");
    }
    for name in ["R", "I", "J", "ring", "std", "QQ", "ii", "pi", "dim"] {
        assert!(is_reserved(name), "{name}");
    }
    assert!(!is_reserved("p1") && !is_reserved("theta"));
}
