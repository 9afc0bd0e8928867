//! Packaging a system's equations as a [`Model`]: baking parameters,
//! solving for u̇, the Jacobians, and the kernel and manifest lists.
//! [`System::into_model`] is [`System::derive`] (Kane's equations baked and
//! solved, a [`Derived`]) then [`System::package`] (kernels, groups, `rhs`),
//! the seam where extra coupled rows are to be added between the two.
//!
//! Kernels (all take `(t, q, u, params, specified, inputs)`; `u` holds the
//! independent speeds, `specified` the value, rate and acceleration of each
//! specified function in turn):
//! - `mass_matrix`, `forcing`: M(q, t) and f(q, u, t) of M u̇ = f;
//! - `qdot`: the kinematic differential equations;
//! - `udot`: u̇ = M⁻¹ f by an LDLᵀ factorisation unrolled over the
//!   structure of M, `Err` on a non-positive pivot; for a model that
//!   needs u̇ only numerically (no Jacobians, constraint forces or
//!   impulses), the articulated-body recursion if the model is a tree of
//!   particles on one-speed joints of at least
//!   [`super::recursive::RECURSIVE_FROM`] speeds ([`super::recursive`],
//!   O(n) code), else, from [`crate::looped::LOOPED_FROM`] speeds on, M
//!   and f then a looped LDLᵀ ([`crate::looped`]), with the same errors;
//! - `dependent_speeds` (with constraints), `constraint_forces` (with
//!   auxiliary speeds), `configuration_residuals` (with holonomic
//!   constraints), `outputs` (with declared outputs);
//! - `normalized_q` (with quaternion frames): q with every quaternion
//!   divided by its norm;
//! - `solve`: u̇ = M⁻¹ f from a given M and f (the `solve` module), so
//!   that `mass_matrix`, `forcing` and `solve` compose to `udot`;
//! - `jacobian_state` = ∂[q̇; u̇]/∂[q; u] and `jacobian_inputs` =
//!   ∂[q̇; u̇]/∂inputs, for linearisation, and `jacobian_state`'s column
//!   blocks `jacobian_state_q` (∂/∂q) and `jacobian_state_u` (∂/∂u) as
//!   kernels of their own (unless [`System::set_jacobians`] turned them
//!   off);
//! - `rhs` = [q̇; u̇] (calls `qdot` and `udot`).

use super::{Ldlt, System};
use crate::emit::{ArgSpec, CompositeSpec, KernelSpec, Shape};
use crate::expr::{Context, Expr, Symbol};
use crate::lower::PIVOT_ERROR_DOC;
use crate::model::{
    fingerprint, BodySummary, Described, Group, Mechanics, Model, PartialRow, Signal,
};
use std::collections::HashMap;

/// How one symbol enters a Kane model's kernels.
#[derive(Clone, Debug)]
pub struct Param {
    /// Symbol name.
    pub name: String,
    /// Unit, if declared.
    pub unit: Option<String>,
    /// `Some(v)`: baked into the kernels as the number v at generation time.
    pub baked: Option<f64>,
}

/// What a Kane model is called and where it comes from.
pub struct ModelInfo<'a> {
    /// Module name.
    pub name: &'a str,
    /// One-line description.
    pub title: &'a str,
    /// Declaration file (relative to the workspace root).
    pub source: &'a str,
    /// The declaration's text (fingerprinted into the manifest).
    pub declaration: &'a str,
}

/// Kane's equations of a system, derived and solved (parameters baked,
/// M factored, u̇ and the constraint forces solved): what
/// [`System::derive`] hands to [`System::package`], the two halves of
/// [`System::into_model`].
pub struct Derived {
    eqs: super::Equations,
    m: Vec<Vec<Expr>>,
    m_flat: Vec<Expr>,
    f: Vec<Expr>,
    qd: Vec<Expr>,
    dependent: Vec<Expr>,
    residuals: Vec<Expr>,
    outputs: Vec<Expr>,
    impulse_response: Vec<Expr>,
    mass_rates: Vec<Expr>,
    /// The symbolic LDLᵀ of M; `None` for the looped solve
    /// ([`crate::looped`]), whose `udot` is then empty, and for the
    /// articulated-body recursion ([`super::recursive`]), whose `udot` is not.
    factors: Option<Ldlt>,
    udot: Vec<Expr>,
    constraint_guards: Vec<Expr>,
    kinematic_denominators: Vec<Expr>,
    kinematic_guards: Vec<Expr>,
    udot_guards: Vec<Expr>,
    udot_map: HashMap<Symbol, Expr>,
    constraint_forces: Vec<Expr>,
    /// The baked parameters' values (for the equations report's summary).
    bake: HashMap<Symbol, Expr>,
}

