//! The animation module (paper section 5): trajectories that turn time into values.
//!
//! * [`HermiteSpline`]: sparse control points with tangents (cubic Hermite segments).
//! * [`DenseSamples`]: evenly spaced samples, linearly interpolated (mocap-like data).
//! * [`StepFunction`]: 0/1 points, a piecewise-constant boolean with exact intervals.
//! * [`Trajectory`]: one of the scalar kinds (or a constant), as the graph uses them.
//!
//! Every trajectory has a duration and a [`LoopMode`]; it can be read either at a
//! controller time (the loop mode applies) or at a phase in `[0, 1]` of its duration (what a
//! modulation node does when it time-scales an input to fill an interval).

pub mod dense;
pub mod hermite;
pub mod ik;
pub mod loop_mode;
pub mod step;
pub mod trajectory;

pub use dense::{DenseSamples, Interpolation};
pub use hermite::{ControlPoint, HermiteSpline, Knot, TangentMode};
pub use loop_mode::{LoopMode, TIME_EPSILON};
pub use step::{StepFunction, StepInterval};
pub use trajectory::Trajectory;

/// Phase in `[0, 1)` of controller time `t` for a cycle of `period` seconds.
pub fn cycle_phase(t: f32, period: f32) -> f32 {
    loop_mode::loop_time(t, period) / period
}
