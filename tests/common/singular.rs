//! Talking to Debian's `Singular` binary: ring declarations, scripts, and
//! reading its bases back. Shared by `tests/singular.rs` and the benchmark.

#![allow(dead_code)]

use contact_lint::algebra::reader::{parse_system, System};
use contact_lint::algebra::{MonomialOrder, QPoly};
use std::io::Write;
use std::process::{Command, Stdio};

/// Whether `Singular` can be started.
pub fn available() -> bool {
    run("quit;").is_some()
}

/// Runs a script (it should end with `quit;`) and returns standard output.
pub fn run(script: &str) -> Option<String> {
    let mut child = Command::new("Singular")
        .args(["-q", "--no-warn", "--no-rc"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    child.stdin.take()?.write_all(script.as_bytes()).ok()?;
    let out = child.wait_with_output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// `ring r = <char>, (vars), <order>;` with `char` "0" or a prime.
pub fn ring(sys: &System, characteristic: &str) -> String {
    let order = match &sys.order {
        MonomialOrder::Lex => "lp".to_string(),
        MonomialOrder::Grevlex => "dp".to_string(),
        MonomialOrder::Blocks(sizes) => {
            let parts: Vec<String> = sizes.iter().map(|k| format!("dp({k})")).collect();
            format!("({})", parts.join(","))
        }
    };
    format!(
        "ring r = {characteristic}, ({}), {order};\nshort = 0;\n",
        sys.vars.join(",")
    )
}

/// `ideal i = ...;` for the system's polynomials.
pub fn ideal(sys: &System) -> String {
    let polys: Vec<String> = sys
        .polys
        .iter()
        .map(|p| p.display_with(&sys.vars, &sys.order))
        .collect();
    format!("ideal i = {};\n", polys.join(",\n  "))
}

/// The reduced basis Singular's `std` gives (`option(redSB)`), each element
/// made monic, read back over Q (coefficients modulo p are read as
/// integers).
pub fn reduced_basis(sys: &System, characteristic: &str) -> Option<Vec<QPoly>> {
    let script = format!(
        "{}option(redSB);\n{}ideal g = std(i);\nint k;\nfor (k = 1; k <= size(g); k++) {{ print(g[k]); }}\nquit;\n",
        ring(sys, characteristic),
        ideal(sys)
    );
    let out = run(&script)?;
    let body: Vec<&str> = out
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    let text = format!("vars {}\n{}", sys.vars.join(", "), body.join(",\n"));
    let read = parse_system(&text).ok()?;
    Some(read.polys.iter().map(|p| p.monic(&sys.order)).collect())
}
