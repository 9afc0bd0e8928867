//! The parser: `syn::parse::Parse` for [`ast::Model`] over a
//! `proc_macro2::TokenStream`, statements by their leading keywords and
//! expressions by a small Pratt parser (`+ -` < `* /` < unary `-` < `^`,
//! `^` right-associative, postfix `in F` on a primary).
//!
//! Nesting is bounded ([`MAX_DEPTH`]) so that no later recursive pass can
//! overflow the stack, whatever the input.

use crate::ast::{
    BinOp, ConstraintLoad, Decl, Expr, Field, FrameDecl, FrameDef, FrameSpec, Item, KinEq, Model,
    Number, PointDecl, PointDef, Sp,
};
use syn::ext::IdentExt;
use syn::parse::{Parse, ParseStream};
use syn::{braced, bracketed, parenthesized, Ident, LitFloat, LitInt, LitStr, Result, Token};

/// The deepest expression nesting accepted.
pub const MAX_DEPTH: usize = 64;

/// The statement keywords (for the error on an unknown statement).
const STATEMENTS: &str = "`name`, `title`, `inertial`, `parameter`, `input`, `coordinates`, \
     `speeds`, `state`, `specified`, `auxiliary speeds`, `constraint forces`, \
     `constraint torques`, `frame`, `point`, `body`, \
     `particle`, `rotor`, `kinematics`, `gravity`, `force`, `torque`, `constraint force`, \
     `constraint torque`, `motion constraint`, `configuration constraint`, `dependent speeds`, \
     `auxiliary velocity`, `auxiliary angular velocity`, `ejection`, `impulse`, `output` or `let`";

impl Parse for Model {
    fn parse(input: ParseStream) -> Result<Model> {
        let mut items = Vec::new();
        while !input.is_empty() {
            if input.peek(Token![;]) {
                input.parse::<Token![;]>()?;
                continue;
            }
            items.push(item(input)?);
        }
        Ok(Model { items })
    }
}

/// Whether the next token is the word `w`.
fn peek_word(input: ParseStream, w: &str) -> bool {
    input.peek(Ident) && input.fork().parse::<Ident>().is_ok_and(|i| i == w)
}

/// Parses the word `w` (an identifier that is not a Rust keyword).
fn word(input: ParseStream, w: &str, what: &str) -> Result<Ident> {
    if peek_word(input, w) {
        return input.parse();
    }
    Err(input.error(format!("expected `{w}` {what}")))
}

/// A user name: an identifier that is not a Rust keyword.
fn name(input: ParseStream, what: &str) -> Result<Ident> {
    if input.peek(Ident) {
        let id: Ident = input.parse()?;
        if id.to_string().starts_with("r#") {
            return Err(syn::Error::new(
                id.span(),
                "raw identifiers cannot be names in a declaration: rename it",
            ));
        }
        return Ok(id);
    }
    if input.peek(Ident::peek_any) {
        let id = Ident::parse_any(input)?;
        return Err(syn::Error::new(
            id.span(),
            format!("`{id}` is a Rust keyword and cannot be a name: rename it"),
        ));
    }
    Err(input.error(format!("expected {what}")))
}

fn semi(input: ParseStream) -> Result<()> {
    if input.peek(Token![;]) {
        input.parse::<Token![;]>()?;
        Ok(())
    } else {
        Err(input.error("expected `;` to end the statement"))
    }
}

fn decl(input: ParseStream, what: &str) -> Result<Decl> {
    let name = name(input, what)?;
    let unit = if input.peek(LitStr) {
        Some(input.parse()?)
    } else {
        None
    };
    Ok(Decl { name, unit })
}

/// `a "u", b, c "v";` (at least one).
fn decls(input: ParseStream, what: &str) -> Result<Vec<Decl>> {
    let mut v = vec![decl(input, what)?];
    while input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        v.push(decl(input, what)?);
    }
    semi(input)?;
    Ok(v)
}

