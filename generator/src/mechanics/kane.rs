//! Kane's method with constraint elimination and auxiliary speeds.
//!
//! For every generalized speed u_r (real and auxiliary) the partial
//! velocities v_r = ∂v/∂u_r and partial angular velocities ω_r give the
//! generalized active forces F_r = Σ v_r·R + ω_r·T and the generalized
//! inertia forces F*_r = Σ v_r·(−m a) + ω_r·(−I·α − ω×I·ω). Accelerations
//! are total time derivatives of the velocities through the kinematic
//! differential equations, so they are exact.
//!
//! **Constraints.** Motion constraints (and the time derivatives of
//! configuration constraints) are linear in the speeds; solving them for the
//! dependent speeds gives u_dep = A u_ind + b. Kane's equations of the
//! constrained system are F̃_r + F̃*_r = 0 with F̃_r = F_r + Σ_s A_sr F_s
//! over the dependent speeds s, with u_dep and u̇_dep = d/dt(A u_ind + b)
//! substituted. The mass-matrix form M u̇_ind = f follows from
//! M = −∂(F̃ + F̃*)/∂u̇ and f = (F̃ + F̃*)|_{u̇=0}.
//!
//! **Auxiliary speeds.** An auxiliary speed adds a velocity along the
//! direction of a constraint force; its equation F_a + F*_a = 0, evaluated
//! at zero auxiliary speeds, is linear in the constraint-force magnitudes
//! (which enter only these equations) and is solved for them.

use super::{BodyId, PointId, System, Vector};
use crate::expr::{Context, Expr, Func, Node, Symbol};
use std::collections::HashMap;

/// Why Kane's equations of a system could not be derived: each names what
/// is inconsistent in the declarations.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum KaneError {
    /// An error recorded while the system was declared.
    #[error("{0}")]
    Declaration(String),
    /// Mass leaves a body whose inertia is central.
    #[error(
        "mass leaves body `{body}`, whose inertia is central: declare its inertia about a reference point (the point its mass properties are measured from)"
    )]
    CentralInertia {
        /// the body
        body: String,
    },
    /// A variable-mass body's mass centre has no offset from its reference point.
    #[error("body `{body}`: its mass centre is not declared from its reference point")]
    CentreNotFromReference {
        /// the body
        body: String,
    },
    /// An ejection port has no offset from its body's reference point.
    #[error("body `{body}`: the ejection port `{port}` is not declared from its reference point")]
    PortNotFromReference {
        /// the body
        body: String,
        /// the port
        port: String,
    },
    /// The dependent speeds are not one per constraint.
    #[error(
        "{dependent} dependent speed(s) declared for {} constraint(s) ({motion} motion, {configuration} configuration); declare one dependent speed per constraint",
        motion + configuration
    )]
    DependentCount {
        /// dependent speeds declared
        dependent: usize,
        /// motion constraints
        motion: usize,
        /// configuration constraints
        configuration: usize,
    },
    /// A dependent speed that is not a generalized speed.
    #[error("dependent speed `{0}` is not a generalized speed")]
    NotASpeed(String),
    /// A dependent speed listed twice.
    #[error("dependent speed `{0}` is listed twice")]
    ListedTwice(String),
    /// A constraint (numbered from 1) is not linear in the speeds.
    #[error("constraint {0} is not linear in the generalized speeds")]
    NonlinearConstraint(usize),
    /// The constraints' coefficient matrix in the dependent speeds (named) is singular.
    #[error(
        "the constraints do not determine the dependent speeds {0} (their coefficient matrix is singular); choose other dependent speeds"
    )]
    SingularConstraints(String),
    /// The auxiliary speeds are not one per constraint force.
    #[error(
        "{auxiliary} auxiliary speed(s) for {forces} constraint force(s) and torque(s); declare one auxiliary speed per constraint force or torque"
    )]
    AuxiliaryCount {
        /// auxiliary speeds
        auxiliary: usize,
        /// constraint forces and torques
        forces: usize,
    },
    /// A constraint force enters an auxiliary speed's equation nonlinearly.
    #[error("a constraint force enters nonlinearly")]
    NonlinearConstraintForce,
    /// The auxiliary speeds' equations are singular in the constraint forces.
    #[error(
        "the auxiliary speeds do not determine the constraint forces (apply each constraint force along a direction its auxiliary velocity has)"
    )]
    UndeterminedConstraintForces,
}

