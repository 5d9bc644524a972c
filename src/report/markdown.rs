//! `--format md`: the report for a pull-request comment: the groups an
//! estimator cannot separate, the matrix as a table (small files), each
//! state's class and parameters, the pairs with their evidence.

use super::data::{count, CellVerdict, FileData, Report};
use super::escape::markdown as md;
use super::roles::RolesSection;
use super::svg::{class_style, verdict_style};
use std::fmt::Write;

/// Above this many states the matrix table is too wide for a comment; the
/// pairs list still gives every verdict that is not `distinguishable`.
const TABLE_STATES: usize = 12;

pub fn render(report: &Report) -> String {
    let mut out = String::from("## contact-lint report\n\n");
    let _ = writeln!(out, "Seed of the generic points: `{}`.\n", report.seed);
    for file in &report.files {
        file_md(file, &mut out);
    }
    out
}

fn file_md(file: &FileData, out: &mut String) {
    let _ = writeln!(out, "### `{}`\n", file.path.replace('`', "'"));
    if !file.analyzed {
        out.push_str("Not analysed: fix the errors below first.\n\n");
    }
    let pairs = file.cells.iter().filter(|c| c.row < c.col).count();
    let distinguishable = file
        .cells
        .iter()
        .filter(|c| c.row < c.col && c.verdict == CellVerdict::Distinguishable)
        .count();
    let _ = writeln!(
        out,
        "{} states, {distinguishable} of {pairs} pairs distinguishable.\n",
        file.states.len()
    );
    for class in &file.classes {
        let names: Vec<String> = class
            .iter()
            .map(|&i| format!("`{}`", file.states[i].name.replace('`', "'")))
            .collect();
        let _ = writeln!(
            out,
            "- **Indistinguishable:** {} (no estimator can separate them)",
            names.join(", ")
        );
    }
    if !file.classes.is_empty() {
        out.push('\n');
    }
    if file.states.len() >= 2 && file.states.len() <= TABLE_STATES {
        matrix_table(file, out);
    }
    if !file.states.is_empty() {
        out.push_str("| state | class | solutions | parameters |\n|---|---|---|---|\n");
        for s in &file.states {
            let params: Vec<String> = s
                .params
                .iter()
                .map(|p| {
                    let images = if p.images.is_empty() {
                        String::new()
                    } else {
                        format!(" → {}", p.images.join(" | "))
                    };
                    format!(
                        "{}: {} ({}){}",
                        md(&p.name),
                        p.identifiability.as_str(),
                        count(p.values, "value"),
                        md(&images)
                    )
                })
                .collect();
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} |",
                md(&s.name),
                s.identifiability.as_str(),
                md(&s
                    .parts
                    .clone()
                    .unwrap_or_else(|| count(s.solutions, "solution"))),
                params.join("; ")
            );
        }
        out.push('\n');
    }
    explanations_md(file, out);
    let shown: Vec<_> = file
        .cells
        .iter()
        .filter(|c| c.row < c.col && c.verdict != CellVerdict::Distinguishable)
        .collect();
    if !shown.is_empty() {
        out.push_str("Pairs the sensors cannot separate, or not surely:\n\n");
        for c in shown {
            let (a, b) = (&file.states[c.row].name, &file.states[c.col].name);
            let verdict = match c.verdict {
                CellVerdict::Special => format!("nested ({a} special, {b} general)"),
                CellVerdict::General => format!("nested ({b} special, {a} general)"),
                v => v.as_str().to_string(),
            };
            let witness = c
                .witness
                .as_ref()
                .map(|w| format!(": {}", md(w)))
                .unwrap_or_default();
            let _ = writeln!(out, "- {} / {}: {}{witness}", md(a), md(b), md(&verdict));
        }
        out.push('\n');
    }
    let separated: Vec<_> = file
        .cells
        .iter()
        .filter(|c| c.row < c.col && c.verdict == CellVerdict::Distinguishable)
        .collect();
    if !separated.is_empty() {
        let _ = writeln!(
            out,
            "<details><summary>{} distinguishable pairs and their witnesses</summary>\n",
            separated.len()
        );
        for c in separated {
            let witness = c.witness.as_deref().unwrap_or("(none given)");
            let equation = c
                .witness_equation
                .as_ref()
                .map(|e| {
                    format!(
                        ", that is `{} = {}`",
                        e.lhs.replace('`', "'"),
                        e.rhs.replace('`', "'")
                    )
                })
                .unwrap_or_default();
            let line = match &c.explanation {
                Some(e) if e.fixed.is_some() => {
                    super::explain::markdown(&super::explain::pair_line(e))
                }
                _ => format!("{}{equation}", md(witness)),
            };
            let _ = writeln!(
                out,
                "- {} / {}: {line}",
                md(&file.states[c.row].name),
                md(&file.states[c.col].name),
            );
        }
        out.push_str("\n</details>\n\n");
    }
    if !file.diagnostics.is_empty() {
        let _ = writeln!(
            out,
            "<details><summary>{} diagnostics</summary>\n",
            file.diagnostics.len()
        );
        for d in &file.diagnostics {
            let _ = writeln!(
                out,
                "- {}:{}: {} `{}`: {}",
                md(&file.path),
                d.line,
                d.severity.as_str(),
                d.rule,
                md(&d.message)
            );
        }
        out.push_str("\n</details>\n\n");
    }
    if let Some(section) = &file.roles {
        roles_md(section, out);
    }
}

