//! (issue 4: decision) — export
