//! The paper-style explanations (issue 19): which coefficients decide, how
//! they determine each parameter, why a witness cannot hold; in the
//! report's cards, the hovers, and consistent with the verdicts of every
//! example.

#[path = "lsp/harness.rs"]
mod harness;

use contact_lint::analysis::{Given, Identifiability, PairVerdict, StateReport, WitnessReason};
use contact_lint::diagnostics::{collect, Config};
use contact_lint::report::{self, Format};
use harness::{doc_position, find, Client};
use serde_json::json;
use std::path::Path;

fn example_path(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(name)
}

fn example(name: &str) -> String {
    std::fs::read_to_string(example_path(name)).unwrap()
}

fn options() -> contact_lint::analysis::Options {
    contact_lint::analysis::Options::default()
}

/// The names `a_nk` of the decisive coefficients of a state's table.
fn decisive(s: &StateReport) -> Vec<Vec<u32>> {
    s.taylor
        .coefficients
        .iter()
        .filter(|c| c.decisive)
        .map(|c| c.index.clone())
        .collect()
}

#[test]
fn the_papers_decisive_coefficients_are_those_it_uses() {
    let c = collect(
        &example("peg_in_hole.contact"),
        &Config::default(),
        &options(),
    );
    let r = c.report.as_ref().expect("analysed");
    let [voe, eov] = [&r.states[0], &r.states[1]];
    // Eq. (16): a00, a10, a11, a20 give four independent equations;
    // a21 = a22 = 0 are the same at p and q and decide nothing.
    assert_eq!(voe.taylor.coefficients.len(), 6);
    assert_eq!(
        decisive(voe),
        vec![vec![0, 0], vec![1, 0], vec![0, 1], vec![2, 0]]
    );
    // Eq. (20): b22 = 0 decides nothing; the rest is a strict subset too.
    let d = decisive(eov);
    assert!(d.len() < eov.taylor.coefficients.len(), "{d:?}");
    assert!(!d.contains(&vec![0, 2]), "{d:?}");
}

#[test]
fn the_papers_first_state_is_derived_in_the_papers_order() {
    let c = collect(
        &example("peg_in_hole.contact"),
        &Config::default(),
        &options(),
    );
    let r = c.report.as_ref().expect("analysed");
    let e = r.states[0].explanation.as_ref().expect("an explanation");
    // a_11 = -p1/p2 with p1^2 + p2^2 = 1 gives p1, p2 first.
    let first = &e.steps[0];
    assert_eq!(first.determined, vec!["p1", "p2"]);
    assert!(matches!(&first.given[0], Given::Coefficient(c) if c.index == vec![0, 1]));
    assert!(first
        .given
        .iter()
        .any(|g| matches!(g, Given::Constraint(_))));
    assert_eq!(e.step_of("p5"), Some(e.steps.len() - 1));
    assert!(e.undetermined.is_empty());
}

#[test]
fn the_papers_pair_would_need_one_equal_to_zero() {
    let c = collect(
        &example("peg_in_hole.contact"),
        &Config::default(),
        &options(),
    );
    let r = c.report.as_ref().expect("analysed");
    let p = &r.pairs[0];
    assert_eq!(p.verdict, PairVerdict::Distinguishable);
    let e = p.explanation.as_ref().expect("an explanation");
    assert_eq!(Some(&e.witness), p.witness.as_ref());
    match &e.reason {
        WitnessReason::Contradiction {
            state,
            constraints,
            reduced,
            ..
        } => {
            assert_eq!(state, "edge_on_vertex");
            assert_eq!(reduced, "1");
            assert_eq!(constraints.len(), 1, "{constraints:?}");
        }
        other => panic!("not derived: {other:?}"),
    }
}

#[test]
fn the_report_card_explains_the_papers_file() {
    let c = collect(
        &example("peg_in_hole.contact"),
        &Config::default(),
        &options(),
    );
    let data = report::build(
        &[("examples/peg_in_hole.contact", &c, None)],
        options().seed,
    );
    let md = report::render(&data, Format::Markdown);
    let start = md.find("How the parameters of").expect("an explanation");
    let end = md.find("<details>").unwrap_or(md.len());
    let pairs = md
        .find("distinguishable pairs and their witnesses")
        .unwrap();
    let pairs_end = pairs + md[pairs..].find("</details>").unwrap();
    insta::assert_snapshot!(
        "peg_in_hole_explanations_md",
        format!("{}\n{}", &md[start..end], &md[pairs..pairs_end])
    );
    let html = report::render(&data, Format::Html);
    assert!(html.contains("How the parameters are determined"));
}