impl Derived {
    /// ∂[q̇; u̇]/∂wrt (row-major): q̇ rows by differentiation; u̇ columns
    /// from ∂u̇/∂x = M⁻¹ (∂f/∂x − (∂M/∂x) u̇), reusing the factorisation.
    fn jacobian(&self, c: &mut Context, wrt: &[Symbol]) -> Vec<Expr> {
        let (eqs, f, m, factors, udot_map, qd) = (
            &self.eqs,
            &self.f,
            &self.m,
            &self.factors,
            &self.udot_map,
            &self.qd,
        );
        let (n, nq) = (eqs.speeds.len(), qd.len());
        let udot_syms: Vec<Expr> = eqs.udot.iter().map(|&s| c.sym(s)).collect();
        // (a looped model has no symbolic factors: factored here, once)
        let owned;
        let factors = match factors {
            Some(factors) => factors,
            None => {
                owned = Ldlt::factor(c, m);
                &owned
            }
        };
        let mut columns = Vec::with_capacity(wrt.len());
        for &x in wrt {
            let r: Vec<Expr> = (0..n)
                .map(|i| {
                    let mut terms = vec![c.diff(f[i], x)];
                    for k in 0..n {
                        let dm = c.diff(m[i][k], x);
                        if !c.is_zero(dm) {
                            let t = c.mul(dm, udot_syms[k]);
                            terms.push(c.neg(t));
                        }
                    }
                    c.add_all(terms)
                })
                .collect();
            let col = factors.solve(c, &r);
            columns.push(c.subst_many(&col, udot_map));
        }
        let mut out = Vec::with_capacity((nq + n) * wrt.len());
        for &e in qd {
            for &x in wrt {
                out.push(c.diff(e, x));
            }
        }
        for i in 0..n {
            for col in &columns {
                out.push(col[i]);
            }
        }
        out
    }
}

/// The parameters (or inputs) that stay runtime arguments.
fn runtime(ps: &[Param]) -> Vec<&Param> {
    ps.iter().filter(|p| p.baked.is_none()).collect()
}

impl System {
    /// Derives Kane's equations and packages them as a [`Model`] with the
    /// kernels listed in the [module documentation](self):
    /// [`System::derive`] then [`System::package`].
    pub fn into_model(
        mut self,
        info: ModelInfo<'_>,
        params: &[Param],
        inputs: &[Param],
    ) -> Result<Model, crate::Error> {
        let derived = self.derive(info.name, params, inputs)?;
        self.package(derived, info, params, inputs)
    }

