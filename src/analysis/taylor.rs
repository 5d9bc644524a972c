//! (issue 4: input-output form and Taylor coefficients) — taylor