/// Kane's equations of a system, with constraints eliminated.
pub struct Equations {
    /// The independent speeds (the state's speeds), in declaration order.
    pub speeds: Vec<Symbol>,
    /// The symbols standing for their time derivatives.
    pub udot: Vec<Symbol>,
    /// M(q, t), one row per independent speed.
    pub mass_matrix: Vec<Vec<Expr>>,
    /// f(q, u, t).
    pub forcing: Vec<Expr>,
    /// q̇ as functions of (q, u, t), dependent speeds eliminated.
    pub qdot: Vec<Expr>,
    /// The dependent speeds as functions of (q, u, t), in the order of
    /// [`System::dependent_speeds`].
    pub dependent: Vec<Expr>,
    /// Run-time guards of the dependent-speed solve's non-constant pivots,
    /// |pivot| − τ·(its row's scale) > 0 ([`super::linalg::ScaledPivot::guard`]).
    pub constraint_pivots: Vec<Expr>,
    /// The configuration-dependent denominators of the kinematic equations
    /// as declared (before the dependent speeds are eliminated): bases of
    /// negative powers that depend on q, and cos x for each tan x: where
    /// they vanish, q̇ = W(q) u is singular (e.g. cos θ of an Euler sequence).
    pub kinematic_denominators: Vec<Expr>,
    /// The constraint-force magnitudes, in order of first application, then
    /// the constraint torques'.
    pub constraint_force_symbols: Vec<Symbol>,
    /// Their values as functions of (q, u, u̇, t).
    pub constraint_forces: Vec<Expr>,
    /// Configuration-constraint residuals f(q, t).
    pub configuration_residuals: Vec<Expr>,
    /// Extra outputs (auxiliary speeds zero, dependent speeds eliminated).
    pub outputs: Vec<Expr>,
    /// The generalized impulse Σ v_r·J of the declared impulses, one per
    /// independent speed (`None` without impulses): M Δu = this.
    pub impulse: Option<Vec<Expr>>,
    /// Rates of the variable-mass bodies' mass properties (name, value):
    /// ṁ, the mass centre's velocity relative to the body, and the rates of
    /// the moments and products (∫xy dm) of inertia about the reference point.
    pub mass_rates: Vec<(String, Expr)>,
}

