//! (issue 3: solving) — ideal
