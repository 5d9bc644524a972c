//! (issue 3: Gröbner engine) — f4
