//! Issue 12: no wrong verdict at any seed. Each model is one of the ways a
//! verdict went wrong; its truth is derived by hand in the comment, and the
//! verdict must be that truth (or honestly inconclusive) for every seed.

use contact_lint::analysis::{FileReport, Identifiability, Options, PairVerdict};
use contact_lint::diagnostics::collect::collect;
use contact_lint::diagnostics::config::Config;

fn report(file: &str, seed: u64) -> FileReport {
    let path = format!("{}/tests/data/soundness/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    let options = Options {
        seed,
        ..Options::default()
    };
    collect(&text, &Config::default(), &options)
        .report
        .expect("analysed")
}

fn classes(r: &FileReport, state: &str) -> Vec<(String, Identifiability, Option<u64>)> {
    let s = r.states.iter().find(|s| s.name == state).unwrap();
    let mut out = vec![(s.name.clone(), s.identifiability, s.solutions)];
    out.extend(
        s.params
            .iter()
            .map(|p| (p.name.clone(), p.identifiability, p.values)),
    );
    out
}

const SEEDS: std::ops::RangeInclusive<u64> = 1..=12;

/// y = (a + b) x + a b x^2 fixes {a, b} as a set: two solutions, a <-> b.
/// A point with a = b (where they coincide) must never give "global".
#[test]
fn coinciding_values_are_not_a_global_verdict() {
    use Identifiability::*;
    for seed in SEEDS.chain([7]) {
        let r = report("sum_and_product.contact", seed);
        assert_eq!(
            classes(&r, "s"),
            vec![
                ("s".into(), Local, Some(2)),
                ("a".into(), Local, Some(2)),
                ("b".into(), Local, Some(2))
            ],
            "seed {seed}: {:?}",
            r.states[0].notes
        );
    }
}

/// A vertex v on a line n·x = d + r with |n| = 1, n2 > 0: the output
/// ry = (d + r - n1 rx - ...)/n2 has slope -n1/n2 in rx, so n1/n2 is
/// fixed, and with n1^2 + n2^2 = 1 and n2 > 0 the normal is fixed (one
/// real value each: the other root -n violates n2 > 0); the theta terms
/// then fix v1, v2; only d + r is fixed, so d and r are unidentifiable.
#[test]
fn sign_assumptions_apply_to_an_unidentifiable_state() {
    use Identifiability::*;
    for seed in SEEDS {
        let r = report("unit_normal_split_offset.contact", seed);
        let got = classes(&r, "ball_on_line");
        assert_eq!(got[0].1, Unidentifiable, "seed {seed}");
        for (name, class, values) in &got[1..] {
            let want = if name == "d" || name == "r" {
                (Unidentifiable, None)
            } else {
                (Global, Some(1))
            };
            assert!(
                (*class, *values) == want || *class == Inconclusive,
                "seed {seed}: {name} is {class:?} {values:?}, want {want:?}"
            );
        }
    }
}

/// f = k (x - x0) with k > 0 (state a) and without (state b): b gives every
/// output of a (same parameters); a gives none of b's with k < 0, half of
/// b's region. So a is nested in b, for every seed.
#[test]
fn a_pair_is_decided_over_the_whole_sign_region() {
    for seed in SEEDS {
        let r = report("spring_sign_region.contact", seed);
        assert_eq!(
            r.pairs[0].verdict,
            PairVerdict::Nested {
                special: "a".into(),
                general: "b".into()
            },
            "seed {seed}: {:?}",
            r.pairs[0].notes
        );
    }
}

/// The ball's offset d + r against the vertex's d: each reproduces the
/// other (d = d + r one way; any r > 0 with d = d - r the other), so the
/// pair is indistinguishable; the map is d -> d + r, which is no
/// coordinate ±p_j, so no witness may name one (such as `d = -v1`, a
/// coincidence of values at one point).
#[test]
fn witnesses_are_maps_or_name_the_family() {
    for seed in SEEDS {
        let r = report("ball_or_vertex_on_line.contact", seed);
        let pair = &r.pairs[0];
        assert_eq!(pair.verdict, PairVerdict::Indistinguishable, "seed {seed}");
        let w = pair.witness.as_deref().unwrap_or("");
        for (name, value) in w
            .split(" with ")
            .nth(1)
            .unwrap_or("")
            .split(", ")
            .filter_map(|kv| kv.split_once(" = "))
        {
            // Only the identical reading can be a map here: n, v are the
            // same in both states, and d is not any single parameter.
            assert!(
                value == name || w.contains("identity system"),
                "seed {seed}: witness {w}"
            );
        }
    }
}

