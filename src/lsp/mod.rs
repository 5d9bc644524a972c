//! The language server (tower-lsp-server on tokio).
// TODO(issue 5): being written.

/// Serves LSP on stdin/stdout until the client exits; returns the exit code.
pub fn serve_stdio() -> i32 {
    eprintln!("contact-lint lsp: not implemented yet");
    2
}
