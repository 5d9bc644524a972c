//! Whether one state reproduces the explicit outputs of another (Definition
//! 1 of the paper, one direction): the identity system at a generic point
//! of the special state, verified for its whole region.

use crate::algebra::{Exceeded, QPoly};
use crate::analysis::note::Note;
use crate::analysis::system::generic::{input_point, Rng};
use crate::analysis::system::identity::{
    explicit_outputs, identity_system, parameter_values, parametric_identity_system, Side,
};
use crate::analysis::system::param_point::{param_point, param_point_scaled, sample_scale};
use crate::analysis::system::solved::Solved;
use crate::analysis::verify::genericity::{self, Outcome};

use crate::algebra::Budget;
use crate::algebra::Q;
use crate::analysis::system::identity::IdentitySystem;
use crate::analysis::verdict::direction::{
    describe_correspondence, describe_values, not_visited, param_side_values, Direction, Evidence,
};
use crate::analysis::verdict::jets_elsewhere::reproduces_over_region;
use crate::analysis::verify::real_points::{exists_real, persisting};
use crate::model::StateModel;

/// Can state `general` reproduce the output of `special` at a generic
/// point of `special`?
pub(crate) fn reproduces(
    d: &Direction,
    notes: &mut Vec<Note>,
    evidence: &mut Evidence,
) -> Result<Option<bool>, Exceeded> {
    let Direction {
        model,
        special,
        general,
        options,
        budget,
    } = *d;
    let (Some(gs), Some(gg)) = (
        explicit_outputs(model, special, budget)?,
        explicit_outputs(model, general, budget)?,
    ) else {
        return reproduces_over_region(d, notes, evidence);
    };
    let mut rng = Rng::for_task(options.seed, &format!("{}|{}", special.name, general.name));
    let u_s = input_point(special, &mut rng);
    let Some(mut p) = param_point(special, &u_s, &mut rng) else {
        notes.push(Note::text(format!(
            "no generic point found for {}",
            special.name
        )));
        return Ok(None);
    };
    let u_g = input_point(general, &mut rng);
    // A point found special (see `genericity`) is replaced by a new draw.
    const DRAWS: usize = 3;
    for draw in 1..=DRAWS {
        let unknown = Side {
            state: general,
            outputs: &gg,
            point: None,
        };
        let fixed = Side {
            state: special,
            outputs: &gs,
            point: Some(&p),
        };
        let sys = identity_system(&unknown, &fixed, &u_g);
        let solved = Solved::solve(sys, budget)?;
        let known = param_side_values(special, &p);
        let (found, point) = exists_real(&solved, &known, &mut rng, budget)?;
        if found.is_none() {
            notes.push(Note::text(format!(
                "could not decide whether {} reproduces {}: the system is positive-dimensional and no real point was found",
                general.name, special.name
            )));
            return Ok(found);
        }
        let family = parametric_identity_system(&unknown, &fixed, &u_g);
        let values = parameter_values(special, &p);
        let mut check = genericity::check(&family, &values, &solved, "p", budget)?;
        if check.outcome == Outcome::Special && draw < DRAWS {
            if let Some(next) = param_point(special, &u_s, &mut rng) {
                notes.push(Note::text(format!(
                    "the point p of {} drawn for {} was special ({}); drawn again",
                    special.name, general.name, check.note
                )));
                p = next;
                continue;
            }
        }
        if found == Some(true) && solved.dim != Some(0) && check.outcome == Outcome::Verified {
            // The dimension is generic; the real point must persist too.
            check = persisting(check, &family, &values, &solved, &known, &point, budget)?;
        }
        if check.outcome == Outcome::Verified {
            check = crate::analysis::verify::input_conditions::with_input_conditions(
                check,
                &solved.system,
                notes,
                budget,
            )?;
        }
        let what = if found == Some(true) {
            "reproduces"
        } else {
            "cannot reproduce"
        };
        notes.push(check.to_note(&format!(
            "{} {what} {} at p = ({}) of seed {}; ",
            general.name,
            special.name,
            describe_values(special, &p),
            options.seed,
        )));
        evidence.verified = Some(check.outcome == Outcome::Verified);
        let at = (&family, &solved, &values[..], &known[..]);
        let mut exact = exact_over_region(d, (found, check.outcome), at, &point, notes)?;
        if exact == Some(false) {
            return Ok(exact);
        }
        if found == Some(true) && exact.is_none() {
            // "Reproduces" must hold over the whole region of `special`,
            // not only near p (`y = c*x` against `y = u^2*x`: c > 0 alone).
            if let Some((answer, note)) = elsewhere(d, (&gs, &gg), (&u_s, &u_g), at, &mut rng)? {
                notes.push(note);
                if answer != Some(true) {
                    evidence.verified = Some(answer.is_some());
                    return Ok(answer);
                }
                exact = answer;
            }
        }
        if found == Some(true) && check.outcome == Outcome::Verified && exact.is_none() {
            notes.push(sampled(special, general));
        }
        if found == Some(true) {
            evidence.sample = sample(special, general, &p, &solved, point.as_ref(), budget)?;
            evidence.map = Some(map_evidence(
                special, &p, &family, &values, &solved, point, budget,
            )?);
        }
        return Ok(found);
    }
    unreachable!("the last draw returns")
}

