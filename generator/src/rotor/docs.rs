//! `docs/rotor-equations.md`: the derived equations printed as Markdown with
//! LaTeX, straight from the symbolic results (written by `kanegen
//! generate`, checked by `generate --check` and the freshness test).
//!
//! The printing pieces (symbol names, numbers, signed terms, non-polynomial
//! leaves) are [`crate::latex`]'s, the printer of the equations reports;
//! this document lays expressions out as nested polynomials: grouped first by the
//! quantities of interest (states, controls, hub motion), then by powers of
//! μ and the other rotor parameters, with a polynomial in ε (rational
//! coefficients) innermost.

// row/column loops over the small matrices print best with their indices
#![allow(clippy::needless_range_loop)]

use super::{control_phasing, derive, names, teetering_equation, teetering_tpp, Options};
use crate::expr::{Context, Expr, Node};
use crate::files::GeneratedFile;
use crate::number::Number;
use std::collections::HashMap;

/// Where the document goes.
pub const PATH: &str = "docs/rotor-equations.md";

/// LaTeX of a symbol name.
fn latex_name(name: &str) -> String {
    let fixed = [
        (names::GAMMA, r"\gamma"),
        (names::EPSILON, r"\varepsilon"),
        (names::KBETA, r"\bar K_\beta"),
        (names::K1, r"K_1"),
        (names::MBETA, r"\bar M_\beta"),
        (names::MBLADE, r"\bar m_b"),
        (names::DELTA, r"\tfrac{\delta}{a}"),
        (names::MU, r"\mu"),
        (names::MU_Y, r"\mu_y"),
        (names::LAMBDA, r"\lambda"),
        (names::THETA0, r"\theta_0"),
        (names::THETA_T, r"\theta_t"),
        (names::A1C, r"A_{1c}"),
        (names::B1C, r"B_{1c}"),
        (names::P, r"\bar p"),
        (names::Q, r"\bar q"),
        (names::PDOT, r"\dot{\bar p}"),
        (names::QDOT, r"\dot{\bar q}"),
        (names::NZ, r"\bar n_z"),
        ("beta", r"\beta"),
        ("beta_d", r"\beta'"),
        ("beta_dd", r"\beta''"),
        ("k1", r"k_1"),
        ("k2", r"k_2"),
    ];
    if let Some((_, l)) = fixed.iter().find(|(n, _)| *n == name) {
        return (*l).to_string();
    }
    for (i, base) in ["a_0", "a_1", "b_1"].iter().enumerate() {
        for (k, prime) in ["", "'", "''"].iter().enumerate() {
            if names::TPP[i][k] == name {
                return format!("{base}{prime}");
            }
        }
    }
    crate::latex::symbol(name, &[])
}

/// The printing order of symbols in monomials.
fn rank(name: &str) -> usize {
    // the parameters but ε, then the inputs in the component's order
    const HEAD: [&str; 6] = [
        names::GAMMA,
        names::K1,
        names::KBETA,
        names::MBETA,
        names::MBLADE,
        names::DELTA,
    ];
    HEAD.iter()
        .chain(&super::COMPONENT_INPUTS)
        .chain(&names::K_SENS)
        .position(|n| *n == name)
        .unwrap_or(if name == names::EPSILON { 100 } else { 50 })
}

struct Printer<'a> {
    c: &'a mut Context,
    /// LaTeX of the atoms (symbols, cos ψ, sin ψ).
    atoms: HashMap<Expr, String>,
}

use crate::latex::{join, number as frac};

/// One bullet of the equations: `- $name = …$` with the LaTeX of `e`
/// (nested in `levels`, atoms named by `atoms`) and a newline.
fn bullet(
    c: &mut Context,
    name: &str,
    e: Expr,
    levels: &[Vec<Expr>],
    atoms: &HashMap<Expr, String>,
) -> String {
    let mut pr = Printer {
        c,
        atoms: atoms.clone(),
    };
    let txt = pr.latex(e, levels);
    format!("- ${name} = {txt}$\n")
}

