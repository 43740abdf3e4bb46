//! Numbers in messages: short whatever their size. `1e308` printed by `{}` is 309 digits.

use std::fmt::{Display, LowerExp};

/// `x` as a message shows it: plain for ordinary magnitudes, exponent form (`1e308`,
/// `-3.5e-39`) for very large or very small ones, `NaN` / `inf` as Rust writes them. An
/// `f32` is written as itself (`1e-30`, not its f64 widening `1.0000000031710769e-30`).
pub fn num<T: Copy + Into<f64> + Display + LowerExp>(x: T) -> String {
    let a = x.into().abs();
    if a.is_finite() && a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn short_forms() {
        assert_eq!(num(1e308), "1e308");
        assert_eq!(num(-3.5e38), "-3.5e38");
        assert_eq!(num(1e-45), "1e-45");
        assert_eq!(num(1e-30f32), "1e-30");
        assert_eq!(num(1e7f32), "1e7");
        assert_eq!(num(0.25), "0.25");
        assert_eq!(num(3600.0), "3600");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(f64::INFINITY), "inf");
    }
}
