//! Pairs by classes: congruent states (an exactly verified affine isometry
//! of their parameters, both ways) carry verdicts over; nothing else does.

use contact_lint::algebra::Q;
use contact_lint::analysis::present::pair_report::pair_report;
use contact_lint::analysis::verdict::classes::{congruent, Coordinate, ParamMap};
use contact_lint::analysis::{analyze, fresh_budget, Options, PairVerdict};
use contact_lint::model::Model;

fn parse_model(text: &str) -> Model {
    let parsed = contact_lint::syntax::parse(text);
    let checked = contact_lint::model::check(&parsed.file);
    assert!(checked.model.skipped.is_empty(), "{:?}", checked.issues);
    checked.model
}

fn network() -> Model {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/soundness/network_classes.contact"
    );
    parse_model(&std::fs::read_to_string(path).unwrap())
}

/// Every derived pair has the verdict its own full analysis gives, and the
/// pairs the congruences cover are derived, not decided.
#[test]
fn derived_pairs_agree_with_deciding_them() {
    let m = network();
    let options = Options::default();
    let report = analyze(&m, &options);
    let derived: Vec<_> = report
        .pairs
        .iter()
        .filter(|p| p.derived_from.is_some())
        .collect();
    let names = |p: &[String; 2]| format!("{}/{}", p[0], p[1]);
    let derived_names: Vec<String> = derived.iter().map(|p| names(&p.states)).collect();
    // s2 and s4 are congruent to s0, s5 to s3: (s2, s4) inside the class,
    // and their pairs with s1 and s5 across classes.
    for pair in ["s2/s4", "s1/s2", "s1/s4", "s2/s5", "s4/s5", "s0/s5"] {
        assert!(
            derived_names.contains(&pair.to_string()),
            "{pair} not derived: {derived_names:?}"
        );
    }
    // s6 is congruent to nothing: no map stands for it, so its pairs come
    // from those decided with s6 itself.
    for p in &derived {
        let from = p.derived_from.as_ref().unwrap();
        assert!(!from.maps.iter().any(|m| m.starts_with("s6")), "{from:?}");
        if p.states.contains(&"s6".to_string()) {
            assert!(
                from.pairs.iter().all(|q| q.contains(&"s6".to_string())),
                "{from:?}"
            );
        }
    }
    for p in &derived {
        let a = m.states.iter().find(|s| s.name == p.states[0]).unwrap();
        let b = m.states.iter().find(|s| s.name == p.states[1]).unwrap();
        let own = pair_report(&m, a, b, &options);
        assert_eq!(
            p.verdict,
            own.verdict,
            "{}: {:?}",
            names(&p.states),
            p.notes
        );
        let from = p.derived_from.as_ref().unwrap();
        assert!(!from.pairs.is_empty() && !from.maps.is_empty(), "{from:?}");
    }
    // s0 and s6 are indistinguishable, decided on their own.
    let s0_s6 = report
        .pairs
        .iter()
        .find(|p| names(&p.states) == "s0/s6")
        .unwrap();
    assert_eq!(
        s0_s6.verdict,
        PairVerdict::Indistinguishable,
        "{:?}",
        s0_s6.notes
    );
}

fn map(from: &str, to: &str, coords: &[(bool, usize, i64)]) -> ParamMap {
    ParamMap {
        from: from.into(),
        to: to.into(),
        coords: coords
            .iter()
            .map(|&(negated, source, offset)| Coordinate {
                negated,
                source,
                offset: Q::from_integer(offset.into()),
            })
            .collect(),
    }
}

fn is_congruent(m: &Model, a: usize, b: usize, sigma: &ParamMap) -> bool {
    let budget = fresh_budget(&Options::default().budget);
    congruent(m, &m.states[a], &m.states[b], sigma, &budget).unwrap()
}

