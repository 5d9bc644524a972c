//! Design studies (issue 20): verdicts derived by hand for the paper's
//! model, the spring model and two models of role changes
//! (`tests/data/study/`, derivations in their headers), the agreement of a
//! study's cell with `analyze` of the changed file written out, the cache,
//! and independence of the seed.

use contact_lint::analysis::{analyze, Identifiability, Options, PairVerdict};
use contact_lint::study::{
    calibration, excitation, roles, ExcitationStudy, Outcome, RolesStudy, Runner, Verdicts,
};
use contact_lint::syntax::ast::File;
use Identifiability::*;

fn read(path: &str) -> File {
    let text = std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let parse = contact_lint::syntax::parse(&text);
    assert!(parse.errors.is_empty(), "{:?}", parse.errors);
    parse.file
}

fn quiet(_: usize, _: usize) {}

/// The tests of this file one at a time: each study already runs on every
/// core, and a verification's time cap (`verify::genericity::TIME_CAP`) is
/// wall-clock, so two studies side by side could turn a verdict
/// inconclusive.
fn serial() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

/// The default budget: what `contact-lint study` uses.
fn options(seed: u64) -> Options {
    Options {
        seed,
        ..Options::default()
    }
}

/// A generous budget: vertex_on_edge with rx held (theta the only input)
/// takes the analysis about 40 s in a release build (its positive-
/// dimensional S(q)); a test build on a shared machine needs more.
fn patient(seed: u64) -> Options {
    Options {
        seed,
        budget: contact_lint::algebra::Budget::analysis(
            std::time::Duration::from_secs(600),
            std::time::Duration::from_secs(1200),
        ),
        ..Options::default()
    }
}

fn roles_of(path: &str, seed: u64) -> RolesStudy {
    let runner = Runner::new(&options(seed), &quiet);
    roles(&read(path), &runner).unwrap()
}

fn excitation_of(path: &str, options: &Options) -> ExcitationStudy {
    let runner = Runner::new(options, &quiet);
    excitation(&read(path), &runner).unwrap()
}

fn split<'a>(s: &'a RolesStudy, inputs: &[&str], outputs: &[&str]) -> &'a Verdicts {
    let sp = s
        .splits
        .iter()
        .find(|sp| sp.inputs == inputs && sp.outputs == outputs)
        .unwrap_or_else(|| panic!("no split {inputs:?} -> {outputs:?}"));
    sp.outcome
        .verdicts()
        .unwrap_or_else(|| panic!("{inputs:?} -> {outputs:?}: {:?}", sp.outcome))
}

fn varied<'a>(s: &'a ExcitationStudy, inputs: &[&str]) -> &'a Verdicts {
    let c = s.cells.iter().find(|c| c.varied == inputs).unwrap();
    c.outcome.verdicts().unwrap()
}

fn class(v: &Verdicts, state: &str) -> Option<Identifiability> {
    v.state(state).unwrap().class
}

fn verdict(v: &Verdicts, a: &str, b: &str) -> Option<PairVerdict> {
    v.pair(a, b).unwrap().verdict.clone()
}

const PEG: &str = "examples/peg_in_hole.contact";

