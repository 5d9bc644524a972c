//! The identity system: the complete set of polynomial equations saying
//! that one state's output function, with unknown parameters, equals a
//! fixed output function G(q, u) for every input u.
//!
//! For explicit outputs y = N/D: N(p,u) D(q,u) - N(q,u) D(p,u) must vanish
//! identically in u modulo sin^2 = 1 - cos^2; after reducing every sin^2
//! the monomials in the inputs and their (cos, sin) are linearly
//! independent functions, so the coefficient of each is an equation in p.
//! Added: H(p) = 0, the `!=` assumptions and D(p, u*) != 0 as Rabinowitsch
//! equations z*a - 1, and the sign assumptions as conditions for counting.

use crate::algebra::{Budget, Exceeded, Monomial, QPoly};
use crate::analysis::form::io_form::IoFormError;
use crate::analysis::note::Note;
use crate::model::{Model, StateModel};
use crate::syntax::ast::Relation;
use num_traits::{One, Zero};
use std::collections::BTreeMap;

use crate::algebra::Q;
use crate::analysis::system::variables::{input_key, InputKey};

/// Marks the notes of conditions at the input point as checked, once
/// `input_conditions::input_point_conditions_hold` has.
pub fn mark_input_conditions_checked(notes: &mut [Note]) {
    for n in notes.iter_mut() {
        if let Note::InputCondition { checked, .. } = n {
            *checked = true;
        }
    }
}

/// The outputs as fractions `num / den` in the state's ring, when every
/// output enters the sensor equations linearly (the explicit input-output
/// form, see `io_form`); `None` when some output does not.
pub fn explicit_outputs(
    model: &Model,
    state: &StateModel,
    budget: &Budget,
) -> Result<Option<Vec<(QPoly, QPoly)>>, Exceeded> {
    let form = match crate::analysis::form::io_form::input_output_form_within(model, state, budget)
    {
        Ok(form) => form,
        Err(IoFormError::Exceeded(e)) => return Err(e),
        Err(_) => return Ok(None),
    };
    Ok(form.explicit.map(|g| {
        g.iter()
            .map(|r| (r.num().clone(), r.den().clone()))
            .collect()
    }))
}

/// The polynomial system of one identity G_T(p, u) = G_S(q, u).
#[derive(Clone, Debug)]
pub struct IdentitySystem {
    /// The unknown state's variables (indices into its `vars`), in the
    /// order of the solve ring's first variables.
    pub unknowns: Vec<usize>,
    /// Names of the solve ring's variables: the unknowns, then z1, z2, ...
    pub names: Vec<String>,
    /// Coefficient equations and H(p), in the solve ring.
    pub equations: Vec<QPoly>,
    /// The polynomials assumed non-zero (in the solve ring, no z).
    pub nonzero: Vec<QPoly>,
    /// Conditions `> 0` for counting real solutions.
    pub positive: Vec<QPoly>,
    /// Caveats (a random input point used for a condition).
    pub notes: Vec<Note>,
    /// The coefficient equations keyed by input monomial (for display).
    pub coefficient_count: usize,
    /// The non-zero conditions that involve inputs, which the system only
    /// imposes at the random input point u*.
    pub input_conditions: Vec<InputCondition>,
    /// The `!=` conditions that involve no input (in the solve ring).
    pub plain_nonzero: Vec<QPoly>,
    /// Trailing ring variables for the fixed side's parameters when it is
    /// kept symbolic (`parametric_identity_system`), after the z's; 0 when
    /// the fixed side is a point.
    pub parameters: usize,
}

impl IdentitySystem {
    pub fn nvars(&self) -> usize {
        self.names.len()
    }
    pub fn nunknowns(&self) -> usize {
        self.unknowns.len()
    }
    /// Every generator: the equations and z_k * a_k - 1.
    pub fn generators(&self) -> Vec<QPoly> {
        let n = self.nvars();
        let k = self.nunknowns();
        let mut g = self.equations.clone();
        for (i, a) in self.nonzero.iter().enumerate() {
            let z = QPoly::q_var(n, k + i);
            g.push(&z.mul(a) - &QPoly::from_i64(n, 1));
        }
        g
    }
    /// The index in the solve ring of a state variable, if an unknown.
    pub fn ring_index(&self, state_var: usize) -> Option<usize> {
        self.unknowns.iter().position(|&v| v == state_var)
    }
}