impl Printer<'_> {
    fn atom(&self, e: Expr) -> String {
        if let Some(s) = self.atoms.get(&e) {
            return s.clone();
        }
        match self.c.node(e) {
            Node::Sym(s) => latex_name(self.c.symbol_name(*s)),
            _ => crate::latex::Latex::new(self.c, &[]).expr(e),
        }
    }

    fn monomial(&self, vars: &[Expr], exps: &[u32]) -> String {
        let mut idx: Vec<usize> = (0..vars.len()).filter(|&i| exps[i] > 0).collect();
        idx.sort_by_key(|&i| (self.sort_key(vars[i]), vars[i]));
        idx.iter()
            .map(|&i| {
                let a = self.atom(vars[i]);
                match exps[i] {
                    1 => a,
                    k => {
                        if a.contains(' ') || a.contains('\'') {
                            format!(r"\left({a}\right)^{{{k}}}")
                        } else {
                            format!("{a}^{{{k}}}")
                        }
                    }
                }
            })
            .collect::<Vec<_>>()
            .join(" ")
    }

    fn sort_key(&self, e: Expr) -> usize {
        match self.c.node(e) {
            Node::Sym(s) => rank(self.c.symbol_name(*s)),
            _ => 60,
        }
    }

    /// Signed terms of e, grouped by `levels` (outermost first).
    fn terms(&mut self, e: Expr, levels: &[Vec<Expr>]) -> Vec<(bool, String)> {
        if let Some(n) = self.c.as_number(e) {
            if n.is_zero() {
                return vec![];
            }
            return vec![(n.is_negative(), frac(n))];
        }
        let vars: Vec<Expr> = match levels.first() {
            Some(v) => v.clone(),
            None => {
                let mut v = crate::series::symbols_of(self.c, &[e]);
                v.sort_by_key(|&x| (self.sort_key(x), x));
                v
            }
        };
        let rest: &[Vec<Expr>] = if levels.is_empty() { &[] } else { &levels[1..] };
        let Ok(p) = self.c.to_poly(e, &vars) else {
            return vec![(false, crate::latex::Latex::new(self.c, &[]).expr(e))];
        };
        let mut keys: Vec<&Vec<u32>> = p.terms.keys().collect();
        keys.sort_by(|a, b| {
            let deg = |k: &Vec<u32>| k.iter().sum::<u32>();
            deg(a).cmp(&deg(b)).then(b.cmp(a))
        });
        let mut out = Vec::new();
        for k in keys {
            let coef = p.terms[k];
            let mono = self.monomial(&vars, k);
            if levels.is_empty() {
                let n = self.c.as_number(coef).unwrap_or(Number::ONE);
                let num = frac(n);
                let body = match (num.as_str(), mono.is_empty()) {
                    ("1", false) => mono,
                    (_, true) => num,
                    _ => format!("{num} {mono}"),
                };
                out.push((n.is_negative(), body));
                continue;
            }
            let inner = self.terms(coef, rest);
            if mono.is_empty() {
                out.extend(inner);
            } else if inner.len() == 1 {
                let (neg, body) = inner.into_iter().next().unwrap_or_default();
                let body = if body == "1" {
                    mono
                } else {
                    format!("{body}\\, {mono}")
                };
                out.push((neg, body));
            } else if !inner.is_empty() {
                out.push((false, format!(r"\left({}\right) {mono}", join(&inner))));
            }
        }
        out
    }

    fn latex(&mut self, e: Expr, levels: &[Vec<Expr>]) -> String {
        let t = self.terms(e, levels);
        if t.is_empty() {
            "0".into()
        } else {
            join(&t)
        }
    }
}