    /// Derives Kane's equations and solves them (parameters baked, M
    /// factored by LDLᵀ, u̇ and the constraint forces solved): the first
    /// half of [`System::into_model`]. Extra coupled rows can be added to
    /// the result before [`System::package`] turns it into kernels.
    pub fn derive(
        &mut self,
        name: &str,
        params: &[Param],
        inputs: &[Param],
    ) -> Result<Derived, crate::Error> {
        let model_error = |message: String| crate::Error::Model {
            model: name.to_string(),
            message,
        };
        let eqs = self.kane().map_err(|source| crate::Error::Kane {
            model: name.to_string(),
            source,
        })?;
        let jacobians = self.jacobians;
        let n = eqs.speeds.len();
        let nq = self.q.len();
        // a model whose u̇ is needed only numerically gets no symbolic LDLᵀ
        // if it is large enough: the order-n recursion from
        // `super::recursive::RECURSIVE_FROM` speeds on if it is a tree of
        // particles on one-speed joints (`super::recursive`), else the
        // looped solve from `crate::looped::LOOPED_FROM` on
        let numeric = !jacobians && eqs.impulse.is_none() && eqs.constraint_forces.is_empty();
        let c = &mut self.ctx;

        // bake parameters into everything at once
        let mut bake: HashMap<Symbol, Expr> = HashMap::new();
        for p in params.iter().chain(inputs) {
            if let Some(v) = p.baked {
                let s = c.symbol(&p.name);
                let k = c.float(v);
                bake.insert(s, k);
            }
        }
        let sections = [
            eqs.mass_matrix
                .iter()
                .flatten()
                .copied()
                .collect::<Vec<_>>(),
            eqs.forcing.clone(),
            eqs.qdot.clone(),
            eqs.dependent.clone(),
            eqs.constraint_pivots.clone(),
            eqs.kinematic_denominators.clone(),
            eqs.constraint_forces.clone(),
            eqs.configuration_residuals.clone(),
            eqs.outputs.clone(),
            eqs.impulse.clone().unwrap_or_default(),
            eqs.mass_rates.iter().map(|(_, e)| *e).collect(),
        ];
        let flat: Vec<Expr> = sections.iter().flatten().copied().collect();
        let flat = c.subst_many(&flat, &bake);
        let mut rest = flat.as_slice();
        let mut take = |len: usize| {
            let (head, tail) = rest.split_at(len);
            rest = tail;
            head.to_vec()
        };
        let m_flat = take(n * n);
        let f = take(n);
        let qd = take(nq);
        let dependent = take(eqs.dependent.len());
        let constraint_pivots = take(eqs.constraint_pivots.len());
        let kinematic_denominators = take(eqs.kinematic_denominators.len());
        let forces_in_udot = take(eqs.constraint_forces.len());
        let residuals = take(eqs.configuration_residuals.len());
        let outputs = take(eqs.outputs.len());
        let impulse = take(eqs.impulse.as_ref().map_or(0, |v| v.len()));
        let mass_rates = take(eqs.mass_rates.len());

        let m: Vec<Vec<Expr>> = m_flat.chunks(n.max(1)).map(|r| r.to_vec()).collect();
        // (after M and f are built: the recursion's nodes come after theirs
        // in the arena, so M's and f's kernels are those of the looped form)
        let tree = if numeric && n >= super::recursive::RECURSIVE_FROM {
            self.recursive_udot().ok()
        } else {
            None
        };
        let large = tree.is_some() || (numeric && n >= crate::looped::LOOPED_FROM);
        let c = &mut self.ctx;
        let tree = tree.map(|t| (c.subst_many(&t.udot, &bake), c.subst_many(&t.pivots, &bake)));
        let (factors, udot) = if large {
            // an identically zero diagonal entry: `udot` could never
            // return `Ok` (the loop's pivot k ≤ Mₖₖ)
            if let Some(j) = (0..n).position(|j| c.is_zero(m[j][j])) {
                let speed = eqs.speeds.get(j).map_or("?", |&u| c.symbol_name(u));
                return Err(model_error(format!(
                    "the mass matrix is singular: its diagonal entry for speed `{speed}` is \
                     identically zero (the speed moves no mass): give the bodies it moves mass \
                     and inertia, or choose other speeds"
                )));
            }
            (None, tree.as_ref().map_or(vec![], |t| t.0.clone()))
        } else {
            let factors = Ldlt::factor(c, &m);
            let udot = factors.solve(c, &f);
            // an identically zero pivot: `udot` could never return `Ok`
            if let Some(j) = factors.pivots().iter().position(|&p| c.is_zero(p)) {
                let speed = eqs.speeds.get(j).map_or("?", |&u| c.symbol_name(u));
                return Err(model_error(format!(
                    "the mass matrix is singular: its LDLᵀ pivot for speed `{speed}` is identically \
                     zero (the speed moves no mass, or only moves it as the speeds before it do): \
                     give the bodies it moves mass and inertia, or choose other speeds"
                )));
            }
            (Some(factors), udot)
        };
        let impulse_response = match &factors {
            Some(factors) if eqs.impulse.is_some() => factors.solve(c, &impulse),
            _ => vec![],
        };
        // guards: the LDLᵀ pivots relative to M's diagonal (index = speed),
        // then the singular configurations: the constraint solve's
        // non-constant pivots relative to their rows' scale, and the
        // kinematic equations' denominators (scale 1: cos θ and the like)
        let constraint_guards = constraint_pivots;
        let singular_tol = crate::lower::Tolerance::Singular.expr(c);
        let kinematic_guards: Vec<Expr> = kinematic_denominators
            .iter()
            .map(|&d| {
                let a = c.abs(d);
                c.sub(a, singular_tol)
            })
            .collect();
        // the constraint guards first: M and f divide by their pivots
        let mut udot_guards = constraint_guards.clone();
        if let Some(factors) = &factors {
            udot_guards.extend(factors.pivot_guards(c, &m));
        }
        // the recursion's pivots D, in the order of the speeds (D > 0)
        if let Some((_, pivots)) = &tree {
            udot_guards.extend(pivots);
        }

        let udot_map: HashMap<Symbol, Expr> =
            eqs.udot.iter().copied().zip(udot.iter().copied()).collect();
        let constraint_forces = c.subst_many(&forces_in_udot, &udot_map);

        Ok(Derived {
            eqs,
            m,
            m_flat,
            f,
            qd,
            dependent,
            residuals,
            outputs,
            impulse_response,
            mass_rates,
            factors,
            udot,
            constraint_guards,
            kinematic_denominators,
            kinematic_guards,
            udot_guards,
            udot_map,
            constraint_forces,
            bake,
        })
    }