impl System {
    /// Derives Kane's equations, eliminating the dependent speeds and
    /// solving the auxiliary speeds' equations for the constraint forces.
    /// Errors name what is inconsistent (counts, nonlinear constraints, a
    /// singular constraint matrix).
    pub fn kane(&mut self) -> Result<Equations, KaneError> {
        if let Some(e) = self.errors.first() {
            return Err(KaneError::Declaration(e.clone()));
        }
        self.check_constraint_declarations()?;
        let udot: Vec<Symbol> = self
            .u
            .clone()
            .iter()
            .map(|&u| {
                let name = format!("{}_dot", self.ctx.symbol_name(u));
                self.ctx.symbol(&name)
            })
            .collect();
        let all_speeds: Vec<Symbol> = self.u.iter().chain(&self.auxiliary).copied().collect();
        let raw = self.kane_sums(&all_speeds, &udot);

        // auxiliary speeds are zero in the motion
        let zero = self.ctx.zero();
        let aux_zero: HashMap<Symbol, Expr> = self.auxiliary.iter().map(|&a| (a, zero)).collect();
        let raw = self.ctx.subst_many(&raw, &aux_zero);
        let (real_rows, aux_rows) = raw.split_at(self.u.len());

        let elim = self.eliminate_dependent_speeds(&udot, &aux_zero)?;
        let independent: Vec<usize> = (0..self.u.len())
            .filter(|i| !self.dependent.contains(&self.u[*i]))
            .collect();
        let rows = self.constrain(real_rows, &independent, &elim);
        let aux_rows = self.ctx.subst_many(aux_rows, &elim.substitution);

        let speeds: Vec<Symbol> = independent.iter().map(|&i| self.u[i]).collect();
        let udot_ind: Vec<Symbol> = independent.iter().map(|&i| udot[i]).collect();
        let udot_zero: HashMap<Symbol, Expr> = udot_ind.iter().map(|&s| (s, zero)).collect();
        let n = speeds.len();
        let mut mass_matrix = vec![vec![zero; n]; n];
        let mut forcing = vec![zero; n];
        for r in 0..n {
            for s in 0..n {
                let d = self.ctx.diff(rows[r], udot_ind[s]);
                let d = self.ctx.neg(d);
                mass_matrix[r][s] = self.ctx.simplify(d);
            }
            forcing[r] = self.ctx.subst(rows[r], &udot_zero);
        }

        let (constraint_force_symbols, constraint_forces) =
            self.solve_constraint_forces(&aux_rows)?;

        // generalized impulses, constrained like the active forces
        let impulse = if self.impulses.is_empty() {
            None
        } else {
            let raw = self.generalized_impulse();
            let raw = self.ctx.subst_many(&raw, &aux_zero);
            Some(self.constrain(&raw, &independent, &elim))
        };
        let mass_rates = self.mass_property_rates()?;
        let mut out_map = elim.substitution.clone();
        out_map.extend(aux_zero.iter().map(|(&k, &v)| (k, v)));
        let output_exprs: Vec<Expr> = self.outputs.iter().map(|(_, e)| *e).collect();
        let outputs = self.ctx.subst_many(&output_exprs, &out_map);
        let kinematic_denominators = self.kinematic_denominators();
        Ok(Equations {
            speeds,
            udot: udot_ind,
            mass_matrix,
            forcing,
            qdot: elim.qdot,
            dependent: elim.dependent,
            constraint_pivots: elim.pivots,
            kinematic_denominators,
            constraint_force_symbols,
            constraint_forces,
            configuration_residuals: self.configuration_constraints.clone(),
            outputs,
            impulse,
            mass_rates,
        })
    }

    /// Generalized quantities of the constrained system: for each
    /// independent speed r, X̃_r = X_r + Σ_s A_sr X_s over the dependent
    /// speeds s, with the dependent speeds (and their rates) substituted.
    /// [`Equations::kinematic_denominators`] of the declared q̇.
    fn kinematic_denominators(&mut self) -> Vec<Expr> {
        let qdot = self.qdot.clone();
        let q = self.q.clone();
        denominators(&mut self.ctx, &qdot, &q)
    }

    fn constrain(&mut self, rows: &[Expr], independent: &[usize], elim: &Elimination) -> Vec<Expr> {
        let mut out = Vec::with_capacity(independent.len());
        for (r, &i) in independent.iter().enumerate() {
            let mut terms = vec![rows[i]];
            for (s, &d) in self.dependent.iter().enumerate() {
                let di = self.u.iter().position(|&u| u == d).unwrap_or(0);
                terms.push(self.ctx.mul(elim.a[s][r], rows[di]));
            }
            out.push(self.ctx.add_all(terms));
        }
        self.ctx.subst_many(&out, &elim.substitution)
    }

    /// Σ over impulses of v_r·J for every real speed.
    fn generalized_impulse(&mut self) -> Vec<Expr> {
        let zero = self.ctx.zero();
        let mut out = vec![zero; self.u.len()];
        for (at, j) in self.impulses.clone() {
            let vel = self.velocity(at);
            let basis = self.vectors().common_basis(&vel);
            let jc = self.vectors().express(&j, basis);
            let vc = self.vectors().express(&vel, basis);
            for (r, acc) in out.iter_mut().enumerate() {
                let ur = self.u[r];
                let terms: Vec<Expr> = (0..3)
                    .map(|i| {
                        let d = self.ctx.diff(vc[i], ur);
                        self.ctx.mul(d, jc[i])
                    })
                    .collect();
                let d = self.ctx.add_all(terms);
                *acc = self.ctx.add(*acc, d);
            }
        }
        out
    }