/// Each state's derivation of its parameters, a numbered list per state.
fn explanations_md(file: &FileData, out: &mut String) {
    for s in &file.states {
        let Some(e) = &s.explanation else {
            continue;
        };
        let counts: Vec<(String, Option<u64>)> = s
            .params
            .iter()
            .map(|p| (p.name.clone(), p.values))
            .collect();
        let _ = writeln!(
            out,
            "How the parameters of {} are determined:\n",
            md(&s.name)
        );
        for (i, line) in super::explain::state_lines(e, &counts, file.outputs.len())
            .iter()
            .enumerate()
        {
            let _ = writeln!(out, "{}. {}", i + 1, super::explain::markdown(line));
        }
        out.push('\n');
    }
}

fn matrix_table(file: &FileData, out: &mut String) {
    out.push_str("| |");
    for s in &file.states {
        let _ = write!(out, " {} |", md(&s.name));
    }
    out.push_str("\n|---|");
    for _ in &file.states {
        out.push_str(":-:|");
    }
    out.push('\n');
    for (i, s) in file.states.iter().enumerate() {
        let _ = write!(out, "| **{}** |", md(&s.name));
        for j in 0..file.states.len() {
            let glyph = if i == j {
                class_style(s.identifiability).0
            } else {
                file.cell(i, j).map_or("", |c| verdict_style(c.verdict).1)
            };
            let _ = write!(out, " {glyph} |");
        }
        out.push('\n');
    }
    out.push_str(
        "\n≠ distinguishable, ≡ indistinguishable, → nested (row special, column general), ← nested (row general), ? inconclusive; diagonal: G global, L local, U unidentifiable.\n\n",
    );
}

/// The roles table (`--studies`): one row per split, best first.
fn roles_md(section: &RolesSection, out: &mut String) {
    out.push_str("#### Roles of the sensors\n\n");
    let t = match section {
        Ok(t) => t,
        Err(why) => {
            let _ = writeln!(out, "No roles study: {}.\n", md(why));
            return;
        }
    };
    let _ = writeln!(
        out,
        "Every split of the sensors {} into inputs and outputs (`contact-lint study roles`); \
         **own**: the file's split, **ideal**: every state global and every pair distinguishable.\n",
        md(&t.sensors.join(", "))
    );
    let mut head = vec!["inputs".to_string(), "outputs".to_string(), String::new()];
    head.extend(t.columns.iter().map(|c| md(c)));
    let _ = writeln!(out, "| {} |", head.join(" | "));
    let _ = writeln!(out, "|{}", "---|".repeat(head.len()));
    for r in &t.rows {
        let mark = match (r.own, r.ideal) {
            (true, true) => "**own**, **ideal**",
            (true, false) => "**own**",
            (false, true) => "**ideal**",
            (false, false) => "",
        };
        let mut row = vec![
            md(&r.inputs.join(", ")),
            md(&r.outputs.join(", ")),
            mark.to_string(),
        ];
        match &r.cells {
            Ok(cells) => row.extend(cells.iter().map(|c| md(c))),
            Err(why) => {
                row.push(md(why));
                row.extend((1..t.columns.len()).map(|_| String::new()));
            }
        }
        let _ = writeln!(out, "| {} |", row.join(" | "));
    }
    out.push('\n');
}
