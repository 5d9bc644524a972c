//! (issue 4: input-output form and Taylor coefficients) — io_form
