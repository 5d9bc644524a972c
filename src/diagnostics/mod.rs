//! Diagnostics: the one `Diagnostic` type, the rule catalogue, severity
//! configuration and suppressions, and the renderers (miette, JSON, SARIF,
//! GitHub). The LSP conversion lives in `lsp/`.

pub mod config;
pub mod diagnostic;
pub mod render_github;
pub mod render_human;
pub mod render_json;
pub mod render_sarif;
pub mod rules;
pub mod suppress;
