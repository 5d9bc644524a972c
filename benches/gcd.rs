//! `cargo bench --bench gcd`: multivariate gcds over Q, the modular
//! algorithm (`gcd_within`) against the reference pseudo-remainder one
//! (`gcd_prs_within`, given `PRS_SECONDS` so the bench ends) and
//! Singular's `gcd`. Prints `BENCH <case> terms=AxB gcd_terms=..
//! modular_ms=.. prs_ms=.. singular_ms=..` (modular: median of 5 runs;
//! Singular timed by its own `rtimer`, so its start-up is not counted).

#[path = "../tests/common/random_poly.rs"]
mod random;
#[path = "../tests/common/singular.rs"]
mod singular;
use random::random_poly;

use contact_lint::algebra::field::q;
use contact_lint::algebra::gcd::{gcd_prs_within, gcd_within};
use contact_lint::algebra::{Budget, Monomial, MonomialOrder, QPoly};
use std::time::{Duration, Instant};

const PRS_SECONDS: u64 = 30;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn poly(n: usize, t: &[(&[u32], i64)]) -> QPoly {
    QPoly::from_terms(n, t.iter().map(|(m, c)| (Monomial(m.to_vec()), q(*c))))
}

/// The whole-result gcd of the rational-function sum in
/// `ratfunc::tests::sum_with_a_shared_denominator_factor`: the 44-term by
/// 15-term pair that once took the reference algorithm over a minute.
fn ratfunc_sum() -> (QPoly, QPoly) {
    let n = 4;
    let tn = poly(
        n,
        &[
            (&[4, 1, 2, 2], -3),
            (&[2, 2, 4, 2], 3),
            (&[2, 0, 1, 3], -6),
            (&[2, 0, 0, 2], -9),
            (&[1, 1, 1, 3], -18),
            (&[1, 0, 2, 2], 6),
            (&[1, 0, 1, 1], 18),
            (&[0, 1, 2, 2], 9),
        ],
    );
    let td = poly(
        n,
        &[
            (&[4, 0, 4, 2], 1),
            (&[4, 0, 3, 1], 6),
            (&[4, 0, 2, 0], 9),
            (&[3, 1, 4, 2], 6),
            (&[3, 1, 3, 1], 18),
            (&[2, 2, 4, 2], 9),
        ],
    );
    let dn = poly(n, &[(&[2, 1, 2, 0], 3), (&[0, 0, 0, 0], -9)]);
    let dd = poly(
        n,
        &[
            (&[2, 0, 2, 2], 1),
            (&[2, 0, 1, 1], 6),
            (&[2, 0, 0, 0], 9),
            (&[1, 1, 2, 2], 6),
            (&[1, 1, 1, 1], 18),
            (&[0, 2, 2, 2], 9),
        ],
    );
    (tn.mul(&dd).add(&dn.mul(&td)), td.mul(&dd))
}

/// Random cofactors of degree `deg` times a common factor of ten terms.
fn random_case(n: usize, deg: u32, seed: u64) -> (QPoly, QPoly) {
    let mut seed = seed;
    let f = random_poly(n, 10, 3, 20, &mut seed);
    let g = random_poly(n, 25, deg, 20, &mut seed);
    let h = random_poly(n, 15, deg, 20, &mut seed);
    (f.mul(&g), f.mul(&h))
}

fn singular_ms(a: &QPoly, b: &QPoly, runs: usize) -> Option<f64> {
    let names: Vec<String> = (0..a.nvars()).map(|i| format!("x{i}")).collect();
    let show = |p: &QPoly| p.display_with(&names, &MonomialOrder::Lex);
    let mut script = String::from("system(\"--ticks-per-sec\", 1000);\n");
    script += &format!(
        "ring r = 0, ({}), dp;\nshort = 0;\npoly a = {};\npoly b = {};\nint t; poly g;\n",
        names.join(","),
        show(a),
        show(b)
    );
    for _ in 0..runs {
        script += "t = rtimer; g = gcd(a, b); print(\"GCD \" + string(rtimer - t));\n";
    }
    script += "quit;\n";
    let out = singular::run(&script)?;
    let times: Vec<f64> = out
        .lines()
        .filter_map(|l| l.trim().strip_prefix("GCD "))
        .filter_map(|v| v.trim().parse().ok())
        .collect();
    (!times.is_empty()).then(|| median(times))
}

fn main() {
    let filter: Option<String> = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    let cases: Vec<(String, (QPoly, QPoly))> = vec![
        ("ratfunc-sum-44x15".into(), ratfunc_sum()),
        ("random-4vars-deg5".into(), random_case(4, 5, 11)),
        ("random-5vars-deg4".into(), random_case(5, 4, 12)),
        ("random-6vars-deg4".into(), random_case(6, 4, 13)),
    ];
    let have_singular = singular::available();
    if !have_singular {
        println!("Singular not found on PATH: reporting ours only");
    }
    for (name, (a, b)) in cases {
        if filter.as_ref().is_some_and(|f| !name.contains(f.as_str())) {
            continue;
        }
        let mut times = Vec::new();
        let mut g = None;
        for _ in 0..5 {
            let t = Instant::now();
            g = Some(gcd_within(&a, &b, &Budget::unlimited()).expect("unlimited"));
            times.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let g = g.expect("ran");
        let modular_ms = median(times);
        let t = Instant::now();
        let budget = Budget::with_time(Duration::from_secs(PRS_SECONDS));
        let prs = match gcd_prs_within(&a, &b, &budget) {
            Ok(r) => {
                assert_eq!(r, g, "{name}: the algorithms disagree");
                format!("{:.1}", t.elapsed().as_secs_f64() * 1e3)
            }
            Err(_) => format!(">{}", PRS_SECONDS * 1000),
        };
        let singular = if have_singular {
            singular_ms(&a, &b, 3).map_or("failed".into(), |ms| format!("{ms:.0}"))
        } else {
            "n/a".into()
        };
        println!(
            "BENCH {name} terms={}x{} gcd_terms={} modular_ms={modular_ms:.1} prs_ms={prs} singular_ms={singular}",
            a.len(),
            b.len(),
            g.len()
        );
    }
}
