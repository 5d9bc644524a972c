//! Stage 2, the system: generic points q and u*, the identity system
//! saying that a state's output equals the output at q, its variants for
//! implicit outputs (jets, proportional sensor equations), the parameter
//! equations implied by extra sensor equations, and the solved system S(q)
//! with its exact solutions.

pub mod divisibility;
pub mod generic;
pub mod identity;
pub mod implicit;
pub mod implied;
pub mod jets;
pub mod maps;
pub mod param_point;
pub mod proportional;
pub mod rng;
pub mod solved;
pub mod square_root_point;
pub mod surface;
pub mod variables;
