//! The equations report of a model: `docs/equations/<model>.md`, Markdown
//! with LaTeX maths (GitHub's ```` ```math ```` blocks), written by
//! `generate` beside the kernels and printed by `kanegen explain MODEL`.
//!
//! From the model's symbolic expressions (not the CSE'd programs):
//! - the quantities (manifest groups) with their symbols, units and baked
//!   values;
//! - the mechanics the model was declared with, where it carries it
//!   ([`crate::model::Mechanics`]: frames, points, bodies, the partial
//!   velocities and partial angular velocities);
//! - the kinematic equations q̇ = W u + w (W = ∂q̇/∂u, w = q̇ at u = 0);
//! - M and f of M u̇ = f, the constraint, auxiliary-speed and output
//!   equations where the model has them.
//!
//! Shared subexpressions are named once, as a reader would: sin θ, cos θ,
//! tan θ of a symbol as `s_θ`, `c_θ`, `t_θ`; a constant combination of
//! parameters used more than once as `k_n`; any other shared sum or larger
//! product as `z_n`, defined before use (topological order). Small products
//! of symbols (`m_1 l_1`) stay inline. Models with many subexpressions get
//! them in a section of their own after the equations.

use crate::emit::{KernelSpec, Shape};
use crate::expr::{Expr, Func, Node, Symbol};
use crate::files::{GeneratedFile, Layout};
use crate::latex::{self, Latex};
use crate::model::Model;
use std::collections::{HashMap, HashSet};
use std::fmt::Write;

/// More named subexpressions than this and they get a section of their own.
const INLINE_DEFINITIONS: usize = 30;

/// Terms per line of a broken-up sum.
const TERMS_PER_LINE: usize = 4;

/// The kernels printed in full, in order, with a heading and a note.
const SECTIONS: [(&str, &str, &str); 6] = [
    (
        "dependent_speeds",
        "Dependent speeds",
        "The speeds the constraints determine, u_dep = A u + b, in the independent speeds.",
    ),
    (
        "configuration_residuals",
        "Configuration constraints",
        "Residuals that vanish on the constraint manifold.",
    ),
    (
        "constraint_forces",
        "Constraint forces (auxiliary speeds)",
        "The constraint-force magnitudes from the auxiliary speeds' equations, at the \
         accelerations u̇ of M u̇ = f.",
    ),
    ("outputs", "Outputs", "The declared outputs."),
    (
        "mass_property_rates",
        "Mass-property rates",
        "Rates of the variable-mass bodies' mass properties.",
    ),
    (
        "impulse_response",
        "Impulse response",
        "The speed change Δu = M⁻¹ Σ v_r·J of the declared impulses.",
    ),
];

fn kernel<'m>(model: &'m Model, name: &str) -> Option<&'m KernelSpec> {
    model.kernels.iter().find(|k| k.name == name)
}

fn arg_symbols(spec: &KernelSpec, name: &str) -> Vec<Symbol> {
    spec.args
        .iter()
        .find(|a| a.name == name)
        .map(|a| a.symbols.clone())
        .unwrap_or_default()
}

/// A display equation, long sums broken over lines.
fn display(out: &mut String, lhs: &str, terms: &[(bool, String)]) {
    out.push_str("```math\n");
    if terms.len() <= TERMS_PER_LINE {
        let _ = writeln!(out, "{lhs} = {}", latex::join(terms));
    } else {
        let _ = writeln!(out, r"\begin{{aligned}}");
        for (i, chunk) in terms.chunks(TERMS_PER_LINE).enumerate() {
            let mut text = latex::join(chunk);
            if i > 0 && !chunk[0].0 {
                text = format!("+ {text}");
            } else if i > 0 {
                text = format!("- {}", &text[1..]);
            }
            if i == 0 {
                let _ = write!(out, "{lhs} ={{}}& {text}");
            } else {
                let _ = write!(out, r" \\{}&{{}} {text}", "\n");
            }
        }
        let _ = writeln!(out, "\n\\end{{aligned}}");
    }
    out.push_str("```\n\n");
}