/// The note of a "reproduces" checked at points drawn over the region.
fn sampled(special: &StateModel, general: &StateModel) -> Note {
    Note::text(format!(
        "{} reproduces {} at each of {} more points drawn over the region of {}",
        general.name,
        special.name,
        crate::analysis::verify::regions::SAMPLES,
        special.name
    ))
}

/// Whether the identity system's one solution, a rational map σ of the
/// special state's parameters, keeps the general state's sign conditions
/// over the whole region of the special state, decided exactly
/// (`region_maps`); `None` when there is no such map or it was not decided.
/// Solutions not finitely many: one of them that is a map (`one_map`).
fn exact_over_region(
    d: &Direction,
    at_p: (Option<bool>, Outcome),
    (family, solved, values, known): (&IdentitySystem, &Solved, &[Q], &[Q]),
    point: &Option<Vec<Q>>,
    notes: &mut Vec<Note>,
) -> Result<Option<bool>, Exceeded> {
    use crate::analysis::verify::region_maps::{decide, OverRegion};
    if at_p != (Some(true), Outcome::Verified) {
        return Ok(None);
    }
    if solved.dim != Some(0) {
        return one_map(d, (family, solved, values, known), point, notes);
    }
    let (special, general) = (d.special, d.general);
    let order = crate::algebra::MonomialOrder::Grevlex;
    let describe = |g: &QPoly| g.display_with(&family.names, &order);
    Ok(
        match decide(special, family, (solved, values), describe, d.budget)? {
            Some(OverRegion::Reproduces) => {
                notes.push(Note::text(format!(
                "{} reproduces {} over the whole region of {}: the solutions of the identity system are maps of the parameters of {}, and almost everywhere in the region one keeps every sign condition of {} (decided exactly: the part where all break one has no real point)",
                general.name, special.name, special.name, special.name, general.name
            )));
                Some(true)
            }
            Some(OverRegion::Fails(g)) => {
                notes.push(Note::text(format!(
                "{} cannot reproduce {} on a part of positive measure of its region: the solutions of the identity system are maps of the parameters of {}, and there each breaks a sign condition (`{g} > 0`; a real point of that open part was found exactly)",
                general.name, special.name, special.name
            )));
                Some(false)
            }
            None => None,
        },
    )
}

/// A fibre that is not finite: whether a real solution at p is a map of
/// p that keeps the general state's signs over the whole region
/// (`region_maps::one_map_over_region`); `Some(true)` then, else `None`.
fn one_map(
    d: &Direction,
    (family, solved, values, known): (&IdentitySystem, &Solved, &[Q], &[Q]),
    point: &Option<Vec<Q>>,
    notes: &mut Vec<Note>,
) -> Result<Option<bool>, Exceeded> {
    use crate::analysis::verify::region_maps::{one_map_over_region, OverRegion};
    let order = crate::algebra::MonomialOrder::Grevlex;
    let describe = |g: &QPoly| g.display_with(&family.names, &order);
    let (special, general) = (d.special, d.general);
    let found = one_map_over_region(
        special,
        family,
        (solved, values, known),
        point,
        describe,
        d.budget,
    )?;
    Ok((found == Some(OverRegion::Reproduces)).then(|| {
        notes.push(Note::text(format!(
            "{} reproduces {} over the whole region of {}: a real solution at p is a map of the parameters of {} that solves the identity system for every point, and almost everywhere in the region it keeps every sign condition of {} (decided exactly)",
            general.name, special.name, special.name, special.name, general.name
        )));
        true
    }))
}

/// Explicit outputs: (output, its expression) pairs.
type Outputs<'a> = &'a [(QPoly, QPoly)];

