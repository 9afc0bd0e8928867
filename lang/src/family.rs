//! Families: compile-time constants and `for` loops, expanded on the token
//! stream before parsing, so the parser, the checks and the interpreter
//! only ever see a flat declaration.
//!
//! - `const n = 3;` (top level only) binds an integer; its value may be
//!   overridden from Rust ([`crate::Instance`]) without editing the text;
//! - `for i in a..=b { … }` (or `a..b`), at the start of a statement at any
//!   level (also inside `kinematics { … }`), repeats its statements with `i`
//!   bound to each integer of the range, in order; loops nest;
//! - `name[e]` (an identifier other than [`KEYWORDS_BEFORE_VECTOR`]
//!   followed directly by `[integer expression]`) is the name `name` with the value of `e` appended (`q[i]` with `i = 2`
//!   is `q2`), so family members are ordinary names of the flat declaration;
//! - a constant or index used as a bare name is its integer value, and
//!   `{n}` inside a string literal is replaced by the value of `n`.
//!
//! Integer expressions are literals, constants and indices in scope, `+`,
//! `-`, `*`, `/` (integer division), unary minus and parentheses. Every
//! mistake is a spanned `syn::Error`; the expansion is bounded
//! ([`MAX_MEMBERS`] iterations in all), so no input makes it explode.
//! [`Expansion::remap`] turns the checker's "unknown name `q4`" of a member
//! name built from an index into an "index out of range" error, and drops
//! the copies of one error that a loop body produces once per iteration.

use proc_macro2::{Delimiter, Group, Ident, Literal, Punct, Spacing, Span, TokenStream, TokenTree};
use std::collections::{BTreeMap, BTreeSet};

/// The keywords that a vector literal `[…]` may follow directly (so
/// `gravity [0, 0, -g] in N` is not a member name).
pub const KEYWORDS_BEFORE_VECTOR: [&str; 4] = ["gravity", "velocity", "rate", "constraint"];

/// Groups nested deeper than this are not expanded (the parser rejects
/// expressions nested beyond 64 anyway).
const MAX_DEPTH: usize = 128;

/// At most this many loop iterations in a whole declaration.
pub const MAX_MEMBERS: i64 = 4096;

/// The flat tokens of a declaration and what the expansion built.
pub struct Expansion {
    /// The declaration without `const` and `for`.
    pub tokens: TokenStream,
    /// The top-level constants, with their (possibly overridden) values.
    pub constants: Vec<(String, i64)>,
    /// Names built from an index: name → (base, index).
    generated: BTreeMap<String, (String, i64)>,
}

struct Expander {
    errors: Vec<syn::Error>,
    generated: BTreeMap<String, (String, i64)>,
    constants: Vec<(String, i64)>,
    overrides: Vec<(String, i64)>,
    used_overrides: BTreeSet<String>,
    iterations: i64,
    depth: usize,
}

/// Expands the constants and loops of a declaration; `overrides` replace
/// the values of top-level constants (each must be declared).
pub fn expand(tokens: TokenStream, overrides: &[(&str, i64)]) -> Result<Expansion, syn::Error> {
    let mut x = Expander {
        errors: Vec::new(),
        generated: BTreeMap::new(),
        constants: Vec::new(),
        overrides: overrides.iter().map(|(n, v)| (n.to_string(), *v)).collect(),
        used_overrides: BTreeSet::new(),
        iterations: 0,
        depth: 0,
    };
    let mut env = Vec::new();
    let list: Vec<TokenTree> = tokens.into_iter().collect();
    let out = x.block(&list, &mut env, true);
    for (name, _) in &x.overrides {
        if !x.used_overrides.contains(name) {
            x.errors.push(syn::Error::new(
                Span::call_site(),
                format!("no `const {name}` is declared, so it cannot be overridden"),
            ));
        }
    }
    if let Some(e) = combine(x.errors) {
        return Err(e);
    }
    Ok(Expansion {
        tokens: out,
        constants: x.constants,
        generated: x.generated,
    })
}

