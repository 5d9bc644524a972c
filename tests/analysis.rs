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