    /// Seed 001's eqs. (45)–(47) for every body mass leaves: ṁ = Σ ṁₖ,
    /// ṙ_cg = Σ ṁₖ (r_eₖ − r_cg)/m, İ_o = Σ ṁₖ (|r_eₖ|² 1 − r_eₖ r_eₖᵀ), with
    /// positions from the body's reference point in its inertia's basis.
    fn mass_property_rates(&mut self) -> Result<Vec<(String, Expr)>, KaneError> {
        let mut out = Vec::new();
        let mut bodies: Vec<BodyId> = self.ejections.iter().map(|e| e.body).collect();
        bodies.sort_unstable();
        bodies.dedup();
        for b in bodies {
            let (name, mass, centre, frame, about) = {
                let body = &self.bodies[b.0];
                (
                    body.name.clone(),
                    body.mass,
                    body.centre,
                    body.inertia.frame,
                    body.about,
                )
            };
            let Some(about) = about else {
                return Err(KaneError::CentralInertia { body: name });
            };
            let Some(r_cg) = self.offset(about, centre) else {
                return Err(KaneError::CentreNotFromReference { body: name });
            };
            let r_cg = self.vectors().express(&r_cg, frame);
            let zero = self.ctx.zero();
            let (mut m_dot, mut cg_dot, mut inertia_dot) = (zero, [zero; 3], [[zero; 3]; 3]);
            let ports: Vec<(PointId, Expr)> = self
                .ejections
                .iter()
                .filter(|e| e.body == b)
                .map(|e| (e.at, e.rate))
                .collect();
            for (at, rate) in ports {
                let Some(r_e) = self.offset(about, at) else {
                    return Err(KaneError::PortNotFromReference {
                        body: name,
                        port: self.point_name(at).to_string(),
                    });
                };
                let r_e = self.vectors().express(&r_e, frame);
                m_dot = self.ctx.add(m_dot, rate);
                let per_mass = self.ctx.div(rate, mass);
                for i in 0..3 {
                    let d = self.ctx.sub(r_e[i], r_cg[i]);
                    let t = self.ctx.mul(per_mass, d);
                    cg_dot[i] = self.ctx.add(cg_dot[i], t);
                }
                let pm = self.point_mass_inertia(rate, &r_e);
                for i in 0..3 {
                    for j in 0..3 {
                        inertia_dot[i][j] = self.ctx.add(inertia_dot[i][j], pm[i][j]);
                    }
                }
            }
            out.push((format!("{name}.m_dot"), m_dot));
            for (i, axis) in ["x", "y", "z"].iter().enumerate() {
                out.push((format!("{name}.cg_{axis}_dot"), cg_dot[i]));
            }
            for (k, label) in ["xx", "yy", "zz"].iter().enumerate() {
                out.push((format!("{name}.I{label}_dot"), inertia_dot[k][k]));
            }
            // products of inertia (∫xy dm): the tensor's off-diagonal negated
            for (label, (i, j)) in [("xy", (0, 1)), ("yz", (1, 2)), ("xz", (0, 2))] {
                let p = self.ctx.neg(inertia_dot[i][j]);
                out.push((format!("{name}.I{label}_dot"), p));
            }
        }
        Ok(out)
    }

    fn check_constraint_declarations(&self) -> Result<(), KaneError> {
        let n_constraints = self.motion_constraints.len() + self.configuration_constraints.len();
        if self.dependent.len() != n_constraints {
            return Err(KaneError::DependentCount {
                dependent: self.dependent.len(),
                motion: self.motion_constraints.len(),
                configuration: self.configuration_constraints.len(),
            });
        }
        for (i, d) in self.dependent.iter().enumerate() {
            if !self.u.contains(d) {
                return Err(KaneError::NotASpeed(self.ctx.symbol_name(*d).to_string()));
            }
            if self.dependent[..i].contains(d) {
                return Err(KaneError::ListedTwice(self.ctx.symbol_name(*d).to_string()));
            }
        }
        Ok(())
    }

