//! Stage 1, the form: a state's outputs as functions of its inputs
//! (`y = G(p, u)`, explicit or implicit), their Taylor coefficients, and
//! the texts of values as `.contact` expressions. Knows no verdicts.

pub mod derivation;
pub mod expr_text;
pub mod io_form;
pub mod poly_matrix;
pub mod render;
pub mod taylor;
pub mod trig_form;
