//! The command line: check, analyze, explain, export, lsp.
// TODO(issue 2)

/// Runs the CLI with the process arguments; returns the exit code.
pub fn main() -> i32 {
    0
}
