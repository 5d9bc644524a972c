//! The parts of a state's real region with other counts (SPEC §3).
//!
//! A verified point q gives the count of S(q') for every q' near q, but
//! the real count may differ on another part of the region: a sign
//! assumption cuts a symmetry on one part and not on another (`q1 < 0`
//! keeps both orders of {q1, q2} where q2 < 0 too), or a cubic has three
//! real roots on one side of its discriminant and one on the other. More
//! points are drawn over the region; each whose count differs is checked
//! like q (a part of positive measure), and the class is that of the
//! largest count found.

use crate::algebra::{Budget, Exceeded, QPoly};
use crate::analysis::report::Identifiability;
use crate::analysis::system::generic::Rng;
use crate::analysis::system::identity::{
    identity_system, parameter_values, parametric_identity_system, Side,
};
use crate::analysis::system::param_point::{param_point_scaled, sample_scale};
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::classes::{classify, classify_count};
use crate::analysis::verify::genericity::{capped, must_stop, Outcome};
use crate::analysis::verify::point_check::verify_point;
use crate::model::{StateModel, VarKind};
use num_traits::Signed;

use crate::algebra::Q;

/// Points drawn over the region besides q: a part holding half of the
/// draws is missed with probability 2^-16.
pub const SAMPLES: usize = 16;

/// Per-parameter classes with their numbers of values.
pub type ParamClasses = Vec<(Identifiability, Option<u64>)>;

/// A part of the region: its count at a verified point of it.
#[derive(Clone, Debug)]
pub struct Part {
    pub solutions: Option<u64>,
    pub params: ParamClasses,
    pub point: Vec<Q>,
}

/// What the draws over the region found.
pub enum Exploration {
    /// Every point drawn gave q's count, or was special.
    Same,
    /// Verified parts with other counts (q's part is not among them), and
    /// the count at every point drawn that was solved.
    Parts(Vec<Part>, Vec<(Option<u64>, Vec<Q>)>),
    /// A point gave another count, but could not be checked: the class
    /// is not known for the whole region.
    /// `limit` when that check stopped at one.
    Unsettled {
        why: String,
        limit: Option<Exceeded>,
    },
}