/// The Markdown document.
pub fn equations_markdown() -> String {
    let mut out = String::new();
    out.push_str(
        "<!-- @generated by `cargo run --release -- generate` from generator/src/rotor.rs \
         (kanegen::rotor::docs). Do not edit. -->\n\n",
    );
    out.push_str(HEADER);
    for (title, opts, wind) in [
        (
            "## Equation (1): the tip-path-plane dynamics, with the paper's truncation\n\n\
             Wind-hub system (μ_y = 0, p̄ = p_w/Ω, q̄ = q_w/Ω), terms of ε³ and higher dropped \
             inside every radial integral, as in the paper's (A2). This is the equation \
             missing from the seed's copy.\n\n",
            Options::PAPER,
            true,
        ),
        (
            "## The model's form: exact in ε, hub-body system\n\n\
             What the generated kernels (`rotor_tpp`, `helicopter`) compute: exact radial \
             integrals, and the in-plane wind (μ, μ_y) in the system whose azimuth origin \
             is the tail (the hub-body system: no rotor sideslip angle, smooth through \
             hover). Setting μ_y = 0 gives the wind-hub form.\n\n",
            Options::EXACT,
            false,
        ),
    ] {
        out.push_str(title);
        out.push_str(&tpp_section(opts, wind));
    }
    out.push_str(&loads_section());
    out.push_str(&teetering_section());
    out.push_str(&phasing_section());
    out
}

const HEADER: &str = r"# Chen's rotor, derived: flapping, tip-path plane, loads

Everything below is printed from the symbolic results of `kanegen::rotor`
(seed 002, Chen, NASA TM-78575): the blade flapping equation derived from
first principles, its harmonic balance and the loads summed over the blades.
The checks (the paper's printed equations, a blade-by-blade simulation, a
strip-theory quadrature) are in `tests/tests/rotor.rs`; where the printed
equations are wrong, `docs/paper-notes.md` (Seed 002) says how and why.

**Nondimensional quantities.** Time is the azimuth ψ = Ωt, so
$(\,)' = \mathrm{d}/\mathrm{d}\psi = \Omega^{-1}\,\mathrm{d}/\mathrm{d}t$;
$\bar p = p/\Omega$, $\bar q = q/\Omega$ (hub roll about the upwind axis,
pitch), $\dot{\bar p} = \dot p/\Omega^2$, $\dot{\bar q} = \dot q/\Omega^2$;
$\bar n_z = (\dot w - uq + pv - g)/(\Omega^2 R)$;
$\bar K_\beta = K_\beta/(I_\beta\Omega^2)$;
$\bar M_\beta = R M_\beta/I_\beta$ (so $eM_\beta/I_\beta = \varepsilon\bar M_\beta$),
$\bar m_b = R^2 m_b/I_\beta$; $\gamma = \rho a c R^4/I_\beta$. The blade pitch is
$\theta = \theta_0 - A_{1c}\cos\psi - B_{1c}\sin\psi + x\theta_t - K_1\beta$ and
the flapping $\beta = a_0 - a_1\cos\psi - b_1\sin\psi$.

";

fn wind_hub(c: &mut Context, e: Expr) -> Expr {
    let Some(mu_y) = c.find_symbol(names::MU_Y) else {
        return e;
    };
    let zero = c.zero();
    c.subst(e, &HashMap::from([(mu_y, zero)]))
}

fn inputs(c: &mut Context) -> Vec<Expr> {
    // θ0, θt, λ, then the component's inputs from A1c on, then δ/a
    [names::THETA0, names::THETA_T, names::LAMBDA]
        .iter()
        .chain(&super::COMPONENT_INPUTS[5..])
        .chain(&[names::DELTA])
        .map(|n| c.var(n))
        .collect()
}

fn params(c: &mut Context) -> Vec<Expr> {
    [names::GAMMA, names::K1, names::MU, names::MU_Y]
        .iter()
        .map(|n| c.var(n))
        .collect()
}

