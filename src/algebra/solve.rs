//! (issue 3: solving) — solve
