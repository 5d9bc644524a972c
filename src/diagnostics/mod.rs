//! Diagnostics: the one `Diagnostic` type, the rule catalogue, severity
//! configuration and suppressions, and the renderers (miette, JSON, SARIF,
//! GitHub). The LSP conversion lives in `lsp/`.
// TODO(issue 2)