/// Draws `SAMPLES` more points of the region of a state and compares
/// their counts with q's (`found`): of S(q) when finite, of each
/// parameter's values (on the check's slice, with the signs) when not.
/// `count_only`: q's check verified the count alone, so only the counts of
/// S are compared, and a point whose check verifies its count is a part.
#[allow(clippy::too_many_arguments)]
pub fn explore(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    u_star: &[Option<Q>],
    (q0, solved0): (&[Q], &Solved),
    (found, count_only): (&(Option<u64>, &ParamClasses), bool),
    rng: &mut Rng,
    budget: &Budget,
) -> Result<Exploration, Exceeded> {
    let mut parts: Vec<Part> = Vec::new();
    let mut seen: Vec<(Option<u64>, Vec<Q>)> = Vec::new();
    let (found_targets, missed, bound) =
        targets(state, outputs, u_star, (q0, solved0), rng, budget)?;
    let targets = found_targets.points;
    for k in 0..targets.len() + SAMPLES {
        budget.check()?;
        let Some(q) = draw(state, u_star, &targets, k, rng) else {
            continue;
        };
        let (solved, (_, solutions, mut params)) =
            match solve_at(state, (outputs, u_star), &q, count_only, &capped(budget)) {
                Ok(x) => x,
                Err(e) if must_stop(&e) => return Err(e),
                // A point of a part found exactly must be counted.
                Err(e) if k < targets.len() => return Ok(unsolved(state, &q, e)),
                // A draw that cannot be solved in time says nothing.
                Err(_) => continue,
            };
        if solved.quotient.is_some() != found.0.is_some() {
            // Finite at one point, infinite at the other: q' is special
            // (each holds off a proper algebraic subset).
            continue;
        }
        let mut findings = crate::analysis::verify::symmetry_check::Findings::default();
        // q' checked like q (see `point_check::verify_point`).
        let check_here = |params: &ParamClasses, findings: &mut _| {
            verify_point(
                state, outputs, u_star, &q, &solved, params, findings, budget,
            )
        };
        let mut checked = None;
        if found.0.is_none() {
            // An infinite S(q'): its classes with the signs come from the
            // check's slice, not from the eliminants.
            let check = match check_here(&params, &mut findings) {
                Ok(c) => c,
                Err(e) if must_stop(&e) => return Err(e),
                Err(_) => continue,
            };
            match (check.outcome, findings.params.take()) {
                (Outcome::Verified, Some(on_slice)) => params = on_slice,
                (Outcome::Verified, None) => {}
                // Not checked here: this draw says nothing.
                _ => continue,
            }
            checked = Some(check);
        }
        if count_only {
            params = found.1.clone();
        }
        if (solutions, &params) == (found.0, found.1) || known_part(&parts, solutions, &params) {
            seen.push((solutions, q));
            continue;
        }
        let check = match checked {
            Some(c) => c,
            None => match check_here(&params, &mut findings) {
                Ok(c) => c,
                Err(e) if must_stop(&e) => return Err(e),
                Err(e) => return Ok(unsolved(state, &q, e)),
            },
        };
        match check.outcome {
            // A count verified alone is a part whose parameters' classes
            // are not known.
            Outcome::Verified | Outcome::CountOnly
                if check.outcome == Outcome::Verified || solutions.is_some() =>
            {
                if check.outcome == Outcome::CountOnly {
                    params = vec![(Identifiability::Inconclusive, None); params.len()];
                }
                seen.push((solutions, q.clone()));
                parts.push(Part {
                    solutions,
                    params,
                    point: q,
                })
            }
            Outcome::Special => continue,
            _ => {
                return Ok(Exploration::Unsettled {
                    why: format!(
                        "the point {} gives {} solutions, but {}",
                        describe(state, &q),
                        solutions.map_or("other".to_string(), |s| s.to_string()),
                        check.note
                    ),
                    limit: check.limit,
                })
            }
        }
    }
    if let Some(unsettled) = unreached(found_targets.unreached, &parts, found.0) {
        return Ok(unsettled);
    }
    if let Some(why) = missed.filter(|_| found.0.is_some()) {
        if let Some(unsettled) = not_visited(&why, bound, found, &parts) {
            return Ok(unsettled);
        }
    }
    Ok(if parts.is_empty() {
        Exploration::Same
    } else {
        Exploration::Parts(parts, seen)
    })
}

/// Whether a part with this count stands for the point already: one with
/// the same classes, or whose classes were not verified (its count alone).
fn known_part(parts: &[Part], solutions: Option<u64>, params: &ParamClasses) -> bool {
    let unverified = |p: &Part| {
        p.params
            .iter()
            .all(|c| c.0 == Identifiability::Inconclusive)
    };
    parts
        .iter()
        .any(|p| p.solutions == solutions && (&p.params == params || unverified(p)))
}

/// A point of the region that could not be solved or checked: the count
/// there is not known.
fn unsolved(state: &StateModel, q: &[Q], e: Exceeded) -> Exploration {
    Exploration::Unsettled {
        why: format!(
            "the point {} of the region could not be solved or checked ({e})",
            describe(state, q)
        ),
        limit: Some(e),
    }
}

/// The state against itself at `q`, solved and classified (its count
/// alone when `count_only`).
fn solve_at(
    state: &StateModel,
    (outputs, u_star): (&[(QPoly, QPoly)], &[Option<Q>]),
    q: &[Q],
    count_only: bool,
    budget: &Budget,
) -> Result<(Solved, crate::analysis::verify::classes::Classified), Exceeded> {
    let (side_u, side_q) = Side::against_itself(state, outputs, q);
    let solved = Solved::solve(identity_system(&side_u, &side_q, u_star), budget)?;
    let mut scratch = Vec::new();
    let found = match count_only {
        true => classify_count(state, &solved, q, budget, &mut scratch)?,
        false => classify(state, &solved, q, budget, &mut scratch)?,
    };
    Ok((solved, found))
}

