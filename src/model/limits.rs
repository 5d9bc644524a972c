//! The size limits of the lowering, shared by the checks (a leaf: both
//! `checks` and `lower` read them).

/// The most terms an expanded expression may have.
pub const MAX_TERMS: usize = 100_000;
/// The highest total degree of an expanded expression.
pub const MAX_DEGREE: u64 = 4096;
/// The largest exponent of `^`.
pub const MAX_EXPONENT: u32 = 64;
/// How deeply lets may be expanded inside each other.
pub const MAX_LET_DEPTH: usize = 4000;
