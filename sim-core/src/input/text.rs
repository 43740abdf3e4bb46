//! A text file's bytes as the parsers want them: without a UTF-8 byte order mark (some
//! Windows editors write one; JSON and BVH parsers would refuse it as a stray character),
//! and no larger than the limit of its kind, checked before anything is parsed.

use crate::error::{Error, Issue};

/// The UTF-8 encoding of U+FEFF.
const BOM: char = '\u{feff}';

/// `text` without a leading byte order mark.
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix(BOM).unwrap_or(text)
}

/// `text` without its byte order mark, or `Error::TooLarge` naming `what` (e.g. "graph
/// file") when it is longer than `max_bytes`.
pub fn checked_text<'a>(text: &'a str, what: &str, max_bytes: usize) -> Result<&'a str, Error> {
    if text.len() > max_bytes {
        return Err(Error::TooLarge(Issue::new(
            what,
            format!(
                "{} bytes is larger than the limit of {} bytes ({} MiB)",
                text.len(),
                max_bytes,
                max_bytes >> 20
            ),
        )));
    }
    Ok(strip_bom(text))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bom_and_size() {
        assert_eq!(strip_bom("\u{feff}{}"), "{}");
        assert_eq!(strip_bom("{}\u{feff}"), "{}\u{feff}");
        assert_eq!(checked_text("\u{feff}ab", "f", 10).unwrap(), "ab");
        let e = checked_text("abc", "graph file", 2)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("graph file: 3 bytes"), "{e}");
    }
}
