//! The Gröbner engines against known answers and against each other.

#[path = "common/singular.rs"]
mod singular;

use contact_lint::algebra::buchberger::{buchberger, is_groebner_basis_of};
use contact_lint::algebra::f4::f4;
use contact_lint::algebra::fglm::fglm;
use contact_lint::algebra::field::{Field, Zp, Q};
use contact_lint::algebra::gb_pairs::{cmp_exps, divides};
use contact_lint::algebra::groebner::{groebner_basis, groebner_q_modular_fglm, reduce};
use contact_lint::algebra::modular::groebner_q_multimodular;
use contact_lint::algebra::reader::{cyclic, katsura, parse_system, System};
use contact_lint::algebra::{Budget, Limit, Monomial, MonomialOrder, Poly, QPoly};
use proptest::prelude::*;
use std::collections::HashSet;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

fn read(text: &str) -> System {
    parse_system(text).expect("a valid system")
}

fn show<F: Field>(g: &[Poly<F>], s: &System) -> Vec<String> {
    g.iter()
        .map(|p| p.display_with(&s.vars, &s.order))
        .collect()
}

fn gb_q(s: &System) -> Vec<QPoly> {
    groebner_basis(&s.polys, &s.order, &Budget::unlimited()).unwrap()
}

fn gb_p(s: &System, p: u32) -> Vec<Poly<Zp>> {
    groebner_basis(&s.polys_mod_p(p).unwrap(), &s.order, &Budget::unlimited()).unwrap()
}

fn lead<F: Field>(p: &Poly<F>, order: &MonomialOrder) -> Vec<u32> {
    p.leading_term(order).unwrap().0 .0.clone()
}

/// The number of monomials outside the leading-term ideal (the number of
/// solutions with multiplicity of a zero-dimensional ideal); `None` past
/// `cap` (not zero-dimensional, or too many).
fn standard_monomials<F: Field>(g: &[Poly<F>], order: &MonomialOrder, cap: usize) -> Option<usize> {
    let leads: Vec<Vec<u32>> = g.iter().map(|p| lead(p, order)).collect();
    let n = g.first()?.nvars();
    let mut seen: HashSet<Vec<u32>> = HashSet::new();
    let mut stack = vec![vec![0u32; n]];
    if leads.iter().any(|l| divides(l, &stack[0])) {
        return Some(0);
    }
    seen.insert(stack[0].clone());
    while let Some(m) = stack.pop() {
        for v in 0..n {
            let mut e = m.clone();
            e[v] += 1;
            if !leads.iter().any(|l| divides(l, &e)) && seen.insert(e.clone()) {
                if seen.len() > cap {
                    return None;
                }
                stack.push(e);
            }
        }
    }
    Some(seen.len())
}

/// Checks every property of a reduced Gröbner basis of `inputs`.
fn assert_reduced_basis_of<F: Field>(g: &[Poly<F>], inputs: &[Poly<F>], order: &MonomialOrder) {
    let again = buchberger(inputs, order, &Budget::unlimited()).unwrap();
    assert_reduced_basis_against(g, inputs, order, &again, order);
}

/// `assert_reduced_basis_of`, with `reference` a Gröbner basis of the
/// ideal for `reference_order` (any order: a grevlex basis checks a lex one
/// where Buchberger in lex would take seconds).
fn assert_reduced_basis_against<F: Field>(
    g: &[Poly<F>],
    inputs: &[Poly<F>],
    order: &MonomialOrder,
    reference: &[Poly<F>],
    reference_order: &MonomialOrder,
) {
    assert!(is_groebner_basis_of(g, inputs, order, &Budget::unlimited()).unwrap());
    let leads: Vec<Vec<u32>> = g.iter().map(|p| lead(p, order)).collect();
    for (k, p) in g.iter().enumerate() {
        assert!(p.leading_term(order).unwrap().1.is_one(), "monic");
        for (j, l) in leads.iter().enumerate() {
            if j != k {
                assert!(!divides(l, &leads[k]), "leading terms minimal");
            }
            for (m, _) in p.terms() {
                if m.0 != leads[k] {
                    assert!(!divides(l, &m.0), "tails reduced");
                }
            }
        }
    }
    for w in leads.windows(2) {
        assert_eq!(
            cmp_exps(order, &w[0], &w[1]),
            std::cmp::Ordering::Less,
            "ascending leads"
        );
    }
    // And every generator of the basis is in the ideal only if the ideal is
    // the same: the basis reduces every input to zero (checked above), and
    // every basis element reduces to zero by the reference basis.
    for p in g {
        assert!(reduce(p, reference, reference_order).is_zero());
    }
}

