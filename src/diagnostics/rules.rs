//! (issue 2: diagnostics) — rules
