//! Time to analyse each example file, and two 3-D models at user scale,
//! next to Singular's time for the exported identifiability ideals.
//! Prints `BENCH <name> engine_ms=.. cli_process_ms=.. singular_std_ms=..
//! singular_process_ms=..` (NA when Singular is not installed): the whole
//! file's analysis in process and as a `contact-lint analyze` process,
//! Singular's `std` time summed over the file's ideals, and the fastest
//! `Singular -q` process for one of them. Then generated networks of 8,
//! 16, 32 and 64 planar contact states (`common/network.rs`): `BENCH
//! network-<n> engine_ms=.. pairs=.. decided=.. derived=.. <verdict>=..
//! peak_mb=..`, and the growth exponent of the time from 16 to 64 states.
//! Run with `cargo bench --bench analysis`.

use contact_lint::analysis::present::export::{export, ExportTarget};
use contact_lint::analysis::{analyze, Options};
use contact_lint::model::Model;
use std::alloc::{GlobalAlloc, Layout};
use std::io::Write;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

#[path = "common/network.rs"]
mod network;

/// The binary's counting allocator (so budgets see live memory as in the
/// CLI), with the live and peak bytes tracked exactly for the report.
struct PeakAlloc;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static INNER: contact_lint::algebra::budget::CountingAlloc =
    contact_lint::algebra::budget::CountingAlloc;

impl PeakAlloc {
    fn grew(size: usize) {
        let live = LIVE.fetch_add(size, Ordering::Relaxed) + size;
        PEAK.fetch_max(live, Ordering::Relaxed);
    }
}

// SAFETY: every call is forwarded unchanged to the counting allocator;
// the bookkeeping touches two atomics and never allocates.
unsafe impl GlobalAlloc for PeakAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = INNER.alloc(layout);
        if !p.is_null() {
            Self::grew(layout.size());
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = INNER.alloc_zeroed(layout);
        if !p.is_null() {
            Self::grew(layout.size());
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        INNER.dealloc(ptr, layout);
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = INNER.realloc(ptr, layout, new_size);
        if !p.is_null() {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            Self::grew(new_size);
        }
        p
    }
}

#[global_allocator]
static ALLOC: PeakAlloc = PeakAlloc;

/// The peak of live heap bytes while `f` runs, above what was live before.
fn peak_during<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let out = f();
    (out, PEAK.load(Ordering::Relaxed).saturating_sub(base))
}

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

/// The generated networks: time for the whole file (one run), its pairs
/// by verdict, and the peak memory of the run.
fn networks(options: &Options) {
    let mut times: Vec<(usize, f64)> = Vec::new();
    for n in [8usize, 16, 32, 64] {
        let text = network::network(n);
        let parsed = contact_lint::syntax::parse(&text);
        let model = contact_lint::model::check(&parsed.file).model;
        let start = Instant::now();
        let (report, peak) = peak_during(|| analyze(&model, options));
        let ms = start.elapsed().as_secs_f64() * 1000.0;
        times.push((n, ms));
        let mut by_verdict: std::collections::BTreeMap<&str, usize> = Default::default();
        for p in &report.pairs {
            *by_verdict.entry(p.verdict.as_str()).or_default() += 1;
        }
        let verdicts: Vec<String> = by_verdict.iter().map(|(k, v)| format!("{k}={v}")).collect();
        // Pairs carried over between congruent states (`analysis::derive`).
        let pairs = report.pairs.len();
        let derived = report
            .pairs
            .iter()
            .filter(|p| p.derived_from.is_some())
            .count();
        let decided = pairs - derived;
        println!(
            "BENCH network-{n} engine_ms={ms:.0} pairs={pairs} decided={decided} derived={derived} {} peak_mb={:.1}",
            verdicts.join(" "),
            peak as f64 / (1024.0 * 1024.0)
        );
    }
    let t = |n| times.iter().find(|(m, _)| *m == n).map(|(_, t)| *t);
    if let (Some(a), Some(b)) = (t(16), t(64)) {
        println!(
            "BENCH network growth exponent 16->64: {:.2}",
            (b / a).ln() / 4f64.ln()
        );
    }
}

fn main() {
    if std::env::args().skip(1).any(|a| a == "network") {
        let options = Options {
            budget: contact_lint::algebra::Budget::with_time(Duration::from_secs(20)),
            ..Options::default()
        };
        networks(&options);
        return;
    }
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
    networks(&options);
}
