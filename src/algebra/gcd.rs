//! (issue 3: solving) — gcd
