//! (issue 3: solving) — real_roots