fn combine(errors: Vec<syn::Error>) -> Option<syn::Error> {
    let mut it = errors.into_iter();
    let mut first = it.next()?;
    for e in it {
        first.combine(e);
    }
    Some(first)
}

fn is_punct(t: Option<&TokenTree>, c: char) -> bool {
    matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == c)
}

fn ident_is(t: Option<&TokenTree>, s: &str) -> bool {
    matches!(t, Some(TokenTree::Ident(i)) if i == s)
}

impl Expander {
    /// Expands one token list (a whole declaration or a group's contents).
    fn block(
        &mut self,
        list: &[TokenTree],
        env: &mut Vec<(String, i64)>,
        top: bool,
    ) -> TokenStream {
        let mut out = TokenStream::new();
        let mut i = 0;
        let mut at_start = true;
        while i < list.len() {
            if at_start && ident_is(list.get(i), "const") {
                i = self.constant(list, i, env, top);
                continue;
            }
            if at_start && ident_is(list.get(i), "for") {
                i = self.family(list, i, env, &mut out);
                continue;
            }
            at_start = false;
            match &list[i] {
                TokenTree::Ident(id) => {
                    let next = list.get(i + 1);
                    let keyword = KEYWORDS_BEFORE_VECTOR.iter().any(|k| id == k);
                    if !keyword && bracket(next).is_some() {
                        let mut name = id.clone();
                        let mut first = true;
                        i += 1;
                        while let Some(g) = bracket(list.get(i)) {
                            name = self.member(&name, g, env, first);
                            first = false;
                            i += 1;
                        }
                        out.extend([TokenTree::Ident(name)]);
                        continue;
                    }
                    match lookup(env, &id.to_string()) {
                        Some(v) => out.extend([int_token(v, id.span())]),
                        None => out.extend([TokenTree::Ident(id.clone())]),
                    }
                }
                TokenTree::Group(g) if self.depth >= MAX_DEPTH => {
                    // deeper than any declaration: left to the parser's error
                    out.extend([TokenTree::Group(g.clone())]);
                }
                TokenTree::Group(g) => {
                    let inner: Vec<TokenTree> = g.stream().into_iter().collect();
                    self.depth += 1;
                    let body = self.block(&inner, env, false);
                    self.depth -= 1;
                    let mut ng = Group::new(g.delimiter(), body);
                    ng.set_span(g.span());
                    out.extend([TokenTree::Group(ng)]);
                    at_start = g.delimiter() == Delimiter::Brace;
                }
                TokenTree::Literal(l) => out.extend([TokenTree::Literal(interpolate(l, env))]),
                TokenTree::Punct(p) => {
                    at_start = p.as_char() == ';';
                    out.extend([TokenTree::Punct(p.clone())]);
                }
            }
            i += 1;
        }
        out
    }

    /// `const NAME = expr;` at `list[i]`; returns the index after it.
    fn constant(
        &mut self,
        list: &[TokenTree],
        i: usize,
        env: &mut Vec<(String, i64)>,
        top: bool,
    ) -> usize {
        let kw = list[i].span();
        let end = (i..list.len())
            .find(|&k| is_punct(list.get(k), ';'))
            .unwrap_or(list.len());
        let after = (end + 1).min(list.len());
        if !top {
            self.errors.push(syn::Error::new(
                kw,
                "a `const` is declared at the top level of the declaration, not inside a block or a `for`",
            ));
            return after;
        }
        let Some(TokenTree::Ident(name)) = list.get(i + 1) else {
            self.errors
                .push(syn::Error::new(kw, "expected `const NAME = integer;`"));
            return after;
        };
        if !is_punct(list.get(i + 2), '=') || end <= i + 3 {
            self.errors.push(syn::Error::new(
                name.span(),
                "expected `const NAME = integer;`",
            ));
            return after;
        }
        let n = name.to_string();
        if lookup(env, &n).is_some() {
            self.errors.push(syn::Error::new(
                name.span(),
                format!("duplicate `const {n}`"),
            ));
            return after;
        }
        let declared = self.integer(&list[i + 3..end], env, name.span(), "a `const`");
        let value = match self.overrides.iter().find(|(o, _)| *o == n) {
            Some((_, v)) => {
                self.used_overrides.insert(n.clone());
                Some(*v)
            }
            None => declared,
        };
        if let Some(v) = value {
            env.push((n.clone(), v));
            self.constants.push((n, v));
        }
        after
    }

