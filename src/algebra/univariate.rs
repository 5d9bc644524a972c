//! (issue 3: solving) — univariate
