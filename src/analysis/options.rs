//! The options of an analysis run: its seed, its budget and who is told
//! of its progress.

use crate::algebra::Budget;
use crate::analysis::progress::Progress;

/// Options of one analysis run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Seed of the generator of generic points (fixed by default).
    pub seed: u64,
    /// Budget for each state and each pair.
    pub budget: Budget,
    /// Told as each state and pair of a file starts and finishes.
    pub progress: Progress,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            seed: 0x00C0_FFEE,
            budget: Budget::analysis(DEFAULT_TIMEOUT, DEFAULT_FILE_TIMEOUT),
            progress: Progress::default(),
        }
    }
}

/// The default time limit of each state and each pair.
pub const DEFAULT_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(10);

/// The default time limit of a whole file: generous, it only stops a file
/// of very many states or pairs.
pub const DEFAULT_FILE_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(60);

/// A budget whose clock starts now: the time limit applies to each state
/// and each pair separately; the file's deadline, the limits and the
/// cancel flag are shared.
pub fn fresh_budget(b: &Budget) -> Budget {
    b.restart_task()
}