/// Names the shared subexpressions of `roots`; returns the named nodes in
/// definition order.
fn name_subexpressions(model: &Model, p: &mut Latex<'_>, roots: &[Expr]) -> Vec<Expr> {
    let ctx = &model.ctx;
    let order = ctx.reachable(roots);
    let root_set: HashSet<Expr> = roots.iter().copied().collect();
    let mut parents: HashMap<Expr, u32> = HashMap::new();
    for &e in &order {
        // a node's distinct children (a square counts once)
        let kids: HashSet<Expr> = ctx.node(e).children().into_iter().collect();
        for c in kids {
            *parents.entry(c).or_default() += 1;
        }
    }
    for &r in roots {
        *parents.entry(r).or_default() += 1;
    }
    let state: HashSet<Symbol> = model
        .kernels
        .iter()
        .flat_map(|k| k.args.iter())
        .filter(|a| a.name != "params")
        .flat_map(|a| a.symbols.iter().copied())
        .collect();
    // nodes depending on a non-parameter symbol
    let mut varying: HashSet<Expr> = HashSet::new();
    let mut named = Vec::new();
    let mut atoms: HashSet<Expr> = HashSet::new();
    let (mut zs, mut ks) = (0usize, 0usize);
    for &e in &order {
        let node = ctx.node(e);
        let varies = match node {
            Node::Sym(s) => state.contains(s),
            _ => node.children().iter().any(|c| varying.contains(c)),
        };
        if varies {
            varying.insert(e);
        }
        match node {
            Node::Num(_) | Node::Sym(_) | Node::Pi => {
                atoms.insert(e);
                continue;
            }
            Node::Call(f @ (Func::Sin | Func::Cos | Func::Tan), a) => {
                if let [x] = a.as_ref() {
                    if let Node::Sym(s) = ctx.node(*x) {
                        let letter = match f {
                            Func::Sin => "s",
                            Func::Cos => "c",
                            _ => "t",
                        };
                        p.name(e, format!("{letter}_{{{}}}", p.symbol_of(*s)));
                        named.push(e);
                        atoms.insert(e);
                        continue;
                    }
                }
            }
            _ => {}
        }
        // shared, or a long sum inside another expression
        let long = matches!(node, Node::Add(_, ts) if ts.len() > 2 * TERMS_PER_LINE)
            && !root_set.contains(&e);
        let shared = parents.get(&e).copied().unwrap_or(0) > 1 || long;
        // small products of atoms, and powers of atoms, read best inline
        let small = match node {
            Node::Mul(_, fs) => fs.len() <= 3 && fs.iter().all(|(b, _)| atoms.contains(b)),
            Node::Call(_, a) => a.iter().all(|b| atoms.contains(b)),
            Node::Pow(b, x) => atoms.contains(b) && atoms.contains(x),
            _ => false,
        };
        if shared && !small {
            let name = if varies {
                zs += 1;
                format!("z_{{{zs}}}")
            } else {
                ks += 1;
                format!("k_{{{ks}}}")
            };
            p.name(e, name);
            named.push(e);
            atoms.insert(e);
        }
    }
    named
}

fn definitions(out: &mut String, model: &Model, p: &Latex<'_>, named: &[Expr]) {
    // the trigonometric abbreviations on one line
    let trig: Vec<String> = named
        .iter()
        .filter(|&&e| matches!(model.ctx.node(e), Node::Call(..)))
        .map(|&e| format!("{} = {}", p.named(e).unwrap_or("?"), p.expr(e)))
        .collect();
    if !trig.is_empty() {
        out.push_str("```math\n");
        for chunk in trig.chunks(6) {
            let _ = writeln!(out, r"{} \\", chunk.join(r",\quad "));
        }
        out.push_str("```\n\n");
    }
    for &e in named {
        if matches!(model.ctx.node(e), Node::Call(..)) {
            continue;
        }
        let lhs = p.named(e).unwrap_or("?").to_string();
        display(out, &lhs, &p.definition(e));
    }
}