    /// Packages derived equations as a [`Model`]: the kernels of the
    /// [module documentation](self), the manifest groups and `rhs`.
    pub fn package(
        mut self,
        d: Derived,
        info: ModelInfo<'_>,
        params: &[Param],
        inputs: &[Param],
    ) -> Result<Model, crate::Error> {
        let states: Vec<Symbol> = self.q.iter().chain(&d.eqs.speeds).copied().collect();
        let normalized_q = self.normalized_q();
        let c = &mut self.ctx;
        let input_syms: Vec<Symbol> = runtime(inputs).iter().map(|p| c.symbol(&p.name)).collect();
        let param_syms: Vec<Symbol> = runtime(params).iter().map(|p| c.symbol(&p.name)).collect();
        let (jac_state, jac_inputs) = if self.jacobians {
            (d.jacobian(c, &states), d.jacobian(c, &input_syms))
        } else {
            (vec![], vec![])
        };
        let blocks = self
            .jacobians
            .then(|| [&self.q, &d.eqs.speeds].map(|w| d.jacobian(c, w)));
        let looped = d.factors.is_none() && d.udot.is_empty();
        let recursive = d.factors.is_none() && !d.udot.is_empty();
        let (n, nq) = (d.eqs.speeds.len(), self.q.len());
        let spec_syms: Vec<Symbol> = self.specified.iter().flatten().copied().collect();
        let arg = |name: &str, symbols: Vec<Symbol>, scalar: bool| ArgSpec {
            name: name.into(),
            symbols,
            scalar,
        };
        let args = vec![
            arg("t", vec![self.t], true),
            arg("q", self.q.clone(), false),
            arg("u", d.eqs.speeds.clone(), false),
            arg("params", param_syms, false),
            arg("specified", spec_syms.clone(), false),
            arg("inputs", input_syms.clone(), false),
        ];
        let kernel =
            |name: &str, doc: &str, shape: Shape, outputs: Vec<Expr>, guards: Vec<Expr>| {
                KernelSpec {
                    name: name.into(),
                    doc: doc.into(),
                    args: args.clone(),
                    shape,
                    outputs,
                    guards,
                    form: Default::default(),
                }
            };
        let ns = states.len();
        // kinematic guards (all, for model-wide indices) join kernels dividing by one
        let kin = (
            &d.kinematic_denominators[..],
            &d.kinematic_guards[..],
            &self.q[..],
        );
        let qdot_guards = guarded(c, &d.qd, &d.constraint_guards, kin);
        // (the looped `udot` divides by what M and f divide by)
        let udot_guards_k = if looped {
            let mf: Vec<Expr> = d.m_flat.iter().chain(&d.f).copied().collect();
            guarded(c, &mf, &d.udot_guards, kin)
        } else {
            guarded(c, &d.udot, &d.udot_guards, kin)
        };
        let dependent_guards = guarded(c, &d.dependent, &d.constraint_guards, kin);
        let force_guards = guarded(c, &d.constraint_forces, &d.udot_guards, kin);
        let impulse_guards = guarded(c, &d.impulse_response, &d.udot_guards, kin);
        let output_guards = guarded(c, &d.outputs, &d.constraint_guards, kin);
        let jac_state_guards = guarded(c, &jac_state, &d.udot_guards, kin);
        let jac_input_guards = guarded(c, &jac_inputs, &d.udot_guards, kin);
        let singular_doc = singular_doc(c, d.constraint_guards.len(), &d.kinematic_denominators);
        let guard_doc = format!("{PIVOT_ERROR_DOC}{singular_doc}");
        let udot_doc = udot_doc(recursive, &guard_doc, &singular_doc);
        let mut kernels = vec![
            kernel(
                "mass_matrix",
                "Mass matrix M(q, t) of Kane's equations M u̇ = f (row-major, symmetric).",
                Shape::Matrix(n, n),
                d.m_flat,
                vec![],
            ),
            kernel(
                "forcing",
                "Forcing f(q, u, t) of Kane's equations M u̇ = f.",
                Shape::Vector(n),
                d.f,
                vec![],
            ),
            kernel(
                "qdot",
                &if qdot_guards.is_empty() {
                    "Kinematic differential equations q̇ = W(q, t) u + w(q, t).".to_string()
                } else {
                    format!("Kinematic differential equations q̇ = W(q, t) u + w(q, t); `Err` before any division by a vanishing denominator:{singular_doc}")
                },
                Shape::Vector(nq),
                d.qd,
                qdot_guards,
            ),
            kernel("udot", &udot_doc, Shape::Vector(n), d.udot, udot_guards_k),
        ];
        if looped {
            let (m_out, f_out) = (kernels[0].outputs.clone(), kernels[1].outputs.clone());
            let doc = crate::looped::udot_doc(&guard_doc);
            kernels[3] = crate::looped::udot_kernel(
                &kernels[3],
                &m_out,
                &f_out,
                kernels[3].guards.clone(),
                doc,
            );
        }
        kernels.push(super::solve::ldlt_kernel(c, &d.m));
        if !d.dependent.is_empty() {
            kernels.push(kernel("dependent_speeds", "The dependent speeds u_dep = A(q, t) u + b(q, t) that satisfy the constraints; `Err` if a pivot of their solve vanishes.", Shape::Vector(d.dependent.len()), d.dependent, dependent_guards));
        }
        if !d.constraint_forces.is_empty() {
            kernels.push(kernel("constraint_forces", &format!("Constraint-force magnitudes from the auxiliary speeds' equations, at u̇ from `udot`. {guard_doc}"), Shape::Vector(d.constraint_forces.len()), d.constraint_forces, force_guards));
        }
        if !d.impulse_response.is_empty() {
            kernels.push(kernel(
                "impulse_response",
                &format!("The jump Δu = M⁻¹ Σ v_r·J of the speeds caused by the declared impulses (with the mass properties before the impulse). {guard_doc}"),
                Shape::Vector(n),
                d.impulse_response,
                impulse_guards,
            ));
        }
        let has_mass_rates = !d.mass_rates.is_empty();
        if has_mass_rates {
            kernels.push(kernel(
                "mass_property_rates",
                "Rates of the variable-mass bodies' mass properties (seed 001 eqs. 45–47): ṁ, the mass centre's velocity relative to the body, and the rates of the moments and products (∫xy dm) of inertia about the reference point, in the inertia's basis (names in the manifest group `mass_property_rates`).",
                Shape::Vector(d.mass_rates.len()),
                d.mass_rates,
                vec![],
            ));
        }
        if !d.residuals.is_empty() {
            kernels.push(kernel("configuration_residuals", "Residuals f(q, t) of the configuration constraints (zero on the constraint; watch them for drift).", Shape::Vector(d.residuals.len()), d.residuals, vec![]));
        }
        if !d.outputs.is_empty() {
            kernels.push(kernel(
                "outputs",
                "The declared outputs.",
                Shape::Vector(d.outputs.len()),
                d.outputs,
                output_guards,
            ));
        }
        if !normalized_q.is_empty() {
            kernels.push(kernel(
                "normalized_q",
                "q with every quaternion (Euler parameters) divided by its norm, the other coordinates unchanged: renormalise the state with it after an integration step if the drift of the norm matters (the equations integrate ė = ½ e ⊗ ω without enforcing |e| = 1).",
                Shape::Vector(nq),
                normalized_q,
                vec![],
            ));
        }
        if self.jacobians {
            kernels.push(kernel(
                "jacobian_state",
                &format!("∂[q̇; u̇]/∂[q; u] (row-major), for linearisation. {guard_doc}"),
                Shape::Matrix(ns, ns),
                jac_state,
                jac_state_guards,
            ));
            let g = (&d.udot_guards[..], kin, &guard_doc[..]);
            kernels.extend(state_blocks(c, blocks, ns, g, &kernel));
            if !input_syms.is_empty() {
                kernels.push(kernel(
                    "jacobian_inputs",
                    &format!("∂[q̇; u̇]/∂inputs (row-major), for linearisation. {guard_doc}"),
                    Shape::Matrix(ns, input_syms.len()),
                    jac_inputs,
                    jac_input_guards,
                ));
            }
        }

        let groups = self.groups(&d.eqs, params, inputs);
        let composites = composites(has_mass_rates);
        // after every kernel, so that no node of theirs moves
        let summary = self.declaration_summary();
        let mechanics = Some(summary.baked(&mut self.ctx, &d.bake));
        Ok(Model {
            name: info.name.into(),
            title: info.title.into(),
            source: info.source.into(),
            declaration_hash: fingerprint(info.declaration),
            ctx: self.ctx,
            states: ns,
            groups,
            kernels,
            composites,
            mechanics,
        })
    }

