//! (issue 4: decision) — cache
