//! `mnet profile`: where a step's time goes. Our phases are timed with `Instant` through the
//! step's [`PhaseClock`]; rapier's own stages (broad and narrow phase, islands, solver
//! assembly, resolution, integration) come from its counters, which only count in a build
//! with rapier's `profiler` feature (`cargo build --release --features profile`; the
//! ordinary build leaves them at zero and the report says so). Native only.

use std::time::Instant;

use rapier3d::counters::Counters;
use serde::Serialize;

use super::phases::{Phase, PhaseClock};
use super::Simulation;
use crate::error::Error;

/// Time of one part, per physics step.
#[derive(Debug, Clone, Serialize)]
pub struct PartTime {
    pub name: &'static str,
    pub us_per_step: f64,
    /// Share of the whole step (our phases and rapier's together).
    pub percent: f64,
}

/// What [`profile`] measured: `mnet profile --json` prints it.
#[derive(Debug, Clone, Serialize)]
pub struct ProfileReport {
    pub physics_hz: f32,
    pub sim_seconds: f32,
    pub steps: u64,
    pub steps_per_second: f64,
    pub us_per_step: f64,
    /// Our phases, in step order (`rapier` is its whole step).
    pub phases: Vec<PartTime>,
    /// rapier's step by stage, when the build counts them (else empty, see `note`).
    pub rapier_stages: Vec<PartTime>,
    /// Solver constraints and contact points per step (from rapier's counters).
    pub constraints_per_step: f64,
    pub contacts_per_step: f64,
    /// Heap allocations per step (null when the program does not count them).
    pub allocations_per_step: Option<f64>,
    /// rapier alone on the same bodies, with and without the servo motors.
    pub bare_rapier: BareRapier,
    pub note: String,
}

/// Whether this build's rapier keeps its stage timers (the `profile` cargo feature).
pub const RAPIER_COUNTS: bool = cfg!(feature = "profile");

/// rapier's stages, summed over steps.
#[derive(Default)]
struct RapierTotals {
    broad_phase: f64,
    narrow_phase: f64,
    islands: f64,
    constraints_collection: f64,
    assembly: f64,
    resolution: f64,
    user_changes: f64,
    step: f64,
    constraints: f64,
    contacts: f64,
}

impl RapierTotals {
    fn add(&mut self, c: &Counters) {
        let s = |t: &rapier3d::counters::Timer| t.time().as_secs_f64();
        self.broad_phase += s(&c.cd.broad_phase_time) + s(&c.cd.final_broad_phase_time);
        self.narrow_phase += s(&c.cd.narrow_phase_time);
        self.islands += s(&c.stages.island_construction_time);
        self.constraints_collection += s(&c.stages.island_constraints_collection_time);
        self.assembly += s(&c.solver.velocity_assembly_time);
        // Integration, impulse writeback and CCD have timers that rapier 0.36 never starts:
        // their time is inside the resolution and `other`.
        self.resolution += s(&c.solver.velocity_resolution_time);
        self.user_changes += s(&c.stages.user_changes);
        self.step += s(&c.step_time);
        self.constraints += c.solver.nconstraints as f64;
        self.contacts += c.solver.ncontacts as f64;
    }
}

/// The profiler's clock: wall time per phase since the previous mark.
struct WallClock {
    last: Instant,
    totals: [f64; Phase::ALL.len()],
    rapier: RapierTotals,
}

impl PhaseClock for WallClock {
    fn lap(&mut self, phase: Phase) {
        let now = Instant::now();
        self.totals[phase as usize] += (now - self.last).as_secs_f64();
        self.last = now;
    }
    fn after_rapier(&mut self, counters: &Counters) {
        self.rapier.add(counters);
    }
}