/// Whether `general` fails to reproduce `special` on some part of the
/// latter's region: points drawn over it, each solved; a point with no
/// real solution whose check says the same holds near it is a part of
/// positive measure (`Some(false)`); one that cannot be checked leaves
/// the answer open (`None`). `None` overall: no such point was found.
pub(crate) fn elsewhere(
    d: &Direction,
    (gs, gg): (Outputs, Outputs),
    (u_s, u_g): (&[Option<Q>], &[Option<Q>]),
    (family, solved, values0, _): (&IdentitySystem, &Solved, &[Q], &[Q]),
    rng: &mut Rng,
) -> Result<Option<(Option<bool>, Note)>, Exceeded> {
    use genericity::{capped, must_stop};
    let (special, general, budget) = (d.special, d.general, d.budget);
    use crate::analysis::verify::sliced_cells::{reproduces_by_slices, Sliced};
    let mut region = crate::analysis::verify::cells::state_points(special, family, solved, budget)?;
    if !region.finite {
        // Not finitely many: a finite slice of the solutions may show them
        // real on every part; else the parts where a slice has none are
        // tried first.
        match reproduces_by_slices(special, family, values0, budget)? {
            Sliced::Reproduces => return Ok(Some((Some(true), sliced_note(special, general)))),
            Sliced::Candidates(points, stopped) => {
                region.points = points;
                if let (Some(why), Some(limit)) = (&mut region.missed, stopped) {
                    why.push_str(&format!("; its slices were not decided: {limit}"));
                }
            }
        }
    }
    let cells = &region.points;
    // First a point of every part where the answer may change (`cells`),
    // then points drawn at random.
    let first = cells.len();
    for k in 0..first + crate::analysis::verify::regions::SAMPLES {
        budget.check()?;
        let scale = sample_scale(k.saturating_sub(first));
        let Some(p) = (match cells.get(k) {
            Some(c) => Some(c.clone()),
            None => param_point_scaled(special, u_s, rng, Some(&scale)),
        }) else {
            continue;
        };
        let unknown = Side {
            state: general,
            outputs: gg,
            point: None,
        };
        let fixed = Side {
            state: special,
            outputs: gs,
            point: Some(&p),
        };
        let step = capped(budget);
        let known = param_side_values(special, &p);
        let solved = Solved::solve(identity_system(&unknown, &fixed, u_g), &step)
            .and_then(|s| exists_real(&s, &known, rng, &step).map(|(found, _)| (s, found)));
        let solved = match solved {
            // At a part's point of small height, no real point of solutions
            // that are not finitely many may be a coincidence of that point
            // (m strictly between k and c at k = c): only a finite set's
            // count persists near it.
            Ok((s, Some(false))) if k < first && s.dim != Some(0) => continue,
            Ok((s, Some(false))) => s,
            Ok(_) => continue,
            Err(e) if must_stop(&e) => return Err(e),
            // A point of a part of the region found exactly must be decided.
            Err(e) if k < first => {
                return Ok(Some((
                    None,
                    Note::text(format!(
                        "whether {} reproduces {} at p' = ({}), a point of a part of its region, is not known: its system could not be solved ({e})",
                        general.name,
                        special.name,
                        describe_values(special, &p)
                    )),
                )))
            }
            Err(_) => continue,
        };
        let family = parametric_identity_system(&unknown, &fixed, u_g);
        let values = parameter_values(special, &p);
        let check = genericity::check(&family, &values, &solved, "p", budget)?;
        let at = format!(
            "{} cannot reproduce {} at p' = ({})",
            general.name,
            special.name,
            describe_values(special, &p)
        );
        return Ok(Some(match check.outcome {
            Outcome::Verified => (
                Some(false),
                Note::text(format!(
                    "{at}, another part of its region; {}, so not on a part of positive measure",
                    check.note
                )),
            ),
            Outcome::Special => continue,
            _ => (
                None,
                check.to_note(&format!(
                    "{at}, and whether that holds on a part of positive measure is unknown: "
                )),
            ),
        }));
    }
    Ok(region
        .missed
        .map(|why| (None, not_visited(special, general, &why))))
}

/// The note of a "reproduces" shown by a slice (`sliced_cells`).
fn sliced_note(special: &StateModel, general: &StateModel) -> Note {
    Note::text(format!(
        "{} reproduces {} over the whole region of {}: its solutions with their free unknowns fixed (at constants or multiples of a parameter) are finitely many, and real, keeping the sign conditions, at a point of every part of the region where their number may change (decided exactly)",
        general.name, special.name, special.name
    ))
}