fn quantities(out: &mut String, model: &Model) {
    out.push_str("## Quantities\n\n");
    for g in &model.groups {
        if g.members.is_empty() {
            continue;
        }
        let _ = writeln!(out, "**{}** — {}\n", g.name, g.description);
        out.push_str("| name | symbol | unit | value |\n|---|---|---|---|\n");
        for m in &g.members {
            let value = m.value.map(|v| format!("{v}")).unwrap_or_default();
            let _ = writeln!(
                out,
                "| `{}` | ${}$ | {} | {} |",
                m.name,
                latex::symbol(&m.name, &[]),
                m.unit.as_deref().unwrap_or(""),
                value
            );
        }
        out.push('\n');
    }
}

fn mechanics(out: &mut String, model: &Model, p: &Latex<'_>) {
    let Some(m) = &model.mechanics else {
        return;
    };
    out.push_str("## Declaration\n\n");
    if !m.frames.is_empty() {
        out.push_str("**Frames** (parent, orientation):\n\n");
        for f in &m.frames {
            let _ = writeln!(out, "- `{}` — {}", f.name, f.about);
        }
        out.push('\n');
    }
    if !m.points.is_empty() {
        out.push_str("**Points**:\n\n");
        for pt in &m.points {
            let _ = writeln!(out, "- `{}` — {}", pt.name, pt.about);
        }
        out.push('\n');
    }
    if !m.bodies.is_empty() {
        out.push_str("**Bodies** (mass, mass centre, frame):\n\n");
        for b in &m.bodies {
            let _ = writeln!(
                out,
                "- `{}` — ${}$, `{}`, `{}`",
                b.name,
                p.expr(b.mass),
                b.centre,
                b.frame
            );
        }
        out.push('\n');
    }
    if !m.partials.is_empty() {
        out.push_str(
            "**Partial velocities** $\\partial\\mathbf v/\\partial u_r$ of the mass centres and \
             **partial angular velocities** $\\partial\\boldsymbol\\omega/\\partial u_r$ of the \
             bodies (components in the basis named; blank: zero):\n\n",
        );
        let speeds: Vec<String> = m.speeds.iter().map(|&s| p.symbol_of(s)).collect();
        out.push_str("| | basis |");
        for s in &speeds {
            let _ = write!(out, " ${s}$ |");
        }
        out.push_str("\n|---|---|");
        for _ in &speeds {
            out.push_str("---|");
        }
        out.push('\n');
        for row in &m.partials {
            let _ = write!(out, "| {} | `{}` |", row.label, row.basis);
            for v in &row.columns {
                let zero = v.iter().all(|&e| model.ctx.is_zero(e));
                if zero {
                    out.push_str(" |");
                } else {
                    let c: Vec<String> = v.iter().map(|&e| p.expr(e)).collect();
                    let _ = write!(out, " $({})$ |", c.join(",\\ ").replace('|', r"\vert "));
                }
            }
            out.push('\n');
        }
        out.push('\n');
    }
}

/// q, u, W = ∂q̇/∂u and w = q̇(u = 0).
type Kinematics = (Vec<Symbol>, Vec<Symbol>, Vec<Vec<Expr>>, Vec<Expr>);