/// Run `sim` for the bench's warm-up, then `seconds` timed, and split the time by phase.
pub fn profile(sim: &mut Simulation, seconds: f32) -> Result<ProfileReport, Error> {
    let anim_hz = sim.settings().anim_hz;
    for _ in 0..(super::bench::WARMUP_SECONDS * anim_hz).round() as u64 {
        sim.step_frame()?;
    }
    let frames = (seconds * anim_hz).round().max(1.0) as u64;
    let mut clock = WallClock {
        last: Instant::now(),
        totals: [0.0; Phase::ALL.len()],
        rapier: RapierTotals::default(),
    };
    let s0 = sim.steps();
    let a0 = allocations();
    let t0 = Instant::now();
    for _ in 0..frames {
        clock.last = Instant::now();
        sim.step_frame_timed(&mut clock)?;
    }
    let wall = t0.elapsed().as_secs_f64();
    let steps = sim.steps() - s0;
    let allocated = allocations() - a0;
    let per_step = |secs: f64| secs * 1e6 / steps as f64;
    let whole: f64 = clock.totals.iter().sum();
    let part = |name, secs: f64| PartTime {
        name,
        us_per_step: per_step(secs),
        percent: 100.0 * secs / whole,
    };
    let phases = Phase::ALL
        .iter()
        .map(|&p| part(p.name(), clock.totals[p as usize]))
        .collect();
    let r = &clock.rapier;
    let rapier_stages = if RAPIER_COUNTS {
        let known = r.broad_phase
            + r.narrow_phase
            + r.islands
            + r.constraints_collection
            + r.assembly
            + r.resolution
            + r.user_changes;
        vec![
            part("broad_phase", r.broad_phase),
            part("narrow_phase", r.narrow_phase),
            part("islands", r.islands),
            part("solver_graph_upkeep", r.constraints_collection),
            part("constraint_assembly", r.assembly),
            part("constraint_resolution", r.resolution),
            part("user_changes", r.user_changes),
            part("other", (r.step - known).max(0.0)),
        ]
    } else {
        Vec::new()
    };
    Ok(ProfileReport {
        physics_hz: sim.settings().physics.hz,
        sim_seconds: seconds,
        steps,
        steps_per_second: steps as f64 / wall,
        us_per_step: per_step(wall),
        phases,
        rapier_stages,
        constraints_per_step: r.constraints / steps as f64,
        contacts_per_step: r.contacts / steps as f64,
        allocations_per_step: (allocations() > 0).then(|| allocated as f64 / steps as f64),
        bare_rapier: bare_rapier(sim.model(), seconds.min(5.0)),
        note: if RAPIER_COUNTS {
            "rapier's profiler is on in this build: its timers add a little to every step, so \
             steps_per_second is below an ordinary build's"
                .into()
        } else {
            "rapier's stages are not counted in this build; build with `--features profile` \
             (npm run profile) to split the rapier phase"
                .into()
        },
    })
}

/// rapier alone, on the bodies and joints of a character floating without gravity (no
/// contacts, no controllers): steps per second with the joints' motors (the PD servos) as
/// built, and with the motors taken off. The difference is what the servos cost inside
/// rapier: in 3D, rapier 0.36 solves a joint with motorized free axes one at a time
/// (`GenericJoint::supports_simd_constraints`), and the others four to a SIMD lane.
#[derive(Debug, Clone, Serialize)]
pub struct BareRapier {
    pub with_motors_steps_per_second: f64,
    pub without_motors_steps_per_second: f64,
}

pub fn bare_rapier(model: &super::Model, seconds: f32) -> BareRapier {
    let rate = |motors: bool| {
        let mut world =
            crate::physics::World::new(&model.def, model.settings.physics, &model.terrain, None);
        world.rapier.gravity = rapier3d::prelude::Vector::ZERO;
        if !motors {
            for j in &world.characters[0].joints {
                let joint = world.rapier.impulse_joints.get_mut(j.joint, false);
                if let Some(joint) = joint {
                    joint.data.motor_axes = rapier3d::prelude::JointAxesMask::empty();
                }
            }
        }
        let steps = (seconds * model.settings.physics.hz).round().max(1.0) as u64;
        let t0 = Instant::now();
        for _ in 0..steps {
            world.rapier.step();
        }
        steps as f64 / t0.elapsed().as_secs_f64()
    };
    BareRapier {
        with_motors_steps_per_second: rate(true),
        without_motors_steps_per_second: rate(false),
    }
}

/// A global allocator that counts allocations, so the profiler can report what a step
/// allocates (`mnet` installs it; one relaxed atomic add per allocation).
pub struct CountingAlloc;

static ALLOCATIONS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

// SAFETY: every call is passed on unchanged to the system allocator.
unsafe impl std::alloc::GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        std::alloc::System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        std::alloc::System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        std::alloc::System.realloc(ptr, layout, size)
    }
}

/// Allocations so far, when [`CountingAlloc`] is the global allocator (else 0).
pub fn allocations() -> u64 {
    ALLOCATIONS.load(std::sync::atomic::Ordering::Relaxed)
}
