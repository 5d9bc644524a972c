//! Stage 3, the verification: whether the point q drawn told the truth for
//! the whole region (the basis with q symbolic, the outputs' symmetries, the
//! persistence of solutions, the parts of the region with other counts),
//! and the counts drawn from a solved system.

pub mod branches;
pub mod cells;
pub mod classes;
pub mod count_targets;
pub mod genericity;
pub mod input_conditions;
pub mod irreducible;
pub mod open_sets;
pub mod persistence;
pub mod point_check;
pub mod real_points;
pub mod region_chart;
pub mod region_maps;
pub mod regions;
pub mod sliced_cells;
pub mod squeeze;
pub mod symmetry;
pub mod symmetry_check;