#[test]
fn textbook_grlex_example() {
    // Cox–Little–O'Shea, Ch. 2 §7: x^3 - 2xy, x^2y - 2y^2 + x in grlex.
    let s = read("vars x, y\norder grevlex\nx^3 - 2*x*y, x^2*y - 2*y^2 + x");
    assert_eq!(show(&gb_q(&s), &s), vec!["y^2 - 1/2*x", "x*y", "x^2"]);
    assert_eq!(show(&gb_p(&s, 101), &s), vec!["y^2 + 50*x", "x*y", "x^2"]);
}

#[test]
fn textbook_lex_example() {
    // Cox–Little–O'Shea, Ch. 2 §8, Example 2.
    let s = read("vars x, y, z\norder lex\nx^2 + y + z - 1, x + y^2 + z - 1, x + y + z^2 - 1");
    assert_eq!(
        show(&gb_q(&s), &s),
        vec![
            "z^6 - 4*z^4 + 4*z^3 - z^2",
            "y*z^2 + 1/2*z^4 - 1/2*z^2",
            "y^2 - y - z^2 + z",
            "x + y + z^2 - 1",
        ]
    );
    let b = buchberger(&s.polys, &s.order, &Budget::unlimited()).unwrap();
    assert_eq!(gb_q(&s), b);
}

#[test]
fn inconsistent_systems_give_the_unit_ideal() {
    let s = read("vars x, y\nx^2 + y^2 - 1, x - 2, y");
    let one = vec![QPoly::from_i64(2, 1)];
    assert_eq!(gb_q(&s), one);
    assert_eq!(
        buchberger(&s.polys, &s.order, &Budget::unlimited()).unwrap(),
        one
    );
    assert_eq!(show(&gb_p(&s, 32003), &s), vec!["1"]);
    let t = read("vars x, y, z\norder lex\nx*y - 1, x*z, z - 1");
    assert_eq!(show(&gb_q(&t), &t), vec!["1"]);
}

#[test]
fn positive_dimensional_ideals() {
    // The twisted cubic.
    let s = read("vars x, y, z\ny - x^2, z - x^3");
    assert_eq!(show(&gb_q(&s), &s), vec!["y^2 - x*z", "x*y - z", "x^2 - y"]);
    assert_eq!(standard_monomials(&gb_q(&s), &s.order, 1000), None);
    let lex = read("vars x, y, z\norder lex\ny - x^2, z - x^3");
    assert_eq!(
        show(&gb_q(&lex), &lex),
        vec!["y^3 - z^2", "x*z - y^2", "x*y - z", "x^2 - y"]
    );
    // Eliminating x with a block order leaves y^3 - z^2.
    let blocks = read("vars x, y, z\norder blocks 1 2\ny - x^2, z - x^3");
    let g = gb_q(&blocks);
    assert_eq!(show(&g[..1], &blocks), vec!["y^3 - z^2"]);
    assert_reduced_basis_of(&g, &blocks.polys, &blocks.order);
    assert_eq!(gb_q(&read("vars x, y\n0")), Vec::<QPoly>::new());
    // Mod p the grevlex basis comes first; FGLM declines, F4 in lex answers.
    let zp = lex.polys_mod_p(101).unwrap();
    assert_eq!(
        gb_p(&lex, 101),
        buchberger(&zp, &lex.order, &Budget::unlimited()).unwrap()
    );
    assert_eq!(gb_p(&lex, 101).len(), 4);
}

#[test]
fn katsura_and_cyclic_count_their_solutions_mod_32003() {
    for (file, count) in [
        ("katsura6.sys", 64),
        ("katsura7.sys", 128),
        ("cyclic6.sys", 156),
    ] {
        let s = read(&std::fs::read_to_string(format!("tests/data/{file}")).unwrap());
        assert_eq!(
            s.field,
            contact_lint::algebra::reader::SystemField::Prime(32003)
        );
        let g = gb_p(&s, 32003);
        assert_eq!(
            standard_monomials(&g, &s.order, 10_000),
            Some(count),
            "{file}"
        );
        assert!(is_groebner_basis_of(
            &g,
            &s.polys_mod_p(32003).unwrap(),
            &s.order,
            &Budget::unlimited()
        )
        .unwrap());
    }
}