    /// `for i in a..=b { … }` at `list[i]`: appends the expanded members to
    /// `out`; returns the index after the loop.
    fn family(
        &mut self,
        list: &[TokenTree],
        i: usize,
        env: &mut Vec<(String, i64)>,
        out: &mut TokenStream,
    ) -> usize {
        let kw = list[i].span();
        let Some(body_at) = (i..list.len()).find(
            |&k| matches!(&list[k], TokenTree::Group(g) if g.delimiter() == Delimiter::Brace),
        ) else {
            self.errors
                .push(syn::Error::new(kw, "expected `for i in a..=b { … }`"));
            return list.len();
        };
        let (Some(TokenTree::Ident(var)), true) =
            (list.get(i + 1), ident_is(list.get(i + 2), "in"))
        else {
            self.errors
                .push(syn::Error::new(kw, "expected `for i in a..=b { … }`"));
            return body_at + 1;
        };
        let range = &list[(i + 3).min(body_at)..body_at];
        let Some(dots) = (0..range.len())
            .find(|&k| is_punct(range.get(k), '.') && is_punct(range.get(k + 1), '.'))
        else {
            self.errors.push(syn::Error::new(
                var.span(),
                "expected a range `a..=b` (or `a..b`) after `in`",
            ));
            return body_at + 1;
        };
        let inclusive = is_punct(range.get(dots + 2), '=');
        let hi_from = dots + if inclusive { 3 } else { 2 };
        let what = "the bound of a `for` (a family's count, fixed at generation time)";
        let lo = self.integer(&range[..dots], env, var.span(), what);
        let hi = self.integer(&range[hi_from.min(range.len())..], env, var.span(), what);
        let (Some(lo), Some(hi)) = (lo, hi) else {
            return body_at + 1;
        };
        let hi = if inclusive { hi } else { hi.saturating_sub(1) };
        let count = hi.saturating_sub(lo).saturating_add(1).max(0);
        if self.iterations.saturating_add(count) > MAX_MEMBERS {
            self.errors.push(syn::Error::new(
                var.span(),
                format!("a declaration's families have at most {MAX_MEMBERS} members in all"),
            ));
            return body_at + 1;
        }
        self.iterations += count;
        let TokenTree::Group(body) = &list[body_at] else {
            return body_at + 1;
        };
        let inner: Vec<TokenTree> = body.stream().into_iter().collect();
        if self.depth >= MAX_DEPTH {
            self.errors
                .push(syn::Error::new(kw, "`for` loops nested too deep"));
            return body_at + 1;
        }
        let errors_before = self.errors.len();
        self.depth += 1;
        for v in lo..=hi {
            env.push((var.to_string(), v));
            out.extend(self.block(&inner, env, false));
            env.pop();
            if self.errors.len() > errors_before {
                break; // the same mistake in every member: report it once
            }
        }
        self.depth -= 1;
        body_at + 1
    }

    /// `base[expr]`: the member's name, spanned on `base` (a further index,
    /// `first` false, is appended after `_`).
    fn member(&mut self, base: &Ident, index: &Group, env: &[(String, i64)], first: bool) -> Ident {
        let toks: Vec<TokenTree> = index.stream().into_iter().collect();
        let what = "an index (`name[i]` builds a family member's name)";
        let Some(v) = self.integer(&toks, env, index.span(), what) else {
            return base.clone();
        };
        if v < 0 {
            self.errors.push(syn::Error::new(
                index.span(),
                format!("index {v} of `{base}` is out of range: a member index is 0 or more"),
            ));
            return base.clone();
        }
        let name = if first {
            format!("{base}{v}")
        } else {
            format!("{base}_{v}")
        };
        let shown = match self.generated.get(&base.to_string()) {
            Some((b, _)) => b.clone(),
            None => base.to_string(),
        };
        self.generated.insert(name.clone(), (shown, v));
        Ident::new(&name, base.span())
    }