/// vertex_on_edge: ry = (p5 - p1*rx - A*cos(theta) - B*sin(theta))/p2 with
/// A = p1*p3 + p2*p4, B = p2*p3 - p1*p4, p1^2 + p2^2 = 1.
/// - theta held at c (only rx moves): ry = K - (p1/p2)*rx with
///   K = (p5 - A*cos(c) - B*sin(c))/p2. The output gives p1/p2, so
///   (p1, p2) up to a common sign, and K: one equation for p3, p4, p5, a
///   two-dimensional set: unidentifiable.
/// - rx held at c (only theta moves): ry = K0 - (A/p2)*cos(theta) -
///   (B/p2)*sin(theta) with K0 = (p5 - p1*c)/p2. Three numbers for four
///   dimensions: for every (p1, p2) on the circle, A and B give p3, p4
///   (the matrix [[p1, p2], [p2, -p1]] has determinant -1) and
///   p5 = p2*K0 + p1*c: a curve of solutions: unidentifiable.
/// - both moving: the paper's two solutions (local). So {theta, rx} is the
///   one set that must vary.
///
/// The pair with only theta moving: vertex_on_edge's output is then
/// K0 + Kc*cos(theta) + Ks*sin(theta); edge_on_vertex's is N/D with
/// D = q1*sin(theta) + q2*cos(theta) and N a sinusoid plus -q5. N/D is a
/// trigonometric polynomial only where D divides N, i.e. N = λ*D, which
/// needs q5 = 0; and vertex_on_edge's output is a constant (what N = λ*D
/// gives) only where A = B = 0, i.e. p3 = p4 = 0. Both are off the generic
/// points: distinguishable.
#[test]
fn paper_excitation_theta_and_rx_must_both_move_for_vertex_on_edge() {
    let _serial = serial();
    let s = excitation_of(PEG, &patient(0x00C0_FFEE));
    assert_eq!(
        class(varied(&s, &["theta", "rx"]), "vertex_on_edge"),
        Some(Local)
    );
    assert_eq!(
        class(varied(&s, &["rx"]), "vertex_on_edge"),
        Some(Unidentifiable),
        "theta held"
    );
    assert_eq!(
        class(varied(&s, &["theta"]), "vertex_on_edge"),
        Some(Unidentifiable),
        "rx held: {:?}",
        varied(&s, &["theta"]).state("vertex_on_edge")
    );
    let needs = s
        .states
        .iter()
        .find(|n| n.state == "vertex_on_edge")
        .unwrap();
    assert_eq!(
        needs.minimal,
        vec![vec!["theta".to_string(), "rx".to_string()]]
    );
    assert_eq!(
        verdict(varied(&s, &["theta"]), "vertex_on_edge", "edge_on_vertex"),
        Some(PairVerdict::Distinguishable),
        "only theta moving"
    );
    // With theta held at c both outputs are lines in rx whose slope and
    // intercept are free (-p1/p2 and K; for edge_on_vertex a ratio of
    // sinusoids in c with free q's): the same family, indistinguishable.
    // So {theta} is the one smallest set that keeps the pair apart.
    let pair = &s.pairs[0];
    let sets: Vec<&Vec<String>> = pair.minimal.iter().map(|(set, _)| set).collect();
    assert_eq!(sets, [&vec!["theta".to_string()]]);
}

/// Swapping rx and ry (inputs theta, ry; output rx): vertex_on_edge gives
/// rx = (p5 - A*cos(theta) - B*sin(theta) - p2*ry)/p1. Its coefficients
/// are p2/p1, p5/p1, A/p1, B/p1: the circle leaves (p1, p2) up to a common
/// sign, then p5, and A, B (so p3, p4) follow from each: two solutions,
/// p -> (-p1, -p2, p3, p4, -p5): local, as with the file's roles.
#[test]
fn paper_roles_swapping_rx_and_ry_keeps_vertex_on_edge_local() {
    let _serial = serial();
    let s = roles_of(PEG, 0x00C0_FFEE);
    let own = s.own().expect("the file's split is listed");
    assert_eq!(own.inputs, ["theta", "rx"]);
    let swapped = split(&s, &["theta", "ry"], &["rx"]);
    assert_eq!(class(swapped, "vertex_on_edge"), Some(Local));
    assert_eq!(swapped.state("vertex_on_edge").unwrap().solutions, Some(2));
    // One input and two outputs: a single sensor equation cannot determine
    // two outputs, the rule's own message says so.
    for sp in &s.splits {
        if sp.outputs.len() == 2 {
            assert!(
                matches!(&sp.outcome, Outcome::NotAdmissible(m) if m.contains("do not determine")),
                "{sp:?}"
            );
        }
    }
    // theta as an angle output (inputs rx, ry) is lowered and analysed.
    assert!(class(split(&s, &["rx", "ry"], &["theta"]), "vertex_on_edge").is_some());
}