#[test]
fn katsura_over_q_and_its_images() {
    let s = read(&katsura(4));
    let g = gb_q(&s);
    assert_eq!(standard_monomials(&g, &s.order, 10_000), Some(16));
    assert_eq!(
        g,
        buchberger(&s.polys, &s.order, &Budget::unlimited()).unwrap()
    );
    let p = 32003;
    let image: Vec<Poly<Zp>> = g
        .iter()
        .map(|f| f.map_coeffs(|c| Zp::from_rational(c, p)).unwrap())
        .collect();
    assert_eq!(image, gb_p(&s, p));
}

#[test]
fn data_files_are_the_generated_systems() {
    for (file, text) in [
        ("katsura6.sys", katsura(6)),
        ("katsura7.sys", katsura(7)),
        ("cyclic6.sys", cyclic(6)),
        ("cyclic7.sys", cyclic(7)),
    ] {
        let on_disk = read(&std::fs::read_to_string(format!("tests/data/{file}")).unwrap());
        assert_eq!(on_disk.polys, read(&text).polys, "{file}");
    }
}

/// Regenerates `tests/data/*.sys` (run with `--ignored`).
#[test]
#[ignore]
fn write_data_files() {
    for (file, text) in [
        ("katsura6.sys", katsura(6)),
        ("katsura7.sys", katsura(7)),
        ("cyclic6.sys", cyclic(6)),
        ("cyclic7.sys", cyclic(7)),
    ] {
        let (head, body) = text.split_once('\n').unwrap();
        let out = format!("{head}\nfield 32003\norder grevlex\n{body}");
        std::fs::write(format!("tests/data/{file}"), out).unwrap();
    }
}

/// The paper's contact state 1 (eq. 15/16) at q = (3/5, 4/5, 2, -1, 7/3),
/// cos u10 = 5/13, sin u10 = 12/13, u20 = 1/2: the Taylor coefficients
/// a00, a10, a11, a20 in p equated to their values at q, with
/// p1^2 + p2^2 = 1 and z*p2 = 1 for p2 ≠ 0.
#[test]
fn contact_state_one() {
    let vars = "vars p1, p2, p3, p4, p5, z\n";
    // Numerators of (16); each coefficient is numerator / p2.
    let numerators = [
        "p5 - (p1*p3 + p2*p4)*5/13 - (p2*p3 - p1*p4)*12/13 - p1/2",
        "-(p2*p3 - p1*p4)*5/13 + (p1*p3 + p2*p4)*12/13",
        "-p1",
        "(p1*p3 + p2*p4)*5/13 + (p2*p3 - p1*p4)*12/13",
    ];
    let q: Vec<Q> = ["3/5", "4/5", "2", "-1", "7/3", "0"]
        .iter()
        .map(|v| {
            read(&format!("vars t\n{v}")).polys[0]
                .constant_term()
                .cloned()
                .unwrap_or_default()
        })
        .collect();
    let p2 = read(&format!("{vars}p2")).polys[0].clone();
    let mut polys: Vec<QPoly> = numerators
        .iter()
        .map(|n| {
            let num = read(&format!("{vars}{n}")).polys[0].clone();
            let value = num.eval(&q) / &q[1];
            num.sub(&p2.scale(&value))
        })
        .collect();
    polys.extend(read(&format!("{vars}p1^2 + p2^2 - 1, z*p2 - 1")).polys);
    let s = read(&format!("{vars}0"));
    let g = groebner_basis(&polys, &MonomialOrder::Grevlex, &Budget::unlimited()).unwrap();
    assert_eq!(
        show(&g, &s),
        vec![
            "p5 - 28/15*z",
            "p4 + 1",
            "p3 - 2",
            "p2 - 16/25*z",
            "p1 - 12/25*z",
            "z^2 - 25/16"
        ]
    );
    assert_eq!(
        standard_monomials(&g, &MonomialOrder::Grevlex, 100),
        Some(2)
    );
    assert_eq!(
        g,
        buchberger(&polys, &MonomialOrder::Grevlex, &Budget::unlimited()).unwrap()
    );
}