/// A condition `c(p, u) ≢ 0` that the system imposes as `c(p, u*) != 0`.
#[derive(Clone, Debug)]
pub struct InputCondition {
    /// How the condition reads in the source (`the denominator ...`).
    pub what: String,
    /// c(p, u*), in the solve ring.
    pub at_point: QPoly,
    /// The coefficients of c as a polynomial in the inputs (modulo
    /// sin^2 + cos^2 = 1), in the solve ring: c ≢ 0 iff one is non-zero.
    pub coefficients: Vec<QPoly>,
}

/// The output function of a state at a parameter point, or with its
/// parameters left unknown, mapped into a common ring.
pub struct Side<'a> {
    pub state: &'a StateModel,
    /// The fractions num/den of each output, in `state`'s ring.
    pub outputs: &'a [(QPoly, QPoly)],
    /// Values of the parameter-side variables (the fixed side), or `None`
    /// for the unknown side.
    pub point: Option<&'a [Q]>,
}

impl<'a> Side<'a> {
    /// A state against itself at `q`: the unknown side p and the fixed
    /// side q, for S(q) = { p : outputs(p) ≡ outputs(q) }.
    pub fn against_itself(
        state: &'a StateModel,
        outputs: &'a [(QPoly, QPoly)],
        q: &'a [Q],
    ) -> (Side<'a>, Side<'a>) {
        let side = |point| Side {
            state,
            outputs,
            point,
        };
        (side(None), side(Some(q)))
    }
}

/// Builds the identity system `unknown(p) ≡ fixed(q)` in the inputs.
/// `u_star` is the random input point (in the unknown state's ring) for
/// conditions that involve inputs.
pub fn identity_system(
    unknown: &Side<'_>,
    fixed: &Side<'_>,
    u_star: &[Option<Q>],
) -> IdentitySystem {
    build(unknown, fixed, u_star, None)
}

/// The same system with the fixed side's parameters left as variables
/// (the ring's last `parameters` variables, after the z's) and its
/// constraints H(q) added: the family of which `identity_system` at a
/// point q is the fibre. Substituting q for them gives the point's
/// generators, up to scalar factors.
pub fn parametric_identity_system(
    unknown: &Side<'_>,
    fixed: &Side<'_>,
    u_star: &[Option<Q>],
) -> IdentitySystem {
    let fixed_vars = fixed.state.unknowns();
    build(unknown, fixed, u_star, Some(fixed_vars))
}

/// The values, at a point of the fixed state, of the parameters of
/// `parametric_identity_system`.
pub fn parameter_values(fixed: &StateModel, point: &[Q]) -> Vec<Q> {
    fixed.unknowns().iter().map(|&v| point[v].clone()).collect()
}

fn build(
    unknown: &Side<'_>,
    fixed: &Side<'_>,
    u_star: &[Option<Q>],
    symbolic: Option<&[usize]>,
) -> IdentitySystem {
    let ring = Ring::new(unknown.state, fixed, u_star, symbolic);
    let coeffs = ring.coefficients(unknown.outputs, fixed.outputs);
    let conditions = ring.conditions(unknown.outputs);
    ring.assemble(coeffs, conditions)
}

/// The ring an identity system is built in: `t`'s unknowns, the fixed
/// side's symbolic parameters (for a family), then one variable per input
/// key of either state.
struct Ring<'a> {
    t: &'a StateModel,
    fixed_state: &'a StateModel,
    fixed_point: Option<&'a [Q]>,
    symbolic: Option<&'a [usize]>,
    u_star: &'a [Option<Q>],
    unknowns: Vec<usize>,
    /// Unknowns, symbolic parameters, both (the coefficients' variables).
    k: usize,
    kq: usize,
    kc: usize,
    keys: Vec<InputKey>,
    /// Variables of the whole ring.
    big: usize,
    /// The (cos, sin) variable pairs of the input keys.
    pairs: Vec<(usize, usize)>,
}

/// The conditions of an identity system, in the unknowns only.
#[derive(Default)]
struct SideConditions {
    notes: Vec<Note>,
    nonzero: Vec<QPoly>,
    positive: Vec<QPoly>,
    input_conditions: Vec<(String, QPoly, Vec<QPoly>)>,
    plain_nonzero: Vec<QPoly>,
}

