//! Stage 4, the verdicts: a state's identifiability and a pair's
//! distinguishability, decided from the verified systems, with the witness
//! coefficient of a distinguishable pair and the Taylor table of a state.

pub mod classes;
pub mod combinations;
pub mod direction;
pub mod identifiability;
pub mod implicit_outputs;
pub mod implicit_regions;
pub mod jets_elsewhere;
pub mod quick;
pub mod reproduces;
pub mod reproduces_jets;
pub mod suggestion;
pub mod taylor_table;
pub mod undecided;
pub mod witness;