fn number(input: ParseStream) -> Result<Number> {
    let neg = if input.peek(Token![-]) {
        Some(input.parse::<Token![-]>()?.span)
    } else {
        None
    };
    let (v, s) = match primary_number(input)? {
        Some(Expr::Int(v, s)) => (v as f64, s),
        Some(Expr::Float(v, s)) => (v, s),
        _ => return Err(input.error("expected a number (the baked value)")),
    };
    let sp = Sp::one(neg.unwrap_or(s)).to(Sp::one(s));
    Ok(Number {
        value: if neg.is_some() { -v } else { v },
        sp,
    })
}

fn item(input: ParseStream) -> Result<Item> {
    // `let` is the one statement keyword that is a Rust keyword
    let kw = if input.peek(Token![let]) {
        Ident::parse_any(input)?
    } else {
        name(input, &format!("a statement: {STATEMENTS}"))?
    };
    let k = kw.to_string();
    let item = match k.as_str() {
        "name" => {
            let n = name(input, "the model's module name (`name rolling_disc;`)")?;
            semi(input)?;
            Item::Name(kw, n)
        }
        "title" => {
            if !input.peek(LitStr) {
                return Err(input.error("expected the title as a string (`title \"…\";`)"));
            }
            let t = input.parse()?;
            semi(input)?;
            Item::Title(kw, t)
        }
        "inertial" => {
            let frame = name(input, "the inertial frame's name (`inertial N, origin O;`)")?;
            if !input.peek(Token![,]) {
                return Err(input.error("expected `, origin O` (`inertial N, origin O;`)"));
            }
            input.parse::<Token![,]>()?;
            word(input, "origin", "(`inertial N, origin O;`)")?;
            let origin = name(input, "the origin's name (`inertial N, origin O;`)")?;
            semi(input)?;
            Item::Inertial { kw, frame, origin }
        }
        "parameter" => parameters(input, kw)?,
        "input" => Item::Input(kw, decls(input, "an input name")?),
        "coordinates" => Item::Coordinates(kw, decls(input, "a coordinate name")?),
        "speeds" => Item::Speeds(kw, decls(input, "a speed name")?),
        "specified" => Item::Specified(kw, decls(input, "a specified function's name")?),
        "state" => Item::States(kw, decls(input, "a first-order state's name")?),
        "auxiliary" => auxiliary(input, kw)?,
        "constraint" => constraint(input, kw)?,
        "frame" => {
            let n = name(input, "the frame's name")?;
            let spec = after_equals(input, frame_spec)?;
            semi(input)?;
            Item::Frame(FrameDecl { kw, name: n, spec })
        }
        "point" => {
            let n = name(input, "the point's name")?;
            let def = if let Some(position) = after_equals(input, expr)? {
                Some(PointDef::Position(position))
            } else if peek_word(input, "with") {
                let w = word(input, "with", "")?;
                word(
                    input,
                    "velocity",
                    "(`point G with velocity [u, v, w] in B;`)",
                )?;
                Some(PointDef::Velocity(w.span(), expr(input)?))
            } else {
                None
            };
            semi(input)?;
            Item::Point(PointDecl { kw, name: n, def })
        }
        "body" | "particle" | "rotor" | "implicit" => mass_item(input, kw)?,
        "kinematics" => kinematics(input, kw)?,
        "gravity" => {
            let e = last(input)?;
            Item::Gravity(kw, e)
        }
        "force" => {
            let (at, e) = load_on(input, "a point", "(`force on P: [X, Y, Z] in B;`)")?;
            Item::Force(kw, at, e)
        }
        "torque" => {
            let (on, e) = load_on(input, "a frame", "(`torque on B: [L, M, N] in B;`)")?;
            Item::Torque(kw, on, e)
        }
        "motion" | "configuration" => {
            word(input, "constraint", &format!("after `{k}`"))?;
            let l = expr(input)?;
            equals(input, "`… constraint lhs = rhs;`")?;
            let r = last(input)?;
            if k == "motion" {
                Item::MotionConstraint(kw, l, r)
            } else {
                Item::ConfigurationConstraint(kw, l, r)
            }
        }
        "dependent" => {
            word(input, "speeds", "after `dependent`")?;
            let mut v = vec![name(input, "a speed")?];
            while input.peek(Token![,]) {
                input.parse::<Token![,]>()?;
                v.push(name(input, "a speed")?);
            }
            semi(input)?;
            Item::DependentSpeeds(kw, v)
        }
        "ejection" => ejection(input, kw)?,
        "impulse" => {
            word(input, "at", "(`impulse at E: J;`)")?;
            let at = name(input, "a point")?;
            colon(input, "`impulse at E: J;`")?;
            let j = last(input)?;
            Item::Impulse(kw, at, j)
        }
        "let" => {
            let n = name(input, "the definition's name (`let alpha = atan2(-v, u);`)")?;
            equals(input, "`let alpha = value;`")?;
            let e = last(input)?;
            Item::Let(kw, n, e)
        }
        "output" => {
            let d = decl(input, "the output's name")?;
            equals(input, "`output h \"m\" = value;`")?;
            let e = last(input)?;
            Item::Output(d, e)
        }
        _ => {
            return Err(syn::Error::new(
                kw.span(),
                format!("unknown statement `{kw}`: a statement starts with {STATEMENTS}"),
            ))
        }
    };
    Ok(item)
}