#[test]
fn budgets_stop_the_engines() {
    let s = read(&katsura(7));
    let zp = s.polys_mod_p(32003).unwrap();
    let tiny = Budget::with_time(Duration::from_millis(1));
    std::thread::sleep(Duration::from_millis(2));
    assert!(matches!(f4(&zp, &s.order, &tiny), Err(e) if matches!(e.limit, Limit::Time(_))));
    assert!(
        matches!(groebner_basis(&s.polys, &s.order, &tiny), Err(e) if matches!(e.limit, Limit::Time(_)))
    );
    let flag = Arc::new(AtomicBool::new(true));
    let cancelled = Budget::unlimited().cancelled_by(flag);
    assert!(matches!(buchberger(&zp, &s.order, &cancelled), Err(e) if e.limit == Limit::Cancelled));
    let pairs = Budget {
        max_pairs: 3,
        ..Budget::unlimited()
    };
    assert!(matches!(f4(&zp, &s.order, &pairs), Err(e) if e.limit == Limit::Pairs(3)));
    assert!(matches!(buchberger(&zp, &s.order, &pairs), Err(e) if e.limit == Limit::Pairs(3)));
    let degree = Budget {
        max_degree: 3,
        ..Budget::unlimited()
    };
    assert!(matches!(f4(&zp, &s.order, &degree), Err(e) if e.limit == Limit::Degree(3)));
    let terms = Budget {
        max_terms: 50,
        ..Budget::unlimited()
    };
    assert!(matches!(f4(&zp, &s.order, &terms), Err(e) if e.limit == Limit::Terms(50)));
}

fn orders() -> impl Strategy<Value = MonomialOrder> {
    prop_oneof![
        Just(MonomialOrder::Grevlex),
        Just(MonomialOrder::Lex),
        Just(MonomialOrder::Blocks(vec![1, 2])),
    ]
}

/// Up to 3 polynomials in 3 variables with up to 4 terms of degree ≤ 3.
fn small_system() -> impl Strategy<Value = Vec<Vec<([u32; 3], i64)>>> {
    let term = (prop::array::uniform3(0u32..=2), -5i64..=5);
    prop::collection::vec(prop::collection::vec(term, 1..=4), 1..=3)
}

