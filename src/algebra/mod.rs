//! The algebra engine: exact polynomials over Q and Z/p, monomial orders,
//! Gröbner bases and solving. Depends on nothing else in the crate.

pub mod budget;
pub mod field;
pub mod monomial;
pub mod poly;
pub mod rational;

// Gröbner bases: the entry point, the engines, multi-modular lifting, the
// FGLM change of order and a plain-text reader of polynomial systems.
pub mod buchberger;
pub mod f4;
pub mod fglm;
pub mod gb_pairs;
pub mod groebner;
pub mod modular;
pub mod reader;

// On top of the bases: univariate polynomials and real roots, rational
// functions and gcds, ideal operations (dimension, counting, saturation,
// elimination), solving (real solutions, sign conditions) and the exact
// decision whether a semi-algebraic set has a real point.
pub mod gcd;
pub mod half_angle;
pub mod hermite;
pub mod ideal;
pub mod matrix;
pub mod modular_gcd;
pub mod open_cad;
pub mod quotient;
pub mod ratfunc;
pub mod real_feasibility;
pub mod real_roots;
pub mod solve;
pub mod staircase;
pub mod strict_linear;
pub mod univariate;

pub use budget::{Budget, Exceeded, Limit};
pub use field::{Field, Zp, Q};
pub use monomial::{Monomial, MonomialOrder};
pub use poly::{Poly, QPoly};
