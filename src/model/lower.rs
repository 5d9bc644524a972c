//! (issue 2: model) — lower
