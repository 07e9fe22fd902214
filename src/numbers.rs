//! Numbers in messages: shortest round-trip digits, in exponent form when plain decimal would be long.
//!
//! Rust's `{}` for f64 is shortest round-trip but prints 1e300 as 301 digits; `Num` prints `{:e}`
//! for |x| ≥ 1e6 and for 0 < |x| < 1e-4, and `{}` otherwise. Every message of the model uses it, and
//! the binding can too.

use std::fmt;

/// `x` for a message: `Num(1e300)` shows "1e300", `Num(0.25)` "0.25", `Num(2.5e-13)` "2.5e-13".
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

/// `x` to `digits` decimals (`{:.6}`) while that stays short, else in exponent form (`{:.6e}`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fixed(pub f64, pub usize);

fn plain(x: f64) -> bool {
    let a = x.abs();
    a == 0.0 || !a.is_finite() || (1e-4..1e6).contains(&a)
}

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if plain(self.0) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

impl fmt::Display for Fixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Fixed(x, digits) = *self;
        if plain(x) {
            write!(f, "{x:.digits$}")
        } else {
            write!(f, "{x:.digits$e}")
        }
    }
}

/// A computed number (a leg length, a margin) to 6 significant digits, trailing zeros dropped:
/// `Sig(2.547272994138728)` shows "2.54727". The user's own numbers keep `Num`'s exact digits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sig(pub f64);

impl fmt::Display for Sig {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if !plain(x) || x == 0.0 {
            return write!(f, "{}", Num(format!("{x:.5e}").parse().unwrap_or(x)));
        }
        let digits = (5 - x.abs().log10().floor() as i32).max(0) as usize;
        let text = format!("{x:.digits$}");
        let text = if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.')
        } else {
            &text
        };
        write!(f, "{text}")
    }
}

/// Computed numbers as "[a, b, …]", each `Sig`.
pub struct SigList<'a>(pub &'a [f64]);

impl fmt::Display for SigList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        bracketed(f, self.0, |x| Sig(x).to_string())
    }
}

/// "[a, b, …]" of `values`, each as `each` writes it.
fn bracketed(
    f: &mut fmt::Formatter<'_>,
    values: &[f64],
    each: impl Fn(f64) -> String,
) -> fmt::Result {
    write!(f, "[")?;
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            write!(f, ", ")?;
        }
        write!(f, "{}", each(*v))?;
    }
    write!(f, "]")
}

/// The six numbers of a pose or a force, as "[a, b, …]".
pub struct List<'a>(pub &'a [f64]);

impl fmt::Display for List<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        bracketed(f, self.0, |x| Num(x).to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_take_the_exponent_form() {
        assert_eq!(Num(1e300).to_string(), "1e300");
        assert_eq!(Num(-2.5e-13).to_string(), "-2.5e-13");
        assert_eq!(Num(0.766205).to_string(), "0.766205");
        assert_eq!(Num(1e6).to_string(), "1e6");
        assert_eq!(Num(999999.5).to_string(), "999999.5");
        assert_eq!(Num(0.0).to_string(), "0");
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
        assert_eq!(Fixed(0.7662051234, 6).to_string(), "0.766205");
        assert_eq!(Fixed(1e300, 3).to_string(), "1.000e300");
        assert_eq!(List(&[1.0, 1e154]).to_string(), "[1, 1e154]");
        assert_eq!(Sig(2.547272994138728).to_string(), "2.54727");
        assert_eq!(Sig(-997.2960000001).to_string(), "-997.296");
        assert_eq!(Sig(1.5).to_string(), "1.5");
        assert_eq!(Sig(2.0).to_string(), "2");
        assert_eq!(Sig(1.234567891e300).to_string(), "1.23457e300");
        assert_eq!(Sig(0.0).to_string(), "0");
        assert_eq!(
            SigList(&[2.547272994138728, 1e-7]).to_string(),
            "[2.54727, 1e-7]"
        );
    }
}