    /// F_r + F*_r for every speed in `speeds` (u̇ as the `udot` symbols;
    /// auxiliary speeds have zero derivative). Constraint forces enter only
    /// the rows of auxiliary speeds.
    fn kane_sums(&mut self, speeds: &[Symbol], udot: &[Symbol]) -> Vec<Expr> {
        let amap = self.second_derivative_map(udot);
        let zero = self.ctx.zero();
        let n = speeds.len();
        let n_real = self.u.len();
        let mut sums = vec![zero; n];

        // each load with its point's velocity (or frame's angular velocity),
        // both expressed once in the velocity's natural basis; partial
        // velocities are derivatives of the components
        let mut applied: Vec<(Result<super::PointId, super::FrameId>, Vector, bool)> = self
            .loads
            .iter()
            .map(|l| match l {
                super::Load::Force(p, f) => (Ok(*p), f.clone(), false),
                super::Load::Torque(fr, t) => (Err(*fr), t.clone(), false),
            })
            .collect();
        // constraint forces at their points, constraint torques on their
        // frames' bodies: magnitude · direction
        let reactions: Vec<_> = self
            .constraint_forces
            .iter()
            .map(|cf| (Ok(cf.at), cf.magnitude, cf.direction.clone()))
            .chain(
                self.constraint_torques
                    .iter()
                    .map(|ct| (Err(ct.at), ct.magnitude, ct.direction.clone())),
            )
            .collect();
        for (at, magnitude, direction) in reactions {
            let mag = self.ctx.sym(magnitude);
            let v = self.vectors().scale(&direction, mag);
            applied.push((at, v, true));
        }
        for (at, load, constraint) in applied {
            let vel = match at {
                Ok(p) => self.velocity(p),
                Err(f) => self.angular_velocity(f),
            };
            let basis = self.vectors().common_basis(&vel);
            let lc = self.vectors().express(&load, basis);
            let vc = self.vectors().express(&vel, basis);
            // applied loads enter every row; constraint forces only the
            // auxiliary speeds' rows
            let first = if constraint { n_real } else { 0 };
            for r in first..n {
                let terms: Vec<Expr> = (0..3)
                    .map(|i| {
                        let d = self.ctx.diff(vc[i], speeds[r]);
                        self.ctx.mul(d, lc[i])
                    })
                    .collect();
                let d = self.ctx.add_all(terms);
                sums[r] = self.ctx.add(sums[r], d);
            }
        }

        // inertia forces: translation in the velocity's natural basis,
        // rotation in the basis the inertia is given in
        for bi in 0..self.bodies.len() {
            let (mass, centre, frame, inertia, inertia_frame) = {
                let b = &self.bodies[bi];
                (b.mass, b.centre, b.frame, b.inertia.m, b.inertia.frame)
            };
            let v = self.velocity(centre);
            let basis = self.vectors().common_basis(&v);
            let vc = self.vectors().express(&v, basis);
            let vb = Vector(vec![(basis, vc)]);
            let a = self.dt_inertial(&vb, &amap);
            let ac = self.vectors().express(&a, basis);
            let rstar: [Expr; 3] = std::array::from_fn(|i| {
                let s = self.ctx.mul(mass, ac[i]);
                self.ctx.neg(s)
            });
            let rotational = inertia.iter().flatten().any(|&x| !self.ctx.is_zero(x));
            let (wc, tstar) = if rotational {
                let w = self.angular_velocity(frame);
                let wc = self.vectors().express(&w, inertia_frame);
                // α = ᴺdω/dt, from the components in the inertia's basis
                // (transport term zero when that basis is the body's)
                let wv = Vector(vec![(inertia_frame, wc)]);
                let alpha_v = self.dt_inertial(&wv, &amap);
                let alpha = self.vectors().express(&alpha_v, inertia_frame);
                let iw = self.vectors().mat_vec(&inertia, &wc, false);
                let ia = self.vectors().mat_vec(&inertia, &alpha, false);
                let gyro = self.vectors().cross3(&wc, &iw);
                let tstar: [Expr; 3] = std::array::from_fn(|i| {
                    let s = self.ctx.add(ia[i], gyro[i]);
                    self.ctx.neg(s)
                });
                (wc, tstar)
            } else {
                ([zero; 3], [zero; 3])
            };
            for r in 0..n {
                let mut terms = vec![sums[r]];
                for i in 0..3 {
                    let dv = self.ctx.diff(vc[i], speeds[r]);
                    terms.push(self.ctx.mul(dv, rstar[i]));
                    if rotational {
                        let dw = self.ctx.diff(wc[i], speeds[r]);
                        terms.push(self.ctx.mul(dw, tstar[i]));
                    }
                }
                sums[r] = self.ctx.add_all(terms);
            }
        }
        sums
    }

