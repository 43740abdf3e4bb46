//! The bytes of a glTF file's buffers: the GLB's binary chunk, or base64 `data:` URIs in a
//! `.gltf`. Nothing else is fetched: an external file is refused naming its URI, so a
//! browser and the CLI read the same file the same way.

use crate::error::Error;

/// Every buffer's bytes, in the document's order; an error names the buffer that cannot be
/// had or is shorter than its declared `byteLength`.
pub fn load(
    doc: &::gltf::Document,
    blob: Option<&[u8]>,
    file: &str,
) -> Result<Vec<Vec<u8>>, Error> {
    doc.buffers()
        .map(|b| {
            let place = match b.name() {
                Some(n) => format!("{file}: buffer {} (\"{n}\")", b.index()),
                None => format!("{file}: buffer {}", b.index()),
            };
            let data = match b.source() {
                ::gltf::buffer::Source::Bin => blob
                    .ok_or_else(|| Error::invalid(&place, "refers to the GLB binary chunk, which the file lacks"))?
                    .to_vec(),
                ::gltf::buffer::Source::Uri(uri) => data_uri(uri).ok_or_else(|| {
                    Error::invalid(
                        &place,
                        format!(
                            "is the external file \"{}\", which is not read: export a .glb, or a .gltf with embedded buffers",
                            short(uri)
                        ),
                    )
                })?
                .map_err(|e| Error::invalid(&place, e))?,
            };
            if data.len() < b.length() {
                return Err(Error::invalid(
                    &place,
                    format!("holds {} bytes, fewer than its byteLength {}", data.len(), b.length()),
                ));
            }
            Ok(data)
        })
        .collect()
}

fn short(uri: &str) -> String {
    uri.chars().take(80).collect()
}

/// The bytes of a base64 `data:` URI, None for any other URI.
fn data_uri(uri: &str) -> Option<Result<Vec<u8>, String>> {
    let rest = uri.strip_prefix("data:")?;
    let (head, body) = rest.split_once(',')?;
    if !head.ends_with(";base64") {
        return Some(Err("is a data: URI that is not base64".into()));
    }
    Some(base64(body))
}

/// Standard base64 (RFC 4648, section 4), padding optional (exporters differ).
fn base64(text: &str) -> Result<Vec<u8>, String> {
    use ::base64::engine::{general_purpose, DecodePaddingMode, Engine, GeneralPurpose};
    const STANDARD: GeneralPurpose = GeneralPurpose::new(
        &::base64::alphabet::STANDARD,
        general_purpose::GeneralPurposeConfig::new()
            .with_decode_padding_mode(DecodePaddingMode::Indifferent),
    );
    STANDARD
        .decode(text)
        .map_err(|e| format!("base64 data: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_decodes_with_and_without_padding() {
        assert_eq!(base64("aGVsbG8=").unwrap(), b"hello");
        assert_eq!(base64("aGVsbG8").unwrap(), b"hello");
        assert_eq!(base64("AAEC/w==").unwrap(), [0, 1, 2, 255]);
        assert!(base64("a$b").is_err());
        assert!(data_uri("model.bin").is_none());
        assert_eq!(
            data_uri("data:application/octet-stream;base64,AAEC")
                .unwrap()
                .unwrap(),
            [0, 1, 2]
        );
    }
}
