//! Budgets: every limit (a state's or pair's time, the file's time, the
//! size of a polynomial, the memory, a cancelled edit) ends the analysis
//! `inconclusive` with the limit named. The reproducers
//! (`tests/data/repro/`) at tiny limits; no test here is timed — a limit of
//! zero makes the outcome independent of the machine's speed.

use contact_lint::algebra::budget::Limit;
use contact_lint::algebra::Budget;
use contact_lint::analysis::{analyze, verdict::quick, Identifiability, Options, PairVerdict};
use contact_lint::diagnostics::{collect, Config, Rule};
use contact_lint::model::Model;
use std::process::Command;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

const BIN: &str = env!("CARGO_BIN_EXE_contact-lint");

fn repro(name: &str) -> String {
    let path = format!("{}/tests/data/repro/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn model_of(text: &str) -> Model {
    let (parse, checked, front) = collect::front_end(text, &Budget::unlimited());
    collect::analyzable(&parse, &checked, &front).expect("an analysable model")
}

fn with(budget: Budget) -> Options {
    Options {
        budget,
        ..Options::default()
    }
}

/// The messages of the file's `analysis-inconclusive` diagnostics.
fn inconclusive(text: &str, options: &Options) -> Vec<String> {
    collect::collect(text, &Config::default(), options)
        .diagnostics
        .into_iter()
        .filter(|d| d.rule == Rule::AnalysisInconclusive)
        .map(|d| d.message)
        .collect()
}

#[test]
fn budget_overrun_40_inputs_ends_inconclusive_at_its_time_limit() {
    let text = repro("budget_overrun_40_inputs.contact");
    let messages = inconclusive(
        &text,
        &with(Budget::analysis(Duration::ZERO, Duration::from_secs(60))),
    );
    assert_eq!(messages.len(), 1, "{messages:?}");
    assert!(
        messages[0].contains("time limit of 0 s reached"),
        "{messages:?}"
    );
}

#[test]
fn budget_overrun_35_inputs_is_decided_within_a_normal_budget() {
    // The output's lowering used to be quadratic in its 7770 terms.
    let text = repro("budget_overrun_35_inputs.contact");
    let m = model_of(&text);
    let r = analyze(&m, &Options::default());
    assert_eq!(
        r.states[0].identifiability,
        Identifiability::Global,
        "{:?}",
        r.states[0].notes
    );
}

#[test]
fn budget_ignored_2000_params_is_not_conclusive_past_its_limit() {
    let mut text = String::from("sensor x, f\ninput x\noutput f\nstate s {\n");
    for i in 0..2000 {
        text += &format!("param p{i}\n");
    }
    text += "constraint f = p0*x\n}\n";
    let messages = inconclusive(
        &text,
        &with(Budget::analysis(Duration::ZERO, Duration::from_secs(60))),
    );
    assert_eq!(messages.len(), 1, "{messages:?}");
    assert!(
        messages[0].contains("time limit of 0 s reached"),
        "{messages:?}"
    );
}

#[test]
fn memory_trig_power_64_ends_at_the_size_limit() {
    let text = repro("memory_trig_power_64.contact");
    let budget = Budget {
        max_terms: 200,
        ..Budget::analysis(Duration::from_secs(600), Duration::from_secs(600))
    };
    let messages = inconclusive(&text, &with(budget));
    assert_eq!(messages.len(), 1, "{messages:?}");
    assert!(
        messages[0].contains("size limit reached: 200 terms"),
        "{messages:?}"
    );
}

fn check_json(args: &[&str], file: &str) -> String {
    let path = format!("{}/tests/data/repro/{file}", env!("CARGO_MANIFEST_DIR"));
    let out = Command::new(BIN)
        .args(["check", "--format", "json"])
        .args(args)
        .arg(&path)
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn the_memory_limit_is_enforced_in_the_cli() {
    // The binary counts its live heap; the 7770-term output of this state
    // alone holds more than 1 MiB.
    let stdout = check_json(&["--max-memory", "1M"], "budget_overrun_35_inputs.contact");
    assert!(
        stdout.contains("memory limit of 1 MiB reached (--max-memory)"),
        "{stdout}"
    );
}

#[test]
fn memory_pair_trig_power_ends_inconclusive_with_its_limit_named() {
    let stdout = check_json(&["--timeout", "30"], "memory_pair_trig_power.contact");
    assert!(
        stdout.contains("could not decide whether a and c are distinguishable"),
        "{stdout}"
    );
    assert!(stdout.contains("size limit reached"), "{stdout}");
}

#[test]
fn the_cli_reads_the_new_limits_and_refuses_bad_sizes() {
    let path = format!(
        "{}/tests/data/repro/memory_trig_power_64.contact",
        env!("CARGO_MANIFEST_DIR")
    );
    let bad = Command::new(BIN)
        .args(["check", "--max-memory", "12X", &path])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("12X"));
    let ok = Command::new(BIN)
        .args([
            "check",
            "--format",
            "json",
            "--timeout",
            "0.001",
            "--file-timeout",
            "30",
            "--max-memory",
            "512M",
            &path,
        ])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&ok.stdout);
    assert!(stdout.contains("time limit of 0.001 s reached"), "{stdout}");
}

