//! The one budget of a computation: a deadline per task (state or pair), a
//! deadline for the whole file, a cancellation flag, and size limits (terms
//! and degree of one polynomial, and the memory of the live data).
//!
//! Every loop of every phase calls `check` (clock, flag, memory), and every
//! step that builds a polynomial calls `check_size` on it, so that a limit
//! ends the computation with `Exceeded` naming it; the analysis turns that
//! into an `inconclusive` verdict.
//!
//! Memory is measured, not guessed: `CountingAlloc` (installed as the global
//! allocator by the binary) keeps the live heap bytes of the process, which
//! `check` compares with `max_memory`. In the CLI the files are analysed
//! one after the other, so that is the memory of one file; in the server it
//! is shared by every open document. Without the allocator installed (a
//! library user, most tests) the memory limit is not enforced, and the term
//! limit still bounds each polynomial.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicI64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Which limit stopped a computation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Limit {
    /// The time limit of one state or pair.
    Time(Duration),
    /// The time limit of the whole file.
    FileTime(Duration),
    /// Critical pairs processed.
    Pairs(u64),
    /// Terms in one polynomial or matrix.
    Terms(u64),
    /// Total degree of an intermediate polynomial.
    Degree(u64),
    /// Bytes of live data (the process's heap).
    Memory(u64),
    /// The caller asked to stop (the document changed, say).
    Cancelled,
}

/// A computation stopped because it hit a limit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Exceeded {
    pub limit: Limit,
}

impl Exceeded {
    /// Whether the limit belongs to more than the step that hit it: the
    /// whole task or file must stop (a cancelled edit, the file's time, the
    /// process's memory), rather than a verification going unverified.
    pub fn is_fatal(&self) -> bool {
        matches!(
            self.limit,
            Limit::Cancelled | Limit::FileTime(_) | Limit::Memory(_)
        )
    }
}

fn seconds(d: &Duration) -> String {
    format!("{} s", d.as_secs_f64())
}

impl std::fmt::Display for Exceeded {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.limit {
            Limit::Time(d) => write!(f, "time limit of {} reached", seconds(d)),
            Limit::FileTime(d) => write!(
                f,
                "time limit of {} for the whole file reached (--file-timeout)",
                seconds(d)
            ),
            Limit::Pairs(n) => write!(f, "size limit reached: {n} critical pairs"),
            Limit::Terms(n) => write!(
                f,
                "size limit reached: {n} terms in one polynomial or table"
            ),
            Limit::Degree(n) => write!(f, "size limit reached: degree {n} in one polynomial"),
            Limit::Memory(n) => write!(
                f,
                "memory limit of {} MiB reached (--max-memory)",
                n.div_ceil(1 << 20)
            ),
            Limit::Cancelled => write!(f, "cancelled"),
        }
    }
}

impl std::error::Error for Exceeded {}

/// The default cap on the terms of one intermediate polynomial or table
/// (the multiplication table of a quotient ring of dimension d has d^3
/// entries): far above what a contact model needs, near what fills the
/// memory limit (an entry costs 100 bytes or more).
pub const DEFAULT_MAX_TERMS: u64 = 5_000_000;

/// The default memory limit (live heap bytes): 1 GiB.
pub const DEFAULT_MAX_MEMORY: u64 = 1 << 30;

/// The default cap on the total degree of one intermediate polynomial.
pub const DEFAULT_MAX_DEGREE: u64 = 4096;

/// Limits shared by every step of one analysis. Cheap to clone (the
/// deadlines are absolute, the flag shared).
#[derive(Clone, Debug)]
pub struct Budget {
    /// The end of this task (a state or a pair).
    pub deadline: Option<Instant>,
    pub time_limit: Option<Duration>,
    /// The end of the whole file's analysis.
    pub file_deadline: Option<Instant>,
    pub file_time_limit: Option<Duration>,
    pub max_pairs: u64,
    pub max_terms: u64,
    pub max_degree: u64,
    /// Live heap bytes allowed (see the module comment).
    pub max_memory: u64,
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
            file_deadline: None,
            file_time_limit: None,
            max_pairs: u64::MAX,
            max_terms: u64::MAX,
            max_degree: u64::MAX,
            max_memory: u64::MAX,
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

