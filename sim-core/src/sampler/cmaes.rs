//! CMA-ES, the (mu/mu_w, lambda) covariance matrix adaptation evolution strategy, as an
//! ask/tell optimizer with no objective inside (the sampler's rollouts are its function
//! evaluations). The update is the one of Hansen's tutorial ("The CMA Evolution Strategy:
//! A Tutorial", 2016, table 1 and appendix C): weighted recombination of the best `mu` of
//! `lambda`, cumulative step-size adaptation, rank-one and rank-mu covariance updates, and
//! the default strategy parameters. The eigendecomposition of C is done every generation
//! (the sampler's dimensions are few; a rollout costs far more). Random numbers come from
//! the sampler's own xoshiro256** stream, so a seed gives the same sequence everywhere
//! (native and wasm builds may still part in the last bits of `ln`/`exp`/`cos`).

use rapier3d::na::{DMatrix, DVector, SymmetricEigen};

use super::rng::Rng;

/// Why a run of CMA-ES has nothing more to give (then restart it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// Every coordinate's standard deviation and evolution path is below the tolerance.
    TolX,
    /// The condition number of C exceeds 1e14.
    Condition,
    /// C or the step size is no longer a finite, positive-definite thing.
    Numerical,
}

/// A CMA-ES run.
#[derive(Debug, Clone)]
pub struct Cmaes {
    n: usize,
    lambda: usize,
    weights: Vec<f64>,
    mueff: f64,
    cc: f64,
    cs: f64,
    c1: f64,
    cmu: f64,
    damps: f64,
    chi_n: f64,
    mean: DVector<f64>,
    sigma: f64,
    c: DMatrix<f64>,
    /// Eigenvectors of C (columns) and the square roots of its eigenvalues.
    b: DMatrix<f64>,
    d: DVector<f64>,
    pc: DVector<f64>,
    ps: DVector<f64>,
    generation: u64,
    numerical_failure: bool,
    rng: Rng,
}

/// Hansen's default population size, `4 + floor(3 ln n)`.
pub fn default_lambda(n: usize) -> usize {
    4 + (3.0 * libm::log(n.max(1) as f64)).floor() as usize
}

/// A standard normal number (Box-Muller, one per pair of uniforms).
fn normal(rng: &mut Rng) -> f64 {
    let u1 = 1.0 - rng.unit(); // (0, 1]
    let u2 = rng.unit();
    (-2.0 * libm::log(u1)).sqrt() * libm::cos(std::f64::consts::TAU * u2)
}