/// The exact check accepts the true maps, both signs of the symmetry, and
/// rejects a wrong offset and a map onto half the region.
#[test]
fn the_congruence_check_is_exact() {
    let m = network();
    let id = |off: i64| {
        map(
            "s0",
            "s2",
            &[
                (false, 0, 0),
                (false, 1, 0),
                (false, 2, 0),
                (false, 3, 0),
                (false, 4, off),
            ],
        )
    };
    assert!(is_congruent(&m, 0, 2, &id(-2)));
    assert!(!is_congruent(&m, 0, 2, &id(-1)));
    // a2 = -a0, b2 = -b0, e2 = -e0 - 2: the other solution, also a congruence.
    let negated = map(
        "s0",
        "s2",
        &[
            (true, 0, 0),
            (true, 1, 0),
            (false, 2, 0),
            (false, 3, 0),
            (true, 4, -2),
        ],
    );
    assert!(is_congruent(&m, 0, 2, &negated));
    // s0 onto s6 (b6 > 0): b6 = b0 leaves the region where b0 < 0.
    let onto_half = map(
        "s0",
        "s6",
        &[
            (false, 0, 0),
            (false, 1, 0),
            (false, 2, 0),
            (false, 3, 0),
            (false, 4, -6),
        ],
    );
    assert!(!is_congruent(&m, 0, 6, &onto_half));
    // The composed map s2 -> s0 -> s4 is e4 = e2 - 2.
    let composed = id(-2)
        .inverse()
        .then(&map(
            "s0",
            "s4",
            &[
                (false, 0, 0),
                (false, 1, 0),
                (false, 2, 0),
                (false, 3, 0),
                (false, 4, -4),
            ],
        ))
        .unwrap();
    assert_eq!(composed.coords[4].offset, Q::from_integer((-2).into()));
    assert!(is_congruent(&m, 2, 4, &composed));
}

/// The region-boundary model: `k -> k` carries x_nonzero into y_any, but
/// not back (k = 0 is outside x_nonzero's region), so nothing is derived
/// and the verdicts are those of each pair's own analysis.
#[test]
fn no_pair_is_derived_across_a_region_boundary() {
    let text = "sensor x, y\ninput x\noutput y\n\
                state x_nonzero { param k\n constraint y = k*x\n assume k != 0 }\n\
                state y_any { param k\n constraint y = k*x }\n\
                state z_flat { param c\n constraint y = c*c - c*c }\n\
                state w_positive { param k\n constraint y = k*x\n assume k > 0 }\n\
                state v_shifted { param k\n constraint y = (k + 1)*x\n assume k > 0 }\n";
    let m = parse_model(text);
    let k = map("x_nonzero", "y_any", &[(false, 0, 0)]);
    assert!(!is_congruent(&m, 0, 1, &k));
    // w_positive -> v_shifted by k -> k - 1 moves the boundary: k - 1 > 0
    // does not follow from k > 0.
    let shift = map("w_positive", "v_shifted", &[(false, 0, -1)]);
    assert!(!is_congruent(&m, 3, 4, &shift));
    let report = analyze(&m, &Options::default());
    for p in &report.pairs {
        assert!(p.derived_from.is_none(), "{:?}", p);
        let a = m.states.iter().find(|s| s.name == p.states[0]).unwrap();
        let b = m.states.iter().find(|s| s.name == p.states[1]).unwrap();
        assert_eq!(
            p.verdict,
            pair_report(&m, a, b, &Options::default()).verdict
        );
    }
}

/// One `indistinguishable-states` diagnostic per member of a class (s0,
/// s2, s4, s6: derived and decided pairs alike), naming the class, and
/// one per member of the pair class (s3, s5): the text as the terminal
/// shows it.
#[test]
fn a_class_is_reported_once_per_member() {
    use contact_lint::diagnostics::render_human::{self, HumanStyle};
    use contact_lint::diagnostics::{collect, Config, Rule};
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/soundness/network_classes.contact"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let c = collect::collect(&text, &Config::default(), &Default::default());
    let ds: Vec<_> = c
        .diagnostics
        .iter()
        .filter(|d| d.rule == Rule::IndistinguishableStates)
        .cloned()
        .collect();
    let on: Vec<&str> = ds.iter().map(|d| &c.text[d.span.range()]).collect();
    assert_eq!(on, ["s0", "s2", "s3", "s4", "s5", "s6"]);
    let style = HumanStyle {
        color: false,
        width: 100,
        max_per_file: 100,
    };
    insta::assert_snapshot!(render_human::render_file(
        "network_classes.contact",
        &c.text,
        &ds,
        &style
    ));
}
