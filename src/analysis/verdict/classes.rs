//! Congruent states: two states X and Y with an affine isometry σ of their
//! parameters (each of Y's parameters is ± one of X's plus a constant, a
//! bijection) such that σ carries every point of X's region into Y's
//! region with the same output, and σ⁻¹ every point of Y's region into
//! X's. This is checked exactly (`congruent`): substitution and ideal
//! membership, no point and no seed.
//!
//! Why congruence, not indistinguishability, carries verdicts over. The
//! latter is not transitive at a region boundary (tests/analysis.rs,
//! `indistinguishability_is_not_transitive_at_a_region_boundary`): B may
//! reproduce A only through a set of B's parameters of measure zero, where
//! C's reproduction of B fails. With X ≅ Y by σ, for every state S:
//! * S reproduces X ⇔ S reproduces Y: σ (or σ⁻¹) sends the parameters of X
//!   that reproduce S's output to parameters of Y with the same output, at
//!   every point, so no exceptional set arises;
//! * X reproduces S ⇔ Y reproduces S: for almost every y of Y's region,
//!   σ⁻¹(y) lies outside the null set of X's region where S fails, since σ
//!   is an isometric bijection between the two regions and maps null sets
//!   to null sets.
//!
//! So the verdict of (X, S) is that of (Y, S), with Y named for X; and X,
//! Y are indistinguishable. Anything not shown congruent is decided as
//! before. A map that is not a bijection (`k ↦ k` between `assume k != 0`
//! and no assumption: σ⁻¹ leaves the region) is never accepted.

use crate::algebra::groebner::{groebner_basis, reduce};
use crate::algebra::{Budget, Exceeded, MonomialOrder, QPoly, Q};
use crate::analysis::report::Correspondence;
use crate::analysis::system::identity::explicit_outputs;
use crate::analysis::system::variables::input_key;
use crate::model::{EquationKind, Model, StateModel, VarKind};
use crate::syntax::ast::Relation;
use num_traits::{Signed, Zero};

/// One coordinate of a map: `±(source unknown) + offset`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Coordinate {
    pub negated: bool,
    /// An index into the source state's `unknowns()`.
    pub source: usize,
    pub offset: Q,
}

/// A map from the unknowns of state `from` to those of `to`: the value of
/// `to`'s unknown `r` (in `unknowns()` order) is `coords[r]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamMap {
    pub from: String,
    pub to: String,
    pub coords: Vec<Coordinate>,
}

/// A state's explicit outputs when it can take part in congruences: one sensor equation per
/// output (so its region is its constraints and assumptions, nothing
/// implied), plain parameters only (no angle parameters), assumptions on
/// the parameters only, explicit outputs.
pub fn eligible(model: &Model, s: &StateModel, budget: &Budget) -> Option<Vec<(QPoly, QPoly)>> {
    let sensors = s
        .equations
        .iter()
        .filter(|e| e.kind == EquationKind::Sensor)
        .count();
    if sensors != model.outputs.len() || s.unknowns().is_empty() {
        return None;
    }
    let plain = |v: usize| matches!(s.vars[v].kind, VarKind::Param(_));
    let trig_of_input = |v: usize| match s.vars[v].kind {
        VarKind::Cos(x) | VarKind::Sin(x) => matches!(s.vars[x].kind, VarKind::Input(_)),
        VarKind::Angle { .. } => false,
        _ => true,
    };
    if !(0..s.nvars()).all(trig_of_input)
        || !(0..s.nvars()).all(|v| !s.is_param_side(v) || plain(v))
        || s.unknowns().len() != s.params.len()
    {
        return None;
    }
    if s.assumptions
        .iter()
        .any(|a| a.poly.vars().iter().any(|&v| !s.is_param_side(v)))
    {
        return None;
    }
    explicit_outputs(model, s, budget).ok().flatten()
}

fn height(c: &Q) -> u64 {
    c.numer().bits() + c.denom().bits()
}

