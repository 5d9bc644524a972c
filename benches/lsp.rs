//! Latency of the language server, in process: from a `didChange` to the
//! syntax diagnostics of the new version, and to the end of its analysis,
//! on the paper's example, on a generated 20-state file and on the
//! generated planar networks of 32 and 64 states (`common/network.rs`),
//! where the time from `didOpen` to the end of the first analysis is
//! reported too. Each edit touches one state, so the other states come
//! from the cache.
//!
//! Run with `cargo bench --bench lsp`.

#[path = "../tests/lsp/harness.rs"]
mod harness;

#[path = "common/network.rs"]
mod network;

use harness::Client;
use serde_json::json;
use std::time::{Duration, Instant};

/// A file of `n` spring-like states, each with its own parameters.
fn generated(n: usize) -> String {
    let mut s = String::from("sensor x, f\ninput x\noutput f\n");
    for i in 0..n {
        s += &format!(
            "state s{i} {{\n    param k{i}, x{i}\n    constraint f = k{i}*(x - x{i}) + {i}\n    assume k{i} > 0\n}}\n"
        );
    }
    s
}

struct Figures {
    open: Duration,
    syntax: Vec<Duration>,
    analysis: Vec<Duration>,
    hits: u64,
    misses: u64,
}

fn median(v: &mut [Duration]) -> Duration {
    v.sort();
    v[v.len() / 2]
}

async fn measure(text: &str, edit_line: u32, rounds: usize) -> Figures {
    let uri = "file:///bench/model.contact";
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    let start = Instant::now();
    c.open(uri, 1, text).await;
    c.analysis_finished(1).await;
    let mut figures = Figures {
        open: start.elapsed(),
        syntax: Vec::new(),
        analysis: Vec::new(),
        hits: 0,
        misses: 0,
    };
    for round in 0..rounds {
        let version = 2 + round as i32;
        // A new constant in one state's constraint (never seen before, so
        // that state is analysed again) or, every third round, a comment
        // (nothing to analyse again).
        let original = text.lines().nth(edit_line as usize).unwrap();
        let new_line = if round % 3 == 2 {
            format!("{original} // round {round}")
        } else {
            format!("{original} + {}", round + 1)
        };
        let start = Instant::now();
        c.replace_line(uri, version, edit_line, &new_line).await;
        c.diagnostics(version, |_| true).await;
        figures.syntax.push(start.elapsed());
        let done = c.analysis_finished(version).await;
        figures.analysis.push(start.elapsed());
        figures.hits += done["cacheHits"].as_u64().unwrap_or(0);
        figures.misses += done["cacheMisses"].as_u64().unwrap_or(0);
    }
    figures
}

fn report(name: &str, mut f: Figures) {
    let rounds = f.syntax.len();
    println!(
        "{name}: didOpen -> analysis done {:?}; {rounds} edits; didChange -> syntax diagnostics median {:?}, -> analysis done median {:?}; cache {} hits / {} misses",
        f.open,
        median(&mut f.syntax),
        median(&mut f.analysis),
        f.hits,
        f.misses
    );
}

fn main() {
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("runtime");
    let paper = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/peg_in_hole.contact"
    ))
    .expect("the paper example");
    // Line 12 (0-based 11): `- p1*rx - p2*ry = 0` of the first state.
    let paper_line = paper
        .lines()
        .position(|l| l.trim_start().starts_with("- p1*rx"))
        .expect("the continuation line of the first constraint") as u32;
    rt.block_on(async {
        report("peg_in_hole.contact", measure(&paper, paper_line, 20).await);
        let big = generated(20);
        let line = big
            .lines()
            .position(|l| l.contains("constraint f = k7*"))
            .unwrap() as u32;
        report("generated 20 states", measure(&big, line, 20).await);
        for n in [32, 64] {
            let text = network::network(n);
            // The first constraint of state s4 (a vertex on an edge).
            let line = text
                .lines()
                .position(|l| l.contains("constraint e4 + 4 "))
                .expect("state s4") as u32;
            report(
                &format!("network of {n} planar states"),
                measure(&text, line, 6).await,
            );
        }
    });
}
