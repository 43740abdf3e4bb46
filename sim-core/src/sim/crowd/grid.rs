//! Where the characters of a crowd start: a grid on the floor, every character facing +z
//! (the way the graphs walk), rows one behind the other.

use crate::error::Error;

/// Distance between neighbours on the grid (m): wider than a character's stance and arm
/// span (about 0.6 m), so walkers start clear of each other.
pub const DEFAULT_SPACING: f32 = 1.5;

/// Largest spacing accepted (m).
pub const MAX_SPACING: f32 = 100.0;

/// Offsets (x, y, z) of `n` characters on a grid of `ceil(sqrt(n))` columns `spacing` apart,
/// centred across x, the first row at z = 0 and later rows behind it (-z). The first
/// character is at the origin exactly only when it is alone; a single character is always
/// at (0, 0, 0).
pub fn grid_offsets(n: usize, spacing: f32) -> Result<Vec<[f32; 3]>, Error> {
    if !(spacing.is_finite() && spacing > 0.0 && spacing <= MAX_SPACING) {
        return Err(Error::invalid(
            "crowd spacing",
            format!("must be a number above 0 and at most {MAX_SPACING} m, found {spacing}"),
        ));
    }
    let columns = (1..=n).find(|c| c * c >= n).unwrap_or(1);
    let centre = (columns - 1) as f32 * 0.5;
    Ok((0..n)
        .map(|k| {
            let (row, column) = (k / columns, k % columns);
            [
                (column as f32 - centre) * spacing,
                0.0,
                0.0 - row as f32 * spacing,
            ]
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_character_stands_at_the_origin() {
        let o = grid_offsets(1, 1.5).unwrap();
        assert_eq!(o.len(), 1);
        assert!(o[0].iter().all(|x| x.to_bits() == 0), "{o:?}");
    }

    #[test]
    fn neighbours_are_spacing_apart_in_rows_behind_the_first() {
        let o = grid_offsets(5, 2.0).unwrap();
        // 3 columns: x -2, 0, 2; the second row 2 m behind.
        assert_eq!(
            o,
            vec![
                [-2.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [2.0, 0.0, 0.0],
                [-2.0, 0.0, -2.0],
                [0.0, 0.0, -2.0]
            ]
        );
    }

    #[test]
    fn bad_spacing_is_refused_naming_it() {
        for s in [0.0, -1.0, f32::NAN, f32::INFINITY, 1000.0] {
            let e = grid_offsets(3, s).unwrap_err().to_string();
            assert!(e.contains("crowd spacing"), "{s}: {e}");
        }
    }
}
