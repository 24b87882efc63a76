//! The one nonlinear least-squares solver: Levenberg–Marquardt with a forward-difference
//! Jacobian, used by the link pose (6 parameters) and the chain-wide refinement (base pose and
//! joint angles).
//!
//! Written here rather than taken from a crate: the problems are small (6 to ~30 parameters),
//! their parameters live on a manifold (a rotation moved by a rotation vector), and both
//! callers also need the Jacobian at the solution (for the covariance), while the
//! `levenberg-marquardt` crate takes a plain parameter vector and an analytic Jacobian.

use nalgebra::{DMatrix, DVector};

/// A least-squares problem over points of some parameter space, moved by steps in ℝⁿ.
pub trait Problem {
    type Point: Clone;
    /// Parameters of a step (n).
    fn dim(&self) -> usize;
    /// The residuals the solver squares and sums.
    fn residuals(&self, at: &Self::Point) -> Vec<f64>;
    /// `at` moved by `step` (n entries).
    fn moved(&self, at: &Self::Point, step: &[f64]) -> Self::Point;
    /// The forward-difference step for parameter `k` at `at`.
    fn difference_step(&self, at: &Self::Point, k: usize) -> f64;
    /// The residuals at `moved`, which is `at` moved along parameter `k` alone; `r` are those
    /// at `at`. A problem that knows which residuals such a step cannot change may copy them
    /// from `r` (they must come out exactly as `residuals(moved)` would give them).
    fn residuals_moved_along(
        &self,
        _at: &Self::Point,
        moved: &Self::Point,
        _k: usize,
        _r: &DVector<f64>,
    ) -> Vec<f64> {
        self.residuals(moved)
    }
}

/// When the solver stops.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    pub max_iterations: usize,
    /// A step that lowers the cost by less than this fraction of it is the last one.
    pub relative_tolerance: f64,
    /// A step that lowers the cost by less than this, in the cost's own units, is the last one
    /// (0: no such floor). Near a minimum a step lowers the cost by about the square of how
    /// far it moves the residuals, so for residuals in pixels 1e-6 stops once a step moves
    /// them by about a thousandth of a pixel in all, however large the cost.
    pub absolute_tolerance: f64,
    /// Stop on a plateau: when this many steps in a row each lower the cost by less than this
    /// fraction of it. Near a minimum the gains fall off quadratically, so this only ends a
    /// crawl (Gauss–Newton steps on a saddle or ridge, where JᵀJ misses the curvature), which
    /// otherwise spends the whole iteration budget for almost nothing.
    pub stall: Option<Stall>,
}

#[derive(Debug, Clone, Copy)]
pub struct Stall {
    pub relative_gain: f64,
    pub steps: usize,
}

/// The solver's answer: the point, its residuals and their sum of squares.
#[derive(Debug, Clone)]
pub struct Solution<P> {
    pub point: P,
    pub residuals: DVector<f64>,
    pub cost: f64,
    /// Jacobian evaluations (outer iterations) it took.
    pub iterations: usize,
}

/// Damping at the start, and how it shrinks on a good step and grows on a bad one.
const INITIAL_DAMPING: f64 = 1e-3;
const DAMPING_DOWN: f64 = 3.0;
const DAMPING_UP: f64 = 8.0;
const MIN_DAMPING: f64 = 1e-9;
/// Tries with growing damping before an iteration gives up.
const DAMPING_TRIES: usize = 10;
/// Diagonal entries below this are damped as if they were this (a parameter the residuals do
/// not see still gets a bounded step).
const MIN_DIAGONAL: f64 = 1e-9;

/// The Jacobian of the residuals at `at` (rows: residuals, columns: parameters), by forward
/// differences from the residuals `r` already computed there.
pub fn jacobian<P: Problem>(problem: &P, at: &P::Point, r: &DVector<f64>) -> DMatrix<f64> {
    let dim = problem.dim();
    let mut jacobian = DMatrix::<f64>::zeros(r.len(), dim);
    let mut step = vec![0.0; dim];
    for c in 0..dim {
        let h = problem.difference_step(at, c);
        step[c] = h;
        let moved = problem.residuals_moved_along(at, &problem.moved(at, &step), c, r);
        step[c] = 0.0;
        for (i, (m, r)) in moved.iter().zip(r.iter()).enumerate() {
            jacobian[(i, c)] = (m - r) / h;
        }
    }
    jacobian
}