    /// Solves the constraints for the dependent speeds.
    fn eliminate_dependent_speeds(
        &mut self,
        udot: &[Symbol],
        aux_zero: &HashMap<Symbol, Expr>,
    ) -> Result<Elimination, KaneError> {
        let zero = self.ctx.zero();
        let mut residuals = self.motion_constraints.clone();
        let first = self.first_derivative_map();
        for &h in &self.configuration_constraints.clone() {
            residuals.push(self.ctx.time_derivative(h, &first));
        }
        let residuals = self.ctx.subst_many(&residuals, aux_zero);
        let independent: Vec<Symbol> = self
            .u
            .iter()
            .filter(|u| !self.dependent.contains(u))
            .copied()
            .collect();
        if self.dependent.is_empty() {
            return Ok(Elimination {
                a: vec![],
                dependent: vec![],
                pivots: vec![],
                substitution: HashMap::new(),
                qdot: self.qdot.clone(),
            });
        }
        let k = self.dependent.len();
        let speeds_zero: HashMap<Symbol, Expr> = self.u.iter().map(|&u| (u, zero)).collect();
        let mut coeff_dep = vec![vec![zero; k]; k];
        let mut rhs = vec![vec![zero; independent.len() + 1]; k];
        for (row, &g) in residuals.iter().enumerate() {
            for (s, &d) in self.dependent.iter().enumerate() {
                coeff_dep[row][s] = self.ctx.diff(g, d);
            }
            for (r, &u) in independent.iter().enumerate() {
                let c = self.ctx.diff(g, u);
                rhs[row][r] = self.ctx.neg(c);
            }
            let c = self.ctx.subst(g, &speeds_zero);
            rhs[row][independent.len()] = self.ctx.neg(c);
            let coeffs: Vec<Expr> = coeff_dep[row]
                .iter()
                .chain(&rhs[row][..independent.len()])
                .copied()
                .collect();
            let free = self.ctx.free_symbols(&coeffs);
            if free.iter().any(|s| self.u.contains(s)) {
                return Err(KaneError::NonlinearConstraint(row + 1));
            }
        }
        let names = self
            .dependent
            .iter()
            .map(|&d| self.ctx.symbol_name(d).to_string())
            .collect::<Vec<_>>()
            .join(", ");
        let scaled =
            super::linalg::gauss_solve_scaled(&mut self.ctx, &coeff_dep, &rhs, independent.len());
        let Some((x, scaled_pivots)) = scaled else {
            return Err(KaneError::SingularConstraints(names));
        };
        let pivots = scaled_pivots
            .iter()
            .map(|p| p.guard(&mut self.ctx))
            .collect();
        let mut dependent = Vec::with_capacity(k);
        let mut a = Vec::with_capacity(k);
        for row in &x {
            let mut terms = vec![row[independent.len()]];
            for (r, &u) in independent.iter().enumerate() {
                let ue = self.ctx.sym(u);
                terms.push(self.ctx.mul(row[r], ue));
            }
            dependent.push(self.ctx.add_all(terms));
            a.push(row[..independent.len()].to_vec());
        }
        let mut substitution: HashMap<Symbol, Expr> = self
            .dependent
            .iter()
            .copied()
            .zip(dependent.iter().copied())
            .collect();
        let qdot = self.ctx.subst_many(&self.qdot.clone(), &substitution);
        // d/dt of u_dep = A u_ind + b along the constrained motion
        let mut map: HashMap<Symbol, Expr> =
            self.q.iter().copied().zip(qdot.iter().copied()).collect();
        map.insert(self.t, self.ctx.one());
        for s in self.specified.clone() {
            let (r, acc) = (self.ctx.sym(s[1]), self.ctx.sym(s[2]));
            map.insert(s[0], r);
            map.insert(s[1], acc);
        }
        for (i, &u) in self.u.iter().enumerate() {
            if !self.dependent.contains(&u) {
                let ud = self.ctx.sym(udot[i]);
                map.insert(u, ud);
            }
        }
        let dep_dot = self.ctx.derivative_along(&dependent, &map);
        for (s, &d) in self.dependent.iter().enumerate() {
            let i = self.u.iter().position(|&u| u == d).unwrap_or(0);
            substitution.insert(udot[i], dep_dot[s]);
        }
        Ok(Elimination {
            a,
            dependent,
            pivots,
            substitution,
            qdot,
        })
    }

