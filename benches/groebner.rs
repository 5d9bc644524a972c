//! `cargo bench --bench groebner`: our engine against Singular's `std` and
//! `slimgb` on katsura-6/7 and cyclic-6/7 modulo 32003, katsura-6/7 over
//! Q, and a 19-solution system in lex modulo 101 and over Q (grevlex +
//! FGLM; `direct_ms` is F4 / the multi-modular engine in lex itself, the
//! path before FGLM, timed once). Prints `BENCH <system> engine_ms=..
//! singular_std_ms=.. singular_slimgb_ms=..` (medians; Singular timed by
//! its own `rtimer`, so its start-up is not counted).

#[path = "../tests/common/singular.rs"]
mod singular;

use contact_lint::algebra::groebner::{groebner_basis, groebner_basis_direct};
use contact_lint::algebra::reader::{cyclic, katsura, parse_system, System, SystemField};
use contact_lint::algebra::{Budget, Field, MonomialOrder, Poly};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

/// A zero-dimensional system (19 solutions) whose lex basis F4 took
/// 1.4 s to compute directly.
const NINETEEN_SOLUTIONS: &str = "vars x, y, z\nfield 101\norder lex\n\
    x^2*y*z^2 + x^2*z^2 + 4*z + 3,\n\
    2*x*y^2*z^2 + 3*x*z + 98*z^2,\n\
    97*x^2*z^2 + 100*x*y + y^2*z^2 + 5*z";

/// The direct engine gets this long before it is reported as `>`.
const DIRECT_LIMIT: std::time::Duration = std::time::Duration::from_secs(10);

/// The basis size, by `groebner_basis` or by the direct engine in the
/// system's own order; `None` past the budget.
fn basis_len(sys: &System, over_q: bool, direct: bool, budget: &Budget) -> Option<usize> {
    fn run<F: Field>(
        polys: &[Poly<F>],
        order: &MonomialOrder,
        direct: bool,
        budget: &Budget,
    ) -> Option<usize> {
        let basis = if direct {
            groebner_basis_direct(polys, order, budget)
        } else {
            groebner_basis(polys, order, budget)
        };
        basis.ok().map(|g| g.len())
    }
    if over_q {
        run(&sys.polys, &sys.order, direct, budget)
    } else {
        let p = match sys.field {
            SystemField::Prime(p) => p,
            SystemField::Rationals => 32003,
        };
        run(&sys.polys_mod_p(p).unwrap(), &sys.order, direct, budget)
    }
}

fn singular_ms(sys: &System, characteristic: &str, runs: usize) -> Option<(f64, f64)> {
    let mut script = String::from("system(\"--ticks-per-sec\", 1000000);\n");
    script += &singular::ring(sys, characteristic);
    script += "option(redSB);\n";
    script += &singular::ideal(sys);
    script += "int t; ideal g;\n";
    for _ in 0..runs {
        script += "t = rtimer; g = std(i); print(\"STD \" + string(rtimer - t));\n";
        script += "t = rtimer; g = slimgb(i); print(\"SLIM \" + string(rtimer - t));\n";
    }
    script += "quit;\n";
    let out = singular::run(&script)?;
    let grab = |tag: &str| -> Vec<f64> {
        out.lines()
            .filter_map(|l| l.trim().strip_prefix(tag))
            .filter_map(|v| v.trim().parse::<f64>().ok())
            // Microsecond ticks, reported in milliseconds.
            .map(|us| us / 1000.0)
            .collect()
    };
    let (s, l) = (grab("STD "), grab("SLIM "));
    (!s.is_empty() && !l.is_empty()).then(|| (median(s), median(l)))
}

fn main() {
    let filter: Option<String> = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    // `--no-direct` leaves out the 10 s direct runs (for profiling a row).
    let skip_direct = std::env::args().any(|a| a == "--no-direct");
    // `--engine-only` leaves out Singular (likewise).
    let engine_only = std::env::args().any(|a| a == "--engine-only");
    let systems: Vec<(String, String, bool)> = vec![
        ("katsura-6".into(), katsura(6), false),
        ("katsura-7".into(), katsura(7), false),
        ("cyclic-6".into(), cyclic(6), false),
        ("cyclic-7".into(), cyclic(7), false),
        ("katsura-6-Q".into(), katsura(6), true),
        ("katsura-7-Q".into(), katsura(7), true),
        ("lex-19".into(), NINETEEN_SOLUTIONS.into(), false),
        ("lex-19-Q".into(), NINETEEN_SOLUTIONS.into(), true),
    ];
    let have_singular = singular::available();
    if !have_singular {
        println!("Singular not found on PATH: reporting our engine only");
    }
    for (name, text, over_q) in systems {
        if filter.as_ref().is_some_and(|f| !name.contains(f.as_str())) {
            continue;
        }
        let sys = parse_system(&text).expect("generated system");
        let runs = if name.starts_with("cyclic-7") || name == "katsura-7-Q" {
            3
        } else {
            5
        };
        let mut times = Vec::new();
        let mut size = 0;
        for _ in 0..runs {
            let t = Instant::now();
            size = basis_len(&sys, over_q, false, &Budget::unlimited()).unwrap();
            times.push(t.elapsed().as_secs_f64() * 1000.0);
        }
        let engine = median(times);
        let direct = (sys.order != MonomialOrder::Grevlex && !skip_direct).then(|| {
            let t = Instant::now();
            match basis_len(&sys, over_q, true, &Budget::with_time(DIRECT_LIMIT)) {
                Some(_) => format!(" direct_ms={:.1}", t.elapsed().as_secs_f64() * 1000.0),
                None => format!(" direct_ms=>{}", DIRECT_LIMIT.as_millis()),
            }
        });
        let direct = direct.unwrap_or_default();
        let characteristic = match (over_q, &sys.field) {
            (true, _) => "0".to_string(),
            (false, SystemField::Prime(p)) => p.to_string(),
            (false, SystemField::Rationals) => "32003".to_string(),
        };
        let characteristic = characteristic.as_str();
        let sing = if have_singular && !engine_only {
            singular_ms(&sys, characteristic, 3)
        } else {
            None
        };
        match sing {
            Some((s, l)) => println!(
                "BENCH {name} engine_ms={engine:.1}{direct} singular_std_ms={s:.1} singular_slimgb_ms={l:.1} (basis size {size})"
            ),
            None => println!("BENCH {name} engine_ms={engine:.1}{direct} singular_std_ms=NA singular_slimgb_ms=NA (basis size {size})"),
        }
    }
}