fn tpp_section(opts: Options, wind: bool) -> String {
    let mut d = derive(opts);
    let s = d.sym.clone();
    let c = &mut d.ctx;
    let mut out = String::new();
    out.push_str(
        "$$\\ddot{\\underline a} + \\Omega D\\,\\dot{\\underline a} + \\Omega^2 K\\,\\underline a = \
         \\Omega^2 \\underline f, \\qquad \\underline a = (a_0, a_1, b_1)^T$$\n\n\
         (rows: the constant, −cos ψ and −sin ψ projections of the blade equation).\n\n",
    );
    let levels = vec![params(c)];
    let flevels = vec![inputs(c), params(c)];
    let labels = ["a_0", "a_1", "b_1"];
    for (mname, m) in [("D", d.tpp.d), ("K", d.tpp.k)] {
        out.push_str(&format!("**{mname}** (row, column):\n\n"));
        for i in 0..3 {
            for j in 0..3 {
                let e = if wind { wind_hub(c, m[i][j]) } else { m[i][j] };
                out.push_str(&bullet(
                    c,
                    &format!("{mname}_{{{}{}}}", labels[i], labels[j]),
                    e,
                    &levels,
                    &HashMap::new(),
                ));
            }
        }
        out.push('\n');
    }
    out.push_str("**f**:\n\n");
    for (i, label) in labels.iter().enumerate() {
        let e = if wind {
            wind_hub(c, d.tpp.f[i])
        } else {
            d.tpp.f[i]
        };
        out.push_str(&bullet(
            c,
            &format!("f_{{{label}}}"),
            e,
            &flevels,
            &HashMap::new(),
        ));
    }
    out.push('\n');
    if wind {
        // the blade equation it comes from
        out.push_str(
            "It is the harmonic balance of the blade flapping equation (the paper's (A2), with \
             the corrections of `docs/paper-notes.md`)\n\n\
             $$\\beta'' + d(\\psi)\\,\\beta' + k(\\psi)\\,\\beta = F(\\psi)$$\n\n",
        );
        let trig = vec![vec![s.cos_psi, s.sin_psi], params(c)];
        let ftrig = vec![inputs(c), vec![s.cos_psi, s.sin_psi], params(c)];
        let atoms = HashMap::from([
            (s.cos_psi, r"\cos\psi".to_string()),
            (s.sin_psi, r"\sin\psi".to_string()),
        ]);
        for (name, e, lv) in [
            ("d", d.blade.damping, &trig),
            ("k", d.blade.stiffness, &trig),
            ("F", d.blade.forcing, &ftrig),
        ] {
            let e = wind_hub(c, e);
            out.push_str(&bullet(c, &format!("{name}(\\psi)"), e, lv, &atoms));
        }
        out.push('\n');
    }
    out
}

fn loads_section() -> String {
    let mut d = derive(Options::PAPER);
    let c = &mut d.ctx;
    let out = String::from(
        "## Rotor loads (wind-hub system, the paper's truncation)\n\n\
         Per blade and summed over the N blades with the harmonics dropped (multiply by N \
         for the rotor): forces per $I_\\beta\\Omega^2/R$, moments per $I_\\beta\\Omega^2$. \
         The thrust and hub moments are linear in the small quantities, the in-plane forces \
         and the torque quadratic. In the paper's normalisation, \
         $T_F/(\\tfrac N2\\rho acR(\\Omega R)^2) = (2/\\gamma)\\,T$, \
         $(2C_H/a\\sigma)_w = (2/\\gamma)\\,H$, $(M_H)_w/(\\tfrac N2 I_\\beta\\Omega^2) = 2M_H$, \
         $2C_Q/a\\sigma = (2/\\gamma)\\,Q$.\n\n",
    );
    let tpp: Vec<Expr> = names::TPP
        .iter()
        .flat_map(|row| row.iter().map(|n| c.var(n)).collect::<Vec<_>>())
        .collect();
    let mut first: Vec<Expr> = inputs(c);
    first.extend(tpp);
    let levels = vec![first, params(c)];
    let names = ["T", "H", "Y", "M_H", "L_H", "Q"];
    let loads: String = (names.iter().zip(d.loads.values))
        .map(|(name, e)| {
            let e = wind_hub(c, e);
            bullet(c, name, e, &levels, &HashMap::new())
        })
        .collect();
    out + &loads + "\n"
}

