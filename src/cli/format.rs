//! `contact-lint format`: the language server's formatter
//! (`syntax::format::format`) on files, for CI and pre-commit.

use super::args::FormatArgs;
use super::inputs::{self, Input};
use crate::syntax::{format::format, ColumnUnit, LineIndex};

/// What became of one file.
enum Outcome {
    Unchanged,
    Changed,
    /// Not formatted (unreadable, not UTF-8, syntax errors, not writable);
    /// the message has been printed.
    Failed,
}

pub fn run(a: &FormatArgs) -> i32 {
    let (inputs, failures) = inputs::expand(&a.paths);
    for f in &failures {
        eprintln!("contact-lint: {f}");
    }
    if inputs.is_empty() && failures.is_empty() {
        eprintln!("contact-lint: warning: no `.contact` files found");
    }
    let (mut changed, mut unchanged, mut failed) = (0, 0, !failures.is_empty());
    let mut files_on_disk = false;
    for input in &inputs {
        files_on_disk |= *input != Input::Stdin;
        match format_one(input, a) {
            Outcome::Unchanged => unchanged += 1,
            Outcome::Changed => changed += 1,
            Outcome::Failed => failed = true,
        }
    }
    // As ruff: a summary for files, none when only stdin was formatted
    // (its text on stdout is the whole answer).
    let checking = a.check || a.diff;
    if files_on_disk {
        if checking {
            eprintln!(
                "{} would be reformatted, {} already formatted",
                files(changed),
                files(unchanged)
            );
        } else {
            eprintln!(
                "{} reformatted, {} left unchanged",
                files(changed),
                files(unchanged)
            );
        }
    }
    if failed {
        2
    } else if checking && changed > 0 {
        1
    } else {
        0
    }
}

fn files(n: usize) -> String {
    format!("{n} file{}", if n == 1 { "" } else { "s" })
}

fn format_one(input: &Input, a: &FormatArgs) -> Outcome {
    let name = input.display();
    let bytes = match input.read() {
        Ok(b) => b,
        Err(e) => {
            eprintln!("contact-lint: cannot read {name}: {e}");
            return Outcome::Failed;
        }
    };
    let Ok(text) = String::from_utf8(bytes) else {
        eprintln!("contact-lint: error: cannot format {name}: the file is not UTF-8");
        return Outcome::Failed;
    };
    let Some(formatted) = format(&text) else {
        eprintln!("{}", syntax_error_message(&name, &text));
        return Outcome::Failed;
    };
    let differs = formatted != text;
    if a.diff {
        super::output::print(&super::diff::unified(&name, &text, &formatted));
    } else if a.check {
        if differs {
            super::output::print(&format!("Would reformat: {name}\n"));
        }
    } else if let Input::File(path) = input {
        // Written only when changed, so mtimes (and build tools) stay quiet.
        if differs {
            if let Err(e) = std::fs::write(path, &formatted) {
                eprintln!("contact-lint: cannot write {name}: {e}");
                return Outcome::Failed;
            }
        }
    } else {
        super::output::print(&formatted);
    }
    if differs {
        Outcome::Changed
    } else {
        Outcome::Unchanged
    }
}

/// `error: cannot format a.contact:3:5: expected ...`: the first syntax
/// error and the count of the others (the formatter leaves a broken file
/// alone; `check` shows them all).
fn syntax_error_message(name: &str, text: &str) -> String {
    let errors = crate::syntax::parse(text).errors;
    let Some(first) = errors.first() else {
        return format!("contact-lint: error: cannot format {name}");
    };
    let at = LineIndex::new(text).line_col(text, first.span.start, ColumnUnit::Char);
    let more = match errors.len() {
        1 => String::new(),
        n => format!(
            " (and {} more syntax error{})",
            n - 1,
            if n == 2 { "" } else { "s" }
        ),
    };
    format!(
        "contact-lint: error: cannot format {name}:{}:{}: {}{more}",
        at.line + 1,
        at.col + 1,
        first.message
    )
}
