//! The command line: check, analyze, study, report, format, explain, export, lsp,
//! completions.
//!
//! Exit codes: 0 nothing at error severity, 1 error diagnostics, 2 usage,
//! I/O or internal failure.

pub mod analyze;
pub mod args;
pub mod check;
pub mod diff;
pub mod format;
pub mod inputs;
pub mod lint;
pub mod output;
pub mod progress;
pub mod report;
pub mod study;

use crate::diagnostics::rules;
use args::{Cli, Command};
use clap::Parser;

/// Runs the CLI with the process arguments; returns the exit code.
pub fn main() -> i32 {
    run(std::env::args_os().collect())
}

/// Runs the CLI with these arguments (the first is the program name).
pub fn run(args: Vec<std::ffi::OsString>) -> i32 {
    if let Some(meant) = args::mistyped_subcommand(&args) {
        let first = args[1].to_string_lossy();
        eprintln!(
            "contact-lint: `{first}` is neither a command nor a file or directory; did you mean `{meant}`?"
        );
        return 2;
    }
    let cli = match Cli::try_parse_from(args::with_default_command(args)) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    match cli.command {
        Command::Check(a) => check::run(&a),
        Command::Analyze(a) => analyze::run(&a),
        Command::Study(a) => study::run(&a),
        Command::Report(a) => report::run(&a),
        Command::Format(a) => format::run(&a),
        Command::Explain { rule } => explain(&rule),
        Command::Export(a) => export(&a),
        Command::Lsp { .. } => crate::lsp::serve_stdio(),
        Command::Completions { shell } => {
            use clap::CommandFactory;
            let mut out = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "contact-lint", &mut out);
            output::print(&String::from_utf8_lossy(&out));
            0
        }
    }
}

fn explain(name: &str) -> i32 {
    match rules::rule(name) {
        Some(rule) => {
            output::print(&rules::explain(rule));
            0
        }
        None => {
            let mut list = String::new();
            for r in rules::RULES {
                list.push_str(&format!("  {:<26} {}\n", r.rule, r.summary));
            }
            eprint!("contact-lint: unknown rule `{name}`. The rules are:\n{list}");
            2
        }
    }
}

fn export(a: &args::ExportArgs) -> i32 {
    use crate::analysis::present::export::{export, ExportTarget};
    use crate::diagnostics::collect;
    let bytes = match std::fs::read(&a.file) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("contact-lint: cannot read {}: {e}", a.file.display());
            return 2;
        }
    };
    let text = String::from_utf8_lossy(&bytes);
    // One state is exported: the lowering's own size caps bound it.
    let (parse, checked, front) = collect::front_end(&text, &crate::algebra::Budget::unlimited());
    let model = collect::analyzable(&parse, &checked, &front);
    let state = model
        .as_ref()
        .and_then(|m| m.states.iter().find(|s| s.name == a.state));
    let (Some(model), Some(state)) = (model.as_ref(), state) else {
        let declared = parse
            .file
            .items
            .iter()
            .any(|i| matches!(i, crate::syntax::ast::Item::State(s) if s.name.name == a.state));
        if declared {
            eprintln!(
                "contact-lint: state `{}` has errors; run `contact-lint check {}`",
                a.state,
                a.file.display()
            );
        } else {
            eprintln!(
                "contact-lint: no state `{}` in {}",
                a.state,
                a.file.display()
            );
        }
        return 2;
    };
    let target = match a.to {
        args::ExportTo::Singular => ExportTarget::Singular,
        args::ExportTo::Macaulay2 => ExportTarget::Macaulay2,
    };
    match export(model, state, target, &collect::fresh(&a.analysis.options())) {
        Ok(script) => {
            output::print(&script);
            0
        }
        Err(e) => {
            eprintln!("contact-lint: cannot export `{}`: {e}", a.state);
            2
        }
    }
}