impl<'a> Ring<'a> {
    fn new(
        t: &'a StateModel,
        fixed: &Side<'a>,
        u_star: &'a [Option<Q>],
        symbolic: Option<&'a [usize]>,
    ) -> Self {
        let unknowns = t.unknowns();
        let k = unknowns.len();
        // Symbolic fixed parameters sit after the unknowns while the
        // coefficients are collected.
        let kq = symbolic.map_or(0, |f| f.len());
        let kc = k + kq;
        let mut keys: Vec<InputKey> = Vec::new();
        for st in [t, fixed.state] {
            for v in 0..st.nvars() {
                if let Some(key) = input_key(st, v) {
                    if !keys.contains(&key) {
                        keys.push(key);
                    }
                }
            }
        }
        keys.sort();
        let pairs: Vec<(usize, usize)> = keys
            .iter()
            .enumerate()
            .filter_map(|(ci, key)| match key {
                InputKey::Cos(i) => keys
                    .iter()
                    .position(|x| *x == InputKey::Sin(*i))
                    .map(|si| (kc + ci, kc + si)),
                _ => None,
            })
            .collect();
        Ring {
            t,
            fixed_state: fixed.state,
            fixed_point: fixed.point,
            symbolic,
            u_star,
            unknowns: unknowns.to_vec(),
            k,
            kq,
            kc,
            big: kc + keys.len(),
            keys,
            pairs,
        }
    }

    /// A polynomial of `st` in the ring; `fixed_side`: `st` is the fixed
    /// state, at its point or symbolic.
    fn map_state(&self, st: &StateModel, fixed_side: bool, p: &QPoly) -> QPoly {
        let (k, kc, big) = (self.k, self.kc, self.big);
        let mut values: Vec<Option<QPoly>> = vec![None; st.nvars()];
        let mut keep: Vec<Option<usize>> = vec![None; st.nvars()];
        for v in 0..st.nvars() {
            if let Some(key) = input_key(st, v) {
                keep[v] = Some(kc + self.keys.iter().position(|x| *x == key).unwrap());
            } else if st.is_param_side(v) {
                match (fixed_side, self.symbolic, self.fixed_point) {
                    (true, Some(fv), _) => match fv.iter().position(|&w| w == v) {
                        Some(i) => keep[v] = Some(k + i),
                        None => values[v] = Some(QPoly::zero(big)),
                    },
                    (true, None, Some(q)) => values[v] = Some(QPoly::constant(big, q[v].clone())),
                    (true, None, None) => unreachable!("a fixed side has a point or is symbolic"),
                    (false, ..) => match self.unknowns.iter().position(|&w| w == v) {
                        Some(i) => keep[v] = Some(i),
                        // A plain angle variable that occurs nowhere.
                        None => values[v] = Some(QPoly::zero(big)),
                    },
                }
            } else {
                values[v] = Some(QPoly::zero(big));
            }
        }
        p.substitute(&values, &keep, big)
    }

    /// The coefficients, in the inputs, of each output's identity
    /// N_t D_f - N_f D_t, keyed by (output, input exponents).
    fn coefficients(
        &self,
        outputs_t: &[(QPoly, QPoly)],
        outputs_f: &[(QPoly, QPoly)],
    ) -> BTreeMap<Vec<u32>, Vec<QPoly>> {
        let mut coeffs: BTreeMap<Vec<u32>, Vec<QPoly>> = BTreeMap::new();
        for (o, (nt, dt)) in outputs_t.iter().enumerate() {
            let (nf, df) = &outputs_f[o];
            let nt = self.map_state(self.t, false, nt);
            let dt = self.map_state(self.t, false, dt);
            let nf = self.map_state(self.fixed_state, true, nf);
            let df = self.map_state(self.fixed_state, true, df);
            let e = nt.mul(&df).sub(&nf.mul(&dt));
            let e = crate::analysis::form::trig_form::reduce_sin_squares(&e, &self.pairs);
            for (inputs, coefficient) in coefficients_in_inputs(&e, self.kc) {
                let mut key = vec![o as u32];
                key.extend(inputs);
                coeffs.entry(key).or_default().push(coefficient);
            }
        }
        coeffs
    }

    fn involves_inputs(&self, p: &QPoly) -> bool {
        p.vars().iter().any(|&v| !self.t.is_param_side(v))
    }