    /// The manifest groups of a packaged model.
    fn groups(&self, eqs: &super::Equations, params: &[Param], inputs: &[Param]) -> Vec<Group> {
        let c = &self.ctx;
        let units = &self.units;
        let sig = |c: &Context, s: Symbol| {
            let name = c.symbol_name(s);
            Signal::new(name, units.get(name).cloned())
        };
        let names =
            |c: &Context, ss: &[Symbol]| -> Vec<Signal> { ss.iter().map(|&s| sig(c, s)).collect() };
        let declared = |ps: &[Param]| -> Vec<Signal> {
            runtime(ps)
                .iter()
                .map(|p| Signal::new(p.name.clone(), p.unit.clone()))
                .collect()
        };
        let mut specified = Vec::new();
        for s in &self.specified {
            let base = units.get(c.symbol_name(s[0])).cloned();
            for (k, suffix) in [(0, ""), (1, "/s"), (2, "/s^2")] {
                specified.push(Signal::new(
                    c.symbol_name(s[k]),
                    base.as_ref().map(|u| format!("{u}{suffix}")),
                ));
            }
        }
        let group = |name: &str, description: &str, members: Vec<Signal>| Group {
            name: name.into(),
            description: description.into(),
            members,
        };
        let q_about = if self.states.is_empty() {
            "Generalized coordinates"
        } else {
            "Generalized coordinates, then the first-order states"
        };
        let mut groups = vec![
            group("q", q_about, names(c, &self.q)),
            group(
                "u",
                "Generalized speeds (independent)",
                names(c, &eqs.speeds),
            ),
            group("params", "Runtime parameters", declared(params)),
            group(
                "specified",
                "Specified functions of time: value, rate, acceleration",
                specified,
            ),
            group(
                "inputs",
                "Inputs (applied loads, controls)",
                declared(inputs),
            ),
        ];
        let baked: Vec<Signal> = params
            .iter()
            .chain(inputs)
            .filter_map(|p| {
                p.baked.map(|v| Signal {
                    value: Some(v),
                    ..Signal::new(p.name.clone(), p.unit.clone())
                })
            })
            .collect();
        let constraints = (0..self.configuration_constraints.len())
            .map(|i| Signal::new(format!("constraint_{i}"), None))
            .collect();
        let mass_rates = eqs
            .mass_rates
            .iter()
            .map(|(name, _)| Signal::new(name.clone(), None))
            .collect();
        let outputs = self
            .outputs
            .iter()
            .map(|(name, _)| Signal::new(name.clone(), units.get(name).cloned()))
            .collect();
        // the groups a model has only where it declares any of their members
        let optional: [(&str, &str, Vec<Signal>); 7] = [
            (
                "baked",
                "Parameters baked into the kernels at generation time (values)",
                baked,
            ),
            (
                "first_order_states",
                "First-order states (the last entries of `q`, their rates in `qdot`)",
                names(c, &self.states),
            ),
            (
                "dependent_speeds",
                "Dependent speeds (outputs of `dependent_speeds`)",
                names(c, &self.dependent),
            ),
            (
                "constraint_forces",
                "Constraint-force magnitudes (outputs of `constraint_forces`)",
                names(c, &eqs.constraint_force_symbols),
            ),
            (
                "configuration_residuals",
                "Configuration-constraint residuals (outputs of `configuration_residuals`)",
                constraints,
            ),
            (
                "mass_property_rates",
                "Mass-property rates (outputs of `mass_property_rates`)",
                mass_rates,
            ),
            (
                "outputs",
                "Declared outputs (outputs of `outputs`)",
                outputs,
            ),
        ];
        for (name, description, members) in optional {
            if !members.is_empty() {
                groups.push(group(name, description, members));
            }
        }
        groups
    }
}

