//! LaTeX of expressions, for the Markdown documents `generate` writes (the
//! equations reports `docs/equations/<model>.md`, [`crate::report`], and
//! Chen's rotor, `docs/rotor-equations.md`, [`crate::rotor::docs`]): one
//! printer for all of them.
//!
//! - [`symbol`]: a declared name as a reader writes it (`theta` → θ,
//!   `omega_x` → ω_x, `m_1` → m₁, `Δ1` → Δ₁), with per-document overrides;
//! - [`Latex`]: expressions with signs, fractions (negative powers as
//!   `\frac`), roots, functions, and named subexpressions (any node can be
//!   given a name, e.g. `s_\theta` for sin θ, and is then printed as it);
//! - [`number`] and [`join`]: the pieces the rotor document's nested
//!   polynomial layout is built from.

use crate::expr::{Context, Expr, Func, Node};
use crate::number::Number;
use std::collections::HashMap;

const GREEK: [(&str, &str); 34] = [
    ("alpha", r"\alpha"),
    ("beta", r"\beta"),
    ("gamma", r"\gamma"),
    ("delta", r"\delta"),
    ("epsilon", r"\varepsilon"),
    ("zeta", r"\zeta"),
    ("eta", r"\eta"),
    ("theta", r"\theta"),
    ("iota", r"\iota"),
    ("kappa", r"\kappa"),
    ("lambda", r"\lambda"),
    ("mu", r"\mu"),
    ("nu", r"\nu"),
    ("xi", r"\xi"),
    ("pi", r"\pi"),
    ("rho", r"\rho"),
    ("sigma", r"\sigma"),
    ("tau", r"\tau"),
    ("phi", r"\phi"),
    ("chi", r"\chi"),
    ("psi", r"\psi"),
    ("omega", r"\omega"),
    ("Gamma", r"\Gamma"),
    ("Delta", r"\Delta"),
    ("Theta", r"\Theta"),
    ("Lambda", r"\Lambda"),
    ("Xi", r"\Xi"),
    ("Pi", r"\Pi"),
    ("Sigma", r"\Sigma"),
    ("Phi", r"\Phi"),
    ("Psi", r"\Psi"),
    ("Omega", r"\Omega"),
    ("Δ", r"\Delta "),
    ("δ", r"\delta "),
];

/// One word of a name: Greek letters by name, other text upright when it is
/// longer than one letter.
fn word(w: &str) -> String {
    if let Some((_, l)) = GREEK.iter().find(|(n, _)| *n == w) {
        return l.trim_end().to_string();
    }
    // a Greek letter followed by digits (Δ1, theta2)
    let split = w
        .char_indices()
        .find(|(_, c)| c.is_ascii_digit())
        .map(|(i, _)| i);
    if let Some(i) = split.filter(|&i| i > 0) {
        let (head, digits) = w.split_at(i);
        if digits.chars().all(|c| c.is_ascii_digit()) {
            return format!("{}_{{{digits}}}", word(head));
        }
    }
    let escaped: String = w
        .chars()
        .map(|c| match c {
            '\\' | '{' | '}' | '$' | '&' | '#' | '%' | '^' | '~' => format!(r"\{c}"),
            c => c.to_string(),
        })
        .collect();
    if w.chars().count() > 1 {
        format!(r"\mathrm{{{escaped}}}")
    } else {
        escaped
    }
}