    /// A polynomial of `t` in the unknowns only, the inputs at u*; a note
    /// when that makes a condition on the inputs one at a point.
    fn to_small(&self, p: &QPoly, notes: &mut Vec<Note>, what: &str) -> QPoly {
        let t = self.t;
        let mut values: Vec<Option<QPoly>> = vec![None; t.nvars()];
        let mut keep: Vec<Option<usize>> = vec![None; t.nvars()];
        for v in 0..t.nvars() {
            if let Some(i) = self.unknowns.iter().position(|&w| w == v) {
                keep[v] = Some(i);
            } else {
                let val = self.u_star[v].clone().unwrap_or_else(Q::zero);
                values[v] = Some(QPoly::constant(self.k, val));
            }
        }
        if self.involves_inputs(p) {
            notes.push(Note::InputCondition {
                what: what.to_string(),
                checked: false,
            });
        }
        p.substitute(&values, &keep, self.k)
    }

    /// The coefficients of a condition as a polynomial in the inputs.
    fn in_inputs(&self, p: &QPoly) -> Vec<QPoly> {
        let e = crate::analysis::form::trig_form::reduce_sin_squares(
            &self.map_state(self.t, false, p),
            &self.pairs,
        );
        // Only the unknowns occur: the fixed side's block is empty here.
        let k = self.k;
        let to_unknowns: Vec<usize> = (0..self.kc).map(|i| if i < k { i } else { 0 }).collect();
        coefficients_in_inputs(&e, self.kc)
            .into_values()
            .map(|c| c.rename_vars(&to_unknowns, k))
            .collect()
    }

    /// The assumptions of `t` and the denominators of its outputs as
    /// conditions on the unknowns.
    fn conditions(&self, outputs_t: &[(QPoly, QPoly)]) -> SideConditions {
        let mut c = SideConditions::default();
        let names_t = self.t.var_names();
        for a in &self.t.assumptions {
            let text = a
                .poly
                .display_with(&names_t, &crate::algebra::MonomialOrder::Grevlex);
            let small = self.to_small(&a.poly, &mut c.notes, &text);
            if self.involves_inputs(&a.poly) {
                c.input_conditions
                    .push((text.clone(), small.clone(), self.in_inputs(&a.poly)));
            } else if a.relation == Relation::NonZero {
                c.plain_nonzero.push(small.clone());
            }
            match a.relation {
                Relation::NonZero => push_nonzero(&mut c.nonzero, small),
                Relation::Positive | Relation::Negative => {
                    let small = if a.relation == Relation::Negative {
                        small.neg()
                    } else {
                        small
                    };
                    if a.poly.vars().iter().all(|&v| self.t.is_param_side(v)) {
                        if !small.is_constant() {
                            c.positive.push(small.clone());
                        }
                    } else {
                        // A sign condition that depends on the inputs: kept
                        // only as non-vanishing.
                        push_nonzero(&mut c.nonzero, small);
                    }
                }
            }
        }
        for (_, dt) in outputs_t.iter() {
            let text = dt.display_with(&names_t, &crate::algebra::MonomialOrder::Grevlex);
            let what = format!("the denominator {text}");
            let small = self.to_small(dt, &mut c.notes, &what);
            if self.involves_inputs(dt) {
                c.input_conditions
                    .push((what, small.clone(), self.in_inputs(dt)));
            } else {
                c.plain_nonzero.push(small.clone());
            }
            push_nonzero(&mut c.nonzero, small);
        }
        c.notes.dedup();
        c
    }

