//! Value parsers of the command line's numbers and specs. Each says what is wrong without
//! the flag's name: the usage error puts the flag first (`--seconds must be a number, found
//! "nan"`). Numbers beyond f64, NaN and infinities are refused everywhere.

use crate::input::num;
use crate::sampler::STRATEGIES;

/// A finite number.
pub fn number(s: &str) -> Result<f64, String> {
    s.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("must be a number, found \"{s}\""))
}

/// Sim seconds of a run: 0 to 3600.
pub fn run_seconds(s: &str) -> Result<f64, String> {
    let x = number(s)?;
    if (0.0..=3600.0).contains(&x) {
        Ok(x)
    } else {
        Err("must be between 0 and 3600".into())
    }
}

/// A number from `lo` to `hi`.
pub fn in_range(lo: f64, hi: f64) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync {
    move |s| {
        let x = number(s)?;
        if (lo..=hi).contains(&x) {
            Ok(x)
        } else {
            Err(format!("must be from {lo} to {hi}, found {}", num(x)))
        }
    }
}

/// A whole number from `lo` to `hi`.
pub fn whole_in_range(
    lo: f64,
    hi: f64,
) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync {
    move |s| {
        let x = in_range(lo, hi)(s)?;
        if x.fract() == 0.0 {
            Ok(x as usize)
        } else {
            Err(format!("must be a whole number, found {}", num(x)))
        }
    }
}

/// A count (a whole number, at least 0; the core checks its own range).
pub fn count(s: &str) -> Result<usize, String> {
    let x = number(s)?;
    if x.fract() == 0.0 && x >= 0.0 {
        Ok(x as usize)
    } else {
        Err(format!("must be a whole number, found {}", num(x)))
    }
}

/// A whole number from 0 to `max`.
pub fn whole_up_to(max: u64) -> impl Fn(&str) -> Result<u64, String> + Clone + Send + Sync {
    move |s| match number(s)? {
        x if x >= 0.0 && x.fract() == 0.0 && x <= max as f64 => Ok(x as u64),
        x => Err(format!(
            "must be a whole number from 0 to {max}, found {}",
            num(x)
        )),
    }
}

/// `i/n` with 0 <= i < n: shard `i` of `n`.
pub fn shard(s: &str) -> Result<(u32, u32), String> {
    let parsed = s
        .split_once('/')
        .and_then(|(i, n)| Some((i.parse::<u32>().ok()?, n.parse::<u32>().ok()?)));
    match parsed {
        Some((i, n)) if n >= 1 && i < n => Ok((i, n)),
        _ => Err(format!("must be i/n with 0 <= i < n, found \"{s}\"")),
    }
}

/// A sampler strategy's name.
pub fn strategy(s: &str) -> Result<String, String> {
    if STRATEGIES.contains(&s) {
        Ok(s.to_string())
    } else {
        Err(format!(
            "must be one of {}, found \"{s}\"",
            STRATEGIES.join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_beyond_f64_nan_and_out_of_range_are_refused() {
        assert_eq!(number("1.5"), Ok(1.5));
        for bad in ["1e400", "nan", "inf", "-inf", "", "0x10", "1,5"] {
            assert_eq!(
                number(bad),
                Err(format!("must be a number, found \"{bad}\""))
            );
        }
        assert!(run_seconds("-1").is_err() && run_seconds("3601").is_err());
        assert_eq!(run_seconds("3600"), Ok(3600.0));
        assert_eq!(
            in_range(0.1, 600.0)("1e9"),
            Err("must be from 0.1 to 600, found 1e9".into())
        );
        assert_eq!(
            whole_in_range(1.0, 50.0)("2.5"),
            Err("must be a whole number, found 2.5".into())
        );
        assert_eq!(
            count("2.5"),
            Err("must be a whole number, found 2.5".into())
        );
        assert_eq!(count("8"), Ok(8));
        assert_eq!(
            whole_up_to(1024)("-1"),
            Err("must be a whole number from 0 to 1024, found -1".into())
        );
        assert_eq!(shard("1/2"), Ok((1, 2)));
        assert!(shard("2/2").is_err() && shard("0/0").is_err() && shard("1").is_err());
        assert!(strategy("cmaes").is_ok() && strategy("nope").is_err());
    }
}

/// A `role=joint` pair of `character-from --role` (the joint name may hold `=` and `:`).
pub fn role_pair(s: &str) -> Result<(String, String), String> {
    match s.split_once('=') {
        Some((role, joint)) if !role.is_empty() && !joint.is_empty() => {
            Ok((role.to_string(), joint.to_string()))
        }
        _ => Err(format!(
            "must be role=joint (like left_foot=mixamorig:LeftFoot), found \"{s}\""
        )),
    }
}
