//! The analysis results known for one version of a document: filled in
//! state by state as the background analysis finishes them.

use crate::analysis::{PairReport, StateReport};

#[derive(Clone, Debug, Default)]
pub struct Results {
    pub version: i32,
    pub states: Vec<StateReport>,
    pub pairs: Vec<PairReport>,
    /// States left out of the analysis because of errors in them.
    pub skipped: Vec<String>,
    /// True once every state and pair of this version is in.
    pub done: bool,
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
