//! `contact-lint report --studies` (issue 20): the roles table of each
//! file in the Markdown (exact, snapshot) and in the HTML (a plain table,
//! no script), the same splits and verdicts as `study roles`.

use contact_lint::analysis::Options;
use contact_lint::diagnostics::{collect, Config};
use contact_lint::report::{self, Format};
use contact_lint::study::{roles, Runner};
use std::path::Path;
use std::process::Command;

const LEDGE: &str = "tests/data/study/ledge_or_wall.contact";

fn text(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// ledge_or_wall (derivation in its header): with the file's split (inputs
/// x, y; output z) the pair is indistinguishable; inputs x, z and output y
/// separate it; one input and two outputs are not admissible.
#[test]
fn the_markdown_report_with_studies_has_the_roles_table() {
    let options = Options::default();
    let c = collect(&text(LEDGE), &Config::default(), &options);
    let mut data = report::build(&[("ledge_or_wall.contact", &c, None)], options.seed);
    data.files[0].roles = Some(report::roles::section(&c, &options));
    let md = report::render(&data, Format::Markdown);
    let table = &md[md
        .find("#### Roles of the sensors")
        .expect("the roles section")..];
    // The rows are the study's splits, in its order.
    let quiet = |_: usize, _: usize| {};
    let study = roles(&c.parse.file, &Runner::new(&options, &quiet)).unwrap();
    let rows: Vec<&str> = table
        .lines()
        .filter(|l| l.starts_with("| "))
        .skip(1)
        .collect();
    assert_eq!(rows.len(), study.splits.len(), "{table}");
    for (row, split) in rows.iter().zip(&study.splits) {
        assert!(
            row.starts_with(&format!(
                "| {} | {} |",
                split.inputs.join(", "),
                split.outputs.join(", ")
            )),
            "{row}"
        );
        assert_eq!(row.contains("**own**"), split.own, "{row}");
    }
    let own = rows.iter().find(|r| r.contains("**own**")).unwrap();
    assert!(own.ends_with("| indistinguishable |"), "{own}");
    let separating = rows.iter().find(|r| r.starts_with("| x, z | y |")).unwrap();
    assert!(separating.ends_with("| distinguishable |"), "{separating}");
    insta::assert_snapshot!("ledge_roles_md", table);
}

#[test]
fn the_report_command_takes_studies_in_html_and_md() {
    let bin = env!("CARGO_BIN_EXE_contact-lint");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(LEDGE);
    let run = |args: &[&str]| Command::new(bin).args(args).output().unwrap();
    let f = file.to_str().unwrap();
    let o = run(&["report", f, "--studies"]);
    let html = String::from_utf8_lossy(&o.stdout);
    assert!(html.contains("<table class=\"roles\">"), "{html}");
    assert_eq!(html.matches("<tr class=\"split\"").count(), 6);
    assert_eq!(html.matches("data-own=\"true\"").count(), 1);
    assert!(!html.contains("<script"));
    // Without the flag, no study is run or shown.
    let o = run(&["report", f, "--format", "md"]);
    assert!(!String::from_utf8_lossy(&o.stdout).contains("Roles of the sensors"));
    let o = run(&["report", f, "--format", "md", "--studies"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("#### Roles of the sensors"));
}