/// `auxiliary speeds …;`, `auxiliary velocity S += …;` or `auxiliary
/// angular velocity F += …;` (after `auxiliary`).
fn auxiliary(input: ParseStream, kw: Ident) -> Result<Item> {
    Ok(if peek_word(input, "angular") {
        word(input, "angular", "")?;
        word(input, "velocity", "after `auxiliary angular`")?;
        let f = name(input, "a frame (`auxiliary angular velocity B += …;`)")?;
        plus_equals(input, "`auxiliary angular velocity B += ua * N.x;`")?;
        let e = last(input)?;
        Item::AuxiliaryAngularVelocity(kw, f, e)
    } else if peek_word(input, "velocity") {
        word(input, "velocity", "")?;
        let p = name(input, "a point (`auxiliary velocity S += …;`)")?;
        plus_equals(input, "`auxiliary velocity S += ua * B.x;`")?;
        let e = last(input)?;
        Item::AuxiliaryVelocity(kw, p, e)
    } else {
        word(
            input,
            "speeds",
            "or `velocity` or `angular velocity` after `auxiliary`",
        )?;
        Item::AuxiliarySpeeds(kw, decls(input, "an auxiliary speed's name")?)
    })
}

/// `constraint forces …;`, `constraint torques …;`, `constraint force lam
/// on S: d;` or `constraint torque M on F: d;` (after `constraint`).
fn constraint(input: ParseStream, kw: Ident) -> Result<Item> {
    Ok(if peek_word(input, "forces") {
        word(input, "forces", "")?;
        Item::ConstraintForces(kw, decls(input, "a constraint force's name")?)
    } else if peek_word(input, "torques") {
        word(input, "torques", "")?;
        Item::ConstraintTorques(kw, decls(input, "a constraint torque's name")?)
    } else if peek_word(input, "torque") {
        word(input, "torque", "")?;
        Item::ConstraintTorque(constraint_load(
            input, kw, "torque", "a frame", "Mz on B", "N.z",
        )?)
    } else {
        word(
            input,
            "force",
            "or `forces`, `torque`, `torques` after `constraint`",
        )?;
        Item::ConstraintForce(constraint_load(
            input, kw, "force", "a point", "lam on S", "B.x",
        )?)
    })
}

/// `on <point or frame>: <vector>;` (after `force` or `torque`; `on_what`
/// and `example` what the errors show).
fn load_on(input: ParseStream, on_what: &str, example: &str) -> Result<(Ident, Expr)> {
    word(input, "on", example)?;
    let on = name(input, on_what)?;
    colon(input, "`… on X: vector;`")?;
    Ok((on, last(input)?))
}

