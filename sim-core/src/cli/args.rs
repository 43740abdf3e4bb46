//! A tiny argument parser: positionals, boolean flags and repeatable `--key value` options.

use std::collections::HashMap;

/// Parsed arguments.
#[derive(Debug, Default)]
pub struct Args {
    pub positional: Vec<String>,
    pub flags: Vec<String>,
    pub options: HashMap<String, Vec<String>>,
}

impl Args {
    /// Parse `argv` knowing which names are flags and which take a value.
    pub fn parse(argv: &[String], flags: &[&str], options: &[&str]) -> Result<Self, String> {
        let mut out = Args::default();
        let mut i = 0;
        while i < argv.len() {
            let a = argv[i].as_str();
            if flags.contains(&a) {
                out.flags.push(a.to_string());
            } else if options.contains(&a) {
                let v = argv
                    .get(i + 1)
                    .ok_or_else(|| format!("{a} needs a value"))?;
                out.options
                    .entry(a.to_string())
                    .or_default()
                    .push(v.clone());
                i += 1;
            } else if a.starts_with("--") {
                return Err(format!("unknown option \"{a}\""));
            } else {
                out.positional.push(a.to_string());
            }
            i += 1;
        }
        Ok(out)
    }

    pub fn flag(&self, name: &str) -> bool {
        self.flags.iter().any(|f| f == name)
    }

    /// The last value of an option, parsed as a finite number.
    pub fn number(&self, name: &str) -> Result<Option<f64>, String> {
        match self.options.get(name).and_then(|v| v.last()) {
            None => Ok(None),
            Some(s) => s
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .map(Some)
                .ok_or_else(|| format!("{name} must be a number, found \"{s}\"")),
        }
    }

    pub fn all(&self, name: &str) -> &[String] {
        self.options.get(name).map(|v| v.as_slice()).unwrap_or(&[])
    }
}