    /// Evaluates an integer expression, or records an error.
    fn integer(
        &mut self,
        toks: &[TokenTree],
        env: &[(String, i64)],
        at: Span,
        what: &str,
    ) -> Option<i64> {
        let mut p = IntParser { toks, pos: 0, env };
        let r = p.sum(0).and_then(|v| match toks.get(p.pos) {
            None => Ok(v),
            Some(t) => Err((t.span(), format!("unexpected `{t}`"))),
        });
        match r {
            Ok(v) => Some(v),
            Err((sp, msg)) => {
                let sp = if toks.is_empty() { at } else { sp };
                self.errors.push(syn::Error::new(
                    sp,
                    format!(
                        "{what} must be an integer constant (integer literals, `const`s and \
                         `for` indices, with + - * / and parentheses): {msg}"
                    ),
                ));
                None
            }
        }
    }
}

fn bracket(t: Option<&TokenTree>) -> Option<&Group> {
    match t {
        Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Bracket => Some(g),
        _ => None,
    }
}

fn lookup(env: &[(String, i64)], name: &str) -> Option<i64> {
    env.iter().rev().find(|(n, _)| n == name).map(|e| e.1)
}

/// An integer as tokens: a literal, parenthesised with its sign if negative.
fn int_token(v: i64, span: Span) -> TokenTree {
    let mut lit = Literal::u64_unsuffixed(v.unsigned_abs());
    lit.set_span(span);
    if v < 0 {
        let mut ts = TokenStream::new();
        let mut minus = Punct::new('-', Spacing::Alone);
        minus.set_span(span);
        ts.extend([TokenTree::Punct(minus), TokenTree::Literal(lit)]);
        let mut g = Group::new(Delimiter::Parenthesis, ts);
        g.set_span(span);
        return TokenTree::Group(g);
    }
    TokenTree::Literal(lit)
}

/// `{n}` in a string literal replaced by the value of `n` in scope.
fn interpolate(l: &Literal, env: &[(String, i64)]) -> Literal {
    let text = l.to_string();
    if !text.starts_with('"') || !text.contains('{') {
        return l.clone();
    }
    let mut t = text.clone();
    for (n, v) in env.iter().rev() {
        t = t.replace(&format!("{{{n}}}"), &v.to_string());
    }
    match t.parse::<Literal>() {
        Ok(mut new) => {
            new.set_span(l.span());
            new
        }
        Err(_) => l.clone(),
    }
}

type IntResult = Result<i64, (Span, String)>;

struct IntParser<'a> {
    toks: &'a [TokenTree],
    pos: usize,
    env: &'a [(String, i64)],
}

