//! The report as one self-contained HTML page: inline CSS and SVG, MathML
//! formulas, no script and no request leaving the page. Per file: the
//! groups of indistinguishable states, the matrix (each cell a link to its
//! evidence), the evidence of each pair, a card per state.

use super::data::{count, Cell, CellVerdict, FileData, Report, StateCard};
use super::escape::xml;
use super::mathml::{formula, formula_or_code};
use super::roles::RolesSection;
use super::svg::{matrix_element, Target};
use crate::analysis::TaylorCoefficient;
use std::fmt::Write;

const STYLE: &str = "
body{font-family:system-ui,sans-serif;margin:0 auto;max-width:1200px;padding:1rem 1.5rem;color:#1f2328;line-height:1.45}
h1{font-size:1.6rem;margin:.2rem 0}h2{font-size:1.3rem;border-bottom:2px solid #d0d7de;padding-bottom:.2rem;margin-top:2.2rem}
h3{font-size:1.05rem;margin:1.2rem 0 .4rem}
.meta,.src{color:#57606a;font-size:.9rem}
code{font-family:ui-monospace,monospace;font-size:.88em;background:#f6f8fa;padding:0 .2em;border-radius:3px;overflow-wrap:anywhere}
.classes li{margin:.2rem 0}.group{background:#fde2e2;border-radius:4px;padding:.05rem .4rem}
figure.matrix-figure{margin:.5rem 0;overflow-x:auto}
.pairs li{margin:.3rem 0}.pairs li:target,.card:target{outline:3px solid #0969da;outline-offset:2px}
.verdict{font-weight:600;border-radius:4px;padding:0 .35rem}
.v-distinguishable .verdict{background:#9ed79b}.v-indistinguishable .verdict{background:#f2a3a3}
.v-nested .verdict{background:#ffd978}.v-inconclusive .verdict,.v-missing .verdict{background:#d0d0d0}
.cards{display:flex;flex-wrap:wrap;gap:1rem}
.card{flex:1 1 520px;min-width:0;border:1px solid #d0d7de;border-radius:8px;padding:.3rem 1rem .8rem;background:#fff}
.card,.pairs li,.diagnostics{content-visibility:auto;contain-intrinsic-size:auto 40em}
.pairs li,.diagnostics{contain-intrinsic-size:auto 1.6em}
.card h3 a{color:inherit;text-decoration:none}
.badge{font-size:.8rem;border-radius:10px;padding:.05rem .5rem;margin-left:.4rem;vertical-align:middle;color:#fff}
.c-global{background:#1b5e20}.c-local{background:#8a5a00}.c-unidentifiable{background:#b71c1c}.c-inconsistent{background:#4a148c}.c-inconclusive{background:#424242}
table{border-collapse:collapse;margin:.3rem 0;font-size:.92rem}th,td{border:1px solid #d0d7de;padding:.15rem .45rem;text-align:left;vertical-align:top}
th{background:#f6f8fa}tr.decisive td:first-child{border-left:4px solid #0969da}
.taylor{display:block;overflow-x:auto;max-width:100%}
math{font-size:1.08em}
details summary{cursor:pointer;color:#57606a}
.notes li{font-size:.9rem}
";

pub fn render(report: &Report) -> String {
    let mut out = String::new();
    out.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
    // No request may leave the page: forbid every fetch but inline styles.
    out.push_str("<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; img-src data:\">\n");
    out.push_str("<title>contact-lint report</title>\n<style>");
    out.push_str(STYLE);
    out.push_str("</style>\n</head>\n<body>\n<header>\n<h1>contact-lint report</h1>\n");
    let _ = writeln!(
        out,
        "<p class=\"meta\">contact-lint {}; generic points drawn with seed <code id=\"seed\">{}</code>; every verdict below is the one of <code>contact-lint analyze --format json</code>.</p>",
        env!("CARGO_PKG_VERSION"),
        report.seed
    );
    if report.files.len() > 1 {
        out.push_str("<nav><ul>");
        for (f, file) in report.files.iter().enumerate() {
            let _ = write!(out, "<li><a href=\"#f{f}\">{}</a></li>", xml(&file.path));
        }
        out.push_str("</ul></nav>\n");
    }
    out.push_str("</header>\n<main>\n");
    for (f, file) in report.files.iter().enumerate() {
        file_section(f, file, &mut out);
    }
    out.push_str("</main>\n</body>\n</html>\n");
    out
}

fn file_section(f: usize, file: &FileData, out: &mut String) {
    let prefix = format!("f{f}");
    let _ = writeln!(
        out,
        "<section class=\"file\" id=\"{prefix}\" data-path=\"{}\" data-states=\"{}\">\n<h2>{}</h2>",
        xml(&file.path),
        file.states.len(),
        xml(&file.path)
    );
    let _ = write!(
        out,
        "<p class=\"meta\">inputs <code>{}</code>, outputs <code>{}</code>; {} states",
        xml(&file.inputs.join(", ")),
        xml(&file.outputs.join(", ")),
        file.states.len()
    );
    if let Some(t) = file.elapsed {
        let _ = write!(
            out,
            "; analysed in <span class=\"elapsed\">{} ms</span>",
            t.as_millis()
        );
    }
    out.push_str("</p>\n");
    if !file.analyzed {
        out.push_str("<p><strong>Not analysed:</strong> fix the errors listed below first.</p>\n");
    }
    if !file.skipped.is_empty() {
        let _ = writeln!(
            out,
            "<p>Left out because of errors in them: {}.</p>",
            xml(&file.skipped.join(", "))
        );
    }
    if file.states.len() > 1 {
        classes(file, &prefix, out);
    }
    if !file.states.is_empty() {
        out.push_str("<h3>Distinguishability matrix</h3>\n<figure class=\"matrix-figure\">");
        out.push_str(&matrix_element(
            file,
            Target {
                anchors: Some(&prefix),
            },
        ));
        out.push_str("<figcaption class=\"meta\">Row state against column state; each cell links to its evidence below.</figcaption></figure>\n");
    }
    if file.cells.iter().any(|c| c.row < c.col) {
        out.push_str("<section class=\"pairs\">\n<h3>Evidence of each pair</h3>\n<ol>\n");
        for c in file.cells.iter().filter(|c| c.row < c.col) {
            pair_item(file, c, &prefix, out);
        }
        out.push_str("</ol>\n</section>\n");
    }
    if !file.states.is_empty() {
        out.push_str("<h3>States</h3>\n<div class=\"cards\">\n");
        for (i, s) in file.states.iter().enumerate() {
            card(file, i, s, &prefix, out);
        }
        out.push_str("</div>\n");
    }
    if let Some(section) = &file.roles {
        roles_html(section, out);
    }
    if !file.diagnostics.is_empty() {
        let _ = writeln!(
            out,
            "<details class=\"diagnostics\"><summary>{} diagnostics</summary><ul>",
            file.diagnostics.len()
        );
        for d in &file.diagnostics {
            let _ = writeln!(
                out,
                "<li><span class=\"src\">{}:{}</span> {} <code>{}</code>: {}</li>",
                xml(&file.path),
                d.line,
                d.severity.as_str(),
                d.rule,
                xml(&d.message)
            );
        }
        out.push_str("</ul></details>\n");
    }
    out.push_str("</section>\n");
}

fn state_link(file: &FileData, i: usize, prefix: &str) -> String {
    format!(
        "<a href=\"#{prefix}-state-{i}\"><code>{}</code></a>",
        xml(&file.states[i].name)
    )
}

fn classes(file: &FileData, prefix: &str, out: &mut String) {
    out.push_str("<section class=\"classes\">\n<h3>Groups an estimator cannot separate</h3>\n");
    if file.classes.is_empty() {
        out.push_str("<p class=\"none\">None: every two states are distinguishable, nested or undecided (see the matrix).</p>\n");
    } else {
        out.push_str("<ul>\n");
        for class in &file.classes {
            let names: Vec<String> = class.iter().map(|&i| state_link(file, i, prefix)).collect();
            let data: Vec<&str> = class
                .iter()
                .map(|&i| file.states[i].name.as_str())
                .collect();
            let _ = writeln!(
                out,
                "<li class=\"group\" data-states=\"{}\">{} — mutually indistinguishable</li>",
                xml(&data.join(" ")),
                names.join(", ")
            );
        }
        out.push_str("</ul>\n");
    }
    out.push_str("</section>\n");
}

fn verified(v: Option<bool>) -> &'static str {
    match v {
        Some(true) => "generic point verified",
        Some(false) => "generic point not verified",
        None => "no generic point checked",
    }
}

fn pair_item(file: &FileData, c: &Cell, prefix: &str, out: &mut String) {
    let (a, b) = (c.row, c.col);
    let verdict = match c.verdict {
        CellVerdict::Special => format!(
            "nested: {} special, {} general",
            xml(&file.states[a].name),
            xml(&file.states[b].name)
        ),
        CellVerdict::General => format!(
            "nested: {} special, {} general",
            xml(&file.states[b].name),
            xml(&file.states[a].name)
        ),
        v => v.as_str().to_string(),
    };
    let _ = write!(
        out,
        "<li class=\"pair v-{}\" id=\"{prefix}-pair-{a}-{b}\" data-verdict=\"{}\" data-states=\"{} {}\">{} / {}: <span class=\"verdict\">{verdict}</span>",
        c.verdict.as_str(),
        c.verdict.as_str(),
        xml(&file.states[a].name),
        xml(&file.states[b].name),
        state_link(file, a, prefix),
        state_link(file, b, prefix),
    );
    if let Some(w) = &c.witness {
        // A coefficient equation as a formula; a sentence as text.
        let w = formula(w).unwrap_or_else(|| xml(w));
        let _ = write!(out, "; witness <span class=\"witness\">{w}</span>");
    }
    let _ = write!(
        out,
        " <span class=\"meta\">({}, {})</span>",
        if c.exact { "exact" } else { "order-limited" },
        verified(c.generic_point_verified)
    );
    let derived = c.explanation.as_ref().filter(|e| {
        matches!(
            e.reason,
            crate::analysis::WitnessReason::Contradiction { .. }
                | crate::analysis::WitnessReason::Forces { .. }
        )
    });
    if let Some(e) = derived {
        let _ = write!(
            out,
            "<div class=\"witness-equation explanation\">{}.</div>",
            pieces_html(&super::explain::pair_line(e))
        );
    } else if let Some(eq) = &c.witness_equation {
        witness_equation(file, eq, out);
    }
    // One closed box per pair: a file of 40 states has 780 of them.
    if !c.notes.is_empty() {
        out.push_str("<details><summary>how it was decided</summary>");
        notes_list(&c.notes, false, out);
        out.push_str("</details>");
    }
    out.push_str("</li>\n");
}

/// The witness written out, as the paper's eq. (21) argues: the
/// coefficient of one state at its generic point against the other's, with
/// the constraints the other's parameters must satisfy too.
fn witness_equation(file: &FileData, eq: &super::witness::WitnessEquation, out: &mut String) {
    let (fixed, unknown) = (&file.states[eq.fixed], &file.states[eq.unknown]);
    let _ = write!(
        out,
        "<div class=\"witness-equation\">that is {}: no real parameters of <code>{}</code> satisfy it at a generic point of <code>{}</code>",
        formula_or_code(&format!("{} = {}", eq.lhs, eq.rhs)),
        xml(&unknown.name),
        xml(&fixed.name)
    );
    if !unknown.param_constraints.is_empty() {
        let h: Vec<String> = unknown
            .param_constraints
            .iter()
            .map(|t| formula_or_code(t))
            .collect();
        let _ = write!(out, " together with its constraints {}", h.join(", "));
    }
    out.push_str(" (the witness search solved this equation and found no real solution).</div>");
}

/// Notes, each in its one-line form where it has one: `expand` puts the
/// whole argument in a closed box under it (the cards), else in the line's
/// tooltip (the pairs: a box per note of 780 pairs doubles the page's load).
fn notes_list(notes: &[super::data::NoteLine], expand: bool, out: &mut String) {
    if notes.is_empty() {
        return;
    }
    out.push_str("<ul class=\"notes\">");
    for n in notes {
        match &n.brief {
            Some(b) if expand => {
                let _ = write!(
                    out,
                    "<li><details><summary>{}</summary>{}</details></li>",
                    xml(b),
                    xml(&n.text)
                );
            }
            Some(b) => {
                let _ = write!(out, "<li title=\"{}\">{}</li>", xml(&n.text), xml(b));
            }
            None => {
                let _ = write!(out, "<li>{}</li>", xml(&n.text));
            }
        }
    }
    out.push_str("</ul>");
}

fn card(file: &FileData, i: usize, s: &StateCard, prefix: &str, out: &mut String) {
    let class = s.identifiability.as_str();
    let _ = writeln!(
        out,
        "<article class=\"card\" id=\"{prefix}-state-{i}\" data-state=\"{}\" data-class=\"{class}\">",
        xml(&s.name)
    );
    let _ = writeln!(
        out,
        "<h3><a href=\"#{prefix}-state-{i}\">{}</a><span class=\"badge c-{class}\">{class}</span></h3>",
        xml(&s.name)
    );
    if let Some(doc) = &s.doc {
        let _ = writeln!(out, "<p class=\"doc\">{}</p>", xml(doc));
    }
    let _ = write!(out, "<p>");
    if let Some(line) = s.line {
        let _ = write!(
            out,
            "<span class=\"src\">{}:{line}</span> · ",
            xml(&file.path)
        );
    }
    let _ = writeln!(
        out,
        "{}; {}; {}</p>",
        xml(&s
            .parts
            .clone()
            .unwrap_or_else(|| count(s.solutions, "solution"))),
        if s.exact {
            "exact"
        } else if s.order_limited() {
            "order-limited"
        } else {
            "undecided"
        },
        verified(s.generic_point_verified)
    );
    if let Some(e) = &s.internal_error {
        let _ = writeln!(out, "<p><strong>internal error:</strong> {}</p>", xml(e));
    }
    params_table(file, s, out);
    explanation(file, s, out);
    if !s.param_constraints.is_empty() {
        out.push_str("<h4>Constraints on the parameters (H)</h4><ul>");
        for t in &s.param_constraints {
            let _ = write!(out, "<li>{}</li>", formula_or_code(t));
        }
        out.push_str("</ul>\n");
    }
    list("Outputs unchanged along", &s.symmetries, out);
    list("Identifiable combinations", &s.combinations, out);
    list("Other solutions", &s.solution_maps, out);
    if let Some((lines, fixes)) = &s.suggestion {
        let _ = writeln!(
            out,
            "<p class=\"fix\"><strong>Verified fix:</strong> add <code>{}</code>, which makes {} global.</p>",
            xml(&lines.join("; ")),
            xml(&fixes.join(", "))
        );
    }
    if !s.forms.is_empty() {
        out.push_str("<h4>Input-output form</h4><ul class=\"forms\">");
        for f in &s.forms {
            let _ = write!(
                out,
                "<li>{}{}</li>",
                formula_or_code(&f.text),
                if f.explicit { "" } else { " (implicit)" }
            );
        }
        out.push_str("</ul>\n");
    }
    taylor(s, out);
    if !s.notes.is_empty() {
        out.push_str("<h4>Generic points and verification</h4>");
        notes_list(&s.notes, true, out);
    }
    out.push_str("</article>\n");
}

/// An explanation's pieces: text escaped, formulas as MathML where they
/// parse.
fn pieces_html(pieces: &[super::explain::Piece]) -> String {
    pieces
        .iter()
        .map(|p| match p {
            super::explain::Piece::Text(t) => xml(t),
            super::explain::Piece::Code(c) => formula_or_code(c),
        })
        .collect()
}

/// How the decisive coefficients determine the parameters, step by step.
fn explanation(file: &FileData, s: &StateCard, out: &mut String) {
    let Some(e) = &s.explanation else {
        return;
    };
    let counts: Vec<(String, Option<u64>)> = s
        .params
        .iter()
        .map(|p| (p.name.clone(), p.values))
        .collect();
    out.push_str("<h4>How the parameters are determined</h4><ol class=\"explanation\">");
    for line in super::explain::state_lines(e, &counts, file.outputs.len()) {
        let _ = write!(out, "<li>{}</li>", pieces_html(&line));
    }
    out.push_str("</ol>\n");
}

fn params_table(file: &FileData, s: &StateCard, out: &mut String) {
    if s.params.is_empty() {
        return;
    }
    out.push_str("<table class=\"params\"><thead><tr><th>parameter</th><th>class</th><th>values</th><th>other values</th><th>declared</th></tr></thead><tbody>");
    let file_name = file.path.rsplit(['/', '\\']).next().unwrap_or(&file.path);
    for p in &s.params {
        let images: Vec<String> = p.images.iter().map(|t| formula_or_code(t)).collect();
        // The solutions that move it, on hover (all are listed below).
        let _ = write!(
            out,
            "<tr data-param=\"{}\" title=\"{}\"><td>{}</td><td><span class=\"badge c-{c}\">{c}</span></td><td>{}</td><td>{}</td><td class=\"src\">{}</td></tr>",
            xml(&p.name),
            xml(&p.maps.join("; ")),
            formula_or_code(&p.name),
            xml(&count(p.values, "value")),
            images.join(", "),
            p.line.map(|l| format!("{}:{l}", xml(file_name))).unwrap_or_default(),
            c = p.identifiability.as_str(),
        );
    }
    out.push_str("</tbody></table>\n");
}

fn list(title: &str, items: &[String], out: &mut String) {
    if items.is_empty() {
        return;
    }
    let _ = write!(out, "<h4>{title}</h4><ul>");
    for t in items {
        let _ = write!(out, "<li><code>{}</code></li>", xml(t));
    }
    out.push_str("</ul>\n");
}

/// The paper's name of a coefficient: `a_nk` with α = (n−k, k) for two
/// inputs, `a_n` for one; otherwise the multi-index.
fn coefficient_name(c: &TaylorCoefficient) -> String {
    match c.index.as_slice() {
        [n] => format!("a<sub>{n}</sub>"),
        [i, k] => format!("a<sub>{}{k}</sub>", i + k),
        index => {
            let parts: Vec<String> = index.iter().map(u32::to_string).collect();
            format!("[{}]", parts.join(","))
        }
    }
}

fn taylor(s: &StateCard, out: &mut String) {
    let t = &s.taylor;
    if t.coefficients.is_empty() {
        return;
    }
    let _ = writeln!(
        out,
        "<h4>Taylor coefficients</h4><p class=\"meta\">∂<sup>|α|</sup>y/∂u<sup>α</sup> at the expansion point, inputs ({}); minimum order {} (the paper's eq. 11, 14), order used {}; the rows marked at the left are decisive: their equations alone, with H, give the verdict's solutions.</p>",
        xml(&t.inputs.join(", ")),
        t.min_order,
        t.order_used
    );
    out.push_str("<table class=\"taylor\"><thead><tr><th>output</th><th>α</th><th>name</th><th>value</th></tr></thead><tbody>");
    for c in &t.coefficients {
        let index: Vec<String> = c.index.iter().map(u32::to_string).collect();
        let _ = write!(
            out,
            "<tr{}><td>{}</td><td>({})</td><td>{}</td><td>{}</td></tr>",
            if c.decisive {
                " class=\"decisive\""
            } else {
                ""
            },
            xml(&c.output),
            index.join(","),
            if t.outputs.len() == 1 {
                coefficient_name(c)
            } else {
                String::new()
            },
            formula_or_code(&c.value)
        );
    }
    out.push_str("</tbody></table>\n");
}

impl StateCard {
    fn order_limited(&self) -> bool {
        !self.exact && self.identifiability != crate::analysis::Identifiability::Inconclusive
    }
}

/// The roles table (`--studies`): a plain table, one row per split, best
/// first; `tr.split[data-own][data-ideal]` for scripts.
fn roles_html(section: &RolesSection, out: &mut String) {
    out.push_str("<section class=\"roles\">\n<h3>Roles of the sensors</h3>\n");
    let t = match section {
        Ok(t) => t,
        Err(why) => {
            let _ = writeln!(out, "<p>No roles study: {}.</p>\n</section>", xml(why));
            return;
        }
    };
    let _ = writeln!(
        out,
        "<p class=\"meta\">Every split of the sensors <code>{}</code> into inputs and outputs (<code>contact-lint study roles</code>); <strong>own</strong>: the file&#39;s split, <strong>ideal</strong>: every state global and every pair distinguishable.</p>",
        xml(&t.sensors.join(", "))
    );
    out.push_str("<table class=\"roles\">\n<thead><tr><th>inputs</th><th>outputs</th><th></th>");
    for c in &t.columns {
        let _ = write!(out, "<th>{}</th>", xml(c));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for r in &t.rows {
        let mark = match (r.own, r.ideal) {
            (true, true) => "own, ideal",
            (true, false) => "own",
            (false, true) => "ideal",
            (false, false) => "",
        };
        let _ = write!(
            out,
            "<tr class=\"split\" data-own=\"{}\" data-ideal=\"{}\"><td><code>{}</code></td><td><code>{}</code></td><td>{mark}</td>",
            r.own,
            r.ideal,
            xml(&r.inputs.join(", ")),
            xml(&r.outputs.join(", "))
        );
        match &r.cells {
            Ok(cells) => {
                for c in cells {
                    let _ = write!(out, "<td>{}</td>", xml(c));
                }
            }
            Err(why) => {
                let _ = write!(
                    out,
                    "<td colspan=\"{}\">{}</td>",
                    t.columns.len().max(1),
                    xml(why)
                );
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n</section>\n");
}