/// LaTeX of a declared name: the part before the first `_` is the base,
/// the rest (joined by commas) its subscript; a trailing `_dot` / `_ddot`
/// is a dot / two dots over the rest; a base of one letter followed by axis
/// letters is subscripted (`Ixx` → I_xx, `Mz` → M_z); other names of
/// several letters are set upright. `overrides` maps whole names first.
pub fn symbol(name: &str, overrides: &[(&str, &str)]) -> String {
    if let Some((_, l)) = overrides.iter().find(|(n, _)| *n == name) {
        return (*l).to_string();
    }
    for (suffix, accent) in [("_ddot", r"\ddot"), ("_dot", r"\dot")] {
        if let Some(rest) = name.strip_suffix(suffix).filter(|r| !r.is_empty()) {
            return format!("{accent}{{{}}}", symbol(rest, overrides));
        }
    }
    let mut parts = name.split('_').filter(|p| !p.is_empty());
    let Some(base) = parts.next() else {
        return r"\_".into();
    };
    let subs: Vec<&str> = parts.collect();
    let mut chars = base.chars();
    if let (Some(first), rest) = (chars.next(), chars.as_str()) {
        if first.is_ascii_alphabetic()
            && !rest.is_empty()
            && rest.chars().all(|c| matches!(c, 'x' | 'y' | 'z'))
            && subs.is_empty()
        {
            return format!("{first}_{{{rest}}}");
        }
    }
    let greek = |w: &str| GREEK.iter().any(|(n, _)| *n == w);
    let plain_word =
        base.chars().count() > 1 && !greek(base) && !base.chars().any(|c| c.is_ascii_digit());
    if plain_word && subs.iter().any(|w| w.chars().count() > 1 && !greek(w)) {
        // a phrase: angle_of_attack
        return format!(r"\mathrm{{{}}}", name.replace('_', r"\_"));
    }
    let subs: Vec<String> = subs.into_iter().map(word).collect();
    let base = word(base);
    if subs.is_empty() {
        base
    } else if base.contains('_') {
        // the base carries digits already: Δ1_x → Δ_{1,x}
        format!("{{{base}}}_{{{}}}", subs.join(","))
    } else {
        format!("{base}_{{{}}}", subs.join(","))
    }
}

/// The magnitude of a number: an integer, `\tfrac{p}{q}`, or a float in
/// its shortest round-trip form.
pub fn number(n: Number) -> String {
    match n {
        Number::Rat(p, 1) => p.abs().to_string(),
        Number::Rat(p, q) => format!(r"\tfrac{{{}}}{{{}}}", p.abs(), q),
        Number::Float(x) => float(x.abs()),
    }
}

/// Significant digits of an inexact number in print (the exact values are
/// in the kernels and the SymPy module).
const DIGITS: usize = 6;

fn float(x: f64) -> String {
    if x.is_nan() {
        return r"\mathrm{NaN}".into();
    }
    if x.is_infinite() {
        return r"\infty".into();
    }
    let exact = format!("{x:?}");
    let rounded = format!("{:.*e}", DIGITS - 1, x);
    let s = if exact.trim_end_matches(".0").len() <= DIGITS + 1 {
        exact
    } else {
        rounded
    };
    // 1.5e-5 → 1.5 \cdot 10^{-5}; 7.64842e-1 → 0.764842
    match s.split_once('e') {
        Some((m, e)) => {
            let m = if m.contains('.') {
                m.trim_end_matches('0').trim_end_matches('.')
            } else {
                m
            };
            match e.parse::<i32>() {
                Ok(k) if (-3..=5).contains(&k) => {
                    let v: f64 = format!("{m}e{k}").parse().unwrap_or(x);
                    let t = format!("{v:?}");
                    t.strip_suffix(".0").unwrap_or(&t).to_string()
                }
                _ => format!(r"{m} \cdot 10^{{{e}}}"),
            }
        }
        None => s.strip_suffix(".0").unwrap_or(&s).to_string(),
    }
}

/// Signed terms joined with ` + ` / ` - ` (the first sign only if negative).
pub fn join(terms: &[(bool, String)]) -> String {
    let mut s = String::new();
    for (i, (neg, body)) in terms.iter().enumerate() {
        match (i, neg) {
            (0, true) => s.push('-'),
            (0, false) => {}
            (_, true) => s.push_str(" - "),
            (_, false) => s.push_str(" + "),
        }
        s.push_str(body);
    }
    if s.is_empty() {
        "0".into()
    } else {
        s
    }
}