/// The report's Markdown.
pub fn markdown(layout: &Layout, model: &mut Model) -> String {
    // W = ∂q̇/∂u and w = q̇(u = 0), made in the model's context
    let mut kinematics: Option<Kinematics> = None;
    if let Some(k) = kernel(model, "qdot") {
        let (q, u, qd) = (arg_symbols(k, "q"), arg_symbols(k, "u"), k.outputs.clone());
        let c = &mut model.ctx;
        let zero = c.zero();
        let at_rest: HashMap<Symbol, Expr> = u.iter().map(|&s| (s, zero)).collect();
        let w_mat: Vec<Vec<Expr>> = qd
            .iter()
            .map(|&e| u.iter().map(|&s| c.diff(e, s)).collect())
            .collect();
        let w: Vec<Expr> = qd.iter().map(|&e| c.subst(e, &at_rest)).collect();
        kinematics = Some((q, u, w_mat, w));
    }
    let model = &*model;
    let mut roots: Vec<Expr> = Vec::new();
    if let Some((_, _, wm, w)) = &kinematics {
        roots.extend(wm.iter().flatten());
        roots.extend(w);
    }
    let m = kernel(model, "mass_matrix");
    let f = kernel(model, "forcing");
    for k in [m, f].into_iter().flatten() {
        roots.extend(&k.outputs);
    }
    for (name, _, _) in SECTIONS {
        if let Some(k) = kernel(model, name) {
            roots.extend(&k.outputs);
        }
    }
    // a model without M and f (euler_body: only its right-hand side): its
    // kernels printed as they are
    let direct: Vec<&KernelSpec> = if m.is_none() && f.is_none() {
        model
            .kernels
            .iter()
            .filter(|k| {
                k.name != "qdot"
                    && !k.name.starts_with("jacobian_")
                    && !SECTIONS.iter().any(|(s, _, _)| *s == k.name)
            })
            .collect()
    } else {
        Vec::new()
    };
    for k in &direct {
        roots.extend(&k.outputs);
    }
    let mut p = Latex::new(&model.ctx, &[]);
    let named = name_subexpressions(model, &mut p, &roots);

    let mut out = String::new();
    let header = layout.model_header(&model.source, &model.name);
    let _ = writeln!(out, "<!-- {} -->\n", header.replace('\n', " "));
    let _ = writeln!(out, "# `{}`: {}\n", model.name, model.title);
    let _ = writeln!(
        out,
        "Equations of `{module_rs}`, printed from the model's symbolic \
         expressions (declaration `{source}`, hash `{hash}`). The same equations as \
         SymPy matrices: `{sympy}`; orderings: \
         `{manifest}`.\n",
        module_rs = layout.module_rs(&model.name),
        sympy = layout.sympy(&model.name),
        manifest = layout.manifest(&model.name),
        source = model.source,
        hash = model.declaration_hash
    );
    quantities(&mut out, model);
    mechanics(&mut out, model, &p);

    let separate = named.len() > INLINE_DEFINITIONS;
    if !named.is_empty() && !separate {
        out.push_str("## Abbreviations and shared subexpressions\n\n");
        definitions(&mut out, model, &p, &named);
    }

    if let Some(kin) = &kinematics {
        kinematics_section(&mut out, model, &p, kin);
    }

    if let (Some(m), Some(f)) = (m, f) {
        motion_section(&mut out, model, &p, m, f);
    }

    for k in &direct {
        let _ = writeln!(
            out,
            "## `{}`\n\n{}\n",
            k.name,
            k.doc.lines().next().unwrap_or("")
        );
        for (i, &e) in k.outputs.iter().enumerate() {
            let lhs = format!(r"\mathrm{{{}}}_{{{}}}", k.name.replace('_', r"\_"), i + 1);
            display(&mut out, &lhs, &p.terms(e));
        }
    }
    for (name, title, note) in SECTIONS {
        if let Some(k) = kernel(model, name) {
            kernel_section(&mut out, model, &p, k, (name, title, note));
        }
    }

    if separate {
        let _ = writeln!(
            out,
            "## Subexpressions\n\n{} named subexpressions, in the order they are defined \
             (each uses only those before it).\n",
            named.len()
        );
        definitions(&mut out, model, &p, &named);
    }
    let others: Vec<&str> = model
        .kernels
        .iter()
        .map(|k| k.name.as_str())
        .filter(|n| {
            !["mass_matrix", "forcing", "qdot"].contains(n)
                && !SECTIONS.iter().any(|(s, _, _)| s == n)
                && !direct.iter().any(|k| k.name == *n)
        })
        .chain(model.composites.iter().map(|c| c.name.as_str()))
        .collect();
    if !others.is_empty() {
        let _ = writeln!(
            out,
            "## Other kernels\n\nComputed from the equations above, not printed: {}.",
            crate::print::code_list(&others)
        );
    }
    out
}