/// `<magnitude> on <point or frame>: <direction>;` (after `constraint
/// force` or `constraint torque`, `what`; `example` and `direction` what
/// the errors show).
fn constraint_load(
    input: ParseStream,
    kw: Ident,
    what: &str,
    on_what: &str,
    example: &str,
    direction: &str,
) -> Result<ConstraintLoad> {
    let magnitude = name(input, &format!("the constraint {what}'s name"))?;
    word(
        input,
        "on",
        &format!("(`constraint {what} {example}: {direction};`)"),
    )?;
    let on = name(input, on_what)?;
    colon(input, &format!("`constraint {what} {example}: direction;`"))?;
    Ok(ConstraintLoad {
        kw,
        magnitude,
        on,
        direction: last(input)?,
    })
}

/// `parameter a "unit" = 1.5, b, …;`
fn parameters(input: ParseStream, kw: Ident) -> Result<Item> {
    let mut v = Vec::new();
    loop {
        let d = decl(input, "a parameter name")?;
        let baked = after_equals(input, number)?;
        v.push((d, baked));
        if !input.peek(Token![,]) {
            break;
        }
        input.parse::<Token![,]>()?;
    }
    semi(input)?;
    Ok(Item::Parameter(kw, v))
}

/// `body b { field: value, … }`, `particle p { … }` or `rotor r { … }`.
fn mass_item(input: ParseStream, kw: Ident) -> Result<Item> {
    let k = kw.to_string();
    let n = name(
        input,
        match k.as_str() {
            "body" => "the body's name",
            "rotor" => "the rotor's name",
            "implicit" => "the unknown's name",
            _ => "the particle's name",
        },
    )?;
    if !input.peek(syn::token::Brace) {
        return Err(input.error(match k.as_str() {
            "body" => "expected `{ mass: …, centre: …, frame: …, inertia: … }`",
            "rotor" => "expected `{ lock: …, hinge_offset: …, …, flapping: [a0, a1, b1], rates: [a0_d, a1_d, b1_d] }`",
            "implicit" => "expected `{ residual: …, start: …, steps: 8 }`",
            _ => "expected `{ mass: …, at: … }`",
        }));
    }
    let content;
    let brace = braced!(content in input);
    let mut fields = Vec::new();
    while !content.is_empty() {
        let fname = name(&content, "a field name")?;
        colon(&content, "`field: value`")?;
        let value = expr(&content)?;
        fields.push(Field { name: fname, value });
        if content.is_empty() {
            break;
        }
        if !content.peek(Token![,]) {
            return Err(content.error("expected `,` between fields"));
        }
        content.parse::<Token![,]>()?;
    }
    let close = brace.span.close();
    Ok(if k == "body" {
        Item::Body {
            kw,
            name: n,
            fields,
            close,
        }
    } else if k == "implicit" {
        Item::Implicit {
            kw,
            name: n,
            fields,
            close,
        }
    } else if k == "rotor" {
        Item::Rotor {
            kw,
            name: n,
            fields,
            close,
        }
    } else {
        Item::Particle {
            kw,
            name: n,
            fields,
            close,
        }
    })
}

/// `kinematics { dot(q) = rate; … }`
fn kinematics(input: ParseStream, kw: Ident) -> Result<Item> {
    if !input.peek(syn::token::Brace) {
        return Err(input.error("expected `{ dot(q) = …; … }`"));
    }
    let content;
    braced!(content in input);
    let mut eqs = Vec::new();
    while !content.is_empty() {
        if content.peek(Token![;]) {
            content.parse::<Token![;]>()?;
            continue;
        }
        let lhs = expr(&content)?;
        equals(&content, "`dot(q) = rate;`")?;
        let rhs = last(&content)?;
        eqs.push(KinEq { lhs, rhs });
    }
    Ok(Item::Kinematics(kw, eqs))
}

