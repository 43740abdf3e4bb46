//! Coverage of the objective space: a grid of cells `spacing` wide along each objective;
//! the range counts as covered when every cell holds a success.

use super::problem::Objective;
use super::rng::Rng;

pub(crate) struct Coverage {
    objectives: Vec<Objective>,
    occupied: Vec<bool>,
}

impl Coverage {
    pub fn new(objectives: &[Objective]) -> Self {
        let cells = objectives.iter().map(|o| o.cells()).product();
        Coverage {
            objectives: objectives.to_vec(),
            occupied: vec![false; cells],
        }
    }

    /// The cell of an objective-space point inside the ranges.
    fn cell(&self, p: &[f64]) -> Option<usize> {
        let mut idx = 0;
        for (o, &x) in self.objectives.iter().zip(p) {
            if !(x >= o.min && x <= o.max) {
                return None;
            }
            let k = (((x - o.min) / o.spacing) as usize).min(o.cells() - 1);
            idx = idx * o.cells() + k;
        }
        Some(idx)
    }

    /// Mark the cell of a success's objective point.
    pub fn occupy(&mut self, p: &[f64]) {
        if let Some(c) = self.cell(p) {
            self.occupied[c] = true;
        }
    }

    pub fn covered(&self) -> bool {
        self.occupied.iter().all(|&o| o)
    }

    /// Cells holding a success.
    pub fn count(&self) -> usize {
        self.occupied.iter().filter(|&&o| o).count()
    }

    pub fn cells(&self) -> usize {
        self.occupied.len()
    }

    /// A requested point: uniform in a random uncovered cell (anywhere once all are covered).
    pub fn pick(&self, rng: &mut Rng) -> Vec<f64> {
        let free: Vec<usize> = (0..self.occupied.len())
            .filter(|&c| !self.occupied[c])
            .collect();
        let cell = if free.is_empty() {
            None
        } else {
            Some(free[rng.below(free.len())])
        };
        let mut rest = cell.unwrap_or(0);
        let mut point = vec![0.0; self.objectives.len()];
        for (k, o) in self.objectives.iter().enumerate().rev() {
            let (lo, hi) = match cell {
                Some(_) => {
                    let i = rest % o.cells();
                    rest /= o.cells();
                    let lo = o.min + i as f64 * o.spacing;
                    (lo, (lo + o.spacing).min(o.max))
                }
                None => (o.min, o.max),
            };
            point[k] = rng.uniform(lo, hi);
        }
        point
    }
}
