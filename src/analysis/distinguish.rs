//! (issue 4: decision) — distinguish
