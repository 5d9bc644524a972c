//! (issue 3: Gröbner engine) — modular