/// Every example: the explanation names only coefficients of its table
/// (decisive ones), only the state's parameters, fixes every parameter of
/// a finite verdict and leaves free only unidentifiable ones; every
/// distinguishable pair explains its own witness, and no other pair has an
/// explanation.
#[test]
fn explanations_agree_with_the_verdicts_of_every_example() {
    let mut bad = Vec::new();
    let mut explained = 0;
    let mut files: Vec<_> =
        std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("examples"))
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "contact"))
            .collect();
    files.sort();
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let c = collect(&text, &Config::default(), &options());
        let Some(r) = &c.report else { continue };
        let file = path.file_name().unwrap().to_string_lossy().to_string();
        for s in &r.states {
            let Some(e) = &s.explanation else { continue };
            explained += 1;
            let finite = s.solutions.is_some();
            for step in &e.steps {
                for g in &step.given {
                    if let Given::Coefficient(c) = g {
                        let row = s.taylor.coefficients.iter().find(|t| {
                            t.index == c.index && t.output == c.output && t.value == c.value
                        });
                        if !row.is_some_and(|t| t.decisive) {
                            bad.push(format!("{file} {}: {c:?} is no decisive row", s.name));
                        }
                    }
                }
                for p in &step.determined {
                    if !s.params.iter().any(|q| &q.name == p) {
                        bad.push(format!("{file} {}: {p} is no parameter", s.name));
                    }
                }
            }
            if finite && !e.undetermined.is_empty() {
                bad.push(format!(
                    "{file} {}: finite but {:?} free",
                    s.name, e.undetermined
                ));
            }
            for p in &e.undetermined {
                let class = s
                    .params
                    .iter()
                    .find(|q| &q.name == p)
                    .map(|q| q.identifiability);
                if class != Some(Identifiability::Unidentifiable) {
                    bad.push(format!("{file} {}: {p} left free but {class:?}", s.name));
                }
            }
        }
        for p in &r.pairs {
            match (&p.verdict, &p.explanation) {
                (PairVerdict::Distinguishable, Some(e))
                    if Some(&e.witness) == p.witness.as_ref() =>
                {
                    // A derived contradiction is about the other state.
                    if let WitnessReason::Contradiction { state, .. } = &e.reason {
                        if !p.states.contains(state) {
                            bad.push(format!("{file} {:?}: about {state}", p.states));
                        }
                    }
                }
                (PairVerdict::Distinguishable, e) => bad.push(format!(
                    "{file} {:?}: witness {:?}, explanation {e:?}",
                    p.states, p.witness
                )),
                (_, Some(e)) => bad.push(format!(
                    "{file} {:?}: {:?} explained {e:?}",
                    p.states, p.verdict
                )),
                _ => {}
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    assert!(explained >= 2, "only {explained} states explained");
}

async fn paper_hover(needle: &str, offset: u32) -> String {
    let uri = "file:///tmp/explain/peg_in_hole.contact";
    let text = example("peg_in_hole.contact");
    let mut c = Client::new();
    c.initialize_with(json!({}), json!({"analysisEvents": true}))
        .await;
    c.open(uri, 1, &text).await;
    c.analysis_finished(1).await;
    let (line, col) = find(&text, needle, 0);
    let hover = c
        .request("textDocument/hover", doc_position(uri, line, col + offset))
        .await
        .unwrap();
    hover["contents"]["value"]
        .as_str()
        .unwrap_or("")
        .to_string()
}

#[tokio::test]
async fn hover_of_a_parameter_shows_its_derivation() {
    // `param p1, p2` of vertex_on_edge.
    let h = paper_hover("param p1", 6).await;
    insta::assert_snapshot!("peg_in_hole_hover_p1", h);
}

#[tokio::test]
async fn hover_of_a_state_explains_its_pairs() {
    let h = paper_hover("state edge_on_vertex", 6).await;
    insta::assert_snapshot!("peg_in_hole_hover_pair", h);
}

#[tokio::test]
async fn hover_of_the_output_marks_only_the_decisive_coefficients() {
    // `output ry`: the Taylor tables of both states, a21 = a22 = 0 and
    // b21, b22 unmarked.
    let h = paper_hover("output ry", 7).await;
    insta::assert_snapshot!("peg_in_hole_hover_output", h);
}