    /// The analysis's defaults: `limit` per task, `file_limit` per file,
    /// the default size caps and `DEFAULT_MAX_MEMORY`.
    pub fn analysis(limit: Duration, file_limit: Duration) -> Self {
        Budget {
            max_terms: DEFAULT_MAX_TERMS,
            max_degree: DEFAULT_MAX_DEGREE,
            max_memory: DEFAULT_MAX_MEMORY,
            ..Budget::with_time(limit).with_file_time(file_limit)
        }
    }

    pub fn cancelled_by(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// With a whole-file time limit (its clock starts at `restart_file`).
    pub fn with_file_time(mut self, limit: Duration) -> Self {
        self.file_time_limit = Some(limit);
        self.file_deadline = Some(Instant::now() + limit);
        self
    }

    /// The same limits with the task's clock restarted now (each state and
    /// each pair gets the whole time limit; the file deadline stays).
    pub fn restart_task(&self) -> Budget {
        let mut b = self.clone();
        if let Some(limit) = b.time_limit {
            b.deadline = Some(Instant::now() + limit);
        }
        b
    }

    /// The same limits with both clocks restarted now (a new file).
    pub fn restart_file(&self) -> Budget {
        let mut b = self.restart_task();
        if let Some(limit) = b.file_time_limit {
            b.file_deadline = Some(Instant::now() + limit);
        }
        b
    }

    /// The stop flag is set.
    pub fn is_cancelled(&self) -> bool {
        self.cancel
            .as_ref()
            .is_some_and(|flag| flag.load(Ordering::Relaxed))
    }

    /// Checks the flag, the clocks and the memory; call this often in loops
    /// (it costs a clock read and two atomic loads).
    pub fn check(&self) -> Result<(), Exceeded> {
        let stop = |limit| Err(Exceeded { limit });
        if self.is_cancelled() {
            return stop(Limit::Cancelled);
        }
        if self.max_memory != u64::MAX && live_bytes() > self.max_memory {
            return stop(Limit::Memory(self.max_memory));
        }
        if self.deadline.is_some() || self.file_deadline.is_some() {
            let now = Instant::now();
            if self.file_deadline.is_some_and(|d| now >= d) {
                return stop(Limit::FileTime(self.file_time_limit.unwrap_or_default()));
            }
            if self.deadline.is_some_and(|d| now >= d) {
                return stop(Limit::Time(self.time_limit.unwrap_or_default()));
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

    /// `check` plus the size caps for a polynomial of `terms` terms and
    /// total degree `degree` that a step just built.
    pub fn check_size(&self, terms: usize, degree: u64) -> Result<(), Exceeded> {
        self.check_terms(terms as u64)?;
        self.check_degree(degree)?;
        self.check()
    }
}

/// Live heap bytes of the process as counted by `CountingAlloc` (0 when it
/// is not the global allocator).
pub fn live_bytes() -> u64 {
    LIVE.load(Ordering::Relaxed).max(0) as u64
}

static LIVE: AtomicI64 = AtomicI64::new(0);

/// Bytes a thread allocates or frees before it adds them to `LIVE`: the
/// shared counter is touched once per this much traffic, not per call
/// (allocation is the hot path of big-number arithmetic), at the cost of
/// an error of at most this much per thread.
const FLUSH: i64 = 256 << 10;

thread_local! {
    static PENDING: Cell<i64> = const { Cell::new(0) };
}

fn account(delta: i64) {
    // `try_with`: a thread's last frees may come after its locals are gone.
    let flushed = PENDING.try_with(|p| {
        let v = p.get() + delta;
        if v.abs() >= FLUSH {
            p.set(0);
            v
        } else {
            p.set(v);
            0
        }
    });
    match flushed {
        Ok(0) => {}
        Ok(v) => {
            LIVE.fetch_add(v, Ordering::Relaxed);
        }
        Err(_) => {
            LIVE.fetch_add(delta, Ordering::Relaxed);
        }
    }
}

/// The system allocator, counting live bytes for `Budget::check`. The
/// binary installs it with `#[global_allocator]`.
pub struct CountingAlloc;

// SAFETY: every call is forwarded unchanged to `System`; the counting
// touches only a thread-local cell and an atomic, never allocates.
unsafe impl GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc(layout);
        if !p.is_null() {
            account(layout.size() as i64);
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = System.alloc_zeroed(layout);
        if !p.is_null() {
            account(layout.size() as i64);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout);
        account(-(layout.size() as i64));
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = System.realloc(ptr, layout, new_size);
        if !p.is_null() {
            account(new_size as i64 - layout.size() as i64);
        }
        p
    }
}