/// When the parts of the region were not all visited (`why`): unsettled,
/// unless the most found is the most any part can have (`bound`, the
/// complex solutions at a generic point, for the state and each parameter).
fn not_visited(
    why: &str,
    bound: Option<usize>,
    found: &(Option<u64>, &ParamClasses),
    parts: &[Part],
) -> Option<Exploration> {
    let most = parts
        .iter()
        .filter_map(|p| p.solutions)
        .chain(found.0)
        .max();
    let values = |i: usize| {
        let all = || {
            parts
                .iter()
                .map(|p| &p.params[i])
                .chain(std::iter::once(&found.1[i]))
        };
        all().any(|c| c.0 == Identifiability::Unidentifiable)
            || all().filter_map(|c| c.1).max() == bound.map(|b| b as u64)
    };
    let full = bound.is_some() && most == bound.map(|b| b as u64);
    if full && (0..found.1.len()).all(values) {
        return None;
    }
    Some(Exploration::Unsettled {
        why: format!(
            "the parts of the region where the count may change were not all visited ({why}); the most found is {} solutions{}",
            most.map_or("no".to_string(), |m| m.to_string()),
            bound.map_or(String::new(), |b| format!(", of {b} complex ones"))
        ),
        limit: None,
    })
}

/// The targets of `count_targets` and the cells of the region.
type Targets = (
    crate::analysis::verify::count_targets::Targets,
    Option<String>,
    Option<usize>,
);

/// Points drawn first: where the most solutions found at q as maps keep
/// the signs (`count_targets`), then a point of every part of the region
/// cut by the border polynomials (`cells`), with why the parts were not
/// all visited and the most solutions a part can have.
fn targets(
    state: &StateModel,
    outputs: &[(QPoly, QPoly)],
    u_star: &[Option<Q>],
    (q0, solved0): (&[Q], &Solved),
    rng: &mut Rng,
    budget: &Budget,
) -> Result<Targets, Exceeded> {
    let (side_u, side_q) = Side::against_itself(state, outputs, q0);
    let family = parametric_identity_system(&side_u, &side_q, u_star);
    let values = parameter_values(state, q0);
    let mut found = crate::analysis::verify::count_targets::count_targets(
        state, &family, solved0, &values, rng, budget,
    )?;
    let cells = crate::analysis::verify::cells::state_points(state, &family, solved0, budget)?;
    found.points.extend(cells.points);
    Ok((found, cells.missed, cells.bound))
}

/// The `k`-th point: the targets first, then points drawn at the scales
/// in turn.
fn draw(
    state: &StateModel,
    u_star: &[Option<Q>],
    targets: &[Vec<Q>],
    k: usize,
    rng: &mut Rng,
) -> Option<Vec<Q>> {
    match targets.get(k) {
        Some(t) => Some(t.clone()),
        None => {
            let scale = sample_scale(k - targets.len());
            param_point_scaled(state, u_star, rng, Some(&scale))
        }
    }
}

/// A part with `unreached` solutions that exists but had no rational point
/// to count on, when no point drawn reached that count: the class is not
/// known.
fn unreached(unreached: Option<u64>, parts: &[Part], at_q: Option<u64>) -> Option<Exploration> {
    let c = unreached?;
    let most = parts.iter().filter_map(|p| p.solutions).chain(at_q).max();
    most.is_none_or(|m| m < c).then(|| Exploration::Unsettled {
        why: format!(
            "a part of the region where {c} solutions keep the sign conditions exists (decided exactly), but no rational point of it was found to count them"
        ),
        limit: None,
    })
}

/// The class of a finite count.
pub fn class_of(count: Option<u64>) -> Identifiability {
    match count {
        Some(1) => Identifiability::Global,
        Some(0) | None => Identifiability::Inconclusive,
        Some(_) => Identifiability::Local,
    }
}

/// The largest count of every part, for the state and per parameter.
pub fn largest(q_part: &Part, parts: &[Part]) -> (Option<u64>, ParamClasses) {
    let all = || std::iter::once(q_part).chain(parts);
    let solutions = all().filter_map(|p| p.solutions).max();
    let params = (0..q_part.params.len())
        .map(|i| {
            let values = all().filter_map(|p| p.params[i].1).max();
            let unidentifiable = all().any(|p| p.params[i].0 == Identifiability::Unidentifiable);
            // A part whose values are not known leaves the class unknown,
            // unless another part already has as many as the most
            // solutions (no parameter takes more values than that).
            let unknown = all().any(|p| p.params[i].0 == Identifiability::Inconclusive);
            if unidentifiable {
                (Identifiability::Unidentifiable, None)
            } else if unknown && (values.is_none() || values != solutions) {
                (Identifiability::Inconclusive, None)
            } else {
                (class_of(values), values)
            }
        })
        .collect();
    (solutions, params)
}

