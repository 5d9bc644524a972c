//! The contact-network report (`contact-lint report`): the exact Markdown,
//! DOT and SVG of an example, well-formed SVG and HTML-escaped user text,
//! DOT that Graphviz reads, and the page's verdicts equal to the analysis.

use contact_lint::analysis::{Options, PairVerdict};
use contact_lint::diagnostics::{collect, Collected, Config};
use contact_lint::report::{self, Format};
use std::path::Path;
use std::process::Command;

fn example(name: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples")
            .join(name),
    )
    .unwrap()
}

fn collected(text: &str) -> Collected {
    collect(text, &Config::default(), &Options::default())
}

/// The report of one file, without timings (they differ per run).
fn render(name: &str, c: &Collected, format: Format) -> String {
    let data = report::build(&[(name, c, None)], Options::default().seed);
    report::render(&data, format)
}

/// A tool the test needs: present, or the test is skipped with a message,
/// unless `CI_REQUIRE_TOOLS` is set (`.ci/run`), where it must be there.
pub fn tool(name: &str, probe: &[&str]) -> bool {
    if Command::new(name).args(probe).output().is_ok() {
        return true;
    }
    assert!(
        std::env::var_os("CI_REQUIRE_TOOLS").is_none(),
        "{name} is required (CI_REQUIRE_TOOLS is set) but not found"
    );
    eprintln!("skipped: {name} not found");
    false
}

#[test]
fn markdown_dot_and_svg_of_the_wrist_example() {
    // Four states with every kind of pair: indistinguishable, nested both
    // ways, distinguishable.
    let c = collected(&example("compliant_wrist.contact"));
    let name = "examples/compliant_wrist.contact";
    insta::assert_snapshot!("wrist_md", render(name, &c, Format::Markdown));
    insta::assert_snapshot!("wrist_dot", render(name, &c, Format::Dot));
    insta::assert_snapshot!("wrist_svg", render(name, &c, Format::Svg));
}

#[test]
fn every_cell_of_the_matrix_is_the_analysis_verdict() {
    for name in [
        "compliant_wrist.contact",
        "peg_in_hole.contact",
        "hinged_link.contact",
    ] {
        let c = collected(&example(name));
        let data = report::build(&[(name, &c, None)], 1);
        let file = &data.files[0];
        let analysis = c.report.as_ref().unwrap();
        let n = analysis.states.len();
        assert_eq!(file.states.len(), n);
        assert_eq!(file.cells.len(), n * (n - 1), "{name}");
        for p in &analysis.pairs {
            let i = file
                .states
                .iter()
                .position(|s| s.name == p.states[0])
                .unwrap();
            let j = file
                .states
                .iter()
                .position(|s| s.name == p.states[1])
                .unwrap();
            for (r, k) in [(i, j), (j, i)] {
                let cell = file.cell(r, k).unwrap();
                assert_eq!(
                    cell.verdict.as_str(),
                    p.verdict.as_str(),
                    "{name} {:?}",
                    p.states
                );
                assert_eq!(cell.witness, p.witness);
                if let PairVerdict::Nested { special, .. } = &p.verdict {
                    let row_special = &file.states[r].name == special;
                    assert_eq!(
                        cell.verdict == report::data::CellVerdict::Special,
                        row_special
                    );
                }
            }
        }
    }
}

#[test]
fn the_papers_witness_is_written_out_as_its_eq_21() {
    // a21 = b21: vertex_on_edge's coefficient is 0, edge_on_vertex's
    // (q1^2 + q2^2)/(...)^2, which with q1^2 + q2^2 = 1 cannot vanish.
    let c = collected(&example("peg_in_hole.contact"));
    let data = report::build(&[("peg_in_hole.contact", &c, None)], 1);
    let file = &data.files[0];
    let cell = file.cell(0, 1).unwrap();
    assert_eq!(cell.witness.as_deref(), Some("a21 = b21"));
    let eq = cell.witness_equation.as_ref().expect("the equation");
    assert_eq!((eq.fixed, eq.unknown), (0, 1));
    assert_eq!(eq.lhs, "0");
    assert!(eq.rhs.starts_with("(q1^2 + q2^2)/"), "{}", eq.rhs);
    assert_eq!(file.states[1].param_constraints, ["q1^2 + q2^2 = 1"]);
    let html = report::render(&data, Format::Html);
    // The page derives it: with the constraint, the numerator reduces to 1.
    assert!(html.contains("so the parameters of edge_on_vertex would need"));
    assert!(html.contains("it cannot hold"));
    // A sentence is no coefficient equation.
    let c = collected(&example("compliant_wrist.contact"));
    let data = report::build(&[("w", &c, None)], 1);
    assert!(data.files[0]
        .cells
        .iter()
        .all(|c| c.witness_equation.is_none()));
}

