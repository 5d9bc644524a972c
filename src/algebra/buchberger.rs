//! (issue 3: Gröbner engine) — buchberger