impl System {
    /// The frames, points, bodies and partial velocities of the declaration
    /// (parameters not yet baked), for the equations report.
    fn declaration_summary(&mut self) -> Mechanics {
        use super::Rate;
        let frames = (0..self.frames.len())
            .map(|i| {
                let f = &self.frames[i];
                let about = match (f.parent, f.rate) {
                    (None, _) => "the inertial frame".to_string(),
                    (Some(p), Rate::Angle(axis, angle)) => format!(
                        "from `{}`, a simple rotation about {:?} by ${}$",
                        self.frames[p.0].name,
                        axis,
                        crate::latex::Latex::new(&self.ctx, &[]).expr(angle)
                    ),
                    (Some(p), Rate::Given(_)) => format!(
                        "from `{}`, direction cosines and angular velocity as declared",
                        self.frames[p.0].name
                    ),
                };
                Described {
                    name: f.name.clone(),
                    about,
                }
            })
            .collect();
        let points = self
            .points
            .iter()
            .enumerate()
            .map(|(i, p)| Described {
                name: p.name.clone(),
                about: if i == 0 {
                    "the inertial origin".to_string()
                } else if p.velocity.is_some() {
                    format!(
                        "velocity declared (from `{}`)",
                        self.points[p.anchor.0].name
                    )
                } else {
                    format!("offset from `{}`", self.points[p.anchor.0].name)
                },
            })
            .collect();
        let speeds = self.u.clone();
        let mut partials = Vec::new();
        let mut bodies = Vec::new();
        for bi in 0..self.bodies.len() {
            let (name, mass, centre, frame, rotational) = {
                let b = &self.bodies[bi];
                let rotational = b.inertia.m.iter().flatten().any(|&x| !self.ctx.is_zero(x));
                (b.name.clone(), b.mass, b.centre, b.frame, rotational)
            };
            bodies.push(BodySummary {
                name: name.clone(),
                mass,
                centre: self.point_name(centre).to_string(),
                frame: self.frame_name(frame).to_string(),
            });
            let mut rows = vec![(
                format!("$\\mathbf v$ of `{}`", self.point_name(centre)),
                self.velocity(centre),
            )];
            if rotational {
                rows.push((
                    format!("$\\boldsymbol\\omega$ of `{}`", self.frame_name(frame)),
                    self.angular_velocity(frame),
                ));
            }
            for (label, v) in rows {
                let basis = self.vectors().common_basis(&v);
                let vc = self.vectors().express(&v, basis);
                let columns = speeds
                    .iter()
                    .map(|&u| vc.map(|x| self.ctx.diff(x, u)))
                    .collect();
                partials.push(PartialRow {
                    label,
                    basis: self.frame_name(basis).to_string(),
                    columns,
                });
            }
        }
        Mechanics {
            frames,
            points,
            bodies,
            speeds,
            partials,
        }
    }
}

