//! The language server (tower-lsp-server on tokio).
// TODO(issue 5)
