//! Diagnostics: the one `Diagnostic` type (defined in `model`, whose checks
//! make the first ones), the rule catalogue, severity
//! configuration and suppressions, the pipeline that produces them, and the
//! renderers (miette, JSON, SARIF, GitHub). The LSP conversion lives in
//! `lsp/`.

pub mod collect;
pub mod config;
pub mod convert;
pub mod json_text;
pub mod position;
pub mod render_github;
pub mod render_human;
pub mod render_json;
pub mod render_sarif;
pub mod rules;
pub mod suppress;

pub use crate::model::diagnostic::{Counts, Diagnostic, Edit, Fix, Label, Rule, Severity};
pub use collect::{collect, collect_bytes, Collected};
pub use config::Config;
pub use position::{FileDiagnostics, Located, Position};