impl Mechanics {
    /// The same with the baked parameters substituted.
    fn baked(mut self, c: &mut Context, bake: &HashMap<Symbol, Expr>) -> Mechanics {
        for b in &mut self.bodies {
            b.mass = c.subst(b.mass, bake);
        }
        for r in &mut self.partials {
            for col in &mut r.columns {
                *col = col.map(|x| c.subst(x, bake));
            }
        }
        self
    }
}

/// `guards`, and the kinematic guards `kin.1` too if `outputs` divide by
/// one of the kinematic denominators `kin.0` (all of them, in order, so
/// that a `SingularConfiguration` index means the same in every kernel).
fn guarded(
    c: &mut Context,
    outputs: &[Expr],
    guards: &[Expr],
    kin: (&[Expr], &[Expr], &[Symbol]),
) -> Vec<Expr> {
    let (dens, kinematic_guards, q) = kin;
    let mut g = guards.to_vec();
    if !dens.is_empty() {
        let found = super::kane::denominators(c, outputs, q);
        if found.iter().any(|d| dens.contains(d)) {
            g.extend(kinematic_guards);
        }
    }
    g
}

/// The documentation of the `SingularConfiguration` guards: the
/// dependent-speed solve's pivots first, then the kinematic denominators.
fn singular_doc(c: &Context, constraint_pivots: usize, kinematic_denominators: &[Expr]) -> String {
    let mut doc = String::new();
    for k in 0..constraint_pivots {
        doc.push_str(&format!(
            " `SingularConfiguration {{ index: {k} }}`: pivot {k} of the dependent-speed solve is within √ε of its row's scale."
        ));
    }
    for (k, &d) in kinematic_denominators.iter().enumerate() {
        doc.push_str(&format!(
            " `SingularConfiguration {{ index: {} }}`: |{}| ≤ √ε (a denominator of the kinematic equations).",
            constraint_pivots + k,
            c.display(d)
        ));
    }
    doc
}

/// The u̇ guards, the kinematic denominators and guards with q, the guard doc.
type BlockGuards<'a> = (&'a [Expr], (&'a [Expr], &'a [Expr], &'a [Symbol]), &'a str);
/// The packaging's kernel constructor (name, doc, shape, outputs, guards).
type KernelFn<'a> = dyn Fn(&str, &str, Shape, Vec<Expr>, Vec<Expr>) -> KernelSpec + 'a;