impl IntParser<'_> {
    fn overflow(&self) -> (Span, String) {
        let sp = self
            .toks
            .get(self.pos.saturating_sub(1))
            .map_or(Span::call_site(), |t| t.span());
        (sp, "integer overflow".into())
    }

    /// The next token if it is one of the operators `ops` (then consumed),
    /// and where it is.
    fn operator(&mut self, ops: &[char]) -> Option<(char, Span)> {
        match self.toks.get(self.pos) {
            Some(TokenTree::Punct(p)) if ops.contains(&p.as_char()) => {
                self.pos += 1;
                Some((p.as_char(), p.span()))
            }
            _ => None,
        }
    }

    fn sum(&mut self, depth: usize) -> IntResult {
        let mut v = self.product(depth)?;
        while let Some((c, _)) = self.operator(&['+', '-']) {
            let r = self.product(depth)?;
            v = if c == '+' {
                v.checked_add(r)
            } else {
                v.checked_sub(r)
            }
            .ok_or_else(|| self.overflow())?;
        }
        Ok(v)
    }

    fn product(&mut self, depth: usize) -> IntResult {
        let mut v = self.unary(depth)?;
        while let Some((c, sp)) = self.operator(&['*', '/']) {
            let r = self.unary(depth)?;
            v = if c == '*' {
                v.checked_mul(r).ok_or_else(|| self.overflow())?
            } else if r == 0 {
                return Err((sp, "division by zero".into()));
            } else {
                v.checked_div(r).ok_or_else(|| self.overflow())?
            };
        }
        Ok(v)
    }

    fn unary(&mut self, depth: usize) -> IntResult {
        if depth > 64 {
            let sp = self
                .toks
                .get(self.pos)
                .map_or(Span::call_site(), |t| t.span());
            return Err((sp, "nested more than 64 deep".into()));
        }
        match self.toks.get(self.pos) {
            Some(TokenTree::Punct(p)) if p.as_char() == '-' => {
                self.pos += 1;
                let v = self.unary(depth + 1)?;
                v.checked_neg().ok_or_else(|| self.overflow())
            }
            Some(TokenTree::Literal(l)) => {
                self.pos += 1;
                l.to_string()
                    .parse::<i64>()
                    .map_err(|_| (l.span(), format!("`{l}` is not an integer")))
            }
            Some(TokenTree::Ident(id)) => {
                self.pos += 1;
                lookup(self.env, &id.to_string()).ok_or_else(|| {
                    (
                        id.span(),
                        format!("`{id}` is not a `const` or a `for` index in scope"),
                    )
                })
            }
            Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Parenthesis => {
                self.pos += 1;
                let inner: Vec<TokenTree> = g.stream().into_iter().collect();
                let mut p = IntParser {
                    toks: &inner,
                    pos: 0,
                    env: self.env,
                };
                let v = p.sum(depth + 1)?;
                match inner.get(p.pos) {
                    None if !inner.is_empty() => Ok(v),
                    None => Err((g.span(), "empty parentheses".into())),
                    Some(t) => Err((t.span(), format!("unexpected `{t}`"))),
                }
            }
            Some(t) => Err((t.span(), format!("unexpected `{t}`"))),
            None => {
                let sp = self.toks.last().map_or(Span::call_site(), |t| t.span());
                Err((sp, "an integer is missing".into()))
            }
        }
    }
}

impl Expansion {
    /// Rewrites the checker's errors: an unknown name built from an index
    /// becomes "index out of range"; copies of one error (a loop body's
    /// mistake, once per member) are reported once.
    pub fn remap(&self, e: syn::Error) -> syn::Error {
        let all: Vec<syn::Error> = e.into_iter().collect();
        let unknown = |msg: &str| -> Option<String> {
            let rest = msg.strip_prefix("unknown name `")?;
            Some(rest[..rest.find('`')?].to_string())
        };
        let missing: BTreeSet<String> = all
            .iter()
            .filter_map(|e| unknown(&e.to_string()))
            .filter(|n| self.generated.contains_key(n))
            .collect();
        let mut seen = BTreeSet::new();
        let mut kept = Vec::new();
        for err in all {
            let msg = err.to_string();
            let key = (msg.clone(), format!("{:?}", err.span()));
            if !seen.insert(key) {
                continue;
            }
            match unknown(&msg).and_then(|n| self.generated.get(&n).map(|g| (n, g))) {
                Some((name, (base, index))) => {
                    let mut indices: Vec<i64> = self
                        .generated
                        .iter()
                        .filter(|(n, (b, _))| b == base && !missing.contains(*n))
                        .map(|(_, (_, i))| *i)
                        .collect();
                    indices.sort_unstable();
                    let members: Vec<String> =
                        indices.iter().map(|i| format!("{base}[{i}]")).collect();
                    let declared = if members.is_empty() {
                        format!("no member of `{base}` is declared")
                    } else {
                        format!("the declared members are {}", members.join(", "))
                    };
                    kept.push(syn::Error::new(
                        err.span(),
                        format!(
                            "index {index} of `{base}` is out of range: `{base}[{index}]` (`{name}`) \
                             is not declared ({declared})"
                        ),
                    ));
                }
                None => kept.push(err),
            }
        }
        combine(kept).unwrap_or_else(|| syn::Error::new(Span::call_site(), "invalid declaration"))
    }
}
