//! Numbers in messages: short whatever their size. `1e308` printed by `{}` is 309 digits.

/// `x` as a message shows it: plain for ordinary magnitudes, exponent form (`1e308`,
/// `-3.5e-39`) for very large or very small ones, `NaN` / `inf` as Rust writes them.
pub fn num(x: f64) -> String {
    let a = x.abs();
    if x.is_finite() && x != 0.0 && !(1e-4..1e9).contains(&a) {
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
        assert_eq!(num(0.25), "0.25");
        assert_eq!(num(3600.0), "3600");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(f64::INFINITY), "inf");
    }
}
