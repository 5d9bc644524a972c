//! The analysis: input-output forms, Taylor coefficients, identifiability
//! and distinguishability verdicts, and the per-state cache.
//! Depends on `model` and `algebra`; knows nothing of LSP or terminals.

pub mod report;

// The input-output form y = G(p, u) and its Taylor coefficients, with
// their helpers: the trig normal form, small polynomial matrices, and the
// printing of values as `.contact` expressions.
pub mod derivation;
pub mod expr_text;
pub mod io_form;
pub mod poly_matrix;
pub mod taylor;
pub mod trig_form;

// Deciding: generic points, the identity system, the verdicts, the cache
// and the export to other computer algebra systems.
pub mod cache;
pub mod classes;
pub mod distinguish;
pub mod export;
pub mod file;
pub mod generic;
pub mod genericity;
pub mod guard;
pub mod identifiability;
pub mod identity;
pub mod implicit;
pub mod implied;
pub mod maps;
pub mod options;
pub mod point_check;
pub mod proportional;
pub mod quick;
pub mod regions;
pub mod render;
pub mod solved;
pub mod symmetry;
pub mod symmetry_check;
pub mod taylor_table;
pub mod witness;
pub mod zero_dim;

pub use report::*;

pub use cache::analyze_cached;
pub use file::analyze;
pub(crate) use file::analyze_with;
pub use options::{fresh_budget, Options, DEFAULT_FILE_TIMEOUT, DEFAULT_TIMEOUT};