/// y = -(q1 + q2) u^2 - q1 q2 x u fixes {q1, q2} as a set. With q1 < 0:
/// where q2 < 0 both orders satisfy it (2 solutions), where q2 > 0 only
/// one does. The class is that of the largest count: local, 2.
#[test]
fn counts_that_differ_between_parts_take_the_largest() {
    use Identifiability::*;
    for seed in SEEDS {
        let r = report("swapped_roots_sign.contact", seed);
        let s = &r.states[0];
        assert_eq!(
            classes(&r, "s"),
            vec![
                ("s".into(), Local, Some(2)),
                ("q1".into(), Local, Some(2)),
                ("q2".into(), Local, Some(2))
            ],
            "seed {seed}: {:?}",
            s.notes
        );
        assert_eq!(
            s.parts.as_deref(),
            Some("2 solutions where q2 < 0, 1 where q2 > 0"),
            "seed {seed}"
        );
        let fix = s.suggestion.as_ref().expect("a checked fix");
        assert_eq!(fix.text(), "assume q2 > 0", "seed {seed}");
    }
}

/// Issue 13: extra sensor equations restrict the region (see the model's
/// comments for each state's truth): `doubled` lives where k = 0, so its
/// output is y = c and both k and c are global (k = 0, c the output);
/// `shifted` has no parameter values; `degenerate` cannot be decided from
/// the chosen equation; `consistent` is the plain line. Pairs: `doubled`
/// (y = c) is the special case of `line` (m = 0, n = c), `consistent` and
/// `line` are the same state.
#[test]
fn extra_sensor_equations_restrict_the_region() {
    use Identifiability::*;
    for seed in SEEDS {
        let r = report("extra_sensor_equations.contact", seed);
        assert_eq!(
            classes(&r, "doubled"),
            vec![
                ("doubled".into(), Global, Some(1)),
                ("k".into(), Global, Some(1)),
                ("c".into(), Global, Some(1))
            ],
            "seed {seed}"
        );
        let doubled = r.states.iter().find(|s| s.name == "doubled").unwrap();
        assert!(
            doubled.notes.iter().any(|n| n.to_string()
                == "the 2 sensor equations for 1 output hold at every input only where k = 0: analysed on that region"),
            "seed {seed}: {:?}",
            doubled.notes
        );
        assert!(classes(&r, "shifted")
            .iter()
            .all(|(_, c, _)| *c == Inconsistent));
        assert!(classes(&r, "degenerate")
            .iter()
            .all(|(_, c, _)| *c == Inconclusive));
        assert_eq!(
            classes(&r, "consistent"),
            vec![
                ("consistent".into(), Global, Some(1)),
                ("a".into(), Global, Some(1)),
                ("b".into(), Global, Some(1))
            ],
            "seed {seed}"
        );
        let pair = |x: &str, y: &str| {
            r.pairs
                .iter()
                .find(|p| p.states == [x.to_string(), y.to_string()])
                .unwrap()
                .verdict
                .clone()
        };
        assert_eq!(
            pair("doubled", "line"),
            PairVerdict::Nested {
                special: "doubled".into(),
                general: "line".into()
            },
            "seed {seed}"
        );
        assert_eq!(
            pair("consistent", "line"),
            PairVerdict::Indistinguishable,
            "seed {seed}"
        );
        assert_eq!(pair("degenerate", "line"), PairVerdict::Inconclusive);
    }
}

