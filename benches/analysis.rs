//! Time to analyse each example file, and two 3-D models at user scale,
//! next to Singular's time for the exported identifiability ideals.
//! Prints `BENCH <name> engine_ms=.. cli_process_ms=.. singular_std_ms=..
//! singular_process_ms=..` (NA when Singular is not installed): the whole
//! file's analysis in process and as a `contact-lint analyze` process,
//! Singular's `std` time summed over the file's ideals, and the fastest
//! `Singular -q` process for one of them. Run with `cargo bench --bench analysis`.

use contact_lint::analysis::present::export::{export, ExportTarget};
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

/// Singular's figures for the exported identifiability ideals of a model:
/// its own time (rtimer, ms) for `std`, summed over the states, and the
/// wall time of the fastest whole `Singular -q` process (one per ideal).
struct SingularTimes {
    std_ms: f64,
    process_ms: f64,
}

fn singular_times(model: &Model, options: &Options) -> Option<SingularTimes> {
    Command::new("Singular").arg("--version").output().ok()?;
    let mut std_ms = 0.0;
    let mut process_ms = f64::INFINITY;
    for s in &model.states {
        let Ok(script) = export(model, s, ExportTarget::Singular, options) else {
            continue;
        };
        let timed = script.replace(
            "ideal J = std(I);",
            "system(\"--ticks-per-sec\", 1000);\nint t0 = rtimer;\nideal J = std(I);\nint t1 = rtimer;\n\"TIME\";\nt1 - t0;",
        );
        let start = Instant::now();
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
        process_ms = process_ms.min(start.elapsed().as_secs_f64() * 1000.0);
        let mut lines = out.lines().skip_while(|l| l.trim() != "TIME");
        lines.next();
        std_ms += lines.next()?.trim().parse::<f64>().ok()?;
    }
    Some(SingularTimes { std_ms, process_ms })
}

/// Wall time of `contact-lint analyze FILE` as a process (ms, median).
fn cli_ms(path: &str) -> f64 {
    median_ms(
        || {
            let out = Command::new(env!("CARGO_BIN_EXE_contact-lint"))
                .args(["analyze", "--format", "json", path])
                .output()
                .expect("the binary runs");
            assert!(!out.stdout.is_empty());
        },
        5,
    )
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
        let cli = cli_ms(&path);
        let (std_ms, process_ms) = match singular_times(&model, &options) {
            Some(t) => (format!("{:.0}", t.std_ms), format!("{:.0}", t.process_ms)),
            None => ("NA".to_string(), "NA".to_string()),
        };
        println!(
            "BENCH {name} engine_ms={engine:.1} cli_process_ms={cli:.0} singular_std_ms={std_ms} singular_process_ms={process_ms} verdicts={verdicts}"
        );
    }
}
