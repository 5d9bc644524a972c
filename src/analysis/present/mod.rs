//! Stage 5, the presentation of verdicts to other tools: the export of a
//! state's ideal as a Singular or Macaulay2 script.

pub mod export;
pub mod note_text;
pub mod pair_report;
pub mod state_report;
