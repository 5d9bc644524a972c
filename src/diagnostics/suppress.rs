//! (issue 2: diagnostics) — suppress
