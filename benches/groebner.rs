//! `cargo bench --bench groebner`: our engine against Singular's `std` and
//! `slimgb` on katsura-6/7 and cyclic-6/7 modulo 32003 and katsura-6/7
//! over Q. Prints `BENCH <system> engine_ms=.. singular_std_ms=..
//! singular_slimgb_ms=..` (medians; Singular timed by its own `rtimer`, so
//! its start-up is not counted).

#[path = "../tests/common/singular.rs"]
mod singular;

use contact_lint::algebra::groebner::groebner_basis;
use contact_lint::algebra::reader::{cyclic, katsura, parse_system};
use contact_lint::algebra::Budget;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn singular_ms(
    sys: &contact_lint::algebra::reader::System,
    characteristic: &str,
    runs: usize,
) -> Option<(f64, f64)> {
    let mut script = String::from("system(\"--ticks-per-sec\", 1000);\n");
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
            .filter_map(|v| v.trim().parse().ok())
            .collect()
    };
    let (s, l) = (grab("STD "), grab("SLIM "));
    (!s.is_empty() && !l.is_empty()).then(|| (median(s), median(l)))
}

fn main() {
    let filter: Option<String> = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    let systems: Vec<(String, String, bool)> = vec![
        ("katsura-6".into(), katsura(6), false),
        ("katsura-7".into(), katsura(7), false),
        ("cyclic-6".into(), cyclic(6), false),
        ("cyclic-7".into(), cyclic(7), false),
        ("katsura-6-Q".into(), katsura(6), true),
        ("katsura-7-Q".into(), katsura(7), true),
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
            size = if over_q {
                groebner_basis(&sys.polys, &sys.order, &Budget::unlimited())
                    .unwrap()
                    .len()
            } else {
                let polys = sys.polys_mod_p(32003).unwrap();
                groebner_basis(&polys, &sys.order, &Budget::unlimited())
                    .unwrap()
                    .len()
            };
            times.push(t.elapsed().as_secs_f64() * 1000.0);
        }
        let engine = median(times);
        let characteristic = if over_q { "0" } else { "32003" };
        let sing = if have_singular {
            singular_ms(&sys, characteristic, 3)
        } else {
            None
        };
        match sing {
            Some((s, l)) => println!(
                "BENCH {name} engine_ms={engine:.1} singular_std_ms={s:.0} singular_slimgb_ms={l:.0} (basis size {size})"
            ),
            None => println!("BENCH {name} engine_ms={engine:.1} singular_std_ms=NA singular_slimgb_ms=NA (basis size {size})"),
        }
    }
}