#[test]
fn reproducing_with_real_points_at_p_only_is_checked_elsewhere() {
    for seed in 1..=50 {
        let r = report("square_gain.contact", seed);
        assert!(
            matches!(
                &r.pairs[0].verdict,
                PairVerdict::Nested { special, general } if special == "squared" && general == "free"
            ),
            "seed {seed}: {:?} {:?}",
            r.pairs[0].verdict,
            r.pairs[0].notes
        );
        // The line a + s = u^2*r^2 of real solutions is no map from p, but
        // its slice s = 0 is a finite family with a real solution, verified.
        assert_eq!(
            r.pairs[0].generic_point_verified,
            Some(true),
            "seed {seed}: {:?}",
            r.pairs[0].notes
        );
    }
}

/// A point of a split output surface lies on one of its components, so a
/// match of the jets there said nothing of the others: through_origin
/// matched two_lines whenever the seed's point was on y = m*x, and the
/// pair came out indistinguishable for some seeds. The truth (derived in
/// the model's header): every state global, two_lines general in both
/// nested pairs, the two single lines distinguishable.
#[test]
fn a_split_output_surface_is_decided_on_every_component() {
    let nested_in_two_lines = |r: &FileReport, other: &str| {
        let p = r
            .pairs
            .iter()
            .find(|p| {
                p.states.contains(&other.to_string()) && p.states.contains(&"two_lines".to_string())
            })
            .unwrap();
        matches!(&p.verdict, PairVerdict::Nested { special, general } if special == other && general == "two_lines")
    };
    for seed in 1..=50 {
        let r = report("split_surface_branches.contact", seed);
        for s in ["two_lines", "through_origin", "offset_line"] {
            assert_eq!(
                classes(&r, s),
                vec![
                    (s.into(), Identifiability::Global, Some(1)),
                    (
                        r.states.iter().find(|x| x.name == s).unwrap().params[0]
                            .name
                            .clone(),
                        Identifiability::Global,
                        Some(1)
                    )
                ],
                "seed {seed}: {s}"
            );
        }
        for other in ["through_origin", "offset_line"] {
            assert!(
                nested_in_two_lines(&r, other),
                "seed {seed}: {other}: {:?}",
                r.pairs
            );
        }
        assert_eq!(
            r.pairs[2].verdict,
            PairVerdict::Distinguishable,
            "seed {seed}"
        );
    }
}

/// Components of a split surface that give different answers (derived in
/// the model's header): local with 3 values, or inconclusive, at every
/// seed; the count found on one component is never the answer alone.
#[test]
fn components_that_identify_differently_give_no_single_components_answer() {
    for seed in 1..=30 {
        let r = report("split_surface_counts.contact", seed);
        let s = &r.states[0];
        assert!(
            matches!(
                (s.identifiability, s.solutions),
                (Identifiability::Local, Some(3)) | (Identifiability::Inconclusive, _)
            ),
            "seed {seed}: {:?} {:?} {:?}",
            s.identifiability,
            s.solutions,
            s.notes
        );
    }
}

/// A match that lies on a strict sign's boundary for every point (the
/// model's header derives each verdict): distinguishable at every seed,
/// not inconclusive because each point drawn looked special.
#[test]
fn a_match_on_a_sign_boundary_everywhere_is_no_match() {
    use PairVerdict::*;
    let nested = |special: &str, general: &str| Nested {
        special: special.into(),
        general: general.into(),
    };
    let expected = [
        ("origin", "pos_intercept", Distinguishable),
        ("origin", "any_line", nested("origin", "any_line")),
        ("origin", "neg_slope", nested("neg_slope", "origin")),
        ("origin", "pos_slope", nested("pos_slope", "origin")),
        (
            "pos_intercept",
            "any_line",
            nested("pos_intercept", "any_line"),
        ),
        ("pos_intercept", "neg_slope", Distinguishable),
        ("pos_intercept", "pos_slope", Distinguishable),
        ("any_line", "neg_slope", nested("neg_slope", "any_line")),
        ("any_line", "pos_slope", nested("pos_slope", "any_line")),
        ("neg_slope", "pos_slope", Distinguishable),
    ];
    for seed in 1..=50 {
        let r = report("open_sign_regions.contact", seed);
        let got: Vec<(&str, &str, PairVerdict)> = r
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
        assert_eq!(got, expected, "seed {seed}");
    }
}

