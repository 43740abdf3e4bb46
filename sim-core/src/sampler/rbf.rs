//! Radial basis interpolation of archived controllers (paper section 7; the paper's system uses w = exp(-30 d^2) over the 3 nearest samples):
//! Gaussian weights `exp(-width * d^2)` over the `k` nearest successes in objective space,
//! normalized to sum 1. Distances are measured with every axis divided by its range, so
//! objectives in different units weigh alike.

/// `(index, weight)` of the `k` points nearest to `target`, weights summing to 1. `scale`
/// divides each axis. Ties go to the lower index; when every weight underflows (a target
/// far from all points) the nearest point gets weight 1.
pub fn weights(
    points: &[&[f64]],
    target: &[f64],
    scale: &[f64],
    k: usize,
    width: f64,
) -> Vec<(usize, f64)> {
    let d2 = |p: &[f64]| -> f64 {
        p.iter()
            .zip(target)
            .zip(scale)
            .map(|((a, b), s)| {
                let d = (a - b) / s;
                d * d
            })
            .sum()
    };
    let mut near: Vec<(f64, usize)> = points.iter().enumerate().map(|(i, p)| (d2(p), i)).collect();
    near.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    near.truncate(k.max(1));
    let mut w: Vec<(usize, f64)> = near
        .iter()
        .map(|&(d2, i)| (i, libm::exp(-width * d2)))
        .collect();
    let sum: f64 = w.iter().map(|x| x.1).sum();
    if !(sum > 1e-300) {
        return near
            .first()
            .map(|&(_, i)| vec![(i, 1.0)])
            .unwrap_or_default();
    }
    for x in &mut w {
        x.1 /= sum;
    }
    w
}

/// The weighted sum of parameter vectors.
pub fn blend(params: &[&[f64]], weights: &[(usize, f64)]) -> Vec<f64> {
    let n = params.first().map_or(0, |p| p.len());
    let mut out = vec![0.0; n];
    for &(i, w) in weights {
        for (o, x) in out.iter_mut().zip(params[i]) {
            *o += w * x;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_three_weighted_by_a_gaussian() {
        let pts: Vec<Vec<f64>> = [0.0, 0.1, 0.2, 0.5, 0.9].iter().map(|x| vec![*x]).collect();
        let refs: Vec<&[f64]> = pts.iter().map(|p| p.as_slice()).collect();
        let w = weights(&refs, &[0.1], &[1.0], 3, 30.0);
        assert_eq!(w.iter().map(|x| x.0).collect::<Vec<_>>(), vec![1, 0, 2]);
        assert!((w.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-12);
        // Equal distance, equal weight; the centre has the most.
        assert!((w[1].1 - w[2].1).abs() < 1e-12 && w[0].1 > w[1].1);
        let e = libm::exp(-30.0f64 * 0.01);
        assert!((w[0].1 - 1.0 / (1.0 + 2.0 * e)).abs() < 1e-12);
        // Interpolating a linear function between symmetric neighbours is exact.
        let params: Vec<Vec<f64>> = pts.iter().map(|p| vec![2.0 * p[0] + 1.0]).collect();
        let prefs: Vec<&[f64]> = params.iter().map(|p| p.as_slice()).collect();
        assert!((blend(&prefs, &w)[0] - 1.2).abs() < 1e-12);
        // Far away: every weight underflows, the nearest wins.
        assert_eq!(weights(&refs, &[1e6], &[1.0], 3, 30.0), vec![(4, 1.0)]);
        // Scale: distances in ranges.
        let w = weights(&refs, &[0.45], &[0.01], 1, 30.0);
        assert_eq!(w, vec![(3, 1.0)]);
    }
}
