//! Text from users before any parser sees it, and numbers as messages show them: every file
//! reader (graph, BVH, sampler archive, character) goes through [`text`], so a byte order
//! mark or a file too large to read is treated the same way everywhere.

pub mod number;
pub mod text;

pub use number::num;
pub use text::{checked_text, strip_bom};