/// The pairs of `file` at `seed`, as (first, second, verdict).
fn pair_verdicts(file: &str, seed: u64) -> Vec<(String, String, PairVerdict)> {
    report(file, seed)
        .pairs
        .iter()
        .map(|p| (p.states[0].clone(), p.states[1].clone(), p.verdict.clone()))
        .collect()
}

/// The verdict of the pair (a, b), in the file's order.
fn pair_verdict(r: &FileReport, a: &str, b: &str) -> PairVerdict {
    r.pairs
        .iter()
        .find(|p| p.states[0] == a && p.states[1] == b)
        .map(|p| p.verdict.clone())
        .unwrap()
}

fn nested(special: &str, general: &str) -> PairVerdict {
    PairVerdict::Nested {
        special: special.into(),
        general: general.into(),
    }
}

/// Regions near 0 (|k| < 1, |a + b| < 1) are parts of positive measure
/// that draws of the usual size rarely meet: every verdict derived in the
/// model's header, at every seed.
#[test]
fn a_bounded_part_of_a_region_is_found_at_every_seed() {
    use PairVerdict::*;
    let expected: Vec<(String, String, PairVerdict)> = [
        ("steep", "shallow", Distinguishable),
        ("steep", "squared", Distinguishable),
        ("steep", "positive", Distinguishable),
        ("steep", "any_sum", nested("steep", "any_sum")),
        ("shallow", "squared", Distinguishable),
        ("shallow", "positive", Distinguishable),
        ("shallow", "any_sum", nested("shallow", "any_sum")),
        ("squared", "positive", Indistinguishable),
        ("squared", "any_sum", nested("squared", "any_sum")),
        ("positive", "any_sum", nested("positive", "any_sum")),
    ]
    .into_iter()
    .map(|(a, b, v)| (a.to_string(), b.to_string(), v))
    .collect();
    for seed in 1..=30 {
        let r = report("bounded_regions.contact", seed);
        assert_eq!(
            classes(&r, "shallow"),
            vec![
                ("shallow".into(), Identifiability::Global, Some(1)),
                ("k".into(), Identifiability::Global, Some(1))
            ],
            "seed {seed}"
        );
        assert_eq!(
            pair_verdicts("bounded_regions.contact", seed),
            expected,
            "seed {seed}"
        );
    }
}

/// With an angle output, a match near the drawn point (w > 0) is not a
/// match over lever's region (w < 0 too): nested, at every seed.
#[test]
fn an_implicit_match_holds_over_the_whole_region() {
    for seed in 1..=50 {
        assert_eq!(
            pair_verdicts("implicit_sign_regions.contact", seed),
            vec![(
                "lever".to_string(),
                "lever_pos".to_string(),
                nested("lever_pos", "lever")
            )],
            "seed {seed}"
        );
    }
}

/// A count that differs between parts of the region, with a non-linear
/// output: the largest, at every seed (derived in the model's header).
#[test]
fn implicit_counts_take_the_largest_part() {
    for seed in 1..=50 {
        let r = report("implicit_count_parts.contact", seed);
        assert_eq!(
            classes(&r, "swapped"),
            vec![
                ("swapped".into(), Identifiability::Local, Some(2)),
                ("a".into(), Identifiability::Local, Some(2)),
                ("b".into(), Identifiability::Local, Some(2))
            ],
            "seed {seed}"
        );
    }
}

