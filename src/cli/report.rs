//! `contact-lint report`: the contact-network report (issue 19) of each
//! input, from the same analysis as `analyze --format json`.

use super::args::{ReportArgs, ReportFormat};
use super::lint::lint_for_command;
use crate::report::{self, Format};

pub fn run(a: &ReportArgs) -> i32 {
    let options = a.analysis.options();
    let session = lint_for_command(
        &a.paths,
        a.stdin_filename.as_deref(),
        a.config.as_deref(),
        &options,
    );
    let files: Vec<_> = session
        .files
        .iter()
        .map(|f| (f.name.as_str(), &f.collected, Some(f.elapsed)))
        .collect();
    let mut data = report::build(&files, options.seed);
    if a.studies {
        for (file, f) in data.files.iter_mut().zip(&session.files) {
            file.roles = Some(report::roles::section(&f.collected, &options));
        }
    }
    let format = match a.format {
        ReportFormat::Html => Format::Html,
        ReportFormat::Svg => Format::Svg,
        ReportFormat::Dot => Format::Dot,
        ReportFormat::Md => Format::Markdown,
    };
    let text = report::render(&data, format);
    match &a.output {
        Some(path) => {
            if let Err(e) = std::fs::write(path, &text) {
                eprintln!("contact-lint: cannot write {}: {e}", path.display());
                return 2;
            }
        }
        None => super::output::print(&text),
    }
    session.exit_code()
}