/// `ejection from b at E: rate mdot, relative velocity v;`
fn ejection(input: ParseStream, kw: Ident) -> Result<Item> {
    let example =
        "(`ejection from airframe at E: rate mdot, relative velocity [VRx, VRy, VRz] in B;`)";
    word(input, "from", example)?;
    let body = name(input, "the body mass leaves")?;
    word(input, "at", example)?;
    let at = name(input, "the ejection port (a point)")?;
    colon(
        input,
        "`ejection from b at E: rate mdot, relative velocity v;`",
    )?;
    word(input, "rate", example)?;
    let rate = expr(input)?;
    if !input.peek(Token![,]) {
        return Err(input.error(format!("expected `,` and the relative velocity {example}")));
    }
    input.parse::<Token![,]>()?;
    word(input, "relative", example)?;
    word(input, "velocity", example)?;
    let velocity = last(input)?;
    Ok(Item::Ejection {
        kw,
        body,
        at,
        rate,
        velocity,
    })
}

/// `= value` (parsed by `value`) if the next token is `=`.
fn after_equals<T>(
    input: ParseStream,
    value: impl FnOnce(ParseStream) -> Result<T>,
) -> Result<Option<T>> {
    if input.peek(Token![=]) {
        input.parse::<Token![=]>()?;
        value(input).map(Some)
    } else {
        Ok(None)
    }
}

/// The statement's last expression, then its `;`.
fn last(input: ParseStream) -> Result<Expr> {
    let e = expr(input)?;
    semi(input)?;
    Ok(e)
}

fn plus_equals(input: ParseStream, example: &str) -> Result<()> {
    if input.peek(Token![+=]) {
        input.parse::<Token![+=]>()?;
        Ok(())
    } else {
        Err(input.error(format!("expected `+=` ({example})")))
    }
}

fn colon(input: ParseStream, example: &str) -> Result<()> {
    if input.peek(Token![:]) && !input.peek(Token![::]) {
        input.parse::<Token![:]>()?;
        Ok(())
    } else {
        Err(input.error(format!("expected `:` ({example})")))
    }
}

fn equals(input: ParseStream, example: &str) -> Result<()> {
    if input.peek(Token![=]) && !input.peek(Token![==]) && !input.peek(Token![=>]) {
        input.parse::<Token![=]>()?;
        Ok(())
    } else {
        Err(input.error(format!("expected `=` ({example})")))
    }
}

fn comma(input: ParseStream, example: &str) -> Result<()> {
    if input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
        Ok(())
    } else {
        Err(input.error(format!("expected `,` ({example})")))
    }
}

/// Items each after a comma, to the end of `content` (a trailing comma
/// allowed): `, a, b` of `quaternion(P, a, b)`.
fn after_commas<T>(
    content: ParseStream,
    mut item: impl FnMut(ParseStream) -> Result<T>,
) -> Result<Vec<T>> {
    let mut items = Vec::new();
    while content.peek(Token![,]) {
        content.parse::<Token![,]>()?;
        if content.is_empty() {
            break;
        }
        items.push(item(content)?);
    }
    Ok(items)
}