/// Parts of a region too thin to be met by points drawn at random
/// (`thin_parts.contact`, truths derived there): decided exactly, as
/// feasibility problems, at every seed.
#[test]
fn thin_parts_of_a_region_are_found_at_every_seed() {
    use Identifiability::*;
    for seed in 1..=50 {
        let r = report("thin_parts.contact", seed);
        let verdict = |a: &str, b: &str| pair_verdict(&r, a, b);
        assert_eq!(verdict("any", "gap"), nested("gap", "any"), "seed {seed}");
        assert_eq!(
            verdict("sq", "outer"),
            PairVerdict::Distinguishable,
            "seed {seed}"
        );
        assert_eq!(
            classes(&r, "narrow"),
            vec![
                ("narrow".into(), Local, Some(2)),
                ("a".into(), Local, Some(2))
            ],
            "seed {seed}"
        );
        assert_eq!(
            classes(&r, "wedge"),
            vec![
                ("wedge".into(), Local, Some(2)),
                ("a".into(), Local, Some(2)),
                ("b".into(), Global, Some(1))
            ],
            "seed {seed}"
        );
        // The sign text is told only when checked: `a > 0` gives 1
        // solution, but `a < 0` does not give 2 everywhere (a < -1/1000).
        let narrow = r.states.iter().find(|s| s.name == "narrow").unwrap();
        assert!(
            !narrow.parts.as_deref().unwrap_or("").contains("where"),
            "seed {seed}: {:?}",
            narrow.parts
        );
    }
}

/// `a^2 + b^2 = 0` has one real point: never "unidentifiable".
#[test]
fn a_complex_curve_with_one_real_point_is_not_unidentifiable() {
    for seed in 1..=20 {
        let r = report("real_point_only.contact", seed);
        for (name, class, _) in classes(&r, "sos") {
            assert!(
                matches!(
                    class,
                    Identifiability::Global | Identifiability::Inconclusive
                ),
                "seed {seed}: {name} is {class:?}"
            );
        }
    }
}

/// Two solutions that are both maps (a swap), and an angle's thin arcs
/// (`swapped_parts.contact`, truths derived there).
#[test]
fn every_map_is_checked_over_the_region_and_thin_arcs_are_found() {
    use Identifiability::*;
    for seed in 1..=30 {
        let r = report("swapped_parts.contact", seed);
        let verdict = |a: &str, b: &str| pair_verdict(&r, a, b);
        assert_eq!(
            verdict("sp", "sp_cut"),
            nested("sp_cut", "sp"),
            "seed {seed}"
        );
        assert_eq!(
            verdict("sp_cut", "sp_disc"),
            PairVerdict::Distinguishable,
            "seed {seed}"
        );
        let tilted = classes(&r, "tilted_cut");
        assert!(
            tilted[0] == ("tilted_cut".into(), Local, Some(2)) || tilted[0].1 == Inconclusive,
            "seed {seed}: {tilted:?}"
        );
    }
}

/// Regions bounded by curves in two parameters (`curved_regions.contact`
/// and `disk_pairs.contact`, truths derived there): an annulus, disks and
/// a chord's projection, decided exactly by the cells of the region at
/// every seed.
#[test]
fn regions_bounded_by_curves_are_decided_at_every_seed() {
    use Identifiability::*;
    for seed in 1..=50 {
        let r = report("curved_regions.contact", seed);
        let verdict = |a: &str, b: &str| pair_verdict(&r, a, b);
        assert_eq!(verdict("big", "big2"), nested("big2", "big"), "seed {seed}");
        assert_eq!(verdict("G", "S1"), nested("S1", "G"), "seed {seed}");
        assert_eq!(
            verdict("big", "G"),
            PairVerdict::Distinguishable,
            "seed {seed}"
        );
        let r = report("disk_pairs.contact", seed);
        let verdict = |a: &str, b: &str| pair_verdict(&r, a, b);
        for (a, b) in [("D0", "D1"), ("od", "cd"), ("D0", "od"), ("D1", "cd")] {
            assert_eq!(
                verdict(a, b),
                PairVerdict::Distinguishable,
                "seed {seed}: {a}~{b}"
            );
        }
        assert_eq!(verdict("D0", "cd"), nested("cd", "D0"), "seed {seed}");
        for s in ["od", "cd"] {
            assert_eq!(classes(&r, s)[0], (s.into(), Local, Some(2)), "seed {seed}");
        }
    }
}

