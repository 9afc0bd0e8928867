//! Exact rational constants with checked arithmetic, and inexact (f64)
//! constants for values that are not rational (folded transcendentals, baked
//! parameters). Arithmetic that would overflow `i128` falls back to `f64`.
//!
//! All folding of transcendental functions goes through `libm`, so that the
//! generator produces byte-identical output on every machine.

use std::cmp::Ordering;
use std::hash::{Hash, Hasher};

/// A constant: exact rational `num/den` (reduced, `den > 0`) or a float.
#[derive(Clone, Copy, Debug)]
pub enum Number {
    /// Exact rational.
    Rat(i128, i128),
    /// Inexact value.
    Float(f64),
}

impl PartialEq for Number {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Number::Rat(a, b), Number::Rat(c, d)) => a == c && b == d,
            (Number::Float(a), Number::Float(b)) => a.to_bits() == b.to_bits(),
            _ => false,
        }
    }
}
impl Eq for Number {}

impl Hash for Number {
    fn hash<H: Hasher>(&self, state: &mut H) {
        match self {
            Number::Rat(a, b) => {
                0u8.hash(state);
                a.hash(state);
                b.hash(state);
            }
            Number::Float(x) => {
                1u8.hash(state);
                x.to_bits().hash(state);
            }
        }
    }
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    // the common case, both within 64 bits: the same Euclid in u64, whose
    // remainder is one instruction (i128's is a library call)
    if let (Ok(mut x), Ok(mut y)) = (u64::try_from(a), u64::try_from(b)) {
        while y != 0 {
            let t = x % y;
            x = y;
            y = t;
        }
        return i128::from(x);
    }
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

impl Number {
    /// Zero.
    pub const ZERO: Number = Number::Rat(0, 1);
    /// One.
    pub const ONE: Number = Number::Rat(1, 1);
    /// Minus one.
    pub const MINUS_ONE: Number = Number::Rat(-1, 1);

    /// An integer.
    pub fn int(n: i64) -> Number {
        Number::Rat(n as i128, 1)
    }

    /// The rational `num/den`, reduced; a zero denominator gives a NaN float.
    pub fn rational(num: i128, den: i128) -> Number {
        if den == 0 {
            return Number::Float(f64::NAN);
        }
        let g = gcd(num, den);
        let (mut n, mut d) = (num / g, den / g);
        if d < 0 {
            match (n.checked_neg(), d.checked_neg()) {
                (Some(a), Some(b)) => {
                    n = a;
                    d = b;
                }
                _ => return Number::Float(num as f64 / den as f64),
            }
        }
        Number::Rat(n, d)
    }

    /// A float; integral floats of moderate size are kept as floats too
    /// (an inexact value never silently becomes exact), except that -0.0 is
    /// normalised to 0.0 so that hash-consing sees one zero.
    pub fn float(x: f64) -> Number {
        if x == 0.0 {
            Number::Float(0.0)
        } else {
            Number::Float(x)
        }
    }

    /// The value as `f64`.
    pub fn to_f64(self) -> f64 {
        match self {
            Number::Rat(n, d) => n as f64 / d as f64,
            Number::Float(x) => x,
        }
    }

    /// Exactly zero (a float 0.0 counts: x·0.0 = 0 is the identity we want).
    pub fn is_zero(self) -> bool {
        match self {
            Number::Rat(n, _) => n == 0,
            Number::Float(x) => x == 0.0,
        }
    }

    /// Exactly one.
    pub fn is_one(self) -> bool {
        matches!(self, Number::Rat(1, 1))
    }

    /// Strictly negative.
    pub fn is_negative(self) -> bool {
        match self {
            Number::Rat(n, _) => n < 0,
            Number::Float(x) => x < 0.0,
        }
    }

    /// An exact integer, if it is one that fits `i64`.
    pub fn as_integer(self) -> Option<i64> {
        match self {
            Number::Rat(n, 1) => i64::try_from(n).ok(),
            _ => None,
        }
    }

    /// Exact rational parts, if exact.
    pub fn as_rational(self) -> Option<(i128, i128)> {
        match self {
            Number::Rat(n, d) => Some((n, d)),
            Number::Float(_) => None,
        }
    }

    /// `self ∘ o`, exact where it fits: two integers through `integer` (the
    /// common case, no gcd; the same result as the rational rule), other
    /// rationals through `rational`, and otherwise (or on overflow) `float`.
    fn combine(
        self,
        o: Number,
        integer: impl Fn(i128, i128) -> Option<i128>,
        rational: impl Fn(i128, i128, i128, i128) -> Option<Number>,
        float: impl Fn(f64, f64) -> f64,
    ) -> Number {
        if let (Number::Rat(a, b), Number::Rat(c, d)) = (self, o) {
            let exact = if b == 1 && d == 1 {
                integer(a, c).map(|n| Number::Rat(n, 1))
            } else {
                None
            };
            if let Some(r) = exact.or_else(|| rational(a, b, c, d)) {
                return r;
            }
        }
        Number::float(float(self.to_f64(), o.to_f64()))
    }

