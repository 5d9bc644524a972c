//! Design studies (issue 20): the file's verdicts under changed sensor
//! roles, held inputs and calibrated parameters. Each changed model is a
//! rewritten syntax tree, lowered by `model` and analysed by `analysis`
//! through one shared cache, so a study adds no verdict logic of its own.
//! Sits above `analysis`, below `diagnostics`; rendering is `cli::study`.

pub mod calibration;
pub mod excitation;
pub mod result;
pub mod rewrite;
pub mod roles;
pub mod run;

pub use calibration::calibration;
pub use excitation::excitation;
pub use result::*;
pub use roles::{roles, StudyError};
pub use run::Runner;
