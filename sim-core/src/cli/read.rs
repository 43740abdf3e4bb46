//! Reading an input file for a command: never more than its kind's limit plus one byte, so
//! `mnet validate /dev/zero` or a 10 GB file fails at once instead of filling the memory.

use std::io::Read;

use serde_json::{json, Value};

/// Exit code of a file that cannot be read.
const UNREADABLE: i32 = 2;

/// The bytes of `path`, at most `max` of them; the error (exit 2, JSON) names the file.
pub fn read_bytes(path: &str, max: usize) -> Result<Vec<u8>, (i32, Value)> {
    let fail = |msg: String| {
        (
            UNREADABLE,
            json!({ "file": path, "error": format!("{path}: {msg}"), "kind": "read" }),
        )
    };
    let file = std::fs::File::open(path).map_err(|e| fail(format!("cannot read: {e}")))?;
    let mut bytes = Vec::new();
    file.take(max as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(format!("cannot read: {e}")))?;
    if bytes.len() > max {
        return Err(fail(format!(
            "the file is larger than the limit of {max} bytes ({} MiB)",
            max >> 20
        )));
    }
    Ok(bytes)
}

/// [`read_bytes`] as UTF-8 text.
pub fn read_text(path: &str, max: usize) -> Result<String, (i32, Value)> {
    let bytes = read_bytes(path, max)?;
    String::from_utf8(bytes).map_err(|e| {
        (
            UNREADABLE,
            json!({ "file": path, "error": format!("{path}: not UTF-8 text ({e})"), "kind": "read" }),
        )
    })
}