/// Counts that differ between parts of a region in two parameters, or on
/// a curve of parameters (`count_parts.contact`, truths derived there): the
/// largest, at every seed, also where the parameters' classes are known
/// at the point only; and the parts of a pair's region cut by a map that is
/// no sign change (`root_map.contact`) or by a thin gap of an implicit
/// output's assumption (`implicit_gap.contact`).
#[test]
fn the_largest_count_of_a_two_parameter_region_is_found_at_every_seed() {
    use Identifiability::*;
    for seed in 1..=50 {
        let r = report("count_parts.contact", seed);
        assert_eq!(
            classes(&r, "cap"),
            vec![
                ("cap".into(), Local, Some(2)),
                ("a".into(), Local, Some(2)),
                ("b".into(), Global, Some(1))
            ],
            "seed {seed}"
        );
        assert_eq!(
            classes(&r, "sqb")[0],
            ("sqb".into(), Local, Some(4)),
            "seed {seed}"
        );
        assert_eq!(
            classes(&r, "quartic")[0],
            ("quartic".into(), Local, Some(4)),
            "seed {seed}"
        );
        let r = report("implicit_gap.contact", seed);
        assert_eq!(
            pair_verdict(&r, "free_par", "gap_par"),
            nested("gap_par", "free_par"),
            "seed {seed}"
        );
        let r = report("root_map.contact", seed);
        assert_eq!(
            pair_verdict(&r, "qr", "qr_pos"),
            nested("qr_pos", "qr"),
            "seed {seed}"
        );
    }
}

/// Pairs over regions of four free parameters (`four_parameter_pairs.contact`,
/// truths derived there): a thin shell of a 4-ball and two curved regions
/// crossing, each part visited by the cells, where random draws missed
/// them. Seeds 1..10 here; `tests/seeds.rs` holds the verdicts the same
/// for 1..50.
#[test]
fn pairs_over_four_parameters_are_decided_at_every_seed() {
    use Identifiability::*;
    for seed in 1..=10 {
        let r = report("four_parameter_pairs.contact", seed);
        assert_eq!(
            pair_verdict(&r, "T", "P"),
            PairVerdict::Distinguishable,
            "seed {seed}"
        );
        assert_eq!(
            pair_verdict(&r, "ball", "ball2"),
            nested("ball", "ball2"),
            "seed {seed}"
        );
        for s in ["T", "P"] {
            assert_eq!(classes(&r, s)[0], (s.into(), Local, Some(2)), "seed {seed}");
        }
    }
}

/// Pairs whose solutions are not finitely many, over regions cut by curves
/// (`projected_disk.contact` and `restricting_parameter.contact`, truths
/// derived there): G's slopes a + b fill (-sqrt2, sqrt2), so G ~ S is
/// indistinguishable (shown by the slice b = k/2); G is nested in S2 by a
/// thin band not proven yet, and E's m strictly between k and c exists for
/// every k != c: never "indistinguishable" or "distinguishable" there
/// (both were said), inconclusive until proven. Seeds 1..10;
/// `tests/seeds.rs` holds them for 1..50.
#[test]
fn pairs_with_infinitely_many_solutions_are_decided_over_the_region() {
    for seed in 1..=10 {
        let r = report("projected_disk.contact", seed);
        let verdict = |a: &str, b: &str| pair_verdict(&r, a, b);
        assert_eq!(
            verdict("G", "S"),
            PairVerdict::Indistinguishable,
            "seed {seed}"
        );
        let band = verdict("G", "S2");
        assert!(
            band == nested("G", "S2") || band == PairVerdict::Inconclusive,
            "seed {seed}: {band:?}"
        );
        assert_eq!(verdict("G", "T"), nested("T", "G"), "seed {seed}");
        assert_eq!(verdict("G", "S1"), nested("S1", "G"), "seed {seed}");
        let r2 = report("restricting_parameter.contact", seed);
        for special in ["B", "C"] {
            let v = pair_verdict(&r2, special, "E");
            assert!(
                v == nested(special, "E") || v == PairVerdict::Inconclusive,
                "seed {seed}: {special}~E {v:?}"
            );
        }
        let v = pair_verdict(&r2, "B", "C");
        assert!(
            v == PairVerdict::Indistinguishable || v == PairVerdict::Inconclusive,
            "seed {seed}: B~C {v:?}"
        );
    }
}
