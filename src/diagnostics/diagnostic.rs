//! (issue 2: diagnostics) — diagnostic
