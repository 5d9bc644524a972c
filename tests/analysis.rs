//! The verdicts: the paper's results and the example files.

mod common;

use contact_lint::analysis::identifiability::state_report;
use contact_lint::analysis::{analyze, Identifiability, Options, PairVerdict};

fn options() -> Options {
    Options::default()
}

#[test]
fn paper_state_1_has_two_solutions_related_by_sign() {
    let m = common::peg_in_hole();
    let r = state_report(&m, &m.states[0], &options());
    println!("{r:#?}");
    assert_eq!(r.identifiability, Identifiability::Local);
    assert_eq!(r.solutions, Some(2));
    assert!(r.exact);
    let classes: Vec<(Identifiability, Option<u64>)> = r
        .params
        .iter()
        .map(|p| (p.identifiability, p.values))
        .collect();
    use Identifiability::*;
    assert_eq!(
        classes,
        vec![
            (Local, Some(2)),
            (Local, Some(2)),
            (Global, Some(1)),
            (Global, Some(1)),
            (Local, Some(2))
        ]
    );
    assert_eq!(r.solution_maps, vec!["p1 -> -p1, p2 -> -p2, p5 -> -p5"]);
    let s = r.suggestion.expect("a checked sign assumption");
    assert_eq!(s.text, "assume p1 > 0");
}

#[test]
fn paper_state_2_is_local_and_states_are_distinguishable() {
    let m = common::peg_in_hole();
    let r = state_report(&m, &m.states[1], &options());
    println!("{r:#?}");
    assert_eq!(r.identifiability, Identifiability::Local);
    assert_eq!(r.solutions, Some(2));
    let f = analyze(&m, &options());
    println!("{:#?}", f.pairs);
    assert_eq!(f.pairs[0].verdict, PairVerdict::Distinguishable);
}

#[test]
fn spring_verdicts() {
    let m = common::spring_contact();
    let f = analyze(&m, &options());
    println!("{f:#?}");
    assert_eq!(f.states[0].identifiability, Identifiability::Global);
    assert_eq!(f.states[1].identifiability, Identifiability::Unidentifiable);
    assert_eq!(f.states[1].combinations, vec!["f0 - k*x0"]);
    assert_eq!(f.pairs[0].verdict, PairVerdict::Indistinguishable);
}

#[test]
#[ignore]
fn debug_pair_system() {
    use contact_lint::analysis::generic::*;
    use contact_lint::analysis::identity::*;
    let m = common::peg_in_hole();
    let (a, b) = (&m.states[0], &m.states[1]);
    for (sp, ge) in [(a, b), (b, a)] {
        let gs = explicit_outputs(&m, sp).unwrap();
        let gg = explicit_outputs(&m, ge).unwrap();
        let mut rng = Rng::new(5);
        let u = input_point(sp, &mut rng);
        let p = param_point(sp, &u, &mut rng).unwrap();
        let ug = input_point(ge, &mut rng);
        let sys = identity_system(
            &Side {
                state: ge,
                outputs: &gg,
                point: None,
            },
            &Side {
                state: sp,
                outputs: &gs,
                point: Some(&p),
            },
            &ug,
        );
        for g in sys.generators() {
            println!(
                "{}",
                g.display_with(&sys.names, &contact_lint::algebra::MonomialOrder::Grevlex)
            );
        }
        let t = std::time::Instant::now();
        let gb = contact_lint::algebra::groebner::groebner_basis(
            &sys.generators(),
            &contact_lint::algebra::MonomialOrder::Grevlex,
            &contact_lint::algebra::Budget::with_time(std::time::Duration::from_secs(20)),
        );
        println!("{:?} {:?}", t.elapsed(), gb.map(|g| g.len()));
    }
}

#[test]
fn hand_built_examples_match_expected() {
    let mut bad = Vec::new();
    for f in common::EXAMPLES {
        let m = common::hand_built(f);
        let r = analyze(&m, &options());
        for x in common::mismatches(&r, &common::expected(f)) {
            bad.push(format!("{f}: {x}"));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
#[ignore]
fn debug_circle_point() {
    let m = common::hand_built("round_hole.contact");
    let s = &m.states[0];
    println!("{:?}", s.var_names());
    let mut rng = contact_lint::analysis::generic::Rng::new(3);
    let p = contact_lint::analysis::implicit::surface_point(&m, s, &mut rng);
    println!("{p:?}");
    let n = s.nvars();
    let unknown = vec![true; n];
    let fixed = vec![None; n];
    let eqs = vec![s.equations[0].poly.clone()];
    let p = contact_lint::analysis::generic::find_point(
        &eqs,
        &Default::default(),
        &unknown,
        &fixed,
        &mut rng,
        5,
    );
    println!("{p:?}");
}

fn load(file: &str) -> contact_lint::model::Model {
    let path = format!("{}/examples/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let parsed = contact_lint::syntax::parse(&text);
    let checked = contact_lint::model::check(&parsed.file);
    assert!(
        checked.model.skipped.is_empty(),
        "{file}: {:?}",
        checked.issues
    );
    checked.model
}

#[test]
fn example_files_match_expected() {
    let mut bad = Vec::new();
    for f in common::EXAMPLES {
        let m = load(f);
        let r = analyze(&m, &options());
        for x in common::mismatches(&r, &common::expected(f)) {
            bad.push(format!("{f}: {x}"));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