/// A cell of the roles study is `analyze` of the file with those roles:
/// the same verdicts, written out by hand here.
#[test]
fn a_roles_cell_is_the_analysis_of_the_changed_file() {
    let _serial = serial();
    let text = std::fs::read_to_string(format!("{}/{PEG}", env!("CARGO_MANIFEST_DIR")))
        .unwrap()
        .replace("input theta, rx", "input theta, ry")
        .replace("output ry", "output rx");
    let parse = contact_lint::syntax::parse(&text);
    let model = contact_lint::model::check(&parse.file).model;
    let report = analyze(&model, &options(0x00C0_FFEE));
    let s = roles_of(PEG, 0x00C0_FFEE);
    let cell = split(&s, &["theta", "ry"], &["rx"]);
    for r in &report.states {
        let c = cell.state(&r.name).unwrap();
        assert_eq!(
            (c.class, c.solutions),
            (Some(r.identifiability), r.solutions)
        );
    }
    for r in &report.pairs {
        let c = cell.pair(&r.states[0], &r.states[1]).unwrap();
        assert_eq!(c.verdict.as_ref(), Some(&r.verdict));
        assert_eq!(c.witness, r.witness);
    }
}

/// preloaded_spring: f = k*(x - x0) + f0 reveals k and f0 - k*x0 only.
/// Knowing x0 gives f0 = (f0 - k*x0) + k*x0, knowing f0 gives x0 (k is
/// non-zero at a generic point): each alone makes the state global, and
/// k (already global) does not. spring is global already.
#[test]
fn spring_calibrating_x0_makes_the_preloaded_spring_global() {
    let _serial = serial();
    let runner = Runner::new(&options(0x00C0_FFEE), &quiet);
    let s = calibration(&read("examples/spring_contact.contact"), &runner).unwrap();
    let pre = s
        .states
        .iter()
        .find(|c| c.state == "preloaded_spring")
        .unwrap();
    assert_eq!(pre.class, Some(Unidentifiable));
    assert_eq!(
        pre.minimal,
        vec![vec!["x0".to_string()], vec!["f0".to_string()]]
    );
    let spring = s.states.iter().find(|c| c.state == "spring").unwrap();
    assert_eq!(spring.class, Some(Global));
    assert!(spring.minimal.is_empty());
}

/// The two models of tests/data/study: the file's split leaves the pair
/// indistinguishable, inputs x, z with output y separates it (derivations
/// in the files), and the calibration study names that split.
#[test]
fn a_role_change_separates_the_pairs_of_the_own_models() {
    let _serial = serial();
    for (path, a, b) in [
        (
            "tests/data/study/ramp_or_rail.contact",
            "inclined_rail",
            "straight_rail",
        ),
        (
            "tests/data/study/ledge_or_wall.contact",
            "curved_wall",
            "flat_wall",
        ),
    ] {
        let s = roles_of(path, 0x00C0_FFEE);
        let own = s.own().unwrap().outcome.verdicts().unwrap();
        assert_eq!(
            verdict(own, a, b),
            Some(PairVerdict::Indistinguishable),
            "{path}"
        );
        let other = split(&s, &["x", "z"], &["y"]);
        assert_eq!(
            verdict(other, a, b),
            Some(PairVerdict::Distinguishable),
            "{path}"
        );
        for state in [a, b] {
            assert_eq!(class(own, state), Some(Unidentifiable), "{path} {state}");
            assert_eq!(class(other, state), Some(Unidentifiable), "{path} {state}");
        }
        let runner = Runner::new(&options(0x00C0_FFEE), &quiet);
        let c = calibration(&read(path), &runner).unwrap();
        let sep = c.pairs.iter().find(|p| p.states == [a, b]).unwrap();
        let first = &c.roles.splits[sep.splits[0]];
        assert_eq!(
            (first.inputs.as_slice(), first.outputs.as_slice()),
            (
                &["x".to_string(), "z".to_string()][..],
                &["y".to_string()][..]
            )
        );
    }
}