/// An expression printer over one context.
pub struct Latex<'a> {
    ctx: &'a Context,
    /// LaTeX per symbol name (from [`symbol`]), memoised.
    overrides: &'a [(&'a str, &'a str)],
    /// Nodes printed as a name (subexpressions, abbreviations).
    names: HashMap<Expr, String>,
}

/// Binding strength of printed text: 0 a sum, 1 a product, 2 an atom.
type Prec = u8;

impl<'a> Latex<'a> {
    /// A printer; `overrides` maps whole symbol names to LaTeX first.
    pub fn new(ctx: &'a Context, overrides: &'a [(&'a str, &'a str)]) -> Latex<'a> {
        Latex {
            ctx,
            overrides,
            names: HashMap::new(),
        }
    }

    /// From now on, `e` is printed as `name`.
    pub fn name(&mut self, e: Expr, name: String) {
        self.names.insert(e, name);
    }

    /// The name `e` was given, if any.
    pub fn named(&self, e: Expr) -> Option<&str> {
        self.names.get(&e).map(String::as_str)
    }

    /// LaTeX of a symbol of the context.
    pub fn symbol_of(&self, s: crate::expr::Symbol) -> String {
        symbol(self.ctx.symbol_name(s), self.overrides)
    }

    /// The expression (named subexpressions inside it printed by name; `e`
    /// itself in full even when it has a name).
    pub fn expr(&self, e: Expr) -> String {
        self.body(e).0
    }

    /// The signed terms of a named node's definition (its own name not used).
    pub fn definition(&self, e: Expr) -> Vec<(bool, String)> {
        match self.ctx.node(e) {
            Node::Add(..) => self.terms(e),
            Node::Mul(c, _) if c.is_negative() => vec![(true, self.product(e).0)],
            _ => vec![(false, self.body(e).0)],
        }
    }

    /// The expression as signed terms (for callers that lay terms out).
    pub fn terms(&self, e: Expr) -> Vec<(bool, String)> {
        match self.ctx.node(e) {
            Node::Add(c, ts) => {
                let mut out: Vec<(bool, String)> =
                    ts.iter().map(|&(t, k)| self.scaled(t, k)).collect();
                if !c.is_zero() {
                    out.push((c.is_negative(), number(*c)));
                }
                out
            }
            Node::Num(n) if n.is_zero() => vec![],
            _ => {
                let (s, neg) = self.signed(e);
                vec![(neg, s)]
            }
        }
    }

    fn scaled(&self, t: Expr, k: Number) -> (bool, String) {
        let (body, neg) = self.signed(t);
        let body = if k.is_one() || k == Number::MINUS_ONE {
            body
        } else {
            let (b, p) = self.wrapped(t);
            let b = if p == 0 {
                format!(r"\left({b}\right)")
            } else {
                b
            };
            match k {
                Number::Rat(p, q) if q != 1 => {
                    // a fraction over the whole product reads better: 1/2 m l²
                    format!(r"\tfrac{{{}}}{{{q}}}\, {b}", p.abs())
                }
                _ => format!(r"{}\, {b}", number(k)),
            }
        };
        (neg ^ k.is_negative(), body)
    }

    /// Text and sign of e, a leading minus of a product taken out.
    fn signed(&self, e: Expr) -> (String, bool) {
        if let Some(n) = self.names.get(&e) {
            return (n.clone(), false);
        }
        match self.ctx.node(e) {
            Node::Mul(c, _) if c.is_negative() => {
                let (s, _) = self.product(e);
                (s, true)
            }
            Node::Num(n) => (number(*n), n.is_negative()),
            _ => (self.body(e).0, false),
        }
    }

    /// Text with its binding strength, a name if it has one.
    fn wrapped(&self, e: Expr) -> (String, Prec) {
        if let Some(n) = self.names.get(&e) {
            return (n.clone(), 2);
        }
        self.body(e)
    }

    fn atom(&self, e: Expr) -> String {
        let (s, p) = self.wrapped(e);
        if p < 2 {
            format!(r"\left({s}\right)")
        } else {
            s
        }
    }

    fn body(&self, e: Expr) -> (String, Prec) {
        match self.ctx.node(e) {
            Node::Num(n) => {
                let s = number(*n);
                if n.is_negative() {
                    (format!("-{s}"), 0)
                } else {
                    (s, 2)
                }
            }
            Node::Sym(s) => (self.symbol_of(*s), 2),
            Node::Pi => (r"\pi".into(), 2),
            Node::Add(..) => (join(&self.terms(e)), 0),
            Node::Mul(c, _) => {
                let (s, _) = self.product(e);
                if c.is_negative() {
                    (format!("-{s}"), 0)
                } else {
                    (s, 1)
                }
            }
            Node::Pow(b, x) => (format!("{}^{{{}}}", self.atom(*b), self.expr(*x)), 2),
            Node::Call(f, a) => {
                let args: Vec<String> = a.iter().map(|&x| self.expr(x)).collect();
                let s = match f {
                    Func::Sin | Func::Cos | Func::Tan | Func::Exp => {
                        format!(r"\{}\left({}\right)", f.name(), args.join(", "))
                    }
                    Func::Ln => format!(r"\ln\left({}\right)", args.join(", ")),
                    Func::Atan => format!(r"\arctan\left({}\right)", args.join(", ")),
                    Func::Abs => format!(r"\left|{}\right|", args.join(", ")),
                    Func::Sign => format!(r"\operatorname{{sgn}}\left({}\right)", args.join(", ")),
                    Func::Atan2 => {
                        format!(r"\operatorname{{atan2}}\left({}\right)", args.join(", "))
                    }
                    Func::Clamp => {
                        format!(r"\operatorname{{sat}}\left({}\right)", args.join(", "))
                    }
                };
                (s, 2)
            }
        }
    }

    /// A product's magnitude: numerator factors, `\frac` over the negative
    /// powers, square roots for half powers.
    fn product(&self, e: Expr) -> (String, Prec) {
        let Node::Mul(c, fs) = self.ctx.node(e) else {
            return self.body(e);
        };
        let mut num: Vec<String> = Vec::new();
        let mut den: Vec<String> = Vec::new();
        let (cn, cd) = match c.as_rational() {
            Some((p, q)) => (Number::Rat(p.abs(), 1), Number::Rat(q, 1)),
            None => (Number::Float(c.to_f64().abs()), Number::ONE),
        };
        for &(b, k) in fs.iter() {
            let neg = k.is_negative();
            let m = if neg { -k } else { k };
            let text = self.power(b, m);
            if neg {
                den.push(text);
            } else {
                num.push(text);
            }
        }
        let coef = |n: Number, v: &mut Vec<String>| {
            if !n.is_one() {
                v.insert(0, number(n));
            }
        };
        coef(cn, &mut num);
        coef(cd, &mut den);
        let top = if num.is_empty() {
            "1".to_string()
        } else {
            num.join(r"\,")
        };
        if den.is_empty() {
            (top, 1)
        } else {
            (format!(r"\frac{{{top}}}{{{}}}", den.join(r"\,")), 2)
        }
    }

    fn power(&self, b: Expr, k: Number) -> String {
        match k {
            Number::Rat(1, 1) => self.factor(b),
            Number::Rat(1, 2) => format!(r"\sqrt{{{}}}", self.expr_or_name(b)),
            Number::Rat(p, 2) => format!(r"\sqrt{{{}}}^{{\,{p}}}", self.expr_or_name(b)),
            Number::Rat(p, 1) => format!("{}^{{{p}}}", self.atom(b)),
            Number::Rat(p, q) => format!(r"{}^{{{p}/{q}}}", self.atom(b)),
            Number::Float(x) => format!("{}^{{{}}}", self.atom(b), float(x)),
        }
    }

    fn factor(&self, b: Expr) -> String {
        let (s, p) = self.wrapped(b);
        if p == 0 {
            format!(r"\left({s}\right)")
        } else {
            s
        }
    }

    fn expr_or_name(&self, e: Expr) -> String {
        self.wrapped(e).0
    }
}
