//! The phases of a step, for the profiler (`mnet profile`). The simulation marks the end of
//! each phase on a [`PhaseClock`]; the ordinary step passes [`NoClock`], whose marks compile
//! to nothing, so timing costs only the runs that ask for it.

/// What the simulation does in one animation frame and its physics steps, in order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Evaluating the T-DAG (once per animation frame).
    Graph,
    /// The IK of limb effectors (once per animation frame).
    Ik,
    /// Pushes, drags and clearing last step's forces.
    Pushes,
    /// The static-friction anchors of the feet.
    Anchors,
    /// Setting the PD servos' targets and gains on the joint motors.
    Servos,
    /// Virtual forces: COM balance, effector forces, root force, gravity compensation.
    VirtualForces,
    /// Checking the forces are finite.
    Checks,
    /// rapier's step, with the blow-up checks after it.
    Rapier,
    /// Reading the sensors the graph sees next frame (COM, feet, contacts, torques).
    Sensors,
}

impl Phase {
    pub const ALL: [Phase; 9] = [
        Phase::Graph,
        Phase::Ik,
        Phase::Pushes,
        Phase::Anchors,
        Phase::Servos,
        Phase::VirtualForces,
        Phase::Checks,
        Phase::Rapier,
        Phase::Sensors,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Phase::Graph => "graph",
            Phase::Ik => "ik",
            Phase::Pushes => "pushes",
            Phase::Anchors => "friction_anchors",
            Phase::Servos => "pd_servos",
            Phase::VirtualForces => "virtual_forces",
            Phase::Checks => "force_checks",
            Phase::Rapier => "rapier",
            Phase::Sensors => "sensors",
        }
    }
}

/// Told when each phase ends; the time since the previous mark belongs to that phase.
pub trait PhaseClock {
    fn lap(&mut self, phase: Phase);
    /// Called after each rapier step with its counters (stage timers in a profiling build).
    #[inline(always)]
    fn after_rapier(&mut self, _counters: &rapier3d::counters::Counters) {}
}

/// The clock of every ordinary step: it keeps nothing.
pub struct NoClock;

impl PhaseClock for NoClock {
    #[inline(always)]
    fn lap(&mut self, _: Phase) {}
}