/// Twenty states whose pairs need the full analysis (every coefficient
/// depends on the parameters).
fn twenty() -> String {
    let mut s = String::from("sensor x, f\ninput x\noutput f\n");
    for i in 0..20 {
        s += &format!(
            "state s{i} {{\n    param k, c\n    constraint f = k*x^{} + c\n}}\n",
            i + 1
        );
    }
    s
}

#[test]
fn the_file_time_limit_ends_every_remaining_state_and_pair() {
    let m = model_of(&twenty());
    let options = with(Budget::analysis(Duration::from_secs(600), Duration::ZERO));
    let r = analyze(&m, &options);
    assert_eq!(r.pairs.len(), 190);
    for s in &r.states {
        assert_eq!(
            s.identifiability,
            Identifiability::Inconclusive,
            "{}",
            s.name
        );
        assert!(
            s.notes
                .iter()
                .any(|n| matches!(n.limit(), Some(e) if matches!(e.limit, Limit::FileTime(_)))),
            "{:?}",
            s.notes
        );
    }
    for p in &r.pairs {
        assert_eq!(p.verdict, PairVerdict::Inconclusive, "{:?}", p.states);
        assert!(
            p.notes
                .iter()
                .any(|n| matches!(n.limit(), Some(e) if matches!(e.limit, Limit::FileTime(_)))),
            "{:?}",
            p.notes
        );
    }
}

#[test]
fn a_cancelled_budget_stops_before_any_verdict() {
    let flag = Arc::new(AtomicBool::new(true));
    let m = model_of(&repro("memory_pair_trig_power.contact"));
    let options = with(
        Budget::analysis(Duration::from_secs(600), Duration::from_secs(600)).cancelled_by(flag),
    );
    let r = analyze(&m, &options);
    for s in &r.states {
        assert_eq!(s.identifiability, Identifiability::Inconclusive);
        assert!(
            s.notes
                .iter()
                .any(|n| matches!(n.limit(), Some(e) if e.limit == Limit::Cancelled)),
            "{:?}",
            s.notes
        );
    }
    assert_eq!(r.pairs[0].verdict, PairVerdict::Inconclusive);
}

#[test]
fn cancelling_a_running_analysis_stops_it() {
    // Without the flag this state takes seconds (3.4 s in the test profile)
    // and no limit stops it; a state that hits a size limit instead can
    // finish before the flag is set on a fast machine.
    let m = model_of(&repro("budget_overrun_40_inputs.contact"));
    let flag = Arc::new(AtomicBool::new(false));
    let options = with(
        Budget::analysis(Duration::from_secs(600), Duration::from_secs(600))
            .cancelled_by(flag.clone()),
    );
    let worker = std::thread::spawn(move || analyze(&m, &options));
    std::thread::sleep(Duration::from_millis(300));
    flag.store(true, Ordering::Relaxed);
    let r = worker.join().unwrap();
    assert_eq!(r.states[0].identifiability, Identifiability::Inconclusive);
    assert!(
        r.states[0]
            .notes
            .iter()
            .any(|n| matches!(n.limit(), Some(e) if e.limit == Limit::Cancelled)),
        "{:?}",
        r.states[0].notes
    );
}

