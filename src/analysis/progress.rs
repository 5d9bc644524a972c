//! Progress of a file's analysis, for a front end to show: a plain
//! observer called as each state and pair starts and finishes. The
//! analysis knows nothing of how (or whether) it is drawn.

use std::sync::Arc;

/// One task of a file's analysis, by the names of its states.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Task<'a> {
    State(&'a str),
    Pair(&'a str, &'a str),
}

/// What happened to a task. `done` counts the tasks of the file finished
/// so far (this one included for `Finished`), out of `total`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event<'a> {
    Started {
        task: Task<'a>,
        done: usize,
        total: usize,
    },
    Finished {
        task: Task<'a>,
        done: usize,
        total: usize,
    },
}

/// Receives the events of an analysis; called from the worker threads.
pub trait Observer: Send + Sync {
    fn event(&self, event: Event<'_>);
}

/// An optional observer in `Options` (cloned with them; printed by name).
#[derive(Clone, Default)]
pub struct Progress(pub Option<Arc<dyn Observer>>);

impl Progress {
    pub fn to(observer: Arc<dyn Observer>) -> Self {
        Progress(Some(observer))
    }
    pub(crate) fn event(&self, event: Event<'_>) {
        if let Some(o) = &self.0 {
            o.event(event);
        }
    }
}

impl std::fmt::Debug for Progress {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Progress(observed)"
        } else {
            "Progress(none)"
        })
    }
}
