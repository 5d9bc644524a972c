//! One file per request: each turns a request on a document's `View` into
//! its LSP answer. The server (`server.rs`) finds the view and calls them.

pub mod code_action;
pub mod completion;
pub mod definition;
pub mod document_symbol;
pub mod formatting;
pub mod hover;
pub mod inlay_hint;
pub mod prepare_rename;
pub mod references;
pub mod rename;
pub mod semantic_tokens;
pub mod show_report;
