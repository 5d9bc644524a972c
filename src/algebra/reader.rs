//! (issue 3: Gröbner engine) — reader