#[test]
fn perf_500_states_pairs_are_decided_by_their_constant_terms() {
    let m = model_of(&repro("perf_500_states.contact"));
    assert_eq!(m.states.len(), 500);
    // The quick test decides every pair of the file, each the same way as
    // the full analysis (checked on a sample; all 124,750 are a benchmark).
    let options = Options::default();
    for (i, j) in [(0, 1), (3, 499), (250, 251)] {
        let (a, b) = (&m.states[i], &m.states[j]);
        let q = quick::pair_report(&m, a, b, &options).expect("decided by the quick test");
        assert_eq!(q.verdict, PairVerdict::Distinguishable);
        assert!(
            q.witness
                .as_deref()
                .unwrap()
                .contains("the constant term in f"),
            "{:?}",
            q.witness
        );
        let full = contact_lint::analysis::present::pair_report::pair_report(&m, a, b, &options);
        assert_eq!(
            full.verdict,
            PairVerdict::Distinguishable,
            "{:?}",
            full.notes
        );
    }
    let fa = quick::fingerprint(&m, &m.states[0], &options.budget).unwrap();
    for s in &m.states[1..] {
        let fb = quick::fingerprint(&m, s, &options.budget).unwrap();
        assert!(quick::differ(&m, &fa, &fb).is_some(), "{}", s.name);
    }
}

#[test]
fn the_quick_test_leaves_undecided_what_it_cannot_prove() {
    let text = "sensor x, f, theta\ninput x, theta\noutput f\n\
        state a { param k constraint f = k*x + 1 }\n\
        state b { param k constraint f = 2*k*x + 1 }\n\
        state c { param k constraint f = k*x + 2 assume k > 0 }\n\
        state d { param k, m constraint f = k*x + 2 constraint k^2 + m^2 = 1 }\n\
        state e { param k constraint f = k*x + sin(theta)^2 }\n\
        state g { param k constraint f = k*x + 1 - cos(theta)^2 }\n\
        state h { param k constraint f = k*x + cos(theta) }\n";
    let m = model_of(text);
    let st = |n: &str| m.states.iter().find(|s| s.name == n).unwrap();
    let o = Options::default();
    // Equal constants, parameter-dependent rest: the full analysis decides.
    assert!(quick::pair_report(&m, st("a"), st("b"), &o).is_none());
    // An assumption or a parameter constraint: the region may be empty.
    assert!(quick::pair_report(&m, st("a"), st("c"), &o).is_none());
    assert!(quick::pair_report(&m, st("a"), st("d"), &o).is_none());
    // sin(theta)^2 = 1 - cos(theta)^2: the same output, never "different".
    assert!(quick::pair_report(&m, st("e"), st("g"), &o).is_none());
    // 1 against cos(theta): different functions of the inputs.
    let r = quick::pair_report(&m, st("a"), st("h"), &o).expect("decided");
    assert_eq!(r.verdict, PairVerdict::Distinguishable);
}

/// 200 states that each expand to their size limit: the lowering alone
/// took 24 s before it ran under the file's time limit. Now the states
/// past the limit are skipped with a warning that names it (none is
/// dropped silently: each state has its error or its warning).
#[test]
fn the_lowering_stops_at_the_file_time_limit() {
    let mut text = String::from("sensor x, y, theta\ninput x, theta\noutput y\n");
    for i in 0..200 {
        text.push_str(&format!(
            "state s{i} {{\n    param k\n    constraint y = (k + x + sin(theta) + cos(theta) + {i})^64\n}}\n"
        ));
    }
    let options = with(Budget::analysis(
        Duration::from_secs(10),
        Duration::from_millis(200),
    ));
    let collected = collect::collect(&text, &Config::default(), &options);
    let mut stopped = 0;
    for i in 0..200 {
        let name = format!("s{i}");
        let own: Vec<_> = collected
            .diagnostics
            .iter()
            .filter(|d| d.state.as_deref() == Some(name.as_str()))
            .collect();
        assert_eq!(own.len(), 1, "{name}: {own:?}");
        match own[0].rule.name() {
            "unsupported-expression" => {}
            "analysis-inconclusive" => {
                assert_eq!(
                    own[0].message,
                    format!("the expressions of state `{name}` were not expanded: time limit of 0.2 s for the whole file reached (--file-timeout); the state is not analysed")
                );
                stopped += 1;
            }
            other => panic!("{name}: {other}"),
        }
    }
    assert!(stopped > 0);
}
