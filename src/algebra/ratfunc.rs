//! (issue 3: solving) — ratfunc
