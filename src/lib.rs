//! contact-lint: a linter and language server for `.contact` models of
//! robot contact states, deciding identifiability and distinguishability
//! exactly (Taylor-series method with Gröbner bases).
//!
//! Layers, each depending only on those listed before it:
//! `syntax` (text -> tree) and `algebra` (exact polynomials, Gröbner bases;
//! depends on nothing) -> `model` (names, checks, lowering to polynomials)
//! -> `analysis` (verdicts) -> `study` (verdicts of changed models)
//! -> `diagnostics` (one Diagnostic type and its renderers) -> `report`
//! (the contact-network report) -> `lsp` -> `cli`.

pub mod algebra;
pub mod analysis;
pub mod cli;
pub mod diagnostics;
pub mod lsp;
pub mod model;
pub mod report;
pub mod study;
pub mod syntax;
