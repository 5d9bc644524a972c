//! `contact-lint check`: lint and print in the chosen format.

use super::args::{CheckArgs, CheckFormat};
use super::lint::{lint_for_command, Session};
use super::output::use_color;
use crate::diagnostics::config::Selection;
use crate::diagnostics::render_human::{self, HumanStyle};
use crate::diagnostics::{render_github, render_json, render_sarif, Counts, FileDiagnostics};
use std::collections::BTreeMap;
use std::io::IsTerminal;

pub fn run(a: &CheckArgs) -> i32 {
    let mut session = lint_for_command(
        &a.paths,
        a.stdin_filename.as_deref(),
        a.config.as_deref(),
        &a.analysis.options(),
    );
    session.retain_rules(&Selection::new(&a.select, &a.ignore));
    if session.files.is_empty() && session.failures.is_empty() {
        eprintln!("contact-lint: warning: no `.contact` files found");
    }
    let outputs = session.outputs();
    let mut text = match a.format {
        CheckFormat::Human => {
            // A file is no terminal.
            let terminal = a.output_file.is_none() && std::io::stdout().is_terminal();
            let style = terminal_style(use_color(a.color, terminal));
            let (mut out, counts) = reports(&outputs, &style);
            if a.statistics {
                out.push_str(&statistics(&outputs));
            }
            if !a.quiet && !session.files.is_empty() {
                out.push_str(&render_human::summary_line(counts, session.files.len()));
                out.push('\n');
            }
            out
        }
        CheckFormat::Json => render_json::render(&outputs),
        CheckFormat::Sarif => render_sarif::render(
            &outputs,
            &render_sarif::Invocation {
                src_root: std::env::current_dir()
                    .ok()
                    .map(|d| d.to_string_lossy().into_owned()),
                failures: session.failures.clone(),
                successful: session.exit_code() != 2,
            },
        ),
        CheckFormat::Github => render_github::render(&outputs),
    };
    match a.format {
        CheckFormat::Human => {}
        CheckFormat::Github if a.statistics => text.push_str(&statistics(&outputs)),
        // One JSON document on stdout (or in the file): the table goes aside.
        _ if a.statistics => eprint!("{}", statistics(&outputs)),
        _ => {}
    }
    if let Some(path) = &a.output_file {
        if let Err(e) = std::fs::write(path, &text) {
            eprintln!("contact-lint: cannot write {}: {e}", path.display());
            return 2;
        }
    } else {
        super::output::print(&text);
    }
    match session.exit_code() {
        1 if a.exit_zero => 0,
        code => code,
    }
}

/// `   9  local-identifiability`: the diagnostics of each rule, most first
/// (then by name), as `ruff --statistics`.
pub fn statistics(outputs: &[FileDiagnostics]) -> String {
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for d in outputs.iter().flat_map(|f| f.diagnostics) {
        *counts.entry(d.rule.name()).or_default() += 1;
    }
    let mut rows: Vec<(&str, usize)> = counts.into_iter().collect();
    rows.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(b.0)));
    rows.iter()
        .map(|(rule, n)| format!("{n:>4}  {rule}\n"))
        .collect()
}

/// How to draw human output, in colour or not (`output::use_color`).
pub fn terminal_style(color: bool) -> HumanStyle {
    let width = std::env::var("COLUMNS")
        .ok()
        .and_then(|c| c.parse().ok())
        .filter(|w: &usize| *w >= 40)
        .unwrap_or(100);
    HumanStyle {
        color,
        width,
        ..HumanStyle::default()
    }
}

/// Every file's reports, then the summary line.
pub fn human(outputs: &[FileDiagnostics], session: &Session, style: &HumanStyle) -> String {
    let (mut out, counts) = reports(outputs, style);
    // With no file checked, the warning or the read errors on stderr say
    // it all; "0 warnings, 0 errors in 0 files" beside them only confuses.
    if !session.files.is_empty() {
        out.push_str(&render_human::summary_line(counts, session.files.len()));
        out.push('\n');
    }
    out
}

/// Every file's reports and the counts of their severities.
fn reports(outputs: &[FileDiagnostics], style: &HumanStyle) -> (String, Counts) {
    let mut out = String::new();
    let mut counts = Counts::default();
    for f in outputs {
        out.push_str(&render_human::render_file(
            f.path,
            f.text,
            f.diagnostics,
            style,
        ));
        counts.merge(Counts::of(f.diagnostics));
    }
    (out, counts)
}