/// The parts as text: each count at a point of its part. With it, when
/// there are two counts and the sign of one parameter told them apart at
/// every point drawn, that parameter, whether the smaller count is where
/// it is negative, and the text that says so ("2 solutions where q2 < 0,
/// 1 where q2 > 0"): a guess from the points until the caller checks it.
pub fn describe_parts(
    state: &StateModel,
    q_part: &Part,
    parts: &[Part],
    seen: &[(Option<u64>, Vec<Q>)],
) -> (String, Option<(usize, bool, String)>) {
    let mut all: Vec<&Part> = std::iter::once(q_part).chain(parts).collect();
    all.sort_by_key(|p| std::cmp::Reverse(p.solutions));
    let count = |s: Option<u64>| s.map_or("infinitely many".to_string(), |k| k.to_string());
    if all.iter().all(|p| p.solutions == q_part.solutions) {
        // The same count (an infinite S(q), or as many solutions): the
        // parts differ in a parameter's values.
        let i = (0..q_part.params.len())
            .find(|&i| all.iter().any(|p| p.params[i] != q_part.params[i]))
            .unwrap_or(0);
        all.sort_by_key(|p| std::cmp::Reverse(p.params[i].1));
        let text = all
            .iter()
            .map(|p| {
                let values = match p.params[i].1 {
                    Some(1) => "1 value".to_string(),
                    v => format!("{} values", count(v)),
                };
                format!(
                    "{values} of {} at ({})",
                    state.params[i].name,
                    describe(state, &p.point)
                )
            })
            .collect::<Vec<_>>()
            .join(", ");
        let text = match q_part.solutions {
            Some(k) => format!("{k} solutions on every part, {text}"),
            None => text,
        };
        return (text, None);
    }
    let first = match all[0].solutions {
        Some(1) => "1 solution".to_string(),
        s => format!("{} solutions", count(s)),
    };
    let counts: Vec<Option<u64>> = all.iter().map(|p| p.solutions).collect();
    let mut points: Vec<(Option<u64>, &[Q])> =
        seen.iter().map(|(s, p)| (*s, p.as_slice())).collect();
    points.push((q_part.solutions, &q_part.point));
    points.extend(parts.iter().map(|p| (p.solutions, p.point.as_slice())));
    if counts.len() == 2 && counts[0] != counts[1] {
        for (i, param) in state.params.iter().enumerate() {
            let Some(v) = state.var_index(&VarKind::Param(i)) else {
                continue;
            };
            let negative_of = |c: Option<u64>| -> Option<bool> {
                let signs: Vec<bool> = points
                    .iter()
                    .filter(|(s, _)| *s == c)
                    .map(|(_, p)| p[v].is_negative())
                    .collect();
                let all_same = signs.iter().all(|&x| x == signs[0]);
                (!signs.is_empty() && all_same).then(|| signs[0])
            };
            if let (Some(a), Some(b)) = (negative_of(counts[0]), negative_of(counts[1])) {
                if a != b {
                    let side = |neg: bool| if neg { "< 0" } else { "> 0" };
                    let text = format!(
                        "{first} where {name} {}, {} where {name} {}",
                        side(a),
                        count(counts[1]),
                        side(b),
                        name = param.name
                    );
                    return (by_points(state, &all), Some((i, b, text)));
                }
            }
        }
    }
    (by_points(state, &all), None)
}

/// Each count at a point of its part, the largest first.
fn by_points(state: &StateModel, all: &[&Part]) -> String {
    let count = |s: Option<u64>| s.map_or("infinitely many".to_string(), |k| k.to_string());
    let first = match all[0].solutions {
        Some(1) => "1 solution".to_string(),
        s => format!("{} solutions", count(s)),
    };
    let rest: Vec<String> = all[1..]
        .iter()
        .map(|p| format!("{} at ({})", count(p.solutions), describe(state, &p.point)))
        .collect();
    format!(
        "{first} at ({}), {}",
        describe(state, &all[0].point),
        rest.join(", ")
    )
}

fn describe(state: &StateModel, q: &[Q]) -> String {
    state
        .unknowns()
        .iter()
        .map(|&v| format!("{} = {}", state.vars[v].name, q[v]))
        .collect::<Vec<_>>()
        .join(", ")
}