#[test]
fn the_svg_is_well_formed_xml_with_one_cell_per_ordered_pair() {
    for name in [
        "compliant_wrist.contact",
        "peg_in_hole.contact",
        "round_hole.contact",
    ] {
        let c = collected(&example(name));
        let svg = render(name, &c, Format::Svg);
        let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
        let n = c.report.as_ref().unwrap().states.len();
        let cells = doc
            .descendants()
            .filter(|e| e.attribute("class").is_some_and(|c| c.starts_with("cell ")))
            .count();
        assert_eq!(cells, n * (n - 1), "{name}");
        let diagonal = doc
            .descendants()
            .filter(|e| e.attribute("class") == Some("diag"))
            .count();
        assert_eq!(diagonal, n, "{name}");
    }
}

/// A state whose doc string and a file name carry markup: escaped in the
/// page, the SVG still XML, DOT still read by Graphviz.
const MARKUP: &str = "sensor x, y\ninput x\noutput y\n\
state a \"<script>alert('x')</script> & <b>bold</b>\" {\n    param k\n    constraint y = k*x\n}\n\
state θ_b \"ok\" {\n    param k, c\n    constraint y = k*x + c\n}\n";

#[test]
fn user_text_is_escaped_in_every_format() {
    let c = collected(MARKUP);
    let name = "dir/<evil> & \"name\".contact";
    let html = render(name, &c, Format::Html);
    assert!(!html.contains("<script>"), "a doc string made a script");
    assert!(!html.contains("<b>bold"));
    assert!(html
        .contains("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &lt;b&gt;bold&lt;/b&gt;"));
    assert!(html.contains("dir/&lt;evil&gt; &amp; &quot;name&quot;.contact"));
    assert!(html.contains("data-state=\"θ_b\""));
    let svg = render(name, &c, Format::Svg);
    roxmltree::Document::parse(&svg).expect("the SVG is XML");
    // In Markdown the name is a code span, where markup is literal.
    let md = render(name, &c, Format::Markdown);
    assert_eq!(md.matches("<evil>").count(), 1, "{md}");
    assert!(md.contains("### `dir/<evil> & \"name\".contact`"), "{md}");
    if tool("dot", &["-V"]) {
        graphviz(&render(name, &c, Format::Dot));
    }
}

/// Runs `dot -Tsvg` on `text`; its output must be XML too.
fn graphviz(text: &str) -> String {
    use std::io::Write;
    let mut child = Command::new("dot")
        .arg("-Tsvg")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stderr.is_empty(),
        "dot: {stderr}\n{text}"
    );
    let svg = String::from_utf8(out.stdout).unwrap();
    // Graphviz writes a DOCTYPE.
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    roxmltree::Document::parse_with_options(&svg, options).expect("Graphviz's SVG");
    svg
}

#[test]
fn graphviz_reads_the_dot_of_every_example() {
    if !tool("dot", &["-V"]) {
        return;
    }
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "contact"))
        .collect();
    files.sort();
    let collected: Vec<(String, Collected)> = files
        .iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, collected(&std::fs::read_to_string(p).unwrap()))
        })
        .collect();
    let inputs: Vec<_> = collected
        .iter()
        .map(|(n, c)| (n.as_str(), c, None))
        .collect();
    let data = report::build(&inputs, Options::default().seed);
    let svg = graphviz(&report::render(&data, Format::Dot));
    // Every state became a node of Graphviz's drawing.
    let states: usize = data.files.iter().map(|f| f.states.len()).sum();
    let nodes = svg.matches("class=\"node\"").count();
    assert_eq!(nodes, states);
}

#[test]
fn the_report_command_writes_each_format_and_fails_on_a_missing_file() {
    let bin = env!("CARGO_BIN_EXE_contact-lint");
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/peg_in_hole.contact");
    let run = |args: &[&str]| Command::new(bin).args(args).output().unwrap();
    let e = example.to_str().unwrap();
    // Warnings only: exit 0, as `analyze` gives.
    let o = run(&["report", e, "--format", "dot"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("digraph contact_states {"));
    let o = run(&["report", e, "--format", "md"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("a21 = b21"));
    let dir = std::env::temp_dir().join(format!("contact-lint-report-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let page = dir.join("peg.html");
    let o = run(&["report", e, "-o", page.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0));
    assert!(o.stdout.is_empty(), "-o writes nothing to stdout");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    // Nothing to fetch: no `src`, no link out (the SVG's xmlns is a name).
    assert!(
        !html.contains(" src=") && !html.contains("href=\"http"),
        "a URL to fetch"
    );
    let o = run(&["report", "/nonexistent/x.contact"]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["report", e, "--format", "pdf"]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}