impl ParamMap {
    /// A candidate map from `from` to `to` read off the values at which one
    /// reproduced the other: each of `to`'s unknowns as ± the unknown of
    /// `from` that leaves the simplest offset (the same position first).
    /// Only a candidate: `congruent` decides.
    pub fn candidate(from: &StateModel, to: &StateModel, c: &Correspondence) -> Option<ParamMap> {
        if c.special == to.name && c.general == from.name {
            let back = Self::read(to, from, &c.special_values, &c.general_values)?;
            return Some(back.inverse());
        }
        if c.special != from.name || c.general != to.name {
            return None;
        }
        Self::read(from, to, &c.special_values, &c.general_values)
    }

    fn read(
        from: &StateModel,
        to: &StateModel,
        from_values: &[(String, Q)],
        to_values: &[(String, Q)],
    ) -> Option<ParamMap> {
        let value = |s: &StateModel, values: &[(String, Q)], v: usize| {
            let name = &s.vars[v].name;
            values
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, q)| q.clone())
        };
        let xs: Vec<Q> = from
            .unknowns()
            .iter()
            .map(|&v| value(from, from_values, v))
            .collect::<Option<_>>()?;
        if xs.len() != to.unknowns().len() {
            return None;
        }
        let mut coords = Vec::with_capacity(xs.len());
        let mut used = vec![false; xs.len()];
        for (r, &w) in to.unknowns().iter().enumerate() {
            let y = value(to, to_values, w)?;
            let mut best: Option<(u64, bool, usize, Q)> = None;
            let mut order: Vec<usize> = (0..xs.len()).collect();
            order.sort_by_key(|&j| j != r);
            for j in order {
                for negated in [false, true] {
                    let offset = if negated { &y + &xs[j] } else { &y - &xs[j] };
                    let h = height(&offset);
                    if best.as_ref().is_none_or(|b| h < b.0) {
                        best = Some((h, negated, j, offset));
                    }
                }
            }
            let (_, negated, source, offset) = best?;
            if std::mem::replace(&mut used[source], true) {
                return None;
            }
            coords.push(Coordinate {
                negated,
                source,
                offset,
            });
        }
        Some(ParamMap {
            from: from.name.clone(),
            to: to.name.clone(),
            coords,
        })
    }

    /// σ⁻¹: `x_j = ±(y_r - offset)` for the `r` whose source is `j`.
    pub fn inverse(&self) -> ParamMap {
        let mut coords: Vec<Option<Coordinate>> = vec![None; self.coords.len()];
        for (r, c) in self.coords.iter().enumerate() {
            let offset = if c.negated {
                c.offset.clone()
            } else {
                -c.offset.clone()
            };
            if let Some(slot) = coords.get_mut(c.source) {
                *slot = Some(Coordinate {
                    negated: c.negated,
                    source: r,
                    offset,
                });
            }
        }
        ParamMap {
            from: self.to.clone(),
            to: self.from.clone(),
            coords: coords
                .into_iter()
                .map(|c| {
                    c.unwrap_or(Coordinate {
                        negated: false,
                        source: usize::MAX,
                        offset: Q::zero(),
                    })
                })
                .collect(),
        }
    }

    /// `next ∘ self` (first `self`, then `next`), or `None` when `next`
    /// does not start where `self` ends.
    pub fn then(&self, next: &ParamMap) -> Option<ParamMap> {
        if next.from != self.to {
            return None;
        }
        let coords = next
            .coords
            .iter()
            .map(|c2| {
                let c1 = self.coords.get(c2.source)?;
                let inner = if c2.negated {
                    -c1.offset.clone()
                } else {
                    c1.offset.clone()
                };
                Some(Coordinate {
                    negated: c1.negated != c2.negated,
                    source: c1.source,
                    offset: inner + &c2.offset,
                })
            })
            .collect::<Option<_>>()?;
        Some(ParamMap {
            from: self.from.clone(),
            to: next.to.clone(),
            coords,
        })
    }

    /// `a4 = a0, e4 = e0 - 4`: each of `to`'s parameters in `from`'s.
    pub fn text(&self, from: &StateModel, to: &StateModel) -> String {
        let name = |s: &StateModel, i: usize| {
            s.unknowns()
                .get(i)
                .map_or("?".to_string(), |&v| s.vars[v].name.clone())
        };
        let parts: Vec<String> = self
            .coords
            .iter()
            .enumerate()
            .map(|(r, c)| {
                let sign = if c.negated { "-" } else { "" };
                let offset = if c.offset.is_zero() {
                    String::new()
                } else if c.offset.is_negative() {
                    format!(" - {}", -c.offset.clone())
                } else {
                    format!(" + {}", c.offset)
                };
                format!("{} = {sign}{}{offset}", name(to, r), name(from, c.source))
            })
            .collect();
        parts.join(", ")
    }
}

