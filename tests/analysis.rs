//! The verdicts: the paper's results and the example files.

mod common;

use contact_lint::analysis::present::state_report::state_report;
use contact_lint::analysis::{analyze, Identifiability, Note, Options, PairVerdict};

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
    assert_eq!(s.text(), "assume p1 > 0");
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
    assert_eq!(texts(&f.states[1].combinations), vec!["f0 - k*x0"]);
    assert_eq!(f.states[1].combinations[0].params, ["k", "x0", "f0"]);
    assert_eq!(f.pairs[0].verdict, PairVerdict::Indistinguishable);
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

#[test]
fn paper_taylor_table_decides_at_order_two() {
    let m = load("peg_in_hole.contact");
    let r = state_report(&m, &m.states[0], &options());
    assert_eq!(r.taylor.min_order, 2);
    assert_eq!(r.taylor.order_used, 2);
    assert_eq!(r.taylor.inputs, vec!["theta", "rx"]);
    let a11 = r
        .taylor
        .coefficients
        .iter()
        .find(|c| c.index == vec![0, 1])
        .unwrap();
    assert_eq!(a11.value, "-p1/p2");
    assert!(a11.decisive);
    assert_eq!(r.taylor.coefficients.len(), 6);
    println!("{:#?}", r.taylor);
}

#[test]
fn paper_states_are_distinguished_by_a21() {
    let m = load("peg_in_hole.contact");
    let f = analyze(&m, &options());
    assert_eq!(f.pairs[0].verdict, PairVerdict::Distinguishable);
    assert_eq!(f.pairs[0].witness.as_deref(), Some("a21 = b21"));
}

/// Indistinguishable and nested pairs name the parameter correspondence
/// that makes one state reproduce the other (derived by hand in the
/// example files' comments).
#[test]
fn reproducing_pairs_name_their_parameter_map() {
    let f = analyze(&load("normal_or_angle.contact"), &options());
    assert_eq!(f.pairs[0].verdict, PairVerdict::Indistinguishable);
    assert_eq!(
        f.pairs[0].witness.as_deref(),
        Some("angle reproduces unit_normal with d = d, cos(phi) = n1, sin(phi) = n2")
    );
    let f = analyze(&load("floor_and_slope.contact"), &options());
    assert!(matches!(f.pairs[0].verdict, PairVerdict::Nested { .. }));
    assert_eq!(
        f.pairs[0].witness.as_deref(),
        Some("on_slope reproduces on_floor with a = 0, b = h")
    );
}

/// Pairs whose output enters non-linearly are compared through the output
/// jets at a generic point: a mismatch is a proof (exact), a match through
/// finitely many orders is order-limited (`exact: false`).
#[test]
fn pairs_with_non_linear_outputs_compare_jets() {
    let f = analyze(&load("arc_ellipse_line.contact"), &options());
    let pair = |a: &str, b: &str| {
        f.pairs
            .iter()
            .find(|p| p.states == [a.to_string(), b.to_string()])
            .unwrap()
    };
    let nested = pair("arc", "ellipse");
    assert_eq!(
        nested.verdict,
        PairVerdict::Nested {
            special: "arc".into(),
            general: "ellipse".into()
        }
    );
    // Each circle and ellipse equation is an irreducible conic (rank 3),
    // so both directions are decided by the multiples: exact.
    assert!(nested.exact);
    assert_eq!(nested.generic_point_verified, Some(true));
    assert_eq!(
        nested.witness.as_deref(),
        Some("ellipse reproduces arc with a = a, b = b, c = 1, r = r")
    );
    for (a, b) in [("arc", "line"), ("ellipse", "line")] {
        let p = pair(a, b);
        assert_eq!(p.verdict, PairVerdict::Distinguishable, "{a}/{b}");
        assert!(p.exact);
        assert!(
            p.witness.as_deref().unwrap().contains("through order 2"),
            "{:?}",
            p.witness
        );
    }
}

fn parse_model(text: &str) -> contact_lint::model::Model {
    let parsed = contact_lint::syntax::parse(text);
    let checked = contact_lint::model::check(&parsed.file);
    assert!(checked.model.skipped.is_empty(), "{:?}", checked.issues);
    checked.model
}