/// A state that uses no held input is the same lowered state as with every
/// input varied: the cache answers for it.
#[test]
fn a_state_untouched_by_a_held_input_comes_from_the_cache() {
    let _serial = serial();
    let text = "sensor x, u, y\ninput x, u\noutput y\n\
                state both { param a, b\n constraint y = a*x + b*u }\n\
                state x_only { param c\n constraint y = c*x }\n";
    let file = contact_lint::syntax::parse(text).file;
    let runner = Runner::new(&options(0x00C0_FFEE), &quiet);
    let s = excitation(&file, &runner).unwrap();
    // Holding u leaves x_only as it was: one hit at least.
    assert!(s.cache.hits >= 1, "{:?}", s.cache);
    assert_eq!(class(varied(&s, &["x"]), "x_only"), Some(Global));
    // y = a*x + b*c with u held at c (measured): a and b*c are seen, and
    // c is known, so b = (b*c)/c: still global.
    assert_eq!(class(varied(&s, &["x"]), "both"), Some(Global));
    // With x held, `both` sees a*c + b*u: b, and a*c with c known: global;
    // x_only sees c_x*x0, a constant: c is known from it, global too.
    assert_eq!(class(varied(&s, &["u"]), "both"), Some(Global));
}

/// Definite verdicts do not depend on the seed: every study at two seeds.
#[test]
fn studies_give_the_same_definite_verdicts_at_two_seeds() {
    let _serial = serial();
    let same = |a: &Verdicts, b: &Verdicts, what: &str| {
        for s in &a.states {
            let t = b.state(&s.name).unwrap();
            if let (Some(x), Some(y)) = (s.definite(), t.definite()) {
                assert_eq!((x, s.solutions), (y, t.solutions), "{what} {}", s.name);
            }
        }
        for p in &a.pairs {
            let q = b.pair(&p.states[0], &p.states[1]).unwrap();
            if let (Some(x), Some(y)) = (p.definite(), q.definite()) {
                assert_eq!(x, y, "{what} {:?}", p.states);
            }
        }
    };
    let (r1, r2) = (roles_of(PEG, 1), roles_of(PEG, 2));
    for (a, b) in r1.splits.iter().zip(&r2.splits) {
        assert_eq!((&a.inputs, &a.outputs), (&b.inputs, &b.outputs));
        if let (Some(x), Some(y)) = (a.outcome.verdicts(), b.outcome.verdicts()) {
            same(x, y, "roles");
        }
    }
    let (e1, e2) = (
        excitation_of(PEG, &options(1)),
        excitation_of(PEG, &options(2)),
    );
    for (a, b) in e1.cells.iter().zip(&e2.cells) {
        same(
            a.outcome.verdicts().unwrap(),
            b.outcome.verdicts().unwrap(),
            "excitation",
        );
    }
    let cal = |seed| {
        let runner = Runner::new(&options(seed), &quiet);
        calibration(&read("examples/spring_contact.contact"), &runner).unwrap()
    };
    let (c1, c2) = (cal(1), cal(2));
    for (a, b) in c1.states.iter().zip(&c2.states) {
        if a.undecided.is_empty() && b.undecided.is_empty() {
            assert_eq!(a.minimal, b.minimal, "calibration {}", a.state);
        }
    }
}

// --------------------------------------------------------------- the CLI

fn cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_contact-lint"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env_remove("NO_COLOR")
        .output()
        .unwrap()
}