/// Whether `map` (from `x` to `y`) makes the states congruent: it carries
/// every point of X's region into Y's with the same output, and so does
/// its inverse from Y to X.
pub fn congruent(
    model: &Model,
    x: &StateModel,
    y: &StateModel,
    map: &ParamMap,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    let (Some(gx), Some(gy)) = (
        explicit_outputs(model, x, budget)?,
        explicit_outputs(model, y, budget)?,
    ) else {
        return Ok(false);
    };
    congruent_with((x, &gx), (y, &gy), map, budget)
}

/// A state with its explicit outputs (numerator, denominator) computed once.
pub type WithOutputs<'a> = (&'a StateModel, &'a [(QPoly, QPoly)]);

/// `congruent` with each state's explicit outputs known.
pub fn congruent_with(
    x: WithOutputs,
    y: WithOutputs,
    map: &ParamMap,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    if map.from != x.0.name || map.to != y.0.name {
        return Ok(false);
    }
    Ok(everywhere(x, y, map, budget)? && everywhere(y, x, &map.inverse(), budget)?)
}

/// Whether σ = `map` sends every point of X's region into Y's region with
/// the same output: in the ring of X's variables (and any input of Y's
/// that X lacks), modulo X's parameter equations and the circles
/// `cos² + sin² = 1`: each output's cross-multiplied identity reduces to
/// 0; Y's denominator under σ is a non-zero constant times X's (Y's output
/// is defined wherever X's is); Y's parameter equations under σ reduce to
/// 0; each of Y's assumptions under σ is a constant that satisfies it, or
/// a constant multiple of one of X's assumptions that implies it.
fn everywhere(
    (x, gx): WithOutputs,
    (y, gy): WithOutputs,
    map: &ParamMap,
    budget: &Budget,
) -> Result<bool, Exceeded> {
    if gx.len() != gy.len() || map.coords.len() != y.unknowns().len() {
        return Ok(false);
    }
    let (nx, ny) = (x.nvars(), y.nvars());
    let n = nx + ny;
    let lift_x = |p: &QPoly| {
        let keep: Vec<Option<usize>> = (0..nx).map(Some).collect();
        p.substitute(&vec![None; nx], &keep, n)
    };
    // Y's variables: its parameters through σ, its inputs and outputs to
    // X's of the same kind (a slot of their own when X has none).
    let mut values: Vec<Option<QPoly>> = vec![None; ny];
    let mut keep: Vec<Option<usize>> = vec![None; ny];
    for v in 0..ny {
        if let Some(r) = y.unknowns().iter().position(|&w| w == v) {
            let c = &map.coords[r];
            let Some(&source) = x.unknowns().get(c.source) else {
                return Ok(false);
            };
            let var = QPoly::q_var(n, source);
            let var = if c.negated { var.neg() } else { var };
            values[v] = Some(var.add(&QPoly::constant(n, c.offset.clone())));
        } else if y.is_param_side(v) {
            return Ok(false);
        } else {
            let same = (0..nx).find(|&w| match input_key(y, v) {
                Some(key) => input_key(x, w) == Some(key),
                None => x.vars[w].kind == y.vars[v].kind,
            });
            keep[v] = Some(same.unwrap_or(nx + v));
        }
    }
    let via = |p: &QPoly| p.substitute_within(&values, &keep, n, budget);
    let mut ideal: Vec<QPoly> = x.param_equations().iter().map(lift_x).collect();
    ideal.extend(x.trig_identities.iter().map(lift_x));
    for t in &y.trig_identities {
        ideal.push(via(t)?);
    }
    let order = MonomialOrder::Grevlex;
    let gb = groebner_basis(&ideal, &order, budget)?;
    let nf = |p: &QPoly| reduce(p, &gb, &order);
    for ((num_x, den_x), (num_y, den_y)) in gx.iter().zip(gy) {
        budget.check()?;
        let (num_x, den_x) = (lift_x(num_x), lift_x(den_x));
        let (num_y, den_y) = (via(num_y)?, via(den_y)?);
        if !nf(&num_y.mul(&den_x).sub(&num_x.mul(&den_y))).is_zero() {
            return Ok(false);
        }
        if multiple(&nf(&den_y), &nf(&den_x)).is_none_or(|l| l.is_zero()) {
            return Ok(false);
        }
    }
    for h in y.param_equations() {
        if !nf(&via(h)?).is_zero() {
            return Ok(false);
        }
    }
    let own: Vec<(QPoly, Relation)> = x
        .assumptions
        .iter()
        .map(|a| (nf(&lift_x(&a.poly)), a.relation))
        .collect();
    for a in &y.assumptions {
        let g = nf(&via(&a.poly)?);
        let implied = match g.constant_term().filter(|_| g.is_constant()) {
            Some(c) => holds(c, a.relation),
            None if g.is_zero() => false,
            None => own
                .iter()
                .any(|(h, rel)| multiple(&g, h).is_some_and(|l| implies(&l, *rel, a.relation))),
        };
        if !implied {
            return Ok(false);
        }
    }
    Ok(true)
}