/// Up to this many parameters (a rigid pose) JᵀJ and Jᵀr are summed directly: at that size
/// the general matrix product's packing costs more than the product itself.
const DIRECT_PRODUCT_MAX_DIM: usize = 6;

/// JᵀJ and Jᵀr.
fn normal_equations(jacobian: &DMatrix<f64>, r: &DVector<f64>) -> (DMatrix<f64>, DVector<f64>) {
    let dim = jacobian.ncols();
    if dim > DIRECT_PRODUCT_MAX_DIM {
        let jt = jacobian.transpose();
        return (&jt * jacobian, &jt * r);
    }
    let mut jt_j = DMatrix::<f64>::zeros(dim, dim);
    let mut jt_r = DVector::<f64>::zeros(dim);
    for a in 0..dim {
        let column = jacobian.column(a);
        jt_r[a] = (0..r.len()).map(|i| column[i] * r[i]).sum();
        for b in a..dim {
            let other = jacobian.column(b);
            let v: f64 = (0..r.len()).map(|i| column[i] * other[i]).sum();
            jt_j[(a, b)] = v;
            jt_j[(b, a)] = v;
        }
    }
    (jt_j, jt_r)
}

/// Levenberg–Marquardt from `start`, with damping scaled by the diagonal of JᵀJ (Marquardt's
/// form, so parameters of different units are treated alike).
pub fn minimise<P: Problem>(
    problem: &P,
    start: P::Point,
    settings: Settings,
) -> Solution<P::Point> {
    let mut point = start;
    let mut r = DVector::from_vec(problem.residuals(&point));
    let mut cost = r.norm_squared();
    let mut iterations = 0;
    if r.is_empty() {
        return Solution {
            point,
            residuals: r,
            cost,
            iterations,
        };
    }
    let dim = problem.dim();
    let mut lambda = INITIAL_DAMPING;
    let mut slow_steps = 0;
    for _ in 0..settings.max_iterations {
        iterations += 1;
        let jacobian = jacobian(problem, &point, &r);
        let (jt_j, jt_r) = normal_equations(&jacobian, &r);
        let mut improved = false;
        for _ in 0..DAMPING_TRIES {
            let mut damped = jt_j.clone();
            for k in 0..dim {
                damped[(k, k)] += lambda * jt_j[(k, k)].max(MIN_DIAGONAL);
            }
            let Some(step) = damped.lu().solve(&(-&jt_r)) else {
                break;
            };
            let candidate = problem.moved(&point, step.as_slice());
            let rc = DVector::from_vec(problem.residuals(&candidate));
            let c = rc.norm_squared();
            if c < cost {
                let gain = (cost - c) / cost.max(1e-12);
                slow_steps = match settings.stall {
                    Some(stall) if gain < stall.relative_gain => slow_steps + 1,
                    _ => 0,
                };
                let stalled = settings
                    .stall
                    .is_some_and(|stall| slow_steps >= stall.steps);
                let converged = gain < settings.relative_tolerance
                    || cost - c < settings.absolute_tolerance
                    || step.norm() < 1e-12
                    || stalled;
                point = candidate;
                r = rc;
                cost = c;
                lambda = (lambda / DAMPING_DOWN).max(MIN_DAMPING);
                improved = !converged;
                break;
            }
            lambda *= DAMPING_UP;
        }
        if !improved {
            break;
        }
    }
    Solution {
        point,
        residuals: r,
        cost,
        iterations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fits y = a·exp(b·x) to exact samples.
    struct Exponential {
        samples: Vec<(f64, f64)>,
    }

    impl Problem for Exponential {
        type Point = [f64; 2];
        fn dim(&self) -> usize {
            2
        }
        fn residuals(&self, at: &[f64; 2]) -> Vec<f64> {
            self.samples
                .iter()
                .map(|(x, y)| at[0] * (at[1] * x).exp() - y)
                .collect()
        }
        fn moved(&self, at: &[f64; 2], step: &[f64]) -> [f64; 2] {
            [at[0] + step[0], at[1] + step[1]]
        }
        fn difference_step(&self, _: &[f64; 2], _: usize) -> f64 {
            1e-7
        }
    }

    #[test]
    fn a_curve_fit_from_far_off_reaches_the_true_parameters() {
        let samples = (0..20)
            .map(|k| {
                let x = k as f64 / 10.0;
                (x, 2.5 * (-1.3 * x).exp())
            })
            .collect();
        let problem = Exponential { samples };
        let settings = Settings {
            max_iterations: 100,
            relative_tolerance: 1e-14,
            absolute_tolerance: 0.0,
            stall: Some(Stall {
                relative_gain: 1e-6,
                steps: 3,
            }),
        };
        let solution = minimise(&problem, [1.0, 0.5], settings);
        assert!(
            (solution.point[0] - 2.5).abs() < 1e-6,
            "{:?}",
            solution.point
        );
        assert!(
            (solution.point[1] + 1.3).abs() < 1e-6,
            "{:?}",
            solution.point
        );
        assert!(solution.cost < 1e-12);
        let j = jacobian(&problem, &solution.point, &solution.residuals);
        // ∂r/∂a at x = 0 is exp(0) = 1.
        assert!((j[(0, 0)] - 1.0).abs() < 1e-5);
    }

    /// r = (x², 1000): Gauss–Newton halves x each step, so the cost's gain is a tiny fraction
    /// of its constant part from the first step: a plateau the stall rule leaves at once.
    struct Plateau;

    impl Problem for Plateau {
        type Point = f64;
        fn dim(&self) -> usize {
            1
        }
        fn residuals(&self, x: &f64) -> Vec<f64> {
            vec![x * x, 1000.0]
        }
        fn moved(&self, x: &f64, step: &[f64]) -> f64 {
            x + step[0]
        }
        fn difference_step(&self, _: &f64, _: usize) -> f64 {
            1e-7
        }
    }

    #[test]
    fn a_crawl_stops_after_the_stall_steps_and_runs_on_without_the_rule() {
        let settings = |stall| Settings {
            max_iterations: 40,
            relative_tolerance: 1e-14,
            absolute_tolerance: 0.0,
            stall,
        };
        let stalled = minimise(
            &Plateau,
            1.0,
            settings(Some(Stall {
                relative_gain: 1e-6,
                steps: 3,
            })),
        );
        assert_eq!(stalled.iterations, 3);
        let crawled = minimise(&Plateau, 1.0, settings(None));
        assert!(crawled.iterations > 5, "{}", crawled.iterations);
        assert!(crawled.point.abs() < stalled.point.abs());
    }

    #[test]
    fn small_normal_equations_match_the_matrix_product() {
        let j = DMatrix::from_fn(9, 4, |i, k| ((i * 7 + k * 3) % 5) as f64 - 1.5);
        let r = DVector::from_fn(9, |i, _| i as f64 * 0.25 - 1.0);
        let (jt_j, jt_r) = normal_equations(&j, &r);
        assert!((jt_j - j.transpose() * &j).abs().max() < 1e-12);
        assert!((jt_r - j.transpose() * &r).abs().max() < 1e-12);
    }

    #[test]
    fn no_residuals_is_a_solution_at_the_start() {
        let problem = Exponential {
            samples: Vec::new(),
        };
        let settings = Settings {
            max_iterations: 10,
            relative_tolerance: 1e-12,
            absolute_tolerance: 0.0,
            stall: None,
        };
        let solution = minimise(&problem, [1.0, 2.0], settings);
        assert_eq!(solution.point, [1.0, 2.0]);
        assert_eq!(solution.iterations, 0);
    }
}