fn teetering_section() -> String {
    let mut d = derive(Options::PAPER);
    let teeter = teetering_equation(&mut d.ctx, &d.sym, &d.blade);
    let tt = teetering_tpp(&mut d.ctx, &d.sym, &teeter);
    let s = d.sym.clone();
    let c = &mut d.ctx;
    let mut out = String::from(
        "## The two-bladed teetering rotor\n\n\
         Teeter angle δ, precone $a_0$ (held), blade 1 at ψ flapping $a_0 + \\delta$, blade 2 \
         at ψ + π flapping $a_0 - \\delta$, ε = 0, $\\bar K_\\beta$ half the teeter spring: \
         the teeter equation (the paper's (A1) at $a_0 = 0$) is\n\n\
         $$\\delta'' + d(\\psi)\\,\\delta' + k(\\psi)\\,\\delta = F(\\psi)$$\n\n",
    );
    let trig = vec![vec![s.cos_psi, s.sin_psi], params(c)];
    let mut fin = inputs(c);
    fin.push(s.tpp[0][0].e);
    let ftrig = vec![fin, vec![s.cos_psi, s.sin_psi], params(c)];
    let atoms = HashMap::from([
        (s.cos_psi, r"\cos\psi".to_string()),
        (s.sin_psi, r"\sin\psi".to_string()),
    ]);
    for (name, e, lv) in [
        ("d", teeter.damping, &trig),
        ("k", teeter.stiffness, &trig),
        ("F", teeter.forcing, &ftrig),
    ] {
        let e = wind_hub(c, e);
        out.push_str(&bullet(c, &format!("{name}(\\psi)"), e, lv, &atoms));
    }
    out.push_str(
        "\nIts harmonic balance with δ = −a₁ cos ψ − b₁ sin ψ is the $a_1$, $b_1$ rows of \
         equation (1) at ε = 0 with $a_0' = a_0'' = 0$ (checked in the tests); e.g.\n\n",
    );
    let levels = vec![params(c)];
    let k11 = wind_hub(c, tt.k[1][1]);
    let k12 = wind_hub(c, tt.k[1][2]);
    for (name, e) in [("K_{a_1a_1}", k11), ("K_{a_1b_1}", k12)] {
        out.push_str(&bullet(c, name, e, &levels, &HashMap::new()));
    }
    out.push('\n');
    out
}

fn phasing_section() -> String {
    let mut d = derive(Options::PAPER);
    let cp = control_phasing(&mut d.ctx, &d.sym, &d.tpp);
    let c = &mut d.ctx;
    let mut out = String::from(
        "## Control phasing (the paper's (16)–(18))\n\n\
         At hover with the hub still, the cyclic rows of (1) are $K_c (a_1, b_1)^T = B\\,(A_{1}, B_{1})^T$ \
         with\n\n",
    );
    let levels = vec![params(c)];
    for (name, m) in [("K_c", cp.k_cyclic), ("B", cp.b_cyclic)] {
        for i in 0..2 {
            for j in 0..2 {
                out.push_str(&bullet(
                    c,
                    &format!("{name}_{{{}{}}}", i + 1, j + 1),
                    m[i][j],
                    &levels,
                    &HashMap::new(),
                ));
            }
        }
    }
    out.push_str(
        "\nso the cyclic that gives the decoupled flapping $a_{1s} = k_1\\delta_L$, \
         $b_{1s} = k_2\\delta_A$ is $(A_{1s}, B_{1s})^T = B^{-1}K_c\\,(k_1\\delta_L, k_2\\delta_A)^T$. \
         With $P^2 - 1 = K_{a_1a_1}$ this is the paper's (17) (its last entry with $k_1$, not \
         $K_1$), and $\\tan\\phi = (P^2 - 1)/(\\gamma(1/8 - \\varepsilon/3 + \\varepsilon^2/4))$ — \
         the paper's (18) prints $P^2$ in the numerator (see `docs/paper-notes.md`).\n",
    );
    out
}

/// The generated document as a file for `generate`.
pub fn file() -> GeneratedFile {
    GeneratedFile {
        path: PATH.into(),
        contents: equations_markdown(),
    }
}
