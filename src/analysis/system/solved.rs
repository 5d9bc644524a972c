//! The solved identity system of a state at a point q, and the decision
//! drawn from it (see `classes` for the counts).

use crate::algebra::groebner::groebner_basis;
use crate::algebra::hermite::{dimension, TracedQuotient};
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly};
use crate::analysis::note::Note;
use crate::analysis::report::Identifiability;
use crate::analysis::system::identity::IdentitySystem;
use crate::syntax::ast::Relation;

use crate::algebra::Q;

/// The solved identity system.
pub struct Solved {
    pub system: IdentitySystem,
    /// Reduced grevlex basis of the generators.
    pub gb: Vec<QPoly>,
    /// `None` for the unit ideal.
    pub dim: Option<usize>,
    pub quotient: Option<TracedQuotient>,
    /// Every solution as an exact point, once found (see
    /// `maps::all_solutions_exact`); kept so the solution maps reuse it.
    pub points: std::sync::OnceLock<Option<Vec<Vec<Q>>>>,
}

impl Solved {
    pub fn solve(system: IdentitySystem, budget: &Budget) -> Result<Solved, Exceeded> {
        let n = system.nvars();
        let gb = groebner_basis(&system.generators(), &MonomialOrder::Grevlex, budget)?;
        let dim = dimension(&gb, &MonomialOrder::Grevlex, n);
        let quotient = if dim == Some(0) {
            TracedQuotient::new(&gb, &MonomialOrder::Grevlex, n, budget)?
        } else {
            None
        };
        Ok(Solved {
            system,
            gb,
            dim,
            quotient,
            points: std::sync::OnceLock::new(),
        })
    }

    /// Real solutions satisfying the sign conditions (zero-dimensional only).
    pub fn count_real(&self, budget: &Budget) -> Result<Option<u64>, Exceeded> {
        match &self.quotient {
            Some(q) => Ok(Some(q.count_real(&self.system.positive, budget)?)),
            None => Ok(None),
        }
    }
}

/// The parameter whose sign separates the parts, the sign of the smaller
/// count, and the text that says so.
pub type SignedParts = (usize, Relation, String);

/// What the decision found, before rendering.
pub struct Decision {
    pub verdict: Identifiability,
    pub solutions: Option<u64>,
    pub params: Vec<(Identifiability, Option<u64>)>,
    pub notes: Vec<Note>,
    pub exact: bool,
    /// Whether the generic point was verified (`None`: no point decided).
    pub verified: Option<bool>,
    pub solved: Option<Solved>,
    /// The generic point (values of the state's parameter-side variables).
    pub q: Option<Vec<Q>>,
    pub u_star: Vec<Option<Q>>,
    pub outputs: Option<Vec<(QPoly, QPoly)>>,
    /// For order-limited verdicts, the Taylor order that decided.
    pub order_used: Option<u32>,
    /// The output's symmetries independent at q (see `symmetry`).
    pub symmetries: Vec<crate::analysis::report::Expression>,
    /// Where parts of the region have other counts (see `regions`): the
    /// counts by part, and the parameter whose sign separates them with
    /// the sign of the smaller count and the text that says so (a guess
    /// until checked).
    pub parts: Option<(String, Option<SignedParts>)>,
}

impl Decision {
    pub fn bare(verdict: Identifiability, nparams: usize, note: Note) -> Self {
        Decision {
            verdict,
            solutions: None,
            params: vec![(verdict, None); nparams],
            notes: vec![note],
            exact: verdict != Identifiability::Inconclusive,
            verified: None,
            solved: None,
            q: None,
            u_star: Vec::new(),
            outputs: None,
            order_used: None,
            symmetries: Vec::new(),
            parts: None,
        }
    }
}