/// `jacobian_state`'s column blocks ∂/∂q and ∂/∂u as kernels of their
/// own, `jacobian_state_q` and `jacobian_state_u`.
fn state_blocks(
    c: &mut Context,
    blocks: Option<[Vec<Expr>; 2]>,
    ns: usize,
    (udot_guards, kin, guard_doc): BlockGuards<'_>,
    kernel: &KernelFn<'_>,
) -> Vec<KernelSpec> {
    let names = [("q", "first"), ("u", "last")];
    let blocks = blocks.unwrap_or_default();
    let mut out = Vec::new();
    for ((suffix, end), block) in names.into_iter().zip(blocks) {
        let width = block.len() / ns.max(1);
        let guards = guarded(c, &block, udot_guards, kin);
        let doc = format!("∂[q̇; u̇]/∂{suffix} (row-major): the {end} {width} columns of `jacobian_state`, as a kernel of its own. {guard_doc}");
        out.push(kernel(
            &format!("jacobian_state_{suffix}"),
            &doc,
            Shape::Matrix(ns, width),
            block,
            guards,
        ));
    }
    out
}

/// The composite kernels: `rhs`, and `rhs_with_mass` for a variable-mass model.
fn composites(has_mass_rates: bool) -> Vec<CompositeSpec> {
    let mut composites = vec![CompositeSpec {
        name: "rhs".into(),
        doc: "State derivative [q̇; u̇] for ODE integration (calls `qdot` and `udot`); `Err` as `udot`.".into(),
        parts: vec!["qdot".into(), "udot".into()],
    }];
    if has_mass_rates {
        composites.push(CompositeSpec {
            name: "rhs_with_mass".into(),
            doc: "State derivative [q̇; u̇; mass-property rates] of the variable-mass model (calls `qdot`, `udot` and `mass_property_rates`); the caller integrates the mass properties, which the kernels take as parameters.".into(),
            parts: vec!["qdot".into(), "udot".into(), "mass_property_rates".into()],
        });
    }
    composites
}

/// Replaces `udot` of a packaged model by the LDLᵀ unrolled over its own
/// `mass_matrix` and solved for its `forcing` ([`Ldlt`], the form
/// [`System::derive`] gives below [`super::recursive::RECURSIVE_FROM`]),
/// keeping `udot`'s singular-configuration guards and putting the unrolled
/// pivots' guards before them: the same model with the other form of u̇,
/// to compare the unrolled LDLᵀ with the articulated-body recursion at one
/// size (as [`crate::looped::use_looped_udot`] does for the looped solve).
pub fn use_unrolled_udot(model: &mut Model) -> Result<(), crate::looped::SwitchError> {
    use crate::looped::{find, singular_guards};
    let (mi, fi, ui) = (
        find(model, "mass_matrix")?,
        find(model, "forcing")?,
        find(model, "udot")?,
    );
    let singular = singular_guards(model, ui);
    let n = model.kernels[fi].outputs.len();
    let m: Vec<Vec<Expr>> = model.kernels[mi]
        .outputs
        .chunks(n.max(1))
        .map(|r| r.to_vec())
        .collect();
    let f = model.kernels[fi].outputs.clone();
    let c = &mut model.ctx;
    let factors = Ldlt::factor(c, &m);
    let udot = factors.solve(c, &f);
    let mut guards = factors.pivot_guards(c, &m);
    guards.extend(singular);
    let k = &mut model.kernels[ui];
    k.doc = udot_doc(false, PIVOT_ERROR_DOC, "");
    k.outputs = udot;
    k.guards = guards;
    k.form = Default::default();
    Ok(())
}

/// `udot`'s documentation: the recursion's, or the unrolled LDLᵀ's.
fn udot_doc(recursive: bool, guard_doc: &str, singular_doc: &str) -> String {
    if recursive {
        format!("u̇ = M⁻¹ f by the articulated-body recursion over the tree of particles, O(n) straight-line code (`kanegen::mechanics::recursive`). `Err(NonPositivePivot {{ index }})` if the recursion's pivot D of the joint speed `index` moves is not > 0 (the first the recursion meets, from the tips towards the root: the joint at fault; a failed pivot makes the pivots of the joints nearer the root NaN).{singular_doc}")
    } else {
        format!("u̇ = M⁻¹ f by an LDLᵀ factorisation unrolled over the structure of M. {guard_doc}")
    }
}