/// `## Kinematic equations`: q̇ = W u + w, row by row.
fn kinematics_section(out: &mut String, model: &Model, p: &Latex<'_>, kin: &Kinematics) {
    let (q, u, wm, w) = kin;
    out.push_str("## Kinematic equations\n\n");
    out.push_str("$\\dot q = W u + w$, row by row:\n\n");
    for (i, &qi) in q.iter().enumerate() {
        let mut terms = Vec::new();
        for (j, &uj) in u.iter().enumerate() {
            let e = wm[i][j];
            if model.ctx.is_zero(e) {
                continue;
            }
            let us = p.symbol_of(uj);
            let t = p.terms(e);
            if let [(neg, body)] = t.as_slice() {
                let body = if body == "1" {
                    us
                } else {
                    format!("{body}\\, {us}")
                };
                terms.push((*neg, body));
            } else {
                terms.push((false, format!(r"\left({}\right) {us}", latex::join(&t))));
            }
        }
        terms.extend(p.terms(w[i]));
        display(out, &format!(r"\dot{{{}}}", p.symbol_of(qi)), &terms);
    }
}

/// `## Equations of motion`: M (its upper triangle when symmetric) and f.
fn motion_section(out: &mut String, model: &Model, p: &Latex<'_>, m: &KernelSpec, f: &KernelSpec) {
    let n = f.outputs.len();
    let speeds = arg_symbols(f, "u");
    out.push_str("## Equations of motion $M \\dot u = f$\n\n");
    if !speeds.is_empty() {
        let u: Vec<String> = speeds.iter().map(|&s| p.symbol_of(s)).collect();
        let _ = writeln!(out, "$u = ({})$.\n", u.join(",\\ "));
    }
    let symmetric = (0..n).all(|i| (0..n).all(|j| m.outputs[i * n + j] == m.outputs[j * n + i]));
    out.push_str("### Mass matrix\n\n");
    out.push_str(if symmetric {
        "Entries on and above the diagonal (M is symmetric); entries not listed are zero.\n\n"
    } else {
        "Entries not listed are zero.\n\n"
    });
    for i in 0..n {
        for j in 0..n {
            let e = m.outputs[i * n + j];
            if (symmetric && j < i) || model.ctx.is_zero(e) {
                continue;
            }
            display(out, &format!("M_{{{},{}}}", i + 1, j + 1), &p.terms(e));
        }
    }
    out.push_str("### Forcing (generalized active and inertia forces at u̇ = 0)\n\n");
    for (i, &e) in f.outputs.iter().enumerate() {
        display(out, &format!("f_{{{}}}", i + 1), &p.terms(e));
    }
}

/// A section of one of the [`SECTIONS`] kernels (constraints, auxiliary
/// speeds, outputs, …): every output entry as an equation.
fn kernel_section(
    out: &mut String,
    model: &Model,
    p: &Latex<'_>,
    k: &KernelSpec,
    (name, title, note): (&str, &str, &str),
) {
    let _ = writeln!(out, "## {title}\n\n{note}\n");
    let (rows, cols) = match k.shape {
        Shape::Matrix(r, c) => (r, c),
        s => (s.len(), 1),
    };
    for i in 0..rows {
        for j in 0..cols {
            let e = k.outputs[i * cols + j];
            let member = model
                .groups
                .iter()
                .find(|g| g.name == name)
                .and_then(|g| g.members.get(i))
                .filter(|_| cols == 1);
            let lhs = if let Some(m) = member {
                latex::symbol(&m.name, &[])
            } else if cols == 1 {
                format!(r"\mathrm{{{}}}_{{{}}}", name.replace('_', r"\_"), i + 1)
            } else {
                format!(
                    r"\mathrm{{{}}}_{{{},{}}}",
                    name.replace('_', r"\_"),
                    i + 1,
                    j + 1
                )
            };
            display(out, &lhs, &p.terms(e));
        }
    }
}

/// The model's equations report (`docs/equations/<model>.md` in this
/// repository).
pub fn file(layout: &Layout, model: &mut Model) -> GeneratedFile {
    GeneratedFile {
        path: layout.equations_md(&model.name),
        contents: markdown(layout, model),
    }
}
