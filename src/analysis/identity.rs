//! (issue 4: decision) — identity