/// Every fix the tool offers, written into the file (after the state's
/// last `param` line) and analysed afresh, makes the state global: the
/// suggestion's check and a full re-analysis at another point agree.
#[test]
fn every_offered_sign_fix_makes_its_state_global() {
    let dir = format!("{}/examples", env!("CARGO_MANIFEST_DIR"));
    let mut offered = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("contact") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let m = parse_model(&text);
        let report = analyze(&m, &options());
        for (state, r) in m.states.iter().zip(&report.states) {
            let Some(fix) = &r.suggestion else { continue };
            offered += 1;
            // Insert the assumptions as the state's first members.
            let open = text[state.name_span.end..].find('{').unwrap() + state.name_span.end + 1;
            let lines = fix.assumptions.join("\n    ");
            let fixed = format!("{}\n    {lines}\n{}", &text[..open], &text[open..]);
            let m2 = parse_model(&fixed);
            let again = contact_lint::analysis::analyze(
                &m2,
                &Options {
                    seed: 7,
                    ..options()
                },
            );
            let r2 = &again.states[m.states.iter().position(|s| s.name == state.name).unwrap()];
            assert_eq!(
                r2.identifiability,
                Identifiability::Global,
                "{}: {} with `{}`",
                path.display(),
                state.name,
                fix.text()
            );
        }
    }
    assert!(offered >= 3, "fixes offered: {offered}");
}

#[test]
fn states_without_a_real_point_are_inconsistent() {
    let m = parse_model(
        "sensor x, y input x output y
         state imaginary { param a, b constraint y = a*x + b constraint a^2 + b^2 = -1 }
         state wrong_sign { param a constraint y = a*x constraint a = -1 assume a > 0 }",
    );
    let f = analyze(&m, &options());
    for s in &f.states {
        assert_eq!(
            s.identifiability,
            Identifiability::Inconsistent,
            "{}: {:?}",
            s.name,
            s.notes
        );
    }
}

#[test]
fn a_cancelled_analysis_is_inconclusive_and_names_the_limit() {
    let m = load("peg_in_hole.contact");
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let o = Options {
        budget: contact_lint::algebra::Budget::unlimited().cancelled_by(flag),
        ..options()
    };
    let f = analyze(&m, &o);
    for s in &f.states {
        assert_eq!(s.identifiability, Identifiability::Inconclusive);
        assert!(
            s.notes.iter().any(|n| matches!(n.limit(), Some(e) if e.limit == contact_lint::algebra::budget::Limit::Cancelled)),
            "{:?}",
            s.notes
        );
    }
    assert_eq!(f.pairs[0].verdict, PairVerdict::Inconclusive);
}

#[test]
fn the_seed_changes_the_point_not_the_verdict() {
    let m = load("peg_in_hole.contact");
    let a = state_report(&m, &m.states[0], &options());
    let again = state_report(&m, &m.states[0], &options());
    assert_eq!(a, again, "same seed, same report");
    let other = state_report(
        &m,
        &m.states[0],
        &Options {
            seed: 12345,
            ..options()
        },
    );
    assert_ne!(a.notes, other.notes, "another seed draws another point");
    assert_eq!(other.identifiability, a.identifiability);
    assert_eq!(other.solutions, a.solutions);
    assert_eq!(other.solution_maps, a.solution_maps);
}