/// How the general state reproduces the special one: a map is shown only
/// when it is one (its coordinates, read as ±p_j, ±1 or 0, solve the
/// family for every p', not a coincidence of values at p); else the
/// solution set is named.
fn map_evidence(
    special: &StateModel,
    p: &[Q],
    family: &IdentitySystem,
    values: &[Q],
    solved: &Solved,
    point: Option<Vec<Q>>,
    budget: &Budget,
) -> Result<String, Exceeded> {
    use crate::analysis::verify::region_maps::{over_region_by_maps, OverRegion};
    let k = solved.system.nunknowns();
    let sigma = match &point {
        Some(x) => crate::analysis::verify::persistence::persistent_map(
            family,
            &x[..k],
            values,
            true,
            budget,
        )?,
        None => None,
    };
    let map = match point {
        Some(x) if sigma.is_some() => describe_correspondence(special, p, &solved.system, &x),
        _ => None,
    };
    // The map is the witness only where it keeps the general state's
    // signs over the whole region (decided exactly); else it holds near p.
    let whole = match &sigma {
        Some(s) => {
            let describe =
                |g: &QPoly| g.display_with(&family.names, &crate::algebra::MonomialOrder::Grevlex);
            let step = crate::analysis::verify::genericity::capped(budget);
            match over_region_by_maps(special, family, std::slice::from_ref(s), describe, &step) {
                Ok(found) => found == Some(OverRegion::Reproduces),
                Err(e) if crate::analysis::verify::genericity::must_stop(&e) => return Err(e),
                Err(_) => false,
            }
        }
        None => false,
    };
    let solving = match solved.dim {
        Some(0) => "the parameters solving the identity system (finitely many)".to_string(),
        Some(dim) => {
            format!("the parameters solving the identity system (a set of dimension {dim})")
        }
        None => "the parameters solving the identity system".into(),
    };
    Ok(match (map, whole) {
        (Some(m), true) => m,
        (Some(m), false) => format!(
            "{}; near p: {m})",
            solving.strip_suffix(')').unwrap_or(&solving)
        ),
        (None, _) => solving,
    })
}

/// A sample for `verdict::classes`: the point found, or else a rational
/// solution (`e2 = e0 - 2` is no ±value of p, so none was returned).
fn sample(
    special: &StateModel,
    general: &StateModel,
    p: &[Q],
    solved: &Solved,
    point: Option<&Vec<Q>>,
    budget: &Budget,
) -> Result<Option<crate::analysis::report::Correspondence>, Exceeded> {
    let x = match point {
        Some(x) => Some(x.clone()),
        None => rational_solution(solved, budget)?,
    };
    Ok(x.map(|x| {
        crate::analysis::verdict::direction::correspondence(special, general, p, &solved.system, &x)
    }))
}

/// A real solution of a zero-dimensional system whose coordinates are
/// rational, each read off its value polynomial's factors of degree 1 or 2
/// and the whole point checked (`solutions_among`, signs included);
/// `None` when there is none such or the system is not zero-dimensional.
fn rational_solution(solved: &Solved, budget: &Budget) -> Result<Option<Vec<Q>>, Exceeded> {
    use crate::analysis::system::maps::{satisfies_signs, solutions_among};
    use num_traits::{Signed, Zero};
    let Some(quotient) = solved.quotient.as_ref().filter(|_| solved.dim == Some(0)) else {
        return Ok(None);
    };
    let n = solved.system.nvars();
    let sqrt = |d: &Q| -> Option<Q> {
        if d.is_negative() {
            return None;
        }
        let (a, b) = (d.numer().sqrt(), d.denom().sqrt());
        (&(&a * &a) == d.numer() && &(&b * &b) == d.denom()).then(|| Q::new(a, b))
    };
    let mut values: Vec<Q> = Vec::new();
    for r in 0..solved.system.nunknowns() {
        let mu = quotient
            .value_polynomial(&QPoly::q_var(n, r), budget)?
            .squarefree_part();
        match mu.degree() {
            Some(1) => values.push(-mu.coeff(0) / mu.coeff(1)),
            Some(2) => {
                let (a, b, c) = (mu.coeff(2), mu.coeff(1), mu.coeff(0));
                let two_a = &a + &a;
                if let Some(s) = sqrt(&(&b * &b - Q::from_integer(4.into()) * &a * &c)) {
                    values.push((-&b + &s) / &two_a);
                    values.push((-&b - &s) / &two_a);
                }
            }
            _ => {}
        }
    }
    values.retain(|v| !v.is_zero());
    let found = solutions_among(solved, &values, budget)?;
    Ok(found.and_then(|f| f.into_iter().find(|p| satisfies_signs(solved, p))))
}