/// The roles table of ramp_or_rail.contact, exactly (its verdicts are
/// derived in the file's header).
#[test]
fn cli_roles_table() {
    let _serial = serial();
    let o = cli(&["study", "roles", "tests/data/study/ramp_or_rail.contact"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    insta::assert_snapshot!(
        "study_roles_ramp_or_rail",
        String::from_utf8(o.stdout).unwrap()
    );
}

/// The JSON document's shape (README, "Design studies").
#[test]
fn cli_study_json_documents() {
    let _serial = serial();
    let doc = |study: &str, path: &str| -> serde_json::Value {
        let o = cli(&["study", study, path, "--format", "json"]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let r = doc("roles", PEG);
    assert_eq!(r["schema"], "contact-lint/study/v1");
    assert_eq!(r["study"], "roles");
    assert_eq!(r["sensors"], serde_json::json!(["rx", "ry", "theta"]));
    let splits = r["splits"].as_array().unwrap();
    assert_eq!(splits.len(), 6);
    let own: Vec<_> = splits.iter().filter(|s| s["own"] == true).collect();
    assert_eq!(own.len(), 1);
    assert_eq!(own[0]["inputs"], serde_json::json!(["theta", "rx"]));
    assert_eq!(own[0]["status"], "analysed");
    assert_eq!(own[0]["states"][0]["identifiability"], "local");
    assert_eq!(own[0]["pairs"][0]["verdict"], "distinguishable");
    assert!(splits
        .iter()
        .any(|s| s["status"] == "not-admissible" && s["reason"].is_string()));
    assert!(r["cache"]["hit_rate"].is_number());

    let e = doc("excitation", PEG);
    assert_eq!(e["study"], "excitation");
    assert_eq!(e["cells"][0]["held"], serde_json::json!([]));
    let s = &e["states"][0];
    assert_eq!(s["name"], "vertex_on_edge");
    assert_eq!(s["minimal_varied"], serde_json::json!([["theta", "rx"]]));

    let c = doc("calibration", "examples/spring_contact.contact");
    assert_eq!(c["study"], "calibration");
    let pre = &c["states"][1];
    assert_eq!(pre["name"], "preloaded_spring");
    assert_eq!(
        pre["minimal_calibrated"],
        serde_json::json!([["x0"], ["f0"]])
    );
    assert_eq!(c["pairs"][0]["verdict"], "indistinguishable");
}

#[test]
fn cli_study_of_a_missing_or_broken_file_exits_2() {
    let _serial = serial();
    let o = cli(&["study", "roles", "no/such/file.contact"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot read"));
    let dir = std::env::temp_dir().join(format!("contact-lint-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let broken = dir.join("broken.contact");
    std::fs::write(&broken, "sensor x\ninput x\nstate s { constraint = }\n").unwrap();
    let o = cli(&["study", "excitation", broken.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("syntax errors"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The roles study replaces the file's `input` and `output` statements, so
/// a file whose own roles are wrong (a sensor both input and output) still
/// gets its splits; the other studies refuse it.
#[test]
fn cli_roles_study_of_a_file_with_wrong_roles() {
    let _serial = serial();
    let dir = std::env::temp_dir().join(format!("contact-lint-study-roles-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("wrong.contact");
    // y = k*x: either role of x and y is admissible, and k is global in both.
    std::fs::write(
        &path,
        "sensor x, y\ninput x, y\noutput y\nstate line {\n    param k\n    constraint y = k*x\n}\n",
    )
    .unwrap();
    let p = path.to_str().unwrap();
    let o = cli(&["study", "roles", p, "--format", "json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let splits = doc["splits"].as_array().unwrap();
    assert_eq!(splits.len(), 2);
    assert!(splits.iter().all(|s| s["own"] == false));
    for s in splits {
        assert_eq!(s["states"][0]["identifiability"], "global", "{s}");
        assert_eq!(s["ideal"], true);
    }
    let o = cli(&["study", "excitation", p]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}
