//! Stage 5, the presentation of verdicts: the state and pair reports, the
//! typed explanations of both (`explain_state`, `explain_pair`), the words
//! of the notes, and the export of a state's ideal as a Singular or
//! Macaulay2 script.

pub mod explain_pair;
pub mod explain_state;
pub mod export;
pub mod note_text;
pub mod pair_report;
pub mod state_report;
