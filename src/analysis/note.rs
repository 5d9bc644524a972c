//! The notes a verdict carries, as typed values: what the code acts on
//! (a limit that stopped a part, a count not shown attained, a condition
//! imposed at the input point, a bug) is a field, never read back from
//! text. Their wording is in `present::note_text`.

use crate::algebra::budget::Exceeded;
use crate::algebra::Q;

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Note {
    /// A part of the analysis stopped at a limit.
    Stopped { part: Part, limit: Exceeded },
    /// The parameter's eliminant has `values` real roots satisfying the
    /// sign conditions; not every one was checked to be attained.
    NotAttained {
        param: String,
        values: u64,
        /// Restated for the slice of S(q) the symmetry check counted on.
        slice: Option<SliceCount>,
    },
    /// A polynomial required non-zero at the random input point only
    /// (`what` names it); `checked` once no solution is lost by that.
    InputCondition { what: String, checked: bool },
    /// A bug caught: a panic's message or an inconsistency found.
    Internal(String),
    /// A reproduction of a pair found from finitely many coefficients.
    OrderLimited(OrderLimit),
    /// The note of one state of a pair.
    OfState { state: String, note: Box<Note> },
    /// The check of a generic point: `text` the whole argument, `brief` it
    /// in one line (`verified generic`, `not verified: <limit>`), for the
    /// terminal report; `limit` when a limit stopped the check.
    Verification {
        brief: String,
        text: String,
        limit: Option<Exceeded>,
    },
    /// How the verdict was reached, in words; `limit` when a check
    /// described in it stopped at a limit.
    Evidence {
        text: String,
        limit: Option<Exceeded>,
    },
}

/// A reproduction found from finitely many Taylor coefficients: `general`
/// matches those of `special` through `order` (an output enters the
/// constraints non-linearly).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OrderLimit {
    pub special: String,
    pub general: String,
    pub order: u32,
}

/// Where another solution of S(q) sends a parameter.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Image {
    /// To `name` (this parameter's or another's), or to its negative.
    Signed {
        name: String,
        negative: bool,
    },
    /// An angle turned by pi.
    Turned(String),
    /// An angle reflected about pi/2 (`pi - name`).
    Reflected(String),
    /// An angle given by its cosine and sine.
    CosSin(Q, Q),
    Value(Q),
}

impl Image {
    pub fn is(&self, name: &str, negative: bool) -> bool {
        matches!(self, Image::Signed { name: n, negative: m } if n == name && *m == negative)
    }
}

/// The parts of a state's analysis that can stop on their own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    Analysis,
    IoForm,
    SolutionMaps,
    TaylorTable,
}

/// The values of a `NotAttained` parameter on the slice of S(q) counted.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SliceCount {
    pub slice: String,
    /// `Some(v)` when only `v` of them satisfy the sign conditions there;
    /// `None` when each is attained.
    pub fewer: Option<u64>,
}

impl Note {
    /// Evidence with no limit in it.
    pub fn text(text: impl Into<String>) -> Note {
        Note::Evidence {
            text: text.into(),
            limit: None,
        }
    }

    /// The analysis stopped at `limit`.
    pub fn stopped(limit: Exceeded) -> Note {
        Note::Stopped {
            part: Part::Analysis,
            limit,
        }
    }

    /// The limit that stopped something this note describes.
    pub fn limit(&self) -> Option<&Exceeded> {
        match self {
            Note::Stopped { limit, .. } => Some(limit),
            Note::Evidence { limit, .. } | Note::Verification { limit, .. } => limit.as_ref(),
            Note::OfState { note, .. } => note.limit(),
            _ => None,
        }
    }

    /// Whether a limit beyond the task's own stopped it (cancelled, the
    /// file's time, the process's memory): such a result is not final.
    pub fn is_fatal(&self) -> bool {
        self.limit().is_some_and(Exceeded::is_fatal)
    }

    /// The note in one line where it has a short form (a verification),
    /// else `None`.
    pub fn brief(&self) -> Option<String> {
        match self {
            Note::Verification { brief, .. } => Some(brief.clone()),
            Note::OfState { state, note } => note.brief().map(|b| format!("{state}: {b}")),
            _ => None,
        }
    }

    pub fn of_state(self, state: &str) -> Note {
        Note::OfState {
            state: state.to_string(),
            note: Box::new(self),
        }
    }
}
