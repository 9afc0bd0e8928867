//! Human-readable printing of expressions (error messages, docs, debugging).
//! Recursive, so meant for expressions of readable size. Also
//! [`code_list`], names as a Markdown code list.

use crate::expr::{Context, Expr, Node};
use crate::number::Number;
use std::ops::Neg;

/// `names` as Markdown code, comma-separated: "`a`, `b`".
pub fn code_list<T: std::fmt::Display>(names: impl IntoIterator<Item = T>) -> String {
    names
        .into_iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn number(n: Number) -> String {
    match n {
        Number::Rat(p, 1) => p.to_string(),
        Number::Rat(p, q) => format!("{p}/{q}"),
        Number::Float(x) => format!("{x:?}"),
    }
}

impl Context {
    /// The expression as text, e.g. `2*x*sin(y) + z^2`.
    pub fn display(&self, e: Expr) -> String {
        self.fmt(e, 0)
    }

    fn fmt(&self, e: Expr, parent_prec: u8) -> String {
        let (s, prec) = match self.node(e) {
            Node::Num(n) => {
                let neg = n.is_negative() || matches!(n, Number::Rat(_, q) if *q != 1);
                (number(*n), if neg { 1 } else { 9 })
            }
            Node::Sym(s) => (self.symbol_name(*s).to_string(), 9),
            Node::Pi => ("pi".to_string(), 9),
            Node::Add(c, ts) => {
                let mut out = String::new();
                for (i, (t, k)) in ts.iter().enumerate() {
                    let body = self.fmt(*t, 2);
                    let (sign, mag) = if k.is_negative() {
                        ("-", k.neg())
                    } else {
                        ("+", *k)
                    };
                    let term = if mag.is_one() {
                        body
                    } else {
                        format!("{}*{}", number(mag), body)
                    };
                    if i == 0 {
                        out.push_str(if sign == "-" { "-" } else { "" });
                    } else {
                        out.push_str(&format!(" {sign} "));
                    }
                    out.push_str(&term);
                }
                if !c.is_zero() {
                    if c.is_negative() {
                        out.push_str(&format!(" - {}", number(c.neg())));
                    } else {
                        out.push_str(&format!(" + {}", number(*c)));
                    }
                }
                (out, 1)
            }
            Node::Mul(c, fs) => {
                let mut parts = Vec::new();
                if !c.is_one() {
                    if *c == Number::MINUS_ONE {
                        parts.push("-1".to_string());
                    } else {
                        parts.push(number(*c));
                    }
                }
                for (b, k) in fs.iter() {
                    let base = self.fmt(*b, 3);
                    if k.is_one() {
                        parts.push(base);
                    } else {
                        parts.push(format!("{}^{}", base, paren_num(*k)));
                    }
                }
                (parts.join("*"), 2)
            }
            Node::Pow(b, x) => (format!("{}^{}", self.fmt(*b, 3), self.fmt(*x, 3)), 3),
            Node::Call(f, a) => {
                let args: Vec<String> = a.iter().map(|x| self.fmt(*x, 0)).collect();
                (format!("{}({})", f.name(), args.join(", ")), 9)
            }
        };
        if prec < parent_prec {
            format!("({s})")
        } else {
            s
        }
    }
}

fn paren_num(k: Number) -> String {
    match k {
        Number::Rat(p, 1) if p >= 0 => p.to_string(),
        _ => format!("({})", number(k)),
    }
}
