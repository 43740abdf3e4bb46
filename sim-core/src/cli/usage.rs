//! clap's errors (and its help) as `mnet` prints them: a JSON object with the reason in
//! `"error"`, worded like the rest of the command line (the flag named first), `"kind":
//! "usage"` and the command's usage lines; exit 2.

use clap::error::{ContextKind, ContextValue, ErrorKind};
use serde_json::{json, Value};

use super::USAGE;

/// The exit code and what to print for a clap error of `argv` (without the program name).
/// Help is not an error: exit 0 with the help as text, or as `{"usage"}` with `--json`.
pub fn clap_error(e: &clap::Error, argv: &[String], json: bool) -> (i32, Value) {
    if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
        let help = e.render().to_string();
        return (
            0,
            if json {
                json!({ "usage": help })
            } else {
                Value::String(help)
            },
        );
    }
    (
        USAGE,
        json!({ "error": message(e, argv), "kind": "usage", "usage": usage(argv) }),
    )
}

/// The usage line of the command in `argv` (of `mnet` itself when there is none).
fn usage(argv: &[String]) -> String {
    let mut parser = super::parser();
    let name = command_name(argv);
    let usage = match parser.find_subcommand_mut(name) {
        // Usage lines of a subcommand name its parent.
        Some(sub) => sub.clone().bin_name(format!("mnet {name}")).render_usage(),
        None => parser.render_usage(),
    };
    usage.to_string()
}

/// One line saying what is wrong, naming the flag or argument.
fn message(e: &clap::Error, argv: &[String]) -> String {
    let strings = |kind| match e.get(kind) {
        Some(ContextValue::String(s)) => vec![s.clone()],
        Some(ContextValue::Strings(v)) => v.clone(),
        _ => Vec::new(),
    };
    let arg = strings(ContextKind::InvalidArg);
    // `--seconds <S>`: the flag alone.
    let flag = arg
        .first()
        .and_then(|a| a.split_whitespace().next())
        .unwrap_or("the argument")
        .to_string();
    let value = strings(ContextKind::InvalidValue).pop().unwrap_or_default();
    match e.kind() {
        ErrorKind::ValueValidation => {
            let why = std::error::Error::source(e).map_or_else(String::new, |s| s.to_string());
            format!("{flag} {why}")
        }
        ErrorKind::InvalidValue if value.is_empty() => format!("{flag} needs a value"),
        ErrorKind::UnknownArgument => match arg.first() {
            Some(a) if a.starts_with('-') => format!("unknown option \"{a}\""),
            Some(a) => format!("{}: unexpected argument \"{a}\"", command_name(argv)),
            None => plain(e),
        },
        ErrorKind::InvalidSubcommand => match strings(ContextKind::InvalidSubcommand).first() {
            Some(c) => format!("unknown command \"{c}\""),
            None => plain(e),
        },
        ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            "no command given".to_string()
        }
        ErrorKind::MissingRequiredArgument => {
            format!("{} needs {}", command_name(argv), arg.join(" and "))
        }
        _ => plain(e),
    }
}

/// The command being run: the first argument that is not an option.
fn command_name(argv: &[String]) -> &str {
    argv.iter()
        .find(|a| !a.starts_with('-'))
        .map_or("mnet", String::as_str)
}

/// clap's own wording, first line, without its `error: ` prefix.
fn plain(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let line = text.lines().next().unwrap_or_default();
    line.strip_prefix("error: ").unwrap_or(line).to_string()
}

/// A usage error found after parsing (by the core, e.g. an objective that is not one of the
/// graph's): exit 2 with the reason.
pub fn usage_error(msg: &str) -> (i32, Value) {
    (USAGE, json!({ "error": msg, "kind": "usage" }))
}