    /// The system: the coefficient equations and H in the unknowns, one
    /// Rabinowitsch variable z per non-zero condition, then the symbolic
    /// parameters with the fixed side's H.
    fn assemble(self, coeffs: BTreeMap<Vec<u32>, Vec<QPoly>>, c: SideConditions) -> IdentitySystem {
        let SideConditions {
            mut notes,
            nonzero,
            positive,
            input_conditions,
            plain_nonzero,
        } = c;
        let (k, kq, kc) = (self.k, self.kq, self.kc);
        let nz = nonzero.len();
        let n = k + nz + kq;
        let lift = |p: &QPoly| -> QPoly {
            let map: Vec<usize> = (0..k).collect();
            p.rename_vars(&map, n)
        };
        // Unknowns stay first; symbolic parameters go after the z's.
        let coefficient_map: Vec<usize> = (0..kc).map(|i| if i < k { i } else { i + nz }).collect();
        let mut equations: Vec<QPoly> = Vec::new();
        let mut coefficient_count = 0;
        for (_, polys) in coeffs {
            for p in polys {
                if !p.is_zero() {
                    let p = p.rename_vars(&coefficient_map, n).primitive();
                    if !equations.contains(&p) {
                        equations.push(p);
                        coefficient_count += 1;
                    }
                }
            }
        }
        for h in self.t.param_equations() {
            let small = self.to_small(h, &mut notes, "H");
            let p = lift(&small);
            if !p.is_zero() && !equations.contains(&p) {
                equations.push(p);
            }
        }
        let t = self.t;
        let mut names: Vec<String> = self
            .unknowns
            .iter()
            .map(|&v| t.vars[v].name.clone())
            .collect();
        for i in 0..nz {
            names.push(format!("z{}", i + 1));
        }
        if let Some(fv) = self.symbolic {
            // H(q) and the trig identities of the fixed side's angles.
            let fs = self.fixed_state;
            let mut keep: Vec<Option<usize>> = vec![None; fs.nvars()];
            let mut values: Vec<Option<QPoly>> = vec![None; fs.nvars()];
            for v in 0..fs.nvars() {
                match fv.iter().position(|&w| w == v) {
                    Some(j) => keep[v] = Some(k + nz + j),
                    None => values[v] = Some(QPoly::zero(n)),
                }
            }
            for h in fs.param_equations() {
                let p = h.substitute(&values, &keep, n).primitive();
                if !p.is_zero() && !equations.contains(&p) {
                    equations.push(p);
                }
            }
            names.extend(fv.iter().map(|&v| format!("{}_q", fs.vars[v].name)));
        }
        IdentitySystem {
            unknowns: self.unknowns,
            names,
            equations,
            nonzero: nonzero.iter().map(&lift).collect(),
            positive: positive.iter().map(&lift).collect(),
            notes,
            coefficient_count,
            input_conditions: input_conditions
                .into_iter()
                .map(|(what, at_point, coefficients)| InputCondition {
                    what,
                    at_point: lift(&at_point),
                    coefficients: coefficients.iter().map(&lift).collect(),
                })
                .collect(),
            plain_nonzero: plain_nonzero.iter().map(&lift).collect(),
            parameters: kq,
        }
    }
}

/// The coefficients of `e` as a polynomial in its variables from `kc` on
/// (the inputs), keyed by their exponents; each is a polynomial in the
/// first `kc` variables.
fn coefficients_in_inputs(e: &QPoly, kc: usize) -> BTreeMap<Vec<u32>, QPoly> {
    let mut by_input: BTreeMap<Vec<u32>, Vec<(Monomial, Q)>> = BTreeMap::new();
    for (m, c) in e.terms() {
        let mut pm = m.0[..kc].to_vec();
        pm.resize(kc, 0);
        by_input
            .entry(m.0[kc..].to_vec())
            .or_default()
            .push((Monomial(pm), c.clone()));
    }
    by_input
        .into_iter()
        .map(|(key, terms)| (key, QPoly::from_terms(kc, terms)))
        .collect()
}

/// `1` as a rational.
pub fn one() -> Q {
    Q::one()
}

/// Adds a parameter-only sign assumption (`p > 0` or `p < 0`) as `±p > 0`
/// to `positive` and as non-zero to `nonzero`: saturating by it removes
/// complex components on its zero set (a degenerate conic with r = 0, say)
/// that no real answer can use.
pub fn push_sign(nonzero: &mut Vec<QPoly>, positive: &mut Vec<QPoly>, p: QPoly, rel: Relation) {
    let p = if rel == Relation::Negative {
        p.neg()
    } else {
        p
    };
    if !p.is_constant() {
        push_nonzero(nonzero, p.clone());
        positive.push(p);
    }
}

/// Adds the condition `p != 0` to `nonzero`, without the factors already
/// there: `d^2 != 0` says no more than `d != 0`, and each listed condition
/// costs the solver a variable.
pub fn push_nonzero(nonzero: &mut Vec<QPoly>, p: QPoly) {
    let mut p = p;
    for d in nonzero.iter() {
        while !p.is_constant() {
            match crate::algebra::gcd::exact_division(&p, d) {
                Some(quotient) => p = quotient,
                None => break,
            }
        }
    }
    if p.is_constant() {
        return;
    }
    let p = p.primitive();
    if !nonzero.contains(&p) {
        nonzero.push(p);
    }
}
