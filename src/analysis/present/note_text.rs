//! The wording of each note (see `analysis::note`), as the text report,
//! the JSON, hovers and diagnostics show it.

use crate::analysis::note::{Image, Note, OrderLimit, Part, SliceCount};
use std::fmt;

impl fmt::Display for OrderLimit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "order-limited: an output enters non-linearly; {} matches the Taylor coefficients of {} through order {}",
            self.general, self.special, self.order
        )
    }
}

impl fmt::Display for Image {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Image::Signed { name, negative } => {
                write!(f, "{}{name}", if *negative { "-" } else { "" })
            }
            Image::Turned(name) => write!(f, "{name} + pi"),
            Image::Reflected(name) => write!(f, "pi - {name}"),
            Image::CosSin(c, s) => write!(f, "cos -> {c}, sin -> {s}"),
            Image::Value(v) => write!(f, "{v}"),
        }
    }
}

impl fmt::Display for Part {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Part::Analysis => "analysis stopped",
            Part::IoForm => "input-output form not computed",
            Part::SolutionMaps => "solution maps not computed",
            Part::TaylorTable => "Taylor table not computed",
        })
    }
}

impl fmt::Display for Note {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Note::Stopped { part, limit } => write!(f, "{part}: {limit}"),
            Note::NotAttained {
                param,
                values,
                slice,
            } => {
                write!(f, "{param}: {values} real values satisfy its eliminant")?;
                match slice {
                    None => f.write_str("; not every one was checked to be attained"),
                    Some(SliceCount {
                        slice,
                        fewer: Some(v),
                    }) => write!(
                        f,
                        ", of which {v} satisfy the sign conditions, on the slice {slice} of S(q)"
                    ),
                    Some(SliceCount { slice, fewer: None }) => {
                        write!(f, "; each is attained, on the slice {slice} of S(q)")
                    }
                }
            }
            Note::InputCondition { what, checked } => {
                write!(f, "{what} is required non-zero at a random input point; ")?;
                f.write_str(if *checked {
                    "verified: no solution of the identity is lost by requiring it there only"
                } else {
                    "it could vanish there only on a proper algebraic subset of parameters"
                })
            }
            Note::Internal(message) => write!(f, "internal error: {message}"),
            Note::OrderLimited(o) => o.fmt(f),
            Note::OfState { state, note } => write!(f, "{state}: {note}"),
            Note::Evidence { text, .. } | Note::Verification { text, .. } => f.write_str(text),
        }
    }
}

/// The notes as one text, separated by `separator`.
pub fn joined(notes: &[Note], separator: &str) -> String {
    notes
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(separator)
}
