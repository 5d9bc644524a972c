//! (issue 2: diagnostics) — config
