//! Budgets for long computations: time, size and a cancellation flag.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Which limit stopped a computation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Limit {
    Time(Duration),
    /// Critical pairs processed.
    Pairs(u64),
    /// Terms in one polynomial or matrix.
    Terms(u64),
    /// Total degree of an intermediate polynomial.
    Degree(u64),
    /// The caller asked to stop (the document changed, say).
    Cancelled,
}

/// A computation stopped because it hit a limit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Exceeded {
    pub limit: Limit,
}

impl std::fmt::Display for Exceeded {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.limit {
            Limit::Time(d) => write!(f, "time limit of {} ms exceeded", d.as_millis()),
            Limit::Pairs(n) => write!(f, "limit of {n} critical pairs exceeded"),
            Limit::Terms(n) => write!(f, "limit of {n} terms exceeded"),
            Limit::Degree(n) => write!(f, "degree limit of {n} exceeded"),
            Limit::Cancelled => write!(f, "cancelled"),
        }
    }
}

impl std::error::Error for Exceeded {}

/// Limits shared by every step of one analysis. Cheap to clone (the
/// deadline is absolute, the flag shared).
#[derive(Clone, Debug)]
pub struct Budget {
    pub deadline: Option<Instant>,
    pub time_limit: Option<Duration>,
    pub max_pairs: u64,
    pub max_terms: u64,
    pub max_degree: u64,
    pub cancel: Option<Arc<AtomicBool>>,
}

impl Default for Budget {
    fn default() -> Self {
        Budget::unlimited()
    }
}

impl Budget {
    pub fn unlimited() -> Self {
        Budget {
            deadline: None,
            time_limit: None,
            max_pairs: u64::MAX,
            max_terms: u64::MAX,
            max_degree: u64::MAX,
            cancel: None,
        }
    }

    /// A budget that runs out `limit` from now.
    pub fn with_time(limit: Duration) -> Self {
        Budget {
            deadline: Some(Instant::now() + limit),
            time_limit: Some(limit),
            ..Budget::unlimited()
        }
    }

    pub fn cancelled_by(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// Checks the clock and the flag; call this often in loops.
    pub fn check(&self) -> Result<(), Exceeded> {
        if let Some(flag) = &self.cancel {
            if flag.load(Ordering::Relaxed) {
                return Err(Exceeded {
                    limit: Limit::Cancelled,
                });
            }
        }
        if let Some(d) = self.deadline {
            if Instant::now() >= d {
                return Err(Exceeded {
                    limit: Limit::Time(self.time_limit.unwrap_or_default()),
                });
            }
        }
        Ok(())
    }

    pub fn check_pairs(&self, n: u64) -> Result<(), Exceeded> {
        if n > self.max_pairs {
            return Err(Exceeded {
                limit: Limit::Pairs(self.max_pairs),
            });
        }
        self.check()
    }

    pub fn check_terms(&self, n: u64) -> Result<(), Exceeded> {
        if n > self.max_terms {
            return Err(Exceeded {
                limit: Limit::Terms(self.max_terms),
            });
        }
        Ok(())
    }

    pub fn check_degree(&self, d: u64) -> Result<(), Exceeded> {
        if d > self.max_degree {
            return Err(Exceeded {
                limit: Limit::Degree(self.max_degree),
            });
        }
        Ok(())
    }
}
