//! (issue 2: model) — names