impl Cmaes {
    /// A run in `mean.len()` dimensions starting at `mean` with step size `sigma`, `lambda`
    /// candidates per generation (`None`: [`default_lambda`]; at least 2), drawing from
    /// `seed`.
    pub fn new(mean: &[f64], sigma: f64, lambda: Option<usize>, seed: u64) -> Cmaes {
        let n = mean.len().max(1);
        let nf = n as f64;
        let lambda = lambda.unwrap_or_else(|| default_lambda(n)).max(2);
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=mu)
            .map(|i| libm::log((lambda as f64 + 1.0) / 2.0) - libm::log(i as f64))
            .collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mueff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3) * (nf + 1.3) + mueff);
        let cmu =
            (1.0 - c1).min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0) * (nf + 2.0) + mueff));
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let mut m = DVector::zeros(n);
        for (i, x) in mean.iter().enumerate() {
            m[i] = *x;
        }
        Cmaes {
            n,
            lambda,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
            mean: m,
            sigma,
            c: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            pc: DVector::zeros(n),
            ps: DVector::zeros(n),
            generation: 0,
            numerical_failure: !(sigma.is_finite() && sigma > 0.0),
            rng: Rng::new(seed),
        }
    }

    pub fn lambda(&self) -> usize {
        self.lambda
    }
    pub fn dims(&self) -> usize {
        self.n
    }
    pub fn sigma(&self) -> f64 {
        self.sigma
    }
    pub fn mean(&self) -> Vec<f64> {
        self.mean.iter().copied().collect()
    }
    /// Generations told so far.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// One point from the current distribution `N(mean, sigma^2 C)`.
    pub fn sample(&mut self) -> Vec<f64> {
        let z = DVector::from_fn(self.n, |_, _| normal(&mut self.rng));
        let y = &self.b * z.component_mul(&self.d);
        (&self.mean + y * self.sigma).iter().copied().collect()
    }

    /// The `lambda` points of the next generation.
    pub fn ask(&mut self) -> Vec<Vec<f64>> {
        (0..self.lambda).map(|_| self.sample()).collect()
    }

    /// Update from one generation: `xs[k]` was evaluated to `fs[k]` (lower is better; a NaN
    /// counts as the worst). Needs at least `mu` points; ties keep the order given.
    pub fn tell(&mut self, xs: &[Vec<f64>], fs: &[f64]) {
        let mu = self.weights.len();
        let count = xs.len().min(fs.len());
        if count < mu || self.numerical_failure {
            return;
        }
        let key = |f: f64| if f.is_nan() { f64::INFINITY } else { f };
        let mut order: Vec<usize> = (0..count).collect();
        order.sort_by(|&a, &b| key(fs[a]).total_cmp(&key(fs[b])).then(a.cmp(&b)));
        let n = self.n;
        let point = |k: usize| DVector::from_fn(n, |i, _| xs[k].get(i).copied().unwrap_or(0.0));
        let old = self.mean.clone();
        let ys: Vec<DVector<f64>> = order[..mu]
            .iter()
            .map(|&k| (point(k) - &old) / self.sigma)
            .collect();
        let mut yw = DVector::zeros(n);
        for (w, y) in self.weights.iter().zip(&ys) {
            yw += y * *w;
        }
        self.mean = &old + &yw * self.sigma;
        // C^(-1/2) y_w = B D^-1 B^T y_w.
        let bt_yw = self.b.transpose() * &yw;
        let inv = DVector::from_fn(n, |i, _| bt_yw[i] / self.d[i]);
        let c_inv_sqrt_yw = &self.b * inv;
        let (cs, cc, c1, cmu) = (self.cs, self.cc, self.c1, self.cmu);
        self.ps = &self.ps * (1.0 - cs) + c_inv_sqrt_yw * (cs * (2.0 - cs) * self.mueff).sqrt();
        let g = self.generation as f64 + 1.0;
        let ps_norm = self.ps.norm();
        let hsig = ps_norm / (1.0 - libm::pow(1.0 - cs, 2.0 * g)).sqrt() / self.chi_n
            < 1.4 + 2.0 / (n as f64 + 1.0);
        let h = if hsig { 1.0 } else { 0.0 };
        self.pc = &self.pc * (1.0 - cc) + &yw * (h * (cc * (2.0 - cc) * self.mueff).sqrt());
        let mut rank_mu = DMatrix::zeros(n, n);
        for (w, y) in self.weights.iter().zip(&ys) {
            rank_mu += (y * y.transpose()) * *w;
        }
        let keep = 1.0 - c1 - cmu + (1.0 - h) * c1 * cc * (2.0 - cc);
        self.c = &self.c * keep + (&self.pc * self.pc.transpose()) * c1 + rank_mu * cmu;
        let step = ((cs / self.damps) * (ps_norm / self.chi_n - 1.0)).min(1.0);
        self.sigma *= libm::exp(step);
        // Flat fitness: the best and the 70th percentile are equal; widen the search.
        let k = ((0.7 * count as f64).ceil() as usize).min(count - 1);
        if key(fs[order[0]]) == key(fs[order[k]]) {
            self.sigma *= libm::exp(0.2 + cs / self.damps);
        }
        self.generation += 1;
        self.decompose();
    }

    fn decompose(&mut self) {
        let n = self.n;
        // Keep C exactly symmetric.
        let c = DMatrix::from_fn(n, n, |i, j| 0.5 * (self.c[(i, j)] + self.c[(j, i)]));
        if !(c.iter().all(|x| x.is_finite()) && self.sigma.is_finite() && self.sigma > 0.0) {
            self.numerical_failure = true;
            return;
        }
        match SymmetricEigen::try_new(c.clone(), 1e-15, 10_000) {
            Some(e) if e.eigenvalues.iter().all(|&l| l > 0.0 && l.is_finite()) => {
                self.c = c;
                self.b = e.eigenvectors;
                self.d = e.eigenvalues.map(f64::sqrt);
            }
            _ => self.numerical_failure = true,
        }
    }

    /// Whether the run has converged or broken down, with `tol_x` the smallest standard
    /// deviation (in the search space's units) still worth sampling.
    pub fn stop(&self, tol_x: f64) -> Option<Stop> {
        if self.numerical_failure {
            return Some(Stop::Numerical);
        }
        let small = (0..self.n).all(|i| {
            self.sigma * self.c[(i, i)].sqrt() < tol_x && self.sigma * self.pc[i].abs() < tol_x
        });
        if small {
            return Some(Stop::TolX);
        }
        let (lo, hi) = self.d.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
        if (hi / lo) * (hi / lo) > 1e14 {
            return Some(Stop::Condition);
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum()
    }

    /// Axis-parallel ellipsoid with condition number 1e6.
    fn ellipsoid(x: &[f64]) -> f64 {
        let n = x.len() as f64;
        x.iter()
            .enumerate()
            .map(|(i, v)| libm::pow(1e6, i as f64 / (n - 1.0)) * v * v)
            .sum()
    }

    fn rosenbrock(x: &[f64]) -> f64 {
        x.windows(2)
            .map(|w| 100.0 * (w[0] * w[0] - w[1]).powi(2) + (w[0] - 1.0).powi(2))
            .sum()
    }

    /// Minimize `f` from `x0`; the evaluations it took to reach `target`, or None within
    /// `max_evals`.
    fn minimize(
        f: fn(&[f64]) -> f64,
        x0: &[f64],
        sigma: f64,
        seed: u64,
        target: f64,
        max_evals: usize,
    ) -> Option<usize> {
        let mut es = Cmaes::new(x0, sigma, None, seed);
        let mut evals = 0;
        while evals < max_evals {
            let xs = es.ask();
            let fs: Vec<f64> = xs.iter().map(|x| f(x)).collect();
            evals += xs.len();
            if fs.iter().any(|&v| v < target) {
                eprintln!(
                    "EVALS {} n={} seed={seed}: {evals}",
                    std::any::type_name_of_val(&f),
                    x0.len()
                );
                return Some(evals);
            }
            es.tell(&xs, &fs);
            assert!(
                es.stop(1e-14).is_none(),
                "stopped early at {evals} evaluations"
            );
        }
        None
    }

    #[test]
    fn default_parameters_follow_the_tutorial() {
        assert_eq!(default_lambda(1), 4);
        assert_eq!(default_lambda(4), 8);
        assert_eq!(default_lambda(10), 10);
        let es = Cmaes::new(&[0.0; 10], 1.0, None, 1);
        assert_eq!(es.weights.len(), 5);
        assert!((es.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(es.weights.windows(2).all(|w| w[0] > w[1]));
        // The tutorial's formulas for n = 10 evaluated by hand (Python): mueff 3.16730,
        // cs 0.284429, c1 0.0152838, cmu 0.0201543, cc 0.294990.
        for (got, want) in [
            (es.mueff, 3.16730),
            (es.cs, 0.284429),
            (es.c1, 0.0152838),
            (es.cmu, 0.0201543),
            (es.cc, 0.294990),
        ] {
            assert!((got - want).abs() < 1e-5, "{got} vs {want}");
        }
    }

    // Evaluations to reach f < 1e-8 from x0 with sigma 0.5, seeds 1 to 5, when written:
    // sphere 10-D 1290-1380; ellipsoid 10-D (condition 1e6) 5290-6120; Rosenbrock 5-D
    // 1712-2216, 10-D 5700-6770 (all five). That is Hansen's published order (sphere ~1.3k,
    // Rosenbrock 10-D ~6k); the limits below leave about twice that.

    #[test]
    fn sphere_10d_reaches_1e_8() {
        for seed in 1..=5 {
            let e = minimize(sphere, &[1.0; 10], 0.5, seed, 1e-8, 3_000);
            assert!(e.is_some(), "seed {seed}: not within 3000 evaluations");
        }
    }

    #[test]
    fn ellipsoid_10d_reaches_1e_8() {
        for seed in 1..=5 {
            let e = minimize(ellipsoid, &[1.0; 10], 0.5, seed, 1e-8, 12_000);
            assert!(e.is_some(), "seed {seed}: not within 12000 evaluations");
        }
    }

    #[test]
    fn rosenbrock_reaches_1e_8() {
        for seed in 1..=5 {
            let e = minimize(rosenbrock, &[0.0; 5], 0.5, seed, 1e-8, 4_500);
            assert!(e.is_some(), "5-D seed {seed}: not within 4500 evaluations");
        }
        // 10-D: with the default population CMA-ES finds the global minimum most of the
        // time (a local one exists near x1 = -1); ask for 4 of 5 seeds.
        let ok = (1..=5)
            .filter(|&s| minimize(rosenbrock, &[0.0; 10], 0.5, s, 1e-8, 15_000).is_some())
            .count();
        assert!(ok >= 4, "10-D: {ok} of 5 seeds");
    }

    #[test]
    fn one_dimension_works() {
        let e = minimize(sphere, &[3.0], 1.0, 1, 1e-10, 1_000);
        assert!(e.is_some());
    }

    #[test]
    fn same_seed_same_sequence() {
        let run = |seed: u64| {
            let mut es = Cmaes::new(&[0.5; 4], 0.3, None, seed);
            let mut all = Vec::new();
            for _ in 0..20 {
                let xs = es.ask();
                let fs: Vec<f64> = xs.iter().map(|x| rosenbrock(x)).collect();
                es.tell(&xs, &fs);
                all.extend(xs);
            }
            (all, es.mean(), es.sigma())
        };
        assert_eq!(run(7), run(7));
        assert_ne!(run(7).0, run(8).0);
    }

    #[test]
    fn converged_runs_stop_and_broken_input_is_safe() {
        let mut es = Cmaes::new(&[1.0; 3], 0.5, None, 2);
        let mut stop = None;
        for _ in 0..2_000 {
            let xs = es.ask();
            let fs: Vec<f64> = xs.iter().map(|x| sphere(x)).collect();
            es.tell(&xs, &fs);
            stop = es.stop(1e-9);
            if stop.is_some() {
                break;
            }
        }
        assert_eq!(stop, Some(Stop::TolX));
        // NaN values rank last, all-NaN generations widen the step (flat fitness).
        let mut es = Cmaes::new(&[0.0; 2], 0.1, None, 3);
        let xs = es.ask();
        es.tell(&xs, &vec![f64::NAN; xs.len()]);
        assert!(es.sigma() > 0.1 && es.stop(1e-12).is_none());
        // A bad step size is reported, never a panic.
        let mut es = Cmaes::new(&[0.0; 2], f64::NAN, None, 3);
        let xs = es.ask();
        es.tell(&xs, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(es.stop(1e-12), Some(Stop::Numerical));
    }
}
