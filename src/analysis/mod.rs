//! The analysis: input-output forms, Taylor coefficients, identifiability
//! and distinguishability verdicts, and the per-state cache.
//! Depends on `model` and `algebra`; knows nothing of LSP or terminals.

pub mod note;
pub mod report;

// The stages, each depending only on the ones before it (and on the
// leaves: report, options).
pub mod form;
pub mod present;
pub mod system;
pub mod verdict;
pub mod verify;

// Running the stages: per state and pair with panics caught, over a file,
// through the cache.
pub mod cache;
pub mod derive;
pub mod file;
pub mod guard;
pub mod options;
pub mod parallel;
pub mod progress;

pub use report::*;

pub use cache::analyze_cached;
pub use file::analyze;
pub(crate) use file::analyze_with;
pub use options::{fresh_budget, Options, DEFAULT_FILE_TIMEOUT, DEFAULT_TIMEOUT};
