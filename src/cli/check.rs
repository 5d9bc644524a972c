//! `contact-lint check`: lint and print in the chosen format.

use super::args::{CheckArgs, CheckFormat};
use super::lint::{lint, Session};
use crate::diagnostics::render_human::{self, HumanStyle};
use crate::diagnostics::{render_github, render_json, render_sarif, Counts, FileDiagnostics};
use std::io::IsTerminal;

pub fn run(a: &CheckArgs) -> i32 {
    let session = lint(&a.paths, &a.analysis.options());
    for f in &session.failures {
        eprintln!("contact-lint: {f}");
    }
    if session.files.is_empty() && session.failures.is_empty() {
        eprintln!("contact-lint: warning: no `.contact` files found");
    }
    let outputs = session.outputs();
    let text = match a.format {
        CheckFormat::Human => human(&outputs, &session, &terminal_style()),
        CheckFormat::Json => render_json::render(&outputs),
        CheckFormat::Sarif => render_sarif::render(&outputs),
        CheckFormat::Github => render_github::render(&outputs),
    };
    super::output::print(&text);
    session.exit_code()
}

/// Colour only on a terminal, and never with `NO_COLOR` set.
pub fn terminal_style() -> HumanStyle {
    let tty = std::io::stdout().is_terminal();
    let color = tty && std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty());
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
    // With no file checked, the warning or the read errors on stderr say
    // it all; "0 warnings, 0 errors in 0 files" beside them only confuses.
    if !session.files.is_empty() {
        out.push_str(&render_human::summary_line(counts, session.files.len()));
        out.push('\n');
    }
    out
}
