//! The algebra engine: exact polynomials over Q and Z/p, monomial orders,
//! Gröbner bases and solving. Depends on nothing else in the crate.

pub mod budget;
pub mod field;
pub mod groebner;
pub mod monomial;
pub mod poly;

pub use budget::{Budget, Exceeded, Limit};
pub use field::{Field, Zp, Q};
pub use monomial::{Monomial, MonomialOrder};
pub use poly::{Poly, QPoly};
