//! Time to analyse each example file, and two 3-D models at user scale,
//! next to Singular's time for the exported identifiability ideals.
//! Prints `BENCH <name> engine_ms=.. singular_ms=..` (singular_ms=NA when
//! Singular is not installed). Run with `cargo bench --bench analysis`.

use contact_lint::analysis::export::{export, ExportTarget};
use contact_lint::analysis::{analyze, Options};
use contact_lint::model::Model;
use std::io::Write;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn load(path: &str) -> Model {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let parsed = contact_lint::syntax::parse(&text);
    contact_lint::model::check(&parsed.file).model
}

/// Singular's own time (rtimer, ms) for `std` of each state's ideal.
fn singular_ms(model: &Model, options: &Options) -> Option<f64> {
    Command::new("Singular").arg("--version").output().ok()?;
    let mut total = 0.0;
    for s in &model.states {
        let Ok(script) = export(model, s, ExportTarget::Singular, options) else {
            continue;
        };
        let timed = script.replace(
            "ideal J = std(I);",
            "system(\"--ticks-per-sec\", 1000);\nint t0 = rtimer;\nideal J = std(I);\nint t1 = rtimer;\n\"TIME\";\nt1 - t0;",
        );
        let mut child = Command::new("Singular")
            .arg("-q")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .ok()?;
        let mut stdin = child.stdin.take()?;
        stdin.write_all(timed.as_bytes()).ok()?;
        stdin.write_all(b"quit;\n").ok()?;
        drop(stdin);
        let out = String::from_utf8(child.wait_with_output().ok()?.stdout).ok()?;
        let mut lines = out.lines().skip_while(|l| l.trim() != "TIME");
        lines.next();
        total += lines.next()?.trim().parse::<f64>().ok()?;
    }
    Some(total)
}

/// Median of `runs` runs; a single run when the first takes over a second.
fn median_ms(mut f: impl FnMut(), runs: usize) -> f64 {
    let t = Instant::now();
    f();
    let first = t.elapsed();
    if first > Duration::from_secs(1) {
        return first.as_secs_f64() * 1000.0;
    }
    let mut times: Vec<Duration> = vec![first];
    for _ in 1..runs {
        let t = Instant::now();
        f();
        times.push(t.elapsed());
    }
    times.sort();
    times[runs / 2].as_secs_f64() * 1000.0
}

fn main() {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut files: Vec<String> = std::fs::read_dir(format!("{root}/examples"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path().display().to_string())
        .filter(|p| p.ends_with(".contact"))
        .collect();
    files.sort();
    files.push(format!(
        "{root}/benches/models/vertex_on_plane_full.contact"
    ));
    files.push(format!("{root}/benches/models/edge_on_edge.contact"));
    let options = Options {
        budget: contact_lint::algebra::Budget::with_time(Duration::from_secs(20)),
        ..Options::default()
    };
    for path in files {
        let model = load(&path);
        let name = std::path::Path::new(&path)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .to_string();
        let mut verdicts = String::new();
        let engine = median_ms(
            || {
                let r = analyze(&model, &options);
                verdicts = r
                    .states
                    .iter()
                    .map(|s| format!("{}:{}", s.name, s.identifiability.as_str()))
                    .collect::<Vec<_>>()
                    .join(",");
            },
            3,
        );
        let singular =
            singular_ms(&model, &options).map_or("NA".to_string(), |ms| format!("{ms:.0}"));
        println!("BENCH {name} engine_ms={engine:.1} singular_ms={singular} verdicts={verdicts}");
    }
}
