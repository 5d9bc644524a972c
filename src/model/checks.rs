//! (issue 2: model) — checks
