//! Seed independence (SPEC §3: `--seed` must never change a verdict): for
//! every model in `examples/` and `tests/data/soundness/`, seeds 1..=50
//! give the same definite verdict facts (class and count per state and
//! parameter, verdict per pair); where `examples/expected.json` has the
//! truth, each definite fact is that truth. Random small models: two
//! seeds never give two different definite verdicts.

use contact_lint::analysis::{FileReport, Identifiability, Options, PairVerdict};
use contact_lint::diagnostics::collect::collect;
use contact_lint::diagnostics::config::Config;
use proptest::prelude::*;
use std::collections::BTreeMap;

mod common;

const SEEDS: u64 = 50;

/// Every definite fact of a report, by name; inconclusive ones left out.
fn facts(r: &FileReport) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for s in &r.states {
        if s.identifiability != Identifiability::Inconclusive {
            out.insert(
                s.name.clone(),
                format!("{} {:?}", s.identifiability.as_str(), s.solutions),
            );
        }
        for p in &s.params {
            if p.identifiability != Identifiability::Inconclusive {
                out.insert(
                    format!("{}.{}", s.name, p.name),
                    format!("{} {:?}", p.identifiability.as_str(), p.values),
                );
            }
        }
    }
    for p in &r.pairs {
        if p.verdict != PairVerdict::Inconclusive {
            out.insert(p.states.join("/"), format!("{:?}", p.verdict));
        }
    }
    out
}

fn analysed(text: &str, seed: u64) -> Option<FileReport> {
    let options = Options {
        seed,
        ..Options::default()
    };
    collect(text, &Config::default(), &options).report
}

/// The facts that differ between seeds: for each, the first two values.
fn disagreements(name: &str, text: &str, seeds: impl Iterator<Item = u64>) -> Vec<String> {
    let mut seen: BTreeMap<String, (String, u64)> = BTreeMap::new();
    let mut out = Vec::new();
    for seed in seeds {
        let Some(r) = analysed(text, seed) else {
            continue;
        };
        for (fact, value) in facts(&r) {
            match seen.get(&fact) {
                None => {
                    seen.insert(fact, (value, seed));
                }
                Some((v, s)) if *v != value => out.push(format!(
                    "{name}: {fact} is {v} at seed {s}, {value} at seed {seed}"
                )),
                _ => {}
            }
        }
    }
    out
}

fn models() -> Vec<(String, String)> {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut out = Vec::new();
    for dir in ["examples", "tests/data/soundness"] {
        let mut files: Vec<_> = std::fs::read_dir(format!("{root}/{dir}"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "contact"))
            .collect();
        files.sort();
        for f in files {
            let name = format!("{dir}/{}", f.file_name().unwrap().to_string_lossy());
            out.push((name, std::fs::read_to_string(&f).unwrap()));
        }
    }
    out
}

#[test]
fn every_model_gives_the_same_verdicts_for_seeds_1_to_50() {
    let models = models();
    // Two threads: the files are independent.
    let (left, right) = models.split_at(models.len() / 2);
    let run = |part: &[(String, String)]| -> Vec<String> {
        part.iter()
            .flat_map(|(name, text)| disagreements(name, text, 1..=SEEDS))
            .collect()
    };
    let (a, b) = std::thread::scope(|s| {
        let h = s.spawn(|| run(left));
        (run(right), h.join().unwrap())
    });
    let all: Vec<String> = a.into_iter().chain(b).collect();
    assert!(all.is_empty(), "{}", all.join("\n"));
}

#[test]
fn definite_example_verdicts_are_the_expected_ones_at_every_tenth_seed() {
    for (name, text) in models() {
        let Some(file) = name.strip_prefix("examples/") else {
            continue;
        };
        let want = common::expected(file);
        if want.is_null() {
            continue;
        }
        for seed in (1..=SEEDS).step_by(10) {
            let r = analysed(&text, seed).expect("analysed");
            let wrong: Vec<String> = common::mismatches(&r, &want)
                .into_iter()
                .filter(|m| !m.contains("\"inconclusive\""))
                .collect();
            assert!(wrong.is_empty(), "{name} seed {seed}: {wrong:?}");
        }
    }
}

/// A small random model: one output, two inputs, two or three parameters,
/// optionally a unit circle and a sign.
fn random_model() -> impl Strategy<Value = String> {
    let term = prop_oneof![
        Just("a*x"),
        Just("b*x"),
        Just("a*b*x"),
        Just("(a + b)*u"),
        Just("a*b*u*x"),
        Just("a^2*u"),
        Just("b^2*x^2"),
        Just("c*u^2"),
        Just("(a - c)*x*u"),
        Just("a"),
        Just("b*c"),
    ];
    (
        proptest::collection::vec(term, 1..4),
        0..4usize,
        any::<bool>(),
    )
        .prop_map(|(terms, sign, circle)| {
            let assume = ["", "assume a > 0", "assume b < 0", "assume a - b > 0"][sign];
            let circle = if circle {
                "constraint a^2 + b^2 = 1"
            } else {
                ""
            };
            format!(
                "sensor x, u, y\ninput x, u\noutput y\nstate s {{\n  param a, b, c\n  constraint y = {}\n  {circle}\n  {assume}\n}}\n",
                terms.join(" + ")
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    #[test]
    fn two_seeds_never_give_two_definite_verdicts(text in random_model(), s in 1u64..1000) {
        let wrong = disagreements("random model", &text, [s, s + 1, s + 7].into_iter());
        prop_assert!(wrong.is_empty(), "{}\n{}", text, wrong.join("\n"));
    }
}