/// `l` with `a = l·b`, when `b` is not zero and there is one.
fn multiple(a: &QPoly, b: &QPoly) -> Option<Q> {
    let (m, cb) = b.terms().first()?;
    let ca = a
        .terms()
        .iter()
        .find(|(ma, _)| ma == m)
        .map_or_else(Q::zero, |(_, c)| c.clone());
    let l = ca / cb;
    a.sub(&b.scale(&l)).is_zero().then_some(l)
}

fn holds(c: &Q, rel: Relation) -> bool {
    match rel {
        Relation::NonZero => !c.is_zero(),
        Relation::Positive => c.is_positive(),
        Relation::Negative => c.is_negative(),
    }
}

/// Whether `h rel 0` implies `l·h want 0`.
fn implies(l: &Q, rel: Relation, want: Relation) -> bool {
    if l.is_zero() {
        return false;
    }
    let flip = |r: Relation| match r {
        Relation::Positive => Relation::Negative,
        Relation::Negative => Relation::Positive,
        Relation::NonZero => Relation::NonZero,
    };
    let scaled = if l.is_positive() { rel } else { flip(rel) };
    want == Relation::NonZero || scaled == want
}

/// The identity map of a state onto itself (a class's representative).
pub fn identity(s: &StateModel) -> ParamMap {
    ParamMap {
        from: s.name.clone(),
        to: s.name.clone(),
        coords: (0..s.unknowns().len())
            .map(|source| Coordinate {
                negated: false,
                source,
                offset: Q::zero(),
            })
            .collect(),
    }
}

/// The shape of a state, the same for congruent states: the number of
/// unknowns and of parameter equations, the assumptions' relations, and
/// the monomials in the inputs of each output's numerator and
/// denominator. Only to choose which pairs to try first.
pub fn signature(s: &StateModel, outputs: &[(QPoly, QPoly)]) -> String {
    use std::collections::BTreeSet;
    use std::fmt::Write;
    let mut relations: Vec<&str> = s.assumptions.iter().map(|a| a.relation.symbol()).collect();
    relations.sort_unstable();
    let mut sig = format!(
        "{} unknowns, {} equations, assume [{}]",
        s.unknowns().len(),
        s.param_equations().len(),
        relations.join(" ")
    );
    for (num, den) in outputs {
        for p in [num, den] {
            let monomials: BTreeSet<Vec<(String, u32)>> = p
                .terms()
                .iter()
                .map(|(m, _)| {
                    m.0.iter()
                        .enumerate()
                        .filter(|&(v, &e)| e > 0 && !s.is_param_side(v))
                        .map(|(v, &e)| (format!("{:?}", input_key(s, v)), e))
                        .collect()
                })
                .collect();
            let _ = write!(sig, "; {monomials:?}");
        }
    }
    sig
}
