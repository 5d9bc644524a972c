//! (issue 2: model) — trig
