//! The analysis results known for one version of a document: filled in
//! state by state as the background analysis finishes them.

use crate::analysis::{PairReport, StateReport};
use crate::diagnostics::Edit;
use crate::study::ExcitationStudy;
use std::sync::Arc;
use std::time::Duration;

/// The excitation study of one version, as the hover shows it.
#[derive(Clone, Debug)]
pub struct Excitation {
    /// The study, or why it could not start.
    pub study: Result<ExcitationStudy, String>,
    /// The study's own budget (this long) ran out: the cells it stopped
    /// are inconclusive.
    pub stopped: Option<Duration>,
}

/// A role change that separates the pair `states`, checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RoleFix {
    pub states: [String; 2],
    pub title: String,
    pub edits: Vec<Edit>,
}

/// A design study of this version (`lsp::studies`): started on demand,
/// run in the background, kept with the version's results.
#[derive(Clone, Debug, Default)]
pub enum Study<T> {
    #[default]
    NotStarted,
    Running,
    Ready(Arc<T>),
}

#[derive(Clone, Debug, Default)]
pub struct Results {
    pub version: i32,
    pub states: Vec<StateReport>,
    pub pairs: Vec<PairReport>,
    /// States left out of the analysis because of errors in them.
    pub skipped: Vec<String>,
    /// True once every state and pair of this version is in.
    pub done: bool,
    /// Which inputs must be excited (the hover on the `input` line).
    pub excitation: Study<Excitation>,
    /// The checked role changes that separate an indistinguishable pair.
    pub role_fixes: Study<Vec<RoleFix>>,
}

impl Results {
    pub fn new(version: i32) -> Results {
        Results {
            version,
            ..Results::default()
        }
    }

    pub fn state(&self, name: &str) -> Option<&StateReport> {
        self.states.iter().find(|s| s.name == name)
    }
}