#[test]
fn cache_recomputes_only_the_changed_state_and_its_pairs() {
    use contact_lint::analysis::analyze_cached;
    use contact_lint::analysis::cache::Cache;
    let text = std::fs::read_to_string(format!(
        "{}/examples/snap_fit.contact",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let cache = Cache::new();
    let m = parse_model(&text);
    let first = analyze_cached(&m, &options(), &cache);
    assert_eq!(cache.stats().misses, 3); // two states, one pair
    assert_eq!(first, analyze(&m, &options()));
    // Comments and whitespace do not matter.
    let m2 = parse_model(&text.replace("// A sign", "//   a sign"));
    analyze_cached(&m2, &options(), &cache);
    assert_eq!(cache.stats().hits, 3);
    // Changing one state recomputes it and the pair only.
    let m3 = parse_model(&text.replace("assume b - a > 0", "assume a - b > 0"));
    let third = analyze_cached(&m3, &options(), &cache);
    assert_eq!(cache.stats().misses, 5);
    assert_eq!(cache.stats().hits, 4);
    assert_eq!(third.states[0].identifiability, Identifiability::Global);
}

#[test]
fn real_counts_agree_with_the_solver() {
    // The Hermite-form counts of the identity systems against the exact
    // real solutions of `algebra::solve`.
    use contact_lint::analysis::verdict::identifiability::decide;
    for f in common::EXAMPLES {
        let m = load(f);
        for s in &m.states {
            let d = decide(&m, s, &options());
            let Some(solved) = &d.solved else { continue };
            if solved.dim != Some(0) {
                continue;
            }
            let budget = contact_lint::algebra::Budget::unlimited();
            let mut sols =
                contact_lint::algebra::solve::real_solutions(&solved.system.generators(), &budget)
                    .expect("zero-dimensional");
            for p in &solved.system.positive {
                sols = sols
                    .filter_poly(
                        p,
                        contact_lint::algebra::solve::SignCondition::Positive,
                        &budget,
                    )
                    .unwrap();
            }
            assert_eq!(
                Some(sols.points.len() as u64),
                d.solutions,
                "{f}: {}",
                s.name
            );
        }
    }
}

#[test]
fn unidentifiable_states_report_combinations() {
    let m = load("vertex_on_plane_yaw.contact");
    let r = state_report(&m, &m.states[0], &options());
    assert_eq!(texts(&r.combinations), vec!["(d - n3*v3)/n3"], "{r:#?}");
    let m = load("snap_fit.contact");
    let r = state_report(&m, &m.states[1], &options());
    assert_eq!(r.solution_maps, vec!["a -> b, b -> a"]);
    assert_eq!(r.suggestion, None, "no single sign separates a from b");
    let m = load("oblique_spring.contact");
    let r = state_report(&m, &m.states[1], &options());
    assert_eq!(r.solution_maps, vec!["k -> -k, n1 -> -n1, n2 -> -n2"]);
    assert_eq!(
        r.suggestion.map(|s| s.text()).as_deref(),
        Some("assume k > 0")
    );
    let m = load("normal_or_angle.contact");
    let r = state_report(&m, &m.states[1], &options());
    assert_eq!(r.solution_maps, vec!["phi -> phi + pi, d -> -d"]);
    // The circle is an irreducible conic: exact, with the Taylor table
    // through the minimum order.
    let m = load("round_hole.contact");
    let r = state_report(&m, &m.states[0], &options());
    assert!(r.exact);
    assert_eq!(r.taylor.order_used, 2);
}

#[test]
fn every_exact_verdict_of_the_examples_has_a_verified_generic_point() {
    let mut unverified = Vec::new();
    let mut input_conditions = 0;
    for f in common::EXAMPLES {
        let m = load(f);
        let r = analyze(&m, &options());
        for s in &r.states {
            let texts: Vec<String> = s.notes.iter().map(ToString::to_string).collect();
            let note = texts.iter().find(|n| n.starts_with("generic point q"));
            match (s.exact, s.generic_point_verified) {
                (true, Some(true)) => {
                    let note = note.expect("a verified point is named in a note");
                    assert!(note.contains("verified generic"), "{f} {}: {note}", s.name);
                    // A finite S(q) is verified with each parameter's values,
                    // an infinite one with each parameter's class.
                    // (An infinite one explained by translations: through a
                    // slice of S(q) meeting each of their orbits once.)
                    let verified = match s.solutions {
                        Some(_) => note.contains("each parameter has as many values near q"),
                        None => {
                            note.contains("so is each parameter's class")
                                || (note.contains("take a line of values")
                                    && note.contains("each parameter has as many values near q"))
                        }
                    };
                    assert!(verified, "{f} {}: {note}", s.name);
                    // Conditions imposed at the random input point are
                    // checked too (peg_in_hole's edge_on_vertex has one).
                    for n in &s.notes {
                        if let Note::InputCondition { checked, .. } = n {
                            assert!(checked, "{f} {}: {n}", s.name);
                            input_conditions += 1;
                        }
                    }
                }
                // Order-limited verdicts come from Taylor coefficients at a
                // point of the output surface; they are checked only once
                // confirmed there (the arcs: verified; the ellipse: its
                // family exceeds the check's budget).
                (false, None | Some(false)) => {}
                (false, Some(true)) => {
                    let note = note.expect("a verified point is named in a note");
                    assert!(
                        note.contains("verified generic")
                            && note.contains("so the solution set between them has that count too"),
                        "{f} {}: {note}",
                        s.name
                    );
                }
                other => unverified.push(format!("{f} {}: {other:?} {note:?}", s.name)),
            }
        }
        for p in &r.pairs {
            let name = format!("{f} {:?}", p.states);
            match p.generic_point_verified {
                Some(true) => {}
                // An order-limited pair (arc in ellipse) is checked only as
                // far as its families fit the budget.
                _ if !p.exact => {}
                other => unverified.push(format!("{name}: {other:?} {:?}", p.notes)),
            }
        }
    }
    assert!(unverified.is_empty(), "{}", unverified.join("\n"));
    // peg_in_hole's edge_on_vertex has one, at least.
    assert!(input_conditions > 0);
    // preloaded_spring reproduces spring on a line of parameters; the real
    // point verified is the map x0 = x0, f0 = 0, found on a slice.
    let m = load("spring_contact.contact");
    let r = analyze(&m, &options());
    assert!(
        r.pairs[0]
            .notes
            .iter()
            .map(ToString::to_string)
            .any(|n| n.contains("is a map from p")),
        "{:?}",
        r.pairs[0].notes
    );
    let m = load("peg_in_hole.contact");
    let r = state_report(&m, &m.states[1], &options());
    assert!(r
        .notes
        .iter()
        .any(|n| matches!(n, Note::InputCondition { checked: true, .. })));
}

#[test]
fn other_seeds_are_verified_too() {
    let m = load("peg_in_hole.contact");
    for seed in [1, 2, 3, 99, 2026] {
        let o = Options { seed, ..options() };
        for s in &m.states {
            let r = state_report(&m, s, &o);
            assert_eq!(
                r.generic_point_verified,
                Some(true),
                "seed {seed}: {:?}",
                r.notes
            );
            assert_eq!(r.solutions, Some(2));
        }
    }
}

/// y = (a - 1) x + (a - 1) b x^2 is globally identifiable, except at
/// a = 1, where y = 0 for every b. The generator draws a = 1 now and then
/// (a/b with a = b); such a point is found special and drawn again, so
/// every seed gives the generic verdict, verified.
#[test]
fn a_special_point_is_drawn_again() {
    let m = parse_model(
        "sensor x, y\ninput x\noutput y\nstate s {\n    param a, b\n    constraint y = (a - 1)*x + (a - 1)*b*x^2\n}\n",
    );
    let mut special = 0;
    for seed in 0..400 {
        let o = Options { seed, ..options() };
        let r = state_report(&m, &m.states[0], &o);
        assert_eq!(
            r.identifiability,
            Identifiability::Global,
            "seed {seed}: {:?}",
            r.notes
        );
        assert_eq!(
            r.generic_point_verified,
            Some(true),
            "seed {seed}: {:?}",
            r.notes
        );
        // a = 1 is refused before any check (a coordinate ±1), and a
        // point found special otherwise is drawn again: no verdict rests
        // on one.
        if r.notes
            .iter()
            .map(ToString::to_string)
            .any(|n| n.starts_with("generic point q = (a = 1,"))
        {
            special += 1;
        }
    }
    assert_eq!(special, 0, "no verdict rests on a = 1");
}

fn point_note(r: &contact_lint::analysis::StateReport) -> String {
    r.notes
        .iter()
        .map(ToString::to_string)
        .find(|n| n.starts_with("generic point q"))
        .expect("a point note")
}

#[test]
fn translations_that_keep_the_outputs_explain_unidentifiable_parameters() {
    // The preload and the rest position slide together along the spring.
    let m = load("spring_contact.contact");
    let r = state_report(&m, &m.states[1], &options());
    assert_eq!(texts(&r.symmetries), vec!["x0 -> x0 + s, f0 -> f0 + s*k"]);
    assert_eq!(r.generic_point_verified, Some(true), "{:?}", r.notes);
    // The vertex's height and the plane's offset (the hand derivation's
    // single combination (d - n3*v3)/n3).
    let m = load("vertex_on_plane_yaw.contact");
    let r = state_report(&m, &m.states[0], &options());
    assert_eq!(texts(&r.symmetries), vec!["v3 -> v3 + s, d -> d + s*n3"]);
    assert_eq!(r.generic_point_verified, Some(true), "{:?}", r.notes);
    let note = point_note(&r);
    assert!(
        note.contains("so v3, d take a line of values")
            && note.contains("the slice v3 = v3_q meets each of their orbits"),
        "{note}"
    );
    // The normal's two values, counted from an eliminant, are found as
    // points of the slice.
    assert!(
        r.notes.iter().map(ToString::to_string).any(|n| n
            == "n1: 2 real values satisfy its eliminant; each is attained, on the slice v3 = v3_q of S(q)"),
        "{:?}",
        r.notes
    );
    // A scaling is no translation: nothing is reported, and the family's
    // basis verifies the point instead.
    let m = parse_model(
        "sensor x, y\ninput x\noutput y\nstate s {\n    param a, b\n    constraint y = a*b*x\n}\n",
    );
    let r = state_report(&m, &m.states[0], &options());
    assert_eq!(r.identifiability, Identifiability::Unidentifiable);
    assert!(r.symmetries.is_empty(), "{:?}", r.symmetries);
    assert_eq!(r.generic_point_verified, Some(true), "{:?}", r.notes);
    assert!(point_note(&r).contains("so is each parameter's class"));
}

#[test]
fn the_edge_on_edge_model_is_verified_but_for_its_number_of_directions() {
    let path = format!(
        "{}/benches/models/edge_on_edge.contact",
        env!("CARGO_MANIFEST_DIR")
    );
    let m = parse_model(&std::fs::read_to_string(path).unwrap());
    let r = state_report(&m, &m.states[0], &options());
    assert_eq!(
        texts(&r.symmetries),
        vec![
            "a3 -> a3 + s, b3 -> b3 + s",
            "a1 -> a1 + s*e1, a2 -> a2 + s*e2, a3 -> a3 + s*e3",
            // (Tidied from a3 -> a3 - s*f3, b1 -> b1 + s*f1, b2 -> b2 + s*f2:
            // plus f3 times the first.)
            "b1 -> b1 + s*f1, b2 -> b2 + s*f2, b3 -> b3 + s*f3",
        ]
    );
    // The classes are certain; that each direction has exactly its two
    // values (e -> -e) rests on q.
    assert_eq!(r.generic_point_verified, Some(false));
    let note = point_note(&r);
    assert!(
        note.contains("so a1, a2, a3, b1, b2, b3 take a line of values")
            && note.contains(
                "e1, e2, e3, f1, f2, f3 have at least as many values at every q' near q as at q"
            ),
        "{note}"
    );
}

#[test]
fn order_limited_verdicts_are_confirmed_where_multiples_of_the_sensor_equation_agree() {
    use contact_lint::analysis::verify::squeeze::CONFIRMED_AT_POINT;
    let confirmed = |r: &contact_lint::analysis::StateReport| {
        r.notes
            .iter()
            .map(ToString::to_string)
            .any(|n| n.starts_with(CONFIRMED_AT_POINT))
    };
    let exact_note = |r: &contact_lint::analysis::StateReport| {
        r.notes.iter().map(ToString::to_string).any(|n| {
            n.starts_with("exact: the sensor equation at the point is irreducible over the complex numbers (its quadric has rank 3)")
        })
    };
    // A circle (and an axis-aligned ellipse) is an irreducible conic: a
    // point gives its output exactly when its equation is a multiple of
    // the generic one, so the multiples decide, exactly, and their family
    // over q verifies the point (the ellipse's Taylor family was beyond
    // the check's budget).
    for (file, i) in [
        ("round_hole.contact", 0),
        ("arc_ellipse_line.contact", 0),
        ("arc_ellipse_line.contact", 1),
    ] {
        let m = load(file);
        let r = state_report(&m, &m.states[i], &options());
        assert!(r.exact, "{file} {}: {:?}", r.name, r.notes);
        assert_eq!(r.identifiability, Identifiability::Global);
        assert!(exact_note(&r), "{file} {}: {:?}", r.name, r.notes);
        assert_eq!(r.generic_point_verified, Some(true), "{:?}", r.notes);
    }
    // y^2 = m^2*x^2 is two lines (rank 2), so the criterion does not
    // apply to it whole; each line y = ±m*x is a component linear in y,
    // irreducible, and p gives its output exactly when y^2 - p^2*x^2
    // vanishes on it: p^2 = m^2, so m -> ±m on both lines, exactly.
    let m = load("squared_curves.contact");
    let r = state_report(&m, &m.states[1], &options());
    assert_eq!(r.name, "squared_line");
    assert!(r.exact, "{:?}", r.notes);
    assert_eq!(
        (r.identifiability, r.solutions),
        (Identifiability::Local, Some(2))
    );
    assert!(!confirmed(&r), "{:?}", r.notes);
    assert!(!exact_note(&r));
    let texts: Vec<String> = r.notes.iter().map(ToString::to_string).collect();
    assert!(
        texts.iter().any(|n| n.starts_with("exact: the output through the point lies on a component of the output surface linear in the output"))
            && texts.iter().any(|n| n.starts_with("the output surface splits at q into 2 components")),
        "{texts:?}"
    );
    assert_eq!(r.generic_point_verified, Some(true), "{:?}", r.notes);
    // The ellipse with c = 1 is the circle, at every point of the arc off
    // a proper algebraic subset (the multiples' family over the arc's
    // parameters keeps its fibre); the arc is no ellipse's multiple.
    let m = load("arc_ellipse_line.contact");
    let r = analyze(&m, &options());
    let notes: Vec<String> = r.pairs[0].notes.iter().map(ToString::to_string).collect();
    assert!(
        notes
            .iter()
            .any(|n| n.starts_with("ellipse reproduces arc for certain at p")
                && n.contains("verified generic")),
        "{notes:?}"
    );
    assert!(
        notes.iter().any(|n| n.starts_with(
            "arc cannot make its sensor equation a non-zero multiple of that of ellipse at p"
        ) && n.contains("verified generic")),
        "{notes:?}"
    );
    // A line matches neither curve's Taylor coefficients, and the
    // mismatch holds off a proper algebraic subset (the jet system's
    // family over the curve's point has no generic solution).
    for pair in &r.pairs[1..] {
        assert_eq!(pair.verdict, PairVerdict::Distinguishable);
        assert!(pair.exact);
        assert_eq!(pair.generic_point_verified, Some(true), "{:?}", pair.notes);
    }
    // Two lines through the origin: the output is the one through the
    // point, so the other line's slope is free (unidentifiable), while the
    // multiples of the equation only swap the slopes (2 solutions). On the
    // line y = a*x, (y - a'*x)*(y - b'*x) vanishes where a' = a or b' = a,
    // the other free: unidentifiable on each line, exactly.
    let m = parse_model(
        "sensor x, y\ninput x\noutput y\nstate s {\n    param a, b\n    constraint (y - a*x)*(y - b*x) = 0\n}\n",
    );
    let r = state_report(&m, &m.states[0], &options());
    assert_eq!(r.identifiability, Identifiability::Unidentifiable);
    assert!(r.exact, "{:?}", r.notes);
    assert!(!confirmed(&r), "{:?}", r.notes);
}

fn texts<T: ToString>(items: &[T]) -> Vec<String> {
    items.iter().map(ToString::to_string).collect()
}

/// Four solutions (±w1, ±w2): no one sign separates q from all of them
/// (`w1 > 0` leaves w2 -> -w2), both together do. The fix names both, and
/// each parameter's help lists only the solutions that move it.
#[test]
fn two_sign_flips_get_one_combined_fix() {
    let path = format!(
        "{}/examples/square_root_stiffness.contact",
        env!("CARGO_MANIFEST_DIR")
    );
    let m = parse_model(&std::fs::read_to_string(path).unwrap());
    let report = analyze(&m, &options());
    let r = &report.states[0];
    assert_eq!(r.solutions, Some(4));
    let fix = r.suggestion.as_ref().expect("a combined sign fix");
    assert_eq!(fix.assumptions, vec!["assume w1 > 0", "assume w2 > 0"]);
    let w1 = &r.params[0];
    let images: Vec<String> = w1.distinct_images().iter().map(|i| i.to_string()).collect();
    assert_eq!(images, vec!["-w1"], "each image once");
    assert_eq!(r.maps_moving(w1), vec!["w1 -> -w1", "w1 -> -w1, w2 -> -w2"]);
}

/// `y^2 = mu^2*x^2 + 1`: the output surface is fixed by mu^2, so mu has two
/// values (mu -> -mu), order-limited. The squeeze's families are checked
/// against their own fibres at the point: a Taylor system built at the
/// point drops the condition 2*y0 != 0 (constant there), the family keeps
/// it with y0 symbolic, and comparing the two staircases once reported
/// "internal error: the fibre at q disagrees with the family's basis".
#[test]
fn a_curved_state_with_a_constant_jacobian_is_verified() {
    let m = parse_model(
        "sensor x, y\ninput x\noutput y\nstate hyperbola {\n    param mu\n    constraint y^2 = mu^2*x^2 + 1\n}\n",
    );
    for seed in [1, 2, 3] {
        let report = analyze(&m, &Options { seed, ..options() });
        let r = &report.states[0];
        assert_eq!(r.identifiability, Identifiability::Local, "seed {seed}");
        assert_eq!(r.solutions, Some(2));
        assert_eq!(r.params[0].values, Some(2));
        assert_eq!(
            r.generic_point_verified,
            Some(true),
            "seed {seed}: {:?}",
            r.notes
        );
        // y^2 - mu^2*x^2 - 1 has a quadric of rank 3: irreducible, so
        // the multiples (mu -> ±mu) are the exact solution set.
        assert!(r.exact, "{:?}", r.notes);
    }
}

/// y = (k*x - k*v1 + d)/k = x - v1 + d/k: the coefficient of x over the
/// denominator is k/k = 1, no combination; the constant term gives
/// (d - k*v1)/k, the one identifiable combination.
#[test]
fn a_coefficient_equal_to_the_denominator_is_no_combination() {
    let m = parse_model(
        "sensor x, y\ninput x\noutput y\nstate cancel {\n    param k, v1, d\n    constraint y = (k*x - k*v1 + d)/k\n    assume k != 0\n}\n",
    );
    let report = analyze(&m, &options());
    let texts: Vec<&str> = report.states[0]
        .combinations
        .iter()
        .map(|c| c.text.as_str())
        .collect();
    assert_eq!(texts, vec!["(d - k*v1)/k"]);
}

/// An ellipse with unknown centre and axes, p*(x - a)^2 + q*(y - b)^2 = 1
/// with p, q > 0 (no rational point drawn at the usual size: its positive
/// p needs q*(y - b)^2 < 1). Hand derivation: the equation is a conic of
/// rank 3, irreducible, so the same output means a multiple; the x^2
/// coefficient fixes the multiple p'/p, the x and y terms give a' = a and
/// b' = b, the y^2 term q' = q, the constant p' = p: global, exact. The
/// five-coefficient conic reproduces it (divide by minus the constant) and
/// it does not reproduce the conic (an x*y term): nested, exact.
#[test]
fn an_ellipse_of_unknown_centre_and_axes_is_decided_exactly() {
    let m = parse_model(
        "sensor x, y\ninput x\noutput y\nstate axes {\n    param a, b, p, q\n    constraint p*(x - a)^2 + q*(y - b)^2 = 1\n    assume p > 0\n    assume q > 0\n}\nstate conic {\n    param c1, c2, c3, c4, c5\n    constraint c1*x^2 + c2*x*y + c3*y^2 + c4*x + c5*y = 1\n}\n",
    );
    let report = analyze(&m, &options());
    for s in &report.states {
        assert_eq!(s.identifiability, Identifiability::Global, "{}", s.name);
        assert!(s.exact, "{}: {:?}", s.name, s.notes);
        assert_eq!(s.generic_point_verified, Some(true), "{:?}", s.notes);
    }
    let pair = &report.pairs[0];
    assert_eq!(
        pair.verdict,
        PairVerdict::Nested {
            special: "axes".into(),
            general: "conic".into()
        }
    );
    assert!(pair.exact);
    assert_eq!(pair.generic_point_verified, Some(true), "{:?}", pair.notes);
}

/// SPEC §3: a verdict whose point could not be verified generic is
/// inconclusive with its reason, never stated. The tilted cam's verdict
/// at its point is local with 4 solutions (derived in the file); its
/// check is beyond the size limit, so it must say inconclusive, or, if a
/// faster check verifies it one day, local with 4.
#[test]
fn an_unverified_point_states_no_verdict() {
    let m = parse_model(include_str!("data/curved/tilted_cam.contact"));
    for seed in [1, 2] {
        let report = analyze(&m, &Options { seed, ..options() });
        let s = &report.states[0];
        match s.identifiability {
            Identifiability::Inconclusive => {
                let notes: Vec<String> = s.notes.iter().map(ToString::to_string).collect();
                assert!(
                    notes
                        .iter()
                        .any(|n| n.contains("could not be verified generic")),
                    "seed {seed}: {notes:?}"
                );
            }
            Identifiability::Local => {
                assert_eq!(s.solutions, Some(4), "seed {seed}");
                assert_eq!(s.generic_point_verified, Some(true), "seed {seed}");
            }
            other => panic!("seed {seed}: {other:?} {:?}", s.notes),
        }
    }
}

/// An angle output (compliant_wrist.contact, derived in its header): the
/// verdicts are those of the angle, its own Taylor coefficients are
/// reported (dphi/dtau = 1/(w*cos(phi0 - beta)) by hand), and a tilt
/// known only up to pi gets the angle fix `assume cos(beta) > 0`.
#[test]
fn an_angle_output_is_decided_through_its_cosine_and_sine() {
    let m = load("compliant_wrist.contact");
    assert_eq!(m.outputs, ["cos(phi)", "sin(phi)"]);
    let report = analyze(&m, &options());
    for s in &report.states {
        assert_eq!(
            s.generic_point_verified,
            Some(true),
            "{}: {:?}",
            s.name,
            s.notes
        );
    }
    for p in &report.pairs {
        assert_eq!(
            p.generic_point_verified,
            Some(true),
            "{:?}: {:?}",
            p.states,
            p.notes
        );
    }
    let wrist = &report.states[0];
    let slope = wrist
        .taylor
        .coefficients
        .iter()
        .find(|c| c.output == "phi" && c.index == [1])
        .expect("phi's first coefficient");
    assert_eq!(
        slope.value,
        "1/(w*cos(beta)*cos(phi0) + w*sin(beta)*sin(phi0))"
    );
    // One output function between the two: two parameters need order 1.
    assert_eq!(wrist.taylor.min_order, 1);
    let tilted = report.states.iter().find(|s| s.name == "tilted").unwrap();
    assert_eq!(tilted.identifiability, Identifiability::Local);
    let fix = tilted.suggestion.as_ref().expect("a fix for beta");
    assert_eq!(fix.assumptions, ["assume cos(beta) > 0"]);
}

/// "Reproduces" compares a state's generic outputs with all of the other's,
/// so it is not transitive at the boundary of a region, and pairs cannot
/// be derived from a class (issue 18's plan needs more than A ≡ B). By
/// hand: x_nonzero (y = k*x, k != 0) and y_any (y = k*x) each reproduce
/// the other's generic outputs: indistinguishable. y_any reproduces
/// z_flat's y = 0 with k = 0, not conversely: nested. x_nonzero cannot
/// give y = 0 and z_flat cannot give k*x: distinguishable, although
/// x_nonzero ≡ y_any and y_any contains z_flat. The diagnostics name a
/// class only where every pair in it is proven.
#[test]
fn indistinguishability_is_not_transitive_at_a_region_boundary() {
    let text = "sensor x, y\ninput x\noutput y\n\
                state x_nonzero { param k\n constraint y = k*x\n assume k != 0 }\n\
                state y_any { param k\n constraint y = k*x }\n\
                state z_flat { param c\n constraint y = c*c - c*c }\n";
    let m = parse_model(text);
    let report = analyze(&m, &options());
    let verdicts: Vec<(&str, &str, PairVerdict)> = report
        .pairs
        .iter()
        .map(|p| {
            (
                p.states[0].as_str(),
                p.states[1].as_str(),
                p.verdict.clone(),
            )
        })
        .collect();
    assert_eq!(
        verdicts,
        [
            ("x_nonzero", "y_any", PairVerdict::Indistinguishable),
            ("x_nonzero", "z_flat", PairVerdict::Distinguishable),
            (
                "y_any",
                "z_flat",
                PairVerdict::Nested {
                    special: "z_flat".into(),
                    general: "y_any".into()
                }
            ),
        ]
    );
}

/// `tan(phi)` divides by `cos(phi)`, an assumption on an output: it is
/// checked on the output surface, not where the parameters are drawn
/// (it made every state inconclusive), and the multiples still decide.
/// By hand: phi0 = atan(k*x0) gives k at any x0 != 0: global.
#[test]
fn a_tangent_of_an_angle_output_is_decided_exactly() {
    let m = parse_model(
        "sensor x, phi\ninput x\noutput phi\nstate s { param k\n constraint tan(phi) = k*x }\n",
    );
    for seed in [1, 2, 3] {
        let report = analyze(&m, &Options { seed, ..options() });
        let s = &report.states[0];
        assert_eq!(
            s.identifiability,
            Identifiability::Global,
            "seed {seed}: {:?}",
            s.notes
        );
        assert!(s.exact, "seed {seed}: {:?}", s.notes);
        assert_eq!(
            s.generic_point_verified,
            Some(true),
            "seed {seed}: {:?}",
            s.notes
        );
    }
}

/// Records every progress event, as owned strings.
#[derive(Default)]
struct Recorder(std::sync::Mutex<Vec<(bool, String, usize, usize)>>);

impl contact_lint::analysis::progress::Observer for Recorder {
    fn event(&self, event: contact_lint::analysis::progress::Event<'_>) {
        use contact_lint::analysis::progress::{Event, Task};
        let name = |t: Task| match t {
            Task::State(s) => s.to_string(),
            Task::Pair(a, b) => format!("{a}/{b}"),
        };
        let row = match event {
            Event::Started { task, done, total } => (false, name(task), done, total),
            Event::Finished { task, done, total } => (true, name(task), done, total),
        };
        self.0.lock().unwrap().push(row);
    }
}

/// The tasks a model's analysis must report: each state and each pair.
fn expected_tasks(m: &contact_lint::model::Model) -> Vec<String> {
    let names: Vec<&str> = m.states.iter().map(|s| s.name.as_str()).collect();
    let mut tasks: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    for (i, a) in names.iter().enumerate() {
        for b in &names[i + 1..] {
            tasks.push(format!("{a}/{b}"));
        }
    }
    tasks.sort();
    tasks
}

fn check_events(events: &[(bool, String, usize, usize)], expected: &[String]) {
    let m = expected.len();
    for finished in [false, true] {
        let mut tasks: Vec<String> = events
            .iter()
            .filter(|e| e.0 == finished)
            .map(|e| e.1.clone())
            .collect();
        tasks.sort();
        assert_eq!(tasks, expected, "finished: {finished}");
    }
    assert!(events.iter().all(|e| e.3 == m), "{events:?}");
    // Finished counts run 1..=m, each once; a task starts before it ends.
    let mut done: Vec<usize> = events.iter().filter(|e| e.0).map(|e| e.2).collect();
    done.sort();
    assert_eq!(done, (1..=m).collect::<Vec<_>>());
    for e in events.iter().filter(|e| !e.0) {
        assert!(e.2 < m, "{e:?}");
        let start = events.iter().position(|x| x == e).unwrap();
        let end = events.iter().position(|x| x.0 && x.1 == e.1).unwrap();
        assert!(start < end, "{e:?}");
    }
}

#[test]
fn progress_reports_every_state_and_pair_once_with_n_of_m() {
    use contact_lint::analysis::cache::Cache;
    use contact_lint::analysis::progress::Progress;
    use std::sync::Arc;
    for file in ["arc_ellipse_line.contact", "round_hole.contact"] {
        let m = load(file);
        let expected = expected_tasks(&m);
        let recorder = Arc::new(Recorder::default());
        let observed = Options {
            progress: Progress::to(recorder.clone()),
            ..options()
        };
        let report = analyze(&m, &observed);
        assert_eq!(report, analyze(&m, &options()), "{file}");
        check_events(&recorder.0.lock().unwrap(), &expected);
        // Through the cache, twice: a cached answer is reported too.
        let cache = Cache::new();
        for _ in 0..2 {
            let recorder = Arc::new(Recorder::default());
            let observed = Options {
                progress: Progress::to(recorder.clone()),
                ..options()
            };
            cache.analyze(&m, &observed);
            check_events(&recorder.0.lock().unwrap(), &expected);
        }
    }
}
