//! Numbers in messages: the shortest text that reads back as the same f64, in exponent form
//! where plain decimals would run long (1e303 is "1e303", not 304 digits).

use std::fmt;

/// An f64 shown for a person: `Num(1e303)` is "1e303", `Num(0.001)` is "0.001", `Num(150.0)` is "150".
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let magnitude = x.abs();
        // Debug is Rust's shortest round-trip form; it already switches to exponents outside
        // [1e-5, 1e16). Its ".0" on whole numbers adds nothing for a reader.
        if x.is_finite() && x == x.trunc() && magnitude < 1e16 {
            write!(f, "{}", x as i64)
        } else if !x.is_finite() || (1e-5..1e16).contains(&magnitude) {
            write!(f, "{x:?}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// A vector of f64 shown as "[a, b, …]" with each entry as [`Num`].
pub struct Nums<'a>(pub &'a [f64]);

impl fmt::Display for Nums<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[")?;
        for (i, &x) in self.0.iter().enumerate() {
            if i > 0 {
                write!(f, ", ")?;
            }
            write!(f, "{}", Num(x))?;
        }
        write!(f, "]")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly_and_stay_short() {
        for x in [1e303, -1e-103, 5e-324, 0.001, 150.0, 2.0 / 3.0, 1e-320, f64::MAX, -0.0, 123456.789, 1e16, 9.99e15] {
            let text = Num(x).to_string();
            assert_eq!(text.parse::<f64>().unwrap(), x, "{text}");
            assert!(text.len() <= 24, "{text}");
        }
        assert_eq!(Num(1e303).to_string(), "1e303");
        assert_eq!(Num(150.0).to_string(), "150");
        assert_eq!(Num(0.001).to_string(), "0.001");
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
        assert_eq!(Num(f64::NEG_INFINITY).to_string(), "-inf");
        assert_eq!(Nums(&[1.0, 2.5]).to_string(), "[1, 2.5]");
    }
}