fn frame_spec(input: ParseStream) -> Result<FrameSpec> {
    let kind = name(
        input,
        "`rotate(…)`, `sequence(…)`, `dcm(…)` or `quaternion(…)`",
    )?;
    let k = kind.to_string();
    if !matches!(k.as_str(), "rotate" | "sequence" | "dcm" | "quaternion") {
        return Err(syn::Error::new(
            kind.span(),
            format!("unknown orientation `{kind}`: use `rotate(P, z, q)`, `sequence(P, z a, y b, x c)`, `dcm(P, [[…], […], […]])` or `quaternion(P, e0, e1, e2, e3)`"),
        ));
    }
    if !input.peek(syn::token::Paren) {
        return Err(input.error(format!("expected `(` after `{kind}`")));
    }
    let content;
    let paren = parenthesized!(content in input);
    let parent = name(&content, "the parent frame")?;
    let def = match k.as_str() {
        "quaternion" => {
            let parts = after_commas(&content, expr)?;
            FrameDef::Quaternion {
                parent,
                parts,
                close: paren.span.close(),
            }
        }
        "rotate" => {
            comma(&content, "`rotate(P, z, q)`")?;
            let axis = name(&content, "an axis `x`, `y` or `z`")?;
            comma(&content, "`rotate(P, z, q)`")?;
            let angle = expr(&content)?;
            FrameDef::Rotate {
                parent,
                axis,
                angle,
            }
        }
        "sequence" => {
            let steps = after_commas(&content, |c| {
                let axis = name(c, "an axis `x`, `y` or `z`")?;
                Ok((axis, expr(c)?))
            })?;
            if steps.is_empty() {
                return Err(
                    content.error("expected `, axis angle` (`sequence(N, z psi, y theta, x phi)`)")
                );
            }
            FrameDef::Sequence { parent, steps }
        }
        _ => {
            comma(&content, "`dcm(P, [[a, b, c], [d, e, f], [g, h, i]])`")?;
            let matrix = expr(&content)?;
            FrameDef::Dcm { parent, matrix }
        }
    };
    if content.peek(Token![,]) {
        content.parse::<Token![,]>()?;
    }
    if !content.is_empty() {
        return Err(content.error(format!("unexpected tokens: `{k}(…)` ends here")));
    }
    let omega = if peek_word(input, "with") {
        let w = word(input, "with", "")?;
        word(input, "angular", "(`with angular velocity [p, q, r]`)")?;
        word(input, "velocity", "(`with angular velocity [p, q, r]`)")?;
        Some((w.span(), expr(input)?))
    } else {
        None
    };
    Ok(FrameSpec { kind, def, omega })
}

/// An expression.
pub fn expr(input: ParseStream) -> Result<Expr> {
    Ok(pratt(input, 0, 0)?.0)
}

fn too_deep(sp: Sp) -> syn::Error {
    crate::check::error(
        sp,
        format!("expression nested too deeply (more than {MAX_DEPTH} levels): split it into outputs or simplify it"),
    )
}

/// Binding powers (left, right) of an infix operator.
fn infix(input: ParseStream) -> Option<(BinOp, u8, u8)> {
    if input.peek(Token![+=])
        || input.peek(Token![-=])
        || input.peek(Token![*=])
        || input.peek(Token![/=])
        || input.peek(Token![^=])
    {
        return None;
    }
    if input.peek(Token![+]) {
        Some((BinOp::Add, 1, 2))
    } else if input.peek(Token![-]) {
        Some((BinOp::Sub, 1, 2))
    } else if input.peek(Token![*]) {
        Some((BinOp::Mul, 3, 4))
    } else if input.peek(Token![/]) {
        Some((BinOp::Div, 3, 4))
    } else if input.peek(Token![^]) {
        Some((BinOp::Pow, 7, 6))
    } else {
        None
    }
}

/// Unary minus binds tighter than `*` and looser than `^`.
const PREFIX_BP: u8 = 5;

fn pratt(input: ParseStream, min_bp: u8, depth: usize) -> Result<(Expr, usize)> {
    if depth > MAX_DEPTH {
        return Err(too_deep(Sp::one(input.span())));
    }
    let (mut lhs, mut d) =
        if input.peek(Token![-]) && !input.peek(Token![-=]) && !input.peek(Token![->]) {
            let op = input.parse::<Token![-]>()?.span;
            let (e, d) = pratt(input, PREFIX_BP, depth + 1)?;
            (Expr::Neg(op, Box::new(e)), d + 1)
        } else {
            primary(input, depth)?
        };
    while let Some((op, lbp, rbp)) = infix(input) {
        if lbp < min_bp {
            break;
        }
        let op_span = input.span();
        let _: proc_macro2::TokenTree = input.parse()?;
        let (r, rd) = pratt(input, rbp, depth + 1)?;
        lhs = Expr::Binary {
            op,
            op_span,
            l: Box::new(lhs),
            r: Box::new(r),
        };
        d = d.max(rd) + 1;
        if d > MAX_DEPTH {
            return Err(too_deep(lhs.sp()));
        }
    }
    Ok((lhs, d))
}

