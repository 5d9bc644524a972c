//! `--format dot`: the states as nodes (with their class), the pairs the
//! sensors cannot separate as edges: indistinguishable ones undirected,
//! nested ones from the special state to the general one. Distinguishable
//! pairs, the usual case, have no edge; inconclusive ones a dashed one.

use super::data::{CellVerdict, Report};
use super::escape::dot;

pub fn render(report: &Report) -> String {
    let mut out = String::from(
        "digraph contact_states {\n  node [shape=box, style=rounded, fontname=\"sans-serif\"];\n  edge [fontname=\"sans-serif\", fontsize=10];\n",
    );
    for (f, file) in report.files.iter().enumerate() {
        out.push_str(&format!(
            "  subgraph cluster_{f} {{\n    label={};\n",
            dot(&file.path)
        ));
        for (i, s) in file.states.iter().enumerate() {
            out.push_str(&format!(
                "    f{f}_s{i} [label={}];\n",
                dot(&format!("{}\n{}", s.name, s.identifiability.as_str()))
            ));
        }
        // Each unordered pair once, from its row-major first cell.
        for c in file.cells.iter().filter(|c| c.row < c.col) {
            let (a, b) = (c.row, c.col);
            let edge = match c.verdict {
                CellVerdict::Distinguishable | CellVerdict::Missing => continue,
                CellVerdict::Indistinguishable => {
                    format!("f{f}_s{a} -> f{f}_s{b} [dir=none, color=\"#c62828\", penwidth=2, label=\"indistinguishable\"]")
                }
                CellVerdict::Special => {
                    format!("f{f}_s{a} -> f{f}_s{b} [color=\"#b07800\", label=\"nested\"]")
                }
                CellVerdict::General => {
                    format!("f{f}_s{b} -> f{f}_s{a} [color=\"#b07800\", label=\"nested\"]")
                }
                CellVerdict::Inconclusive => {
                    format!("f{f}_s{a} -> f{f}_s{b} [dir=none, style=dashed, color=\"#757575\", label=\"inconclusive\"]")
                }
            };
            out.push_str(&format!("    {edge};\n"));
        }
        out.push_str("  }\n");
    }
    out.push_str("}\n");
    out
}