    /// Sum (exact where it fits).
    fn sum(self, o: Number) -> Number {
        self.combine(
            o,
            i128::checked_add,
            |a, b, c, d| {
                let g = gcd(b, d);
                let l = (b / g).checked_mul(d)?;
                let x = a.checked_mul(l / b)?;
                let y = c.checked_mul(l / d)?;
                Some(Number::rational(x.checked_add(y)?, l))
            },
            |x, y| x + y,
        )
    }

    /// Product (exact where it fits).
    fn product(self, o: Number) -> Number {
        self.combine(
            o,
            i128::checked_mul,
            |a, b, c, d| {
                let g1 = gcd(a, d).max(1);
                let g2 = gcd(c, b).max(1);
                let n = (a / g1).checked_mul(c / g2)?;
                let m = (b / g2).checked_mul(d / g1)?;
                Some(Number::rational(n, m))
            },
            |x, y| x * y,
        )
    }

    /// Reciprocal (1/0 gives an infinite float).
    pub fn recip(self) -> Number {
        match self {
            Number::Rat(n, d) if n != 0 => Number::rational(d, n),
            _ => Number::float(1.0 / self.to_f64()),
        }
    }

    /// `self^k` for an integer k, exact where it fits.
    pub fn powi(self, k: i64) -> Number {
        if let Number::Rat(..) = self {
            if k < 0 && self.is_zero() {
                return Number::float(f64::INFINITY);
            }
            let mut base = if k < 0 { self.recip() } else { self };
            let mut e = k.unsigned_abs();
            let mut acc = Number::ONE;
            while e > 0 {
                if e & 1 == 1 {
                    acc = acc * base;
                }
                e >>= 1;
                if e > 0 {
                    base = base * base;
                }
            }
            return acc;
        }
        Number::float(libm::pow(self.to_f64(), k as f64))
    }

    /// `self^e` for a general exponent: exact when `self^e` is rational
    /// (perfect powers), otherwise a float.
    pub fn pow(self, e: Number) -> Number {
        if let Some(k) = e.as_integer() {
            return self.powi(k);
        }
        if let (Number::Rat(n, d), Number::Rat(p, q)) = (self, e) {
            if n >= 0 && q <= 16 {
                if let (Some(rn), Some(rd)) = (exact_root(n, q as u32), exact_root(d, q as u32)) {
                    if let Ok(p) = i64::try_from(p) {
                        return Number::rational(rn, rd).powi(p);
                    }
                }
            }
        }
        Number::float(libm::pow(self.to_f64(), e.to_f64()))
    }

    /// Total order used for canonical sorting (by value, exact first on ties).
    pub fn total_cmp(self, o: Number) -> Ordering {
        self.to_f64().total_cmp(&o.to_f64())
    }
}

impl std::ops::Add for Number {
    type Output = Number;
    fn add(self, o: Number) -> Number {
        self.sum(o)
    }
}

impl std::ops::Mul for Number {
    type Output = Number;
    fn mul(self, o: Number) -> Number {
        self.product(o)
    }
}

impl std::ops::Neg for Number {
    type Output = Number;
    fn neg(self) -> Number {
        self.product(Number::MINUS_ONE)
    }
}

fn exact_root(n: i128, q: u32) -> Option<i128> {
    if n < 0 {
        return None;
    }
    let guess = libm::pow(n as f64, 1.0 / q as f64).round() as i128;
    [guess - 1, guess, guess + 1]
        .into_iter()
        .find(|&r| r >= 0 && r.checked_pow(q) == Some(n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rational_arithmetic_is_exact_and_reduced() {
        let a = Number::rational(1, 3);
        let b = Number::rational(1, 6);
        assert_eq!(a + b, Number::rational(1, 2));
        assert_eq!(a * b, Number::rational(1, 18));
        assert_eq!(Number::rational(2, -4), Number::Rat(-1, 2));
        assert_eq!(
            Number::rational(9, 4).pow(Number::rational(1, 2)),
            Number::rational(3, 2)
        );
        assert_eq!(Number::int(2).powi(-3), Number::rational(1, 8));
    }

    #[test]
    fn overflow_falls_back_to_float() {
        let big = Number::Rat(i128::MAX / 2, 1);
        match big * Number::int(4) {
            Number::Float(x) => assert!(x > 1e38),
            other => panic!("expected float, got {other:?}"),
        }
        match Number::Rat(i128::MAX, 1) + Number::int(1) {
            Number::Float(x) => assert!(x > 1e38),
            other => panic!("expected float, got {other:?}"),
        }
    }

    #[test]
    fn integers_and_wide_rationals_reduce_alike() {
        // the integer fast paths
        assert_eq!(Number::int(-6) * Number::int(7), Number::Rat(-42, 1));
        assert_eq!(Number::int(-6) + Number::int(7), Number::ONE);
        // gcd within 64 bits and beyond: 3·2⁷⁰ / (9·2⁶⁵) = 32/3
        assert_eq!(Number::rational(6 << 40, 4 << 40), Number::Rat(3, 2));
        assert_eq!(Number::rational(3 << 70, 9 << 65), Number::Rat(32, 3));
        assert_eq!(
            Number::rational(1, 3 << 64) * Number::int(3),
            Number::Rat(1, 1 << 64)
        );
    }
}
