//! (issue 4: decision) — generic