    /// Solves the auxiliary speeds' equations (linear in the constraint
    /// forces) for the constraint-force magnitudes.
    fn solve_constraint_forces(
        &mut self,
        aux_rows: &[Expr],
    ) -> Result<(Vec<Symbol>, Vec<Expr>), KaneError> {
        let mut lambdas: Vec<Symbol> = Vec::new();
        let magnitudes = self
            .constraint_forces
            .iter()
            .map(|cf| cf.magnitude)
            .chain(self.constraint_torques.iter().map(|ct| ct.magnitude));
        for m in magnitudes {
            if !lambdas.contains(&m) {
                lambdas.push(m);
            }
        }
        if lambdas.len() != aux_rows.len() {
            return Err(KaneError::AuxiliaryCount {
                auxiliary: aux_rows.len(),
                forces: lambdas.len(),
            });
        }
        if lambdas.is_empty() {
            return Ok((vec![], vec![]));
        }
        let zero = self.ctx.zero();
        let lambda_zero: HashMap<Symbol, Expr> = lambdas.iter().map(|&l| (l, zero)).collect();
        let mut k = Vec::with_capacity(aux_rows.len());
        let mut rhs = Vec::with_capacity(aux_rows.len());
        for &row in aux_rows {
            let coeffs: Vec<Expr> = lambdas
                .iter()
                .map(|&l| {
                    let d = self.ctx.diff(row, l);
                    self.ctx.simplify(d)
                })
                .collect();
            let free = self.ctx.free_symbols(&coeffs);
            if free.iter().any(|s| lambdas.contains(s)) {
                return Err(KaneError::NonlinearConstraintForce);
            }
            k.push(coeffs);
            let h = self.ctx.subst(row, &lambda_zero);
            rhs.push(vec![self.ctx.neg(h)]);
        }
        let Some((x, _)) = super::gauss_solve(&mut self.ctx, &k, &rhs) else {
            return Err(KaneError::UndeterminedConstraintForces);
        };
        Ok((lambdas, x.into_iter().map(|r| r[0]).collect()))
    }
}

struct Elimination {
    /// A: ∂u_dep/∂u_ind, one row per dependent speed.
    a: Vec<Vec<Expr>>,
    /// u_dep = A u_ind + b.
    dependent: Vec<Expr>,
    /// guards of the non-constant pivots of the solve
    pivots: Vec<Expr>,
    /// u_dep → A u_ind + b, u̇_dep → its time derivative
    substitution: HashMap<Symbol, Expr>,
    /// q̇ with the dependent speeds eliminated
    qdot: Vec<Expr>,
}

/// The denominators of `roots` that depend on the symbols `q`: bases of
/// negative powers, and cos x for each tan x (in the order of the
/// expression graph, each once).
pub(crate) fn denominators(ctx: &mut Context, roots: &[Expr], q: &[Symbol]) -> Vec<Expr> {
    let mut found = Vec::new();
    for e in ctx.reachable(roots) {
        match ctx.node(e).clone() {
            Node::Mul(_, fs) => {
                for (b, k) in fs.iter() {
                    if matches!(k.as_rational(), Some((p, _)) if p < 0) {
                        found.push(*b);
                    }
                }
            }
            Node::Call(Func::Tan, a) => {
                if let Some(&x) = a.first() {
                    let c = ctx.cos(x);
                    found.push(c);
                }
            }
            _ => {}
        }
    }
    let mut out: Vec<Expr> = Vec::new();
    for d in found {
        let depends = ctx.free_symbols(&[d]).iter().any(|s| q.contains(s));
        if depends && !out.contains(&d) {
            out.push(d);
        }
    }
    out
}