fn to_poly<F: Field>(terms: &[([u32; 3], i64)], one: &F) -> Poly<F> {
    Poly::from_terms(
        3,
        terms
            .iter()
            .map(|(e, c)| (Monomial(e.to_vec()), one.from_i64_like(*c))),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn f4_equals_buchberger_mod_101(sys in small_system(), order in orders()) {
        let one = Zp::new(1, 101);
        let polys: Vec<Poly<Zp>> = sys.iter().map(|t| to_poly(t, &one)).collect();
        // A budget keeps a pathological draw from eating the machine (one
        // lex draw once grew past 24 GB); such draws are rejected, not passed.
        let budget = Budget { max_terms: 20_000, ..Budget::with_time(Duration::from_secs(5)) };
        let (Ok(a), Ok(b)) = (f4(&polys, &order, &budget), buchberger(&polys, &order, &budget)) else {
            return Err(TestCaseError::reject("budget exceeded"));
        };
        prop_assert_eq!(&a, &b);
        assert_reduced_basis_of(&a, &polys, &order);
    }

    #[test]
    fn modular_equals_buchberger_over_q(sys in small_system(), order in orders()) {
        let one = Q::from_integer(1.into());
        let polys: Vec<QPoly> = sys.iter().map(|t| to_poly(t, &one)).collect();
        let budget = Budget::with_time(Duration::from_secs(5));
        let Ok(b) = buchberger(&polys, &order, &budget) else {
            return Err(TestCaseError::reject("coefficient growth"));
        };
        // Bounded too: an unbounded call here once ran out of memory.
        // (groebner_basis would answer small draws by Buchberger itself.)
        let Ok(a) = groebner_q_multimodular(&polys, &order, &Budget::with_time(Duration::from_secs(10))) else {
            return Err(TestCaseError::reject("budget exceeded"));
        };
        prop_assert_eq!(&a, &b);
        assert_reduced_basis_of(&a, &polys, &order);
        // Its image modulo a large prime is the basis computed there.
        let p = 1_000_000_007;
        if let Some(image) = a.iter().map(|f| f.map_coeffs(|c| Zp::from_rational(c, p))).collect::<Option<Vec<_>>>() {
            let zp: Vec<Poly<Zp>> = polys.iter().map(|f| f.map_coeffs(|c| Zp::from_rational(c, p)).unwrap()).collect();
            prop_assert_eq!(image, f4(&zp, &order, &Budget::unlimited()).unwrap());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The integer-only zero test agrees with exact evaluation, on points
    /// that are roots by construction as often as on random ones.
    #[test]
    fn vanishing_in_integers_agrees_with_evaluation(
        sys in small_system(),
        point in proptest::collection::vec((-9i64..10, 1i64..8), 3),
        shift in proptest::bool::ANY,
    ) {
        let one = Q::from_integer(1.into());
        let x: Vec<Q> = point.iter().map(|&(a, b)| Q::new(a.into(), b.into())).collect();
        for t in &sys {
            let mut f = to_poly(t, &one).scale(&Q::new(3.into(), 7.into()));
            if shift {
                // f - f(x) vanishes at x.
                let v = f.eval(&x);
                f = f.sub(&QPoly::constant(3, v));
            }
            prop_assert_eq!(f.vanishes_at(&x), f.eval(&x) == Q::from_integer(0.into()));
        }
    }
}

/// A lex system found by scanning the proptest's space: F4 selecting pairs
/// by lcm degree alone grew past 1 GB on it (the proptest's OOM); with the
/// sugar strategy it is the same 3-element basis Buchberger finds.
#[test]
fn f4_in_lex_selects_by_sugar() {
    let one = Zp::new(1, 101);
    let sys: Vec<Vec<([u32; 3], i64)>> = vec![
        vec![([2, 2, 2], 2), ([1, 0, 0], -3)],
        vec![([2, 1, 2], 3), ([1, 0, 2], 2), ([0, 1, 0], -4)],
        vec![([2, 2, 2], 3), ([1, 2, 0], 3), ([0, 0, 0], -3)],
    ];
    let polys: Vec<Poly<Zp>> = sys.iter().map(|t| to_poly(t, &one)).collect();
    let budget = Budget::with_time(Duration::from_secs(60));
    let a = f4(&polys, &MonomialOrder::Lex, &budget).expect("F4 finishes");
    let b = buchberger(&polys, &MonomialOrder::Lex, &budget).expect("Buchberger finishes");
    assert_eq!(a, b);
    assert_eq!(a.len(), 3);
    assert_reduced_basis_of(&a, &polys, &MonomialOrder::Lex);
}

#[test]
fn a_trace_learnt_on_one_prime_gives_the_basis_on_another() {
    use contact_lint::algebra::f4::{f4_traced, Trace, TraceMode};
    let s = read(&katsura(5));
    let mut trace = Trace::default();
    let (p, q) = (32003, 2_147_483_629);
    let learnt = f4_traced(
        &s.polys_mod_p(p).unwrap(),
        &s.order,
        &Budget::unlimited(),
        TraceMode::Record(&mut trace),
    )
    .unwrap();
    assert_eq!(learnt, gb_p(&s, p));
    let followed = f4_traced(
        &s.polys_mod_p(q).unwrap(),
        &s.order,
        &Budget::unlimited(),
        TraceMode::Replay(&trace),
    )
    .unwrap();
    assert_eq!(followed, gb_p(&s, q));
}

/// A zero-dimensional system (19 solutions with multiplicity) whose lex
/// basis took F4 1.4 s and Buchberger over 8 s directly; through grevlex
/// and FGLM it is milliseconds.
const NINETEEN_SOLUTIONS: &str = "vars x, y, z\nfield 101\norder lex\n\
    x^2*y*z^2 + x^2*z^2 + 4*z + 3,\n\
    2*x*y^2*z^2 + 3*x*z + 98*z^2,\n\
    97*x^2*z^2 + 100*x*y + y^2*z^2 + 5*z";

#[test]
fn fglm_gives_the_lex_basis_of_a_nineteen_solution_system() {
    let s = read(NINETEEN_SOLUTIONS);
    let polys = s.polys_mod_p(101).unwrap();
    let lex = groebner_basis(&polys, &MonomialOrder::Lex, &Budget::unlimited()).unwrap();
    let grevlex = groebner_basis(&polys, &MonomialOrder::Grevlex, &Budget::unlimited()).unwrap();
    assert_eq!(
        standard_monomials(&grevlex, &MonomialOrder::Grevlex, 1000),
        Some(19)
    );
    // Shape position: z^19 + ..., y - (z^18 ...), x - (z^18 ...).
    let leads: Vec<Vec<u32>> = lex.iter().map(|p| lead(p, &MonomialOrder::Lex)).collect();
    assert_eq!(leads, vec![vec![0, 0, 19], vec![0, 1, 0], vec![1, 0, 0]]);
    assert_reduced_basis_against(
        &lex,
        &polys,
        &MonomialOrder::Lex,
        &grevlex,
        &MonomialOrder::Grevlex,
    );
    match singular::reduced_basis(&s, "101") {
        Some(theirs) => {
            let theirs: Vec<Poly<Zp>> = theirs
                .iter()
                .map(|f| f.map_coeffs(|c| Zp::from_rational(c, 101)).unwrap())
                .collect();
            assert_eq!(lex, theirs);
        }
        None => eprintln!("Singular not found: FGLM's lex basis checked without it"),
    }
    // Over Q the same system has its own lex basis (checking it by
    // reduction over Q takes seconds: Singular's is the reference).
    let q_lex = groebner_basis(&s.polys, &MonomialOrder::Lex, &Budget::unlimited()).unwrap();
    let leads: Vec<Vec<u32>> = q_lex.iter().map(|p| lead(p, &MonomialOrder::Lex)).collect();
    assert_eq!(leads, vec![vec![0, 0, 19], vec![0, 1, 0], vec![1, 0, 0]]);
    if let Some(theirs) = singular::reduced_basis(&s, "0") {
        assert_eq!(q_lex, theirs);
    }
}

#[test]
fn fglm_stops_on_its_budget() {
    let s = read(NINETEEN_SOLUTIONS);
    let polys = s.polys_mod_p(101).unwrap();
    let grevlex = groebner_basis(&polys, &MonomialOrder::Grevlex, &Budget::unlimited()).unwrap();
    let expired = Budget::with_time(Duration::from_millis(1));
    std::thread::sleep(Duration::from_millis(2));
    let r = fglm(
        &grevlex,
        &MonomialOrder::Grevlex,
        &MonomialOrder::Lex,
        &expired,
    );
    assert!(matches!(r, Err(e) if matches!(e.limit, Limit::Time(_))));
    let flag = Arc::new(AtomicBool::new(true));
    let cancelled = Budget::unlimited().cancelled_by(flag);
    assert!(
        matches!(groebner_basis(&polys, &MonomialOrder::Lex, &cancelled), Err(e) if e.limit == Limit::Cancelled)
    );
    // The whole request, over Z/p and over Q (the lift's primes check it).
    assert!(
        matches!(groebner_basis(&polys, &MonomialOrder::Lex, &expired), Err(e) if matches!(e.limit, Limit::Time(_)))
    );
    assert!(
        matches!(groebner_basis(&s.polys, &MonomialOrder::Lex, &expired), Err(e) if matches!(e.limit, Limit::Time(_)))
    );
    // The D x D matrices count as terms.
    let terms = Budget {
        max_terms: 100,
        ..Budget::unlimited()
    };
    assert!(
        matches!(fglm(&grevlex, &MonomialOrder::Grevlex, &MonomialOrder::Lex, &terms), Err(e) if e.limit == Limit::Terms(100))
    );
}

/// Three polynomials in 3 variables, the i-th with a pure power of
/// variable i (degree 1-3) among up to 3 terms of degree ≤ 2 in each
/// variable: mostly zero-dimensional (the rest are rejected).
fn zero_dimensional_system() -> impl Strategy<Value = Vec<Vec<([u32; 3], i64)>>> {
    let term = (prop::array::uniform3(0u32..=2), -5i64..=5);
    let poly = |v: usize| {
        (
            1u32..=3,
            prop_oneof![-5i64..=-1, 1i64..=5],
            prop::collection::vec(term.clone(), 1..=3),
        )
            .prop_map(move |(d, c, mut rest)| {
                let mut e = [0u32; 3];
                e[v] = d;
                rest.push((e, c));
                rest
            })
    };
    (poly(0), poly(1), poly(2)).prop_map(|(a, b, c)| vec![a, b, c])
}

/// FGLM from the grevlex basis against Buchberger in the target order;
/// `Err` rejects a draw that is not zero-dimensional or exceeds a budget.
fn fglm_agrees_with_buchberger<F: Field>(
    polys: &[Poly<F>],
    order: &MonomialOrder,
) -> Result<(), TestCaseError> {
    let budget = Budget {
        max_terms: 20_000,
        ..Budget::with_time(Duration::from_millis(250))
    };
    let grevlex = groebner_basis(polys, &MonomialOrder::Grevlex, &budget)
        .map_err(|_| TestCaseError::reject("budget exceeded"))?;
    if standard_monomials(&grevlex, &MonomialOrder::Grevlex, 200).is_none() {
        return Err(TestCaseError::reject("not zero-dimensional"));
    }
    let Ok(b) = buchberger(polys, order, &budget) else {
        return Err(TestCaseError::reject("budget exceeded"));
    };
    let a = fglm(&grevlex, &MonomialOrder::Grevlex, order, &budget)
        .map_err(|_| TestCaseError::reject("budget exceeded"))?;
    prop_assert_eq!(a.as_ref(), Some(&b));
    // The entry point takes the same route.
    let c = groebner_basis(polys, order, &budget)
        .map_err(|_| TestCaseError::reject("budget exceeded"))?;
    prop_assert_eq!(&c, &b);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn fglm_equals_buchberger_mod_101(
        sys in zero_dimensional_system(),
        lex in proptest::bool::ANY,
    ) {
        let one = Zp::new(1, 101);
        let polys: Vec<Poly<Zp>> = sys.iter().map(|t| to_poly(t, &one)).collect();
        let order = if lex { MonomialOrder::Lex } else { MonomialOrder::Blocks(vec![1, 2]) };
        fglm_agrees_with_buchberger(&polys, &order)?;
    }

}

proptest! {
    // Buchberger over Q is the slow side: fewer draws.
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn fglm_equals_buchberger_over_q(
        sys in zero_dimensional_system(),
        lex in proptest::bool::ANY,
    ) {
        let one = Q::from_integer(1.into());
        let polys: Vec<QPoly> = sys.iter().map(|t| to_poly(t, &one)).collect();
        let order = if lex { MonomialOrder::Lex } else { MonomialOrder::Blocks(vec![1, 2]) };
        fglm_agrees_with_buchberger(&polys, &order)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// The route of large zero-dimensional lex requests over Q (grevlex by
    /// modular images, FGLM modulo primes, lift, exact check), taken here
    /// on the small draws too, against Buchberger in lex over Q.
    #[test]
    fn modular_fglm_equals_buchberger_lex_over_q(sys in zero_dimensional_system()) {
        let one = Q::from_integer(1.into());
        let polys: Vec<QPoly> = sys.iter().map(|t| to_poly(t, &one)).collect();
        let budget = Budget {
            max_terms: 20_000,
            ..Budget::with_time(Duration::from_millis(250))
        };
        let Ok(b) = buchberger(&polys, &MonomialOrder::Lex, &budget) else {
            return Err(TestCaseError::reject("budget exceeded"));
        };
        let Ok(a) = groebner_q_modular_fglm(&polys, &MonomialOrder::Lex, &budget) else {
            return Err(TestCaseError::reject("budget exceeded"));
        };
        let Some(a) = a else {
            return Err(TestCaseError::reject("not zero-dimensional"));
        };
        prop_assert_eq!(a, b);
    }
}

/// The first prime the engines draw (the multi-modular engine and the
/// FGLM lift both start at 2^31 - 1).
const FIRST_PRIME: i64 = 2_147_483_647;

/// An unlucky first prime, where the ideal modulo p is not the image of
/// the ideal over Q, is set aside: the answer is the basis over Q.
#[test]
fn an_unlucky_first_prime_is_detected() {
    let b = Budget::unlimited();
    let x = QPoly::q_var(2, 0);
    let y = QPoly::q_var(2, 1);
    let c = |n: i64| QPoly::from_i64(2, n);
    // x^2 + y and x^2 + (1 + p) y + 1: their difference is -p y - 1, so
    // over Q y = -1/p, x^2 = 1/p, but modulo p the ideal is the unit ideal
    // (no input's leading coefficient vanishes: only the leads tell).
    let polys = vec![
        &x.pow(2) + &y,
        &(&x.pow(2) + &y.scale(&Q::from_integer((1 + FIRST_PRIME).into()))) + &c(1),
    ];
    let mod_p: Vec<Poly<Zp>> = polys
        .iter()
        .map(|f| {
            f.map_coeffs(|q| Zp::from_rational(q, FIRST_PRIME as u32))
                .unwrap()
        })
        .collect();
    assert_eq!(
        f4(&mod_p, &MonomialOrder::Grevlex, &b).unwrap(),
        vec![Poly::constant(2, Zp::new(1, FIRST_PRIME as u32))]
    );
    for order in [MonomialOrder::Grevlex, MonomialOrder::Lex] {
        let exact = buchberger(&polys, &order, &b).unwrap();
        assert_eq!(exact.len(), 2, "{order:?}");
        assert_eq!(groebner_q_multimodular(&polys, &order, &b).unwrap(), exact);
        assert_eq!(groebner_basis(&polys, &order, &b).unwrap(), exact);
    }
    assert_eq!(
        groebner_q_modular_fglm(&polys, &MonomialOrder::Lex, &b).unwrap(),
        Some(buchberger(&polys, &MonomialOrder::Lex, &b).unwrap())
    );
    // The points (0, 0), (1, p), (2, 1), by x(x-1)(x-2) and
    // 2y - 2p x - (1-2p)(x^2 - x): over Q in lex (x > y) the basis is in
    // shape position (y^3 + ..., x - g(y)); modulo p two points share
    // y = 0, so the lex walk modulo the first prime meets other leads (the
    // grevlex basis has no p in a denominator: that prime is not skipped).
    let two_p = Q::from_integer((2 * FIRST_PRIME).into());
    let points = vec![
        &(&x.pow(3) - &x.pow(2).scale(&Q::from_integer(3.into())))
            + &x.scale(&Q::from_integer(2.into())),
        &(&y.scale(&Q::from_integer(2.into())) - &x.scale(&two_p))
            - &(&x.pow(2) - &x).scale(&Q::from_integer((1 - 2 * FIRST_PRIME).into())),
    ];
    let exact = buchberger(&points, &MonomialOrder::Lex, &b).unwrap();
    let leads: Vec<Vec<u32>> = exact.iter().map(|p| lead(p, &MonomialOrder::Lex)).collect();
    assert_eq!(leads, vec![vec![0, 3], vec![1, 0]]);
    let points_mod_p: Vec<Poly<Zp>> = points
        .iter()
        .map(|f| {
            f.map_coeffs(|q| Zp::from_rational(q, FIRST_PRIME as u32))
                .unwrap()
        })
        .collect();
    let lex_mod_p = f4(&points_mod_p, &MonomialOrder::Lex, &b).unwrap();
    let leads_mod_p: Vec<Vec<u32>> = lex_mod_p
        .iter()
        .map(|p| lead(p, &MonomialOrder::Lex))
        .collect();
    assert_ne!(leads_mod_p, leads);
    let grevlex = buchberger(&points, &MonomialOrder::Grevlex, &b).unwrap();
    assert!(grevlex
        .iter()
        .all(|g| g
            .terms()
            .iter()
            .all(|(_, c)| Zp::from_rational(c, FIRST_PRIME as u32).is_some())));
    let lex = fglm(&grevlex, &MonomialOrder::Grevlex, &MonomialOrder::Lex, &b)
        .unwrap()
        .unwrap();
    assert_eq!(lex, exact);
    assert_eq!(
        groebner_q_modular_fglm(&points, &MonomialOrder::Lex, &b).unwrap(),
        Some(exact.clone())
    );
    assert_eq!(
        groebner_basis(&points, &MonomialOrder::Lex, &b).unwrap(),
        exact
    );
}