/// A number literal (no suffix), or `None` if the next token is not one.
fn primary_number(input: ParseStream) -> Result<Option<Expr>> {
    let (digits, suffix, span, float) = if input.peek(LitInt) {
        let lit: LitInt = input.parse()?;
        (
            lit.base10_digits().to_string(),
            lit.suffix().to_string(),
            lit.span(),
            false,
        )
    } else if input.peek(LitFloat) {
        let lit: LitFloat = input.parse()?;
        (
            lit.base10_digits().to_string(),
            lit.suffix().to_string(),
            lit.span(),
            true,
        )
    } else {
        return Ok(None);
    };
    if !suffix.is_empty() {
        return Err(syn::Error::new(
            span,
            "remove the type suffix: numbers in a declaration are plain",
        ));
    }
    if float {
        match digits.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(Expr::Float(v, span))),
            _ => Err(syn::Error::new(span, "number out of range of f64")),
        }
    } else {
        match digits.parse::<i64>() {
            Ok(v) => Ok(Some(Expr::Int(v, span))),
            Err(_) => Err(syn::Error::new(
                span,
                "integer too large: write it as a float (`1e20`)",
            )),
        }
    }
}

/// Comma-separated expressions (trailing comma allowed) filling `content`.
fn list(content: ParseStream, depth: usize) -> Result<(Vec<Expr>, usize)> {
    let mut items = Vec::new();
    let mut d = 0;
    while !content.is_empty() {
        let (e, ed) = pratt(content, 0, depth + 1)?;
        items.push(e);
        d = d.max(ed);
        if content.is_empty() {
            break;
        }
        comma(content, "between list elements")?;
    }
    Ok((items, d))
}

fn primary(input: ParseStream, depth: usize) -> Result<(Expr, usize)> {
    let (e, d) = if let Some(n) = primary_number(input)? {
        (n, 1)
    } else if input.peek(syn::token::Paren) {
        let content;
        let p = parenthesized!(content in input);
        let (e, d) = pratt(&content, 0, depth + 1)?;
        if !content.is_empty() {
            return Err(content.error("expected an operator or `)`"));
        }
        let sp = Sp {
            lo: p.span.open(),
            hi: p.span.close(),
        };
        (Expr::Paren(sp, Box::new(e)), d + 1)
    } else if input.peek(syn::token::Bracket) {
        let content;
        let b = bracketed!(content in input);
        let (items, d) = list(&content, depth)?;
        let sp = Sp {
            lo: b.span.open(),
            hi: b.span.close(),
        };
        (Expr::List { sp, items }, d + 1)
    } else if input.peek(Ident) {
        let id: Ident = input.parse()?;
        if input.peek(syn::token::Paren) {
            let content;
            let p = parenthesized!(content in input);
            let (args, d) = list(&content, depth)?;
            (
                Expr::Call {
                    func: id,
                    args,
                    close: p.span.close(),
                },
                d + 1,
            )
        } else if input.peek(Token![.]) && !input.peek(Token![..]) {
            input.parse::<Token![.]>()?;
            let axis = name(input, "an axis `x`, `y` or `z` after `.`")?;
            (Expr::Unit(id, axis), 1)
        } else {
            (Expr::Name(id), 1)
        }
    } else if input.peek(Ident::peek_any) {
        return Err(input.error("expected an expression: a Rust keyword cannot be a name"));
    } else {
        return Err(
            input.error("expected an expression (a number, a name, `(`, `[` or a function call)")
        );
    };
    if input.peek(Token![in]) {
        input.parse::<Token![in]>()?;
        let f = name(input, "a frame after `in`")?;
        let d = d + 1;
        if d > MAX_DEPTH {
            return Err(too_deep(e.sp()));
        }
        return Ok((Expr::In(Box::new(e), f), d));
    }
    if d > MAX_DEPTH {
        return Err(too_deep(e.sp()));
    }
    Ok((e, d))
}
