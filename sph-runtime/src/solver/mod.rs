//! The time loop: a scheme (stages + integrator + time-step rule) advancing a system, with
//! checks that stop a run cleanly on NaN or on particles leaving the domain.

mod exchange;
mod health;
mod motion;
mod remesh;
mod scheme;
#[cfg(test)]
mod tests;
mod time_step;
mod timings;
mod unread;

pub use exchange::Exchange;
pub use health::{check_finite, check_motion, first_non_finite};
pub use motion::{Motion, PrescribedMotion, REFERENCE_POSITION, RigidMotion, smooth_start};
pub use remesh::{
    Lattice, MeshSmagorinsky, REMESHINGS, Remesh, STEPS_SINCE_REMESH, TIME_SINCE_REMESH, WalledBox, remesh,
    remesh_around,
};
pub use scheme::{InitialValue, Scheme};
pub use time_step::TimeStep;
pub use timings::{CHECKS, HALO, INTEGRATOR, NEIGHBOURS, Timings};
pub use unread::{SimilarName, UnreadProperty, Writer, unread_properties};

use std::time::{Duration, Instant};

use crate::dsl::{Stage, System};
use crate::error::Result;

/// A scheme advancing a system in time.
pub struct Solver<const D: usize> {
    /// The particles and their neighbours.
    pub system: System<D>,
    scheme: Scheme<D>,
    t: f64,
    count: u64,
    dt: f64,
    rates_ready: bool,
    timings: Timings,
    /// The total of `timings` after the last step.
    last_total: Duration,
    /// A distributed run's halo exchange ([`Solver::distribute`]).
    exchange: Option<Box<dyn Exchange<D>>>,
}

impl<const D: usize> Solver<D> {
    /// A solver for a new run, at time 0.
    pub fn new(system: System<D>, scheme: Scheme<D>) -> Result<Self> {
        Self::start(system, scheme, 0.0, 0, false)
    }

    /// A solver continuing from a snapshot at time `t` after `count` steps. The snapshot holds
    /// the rates of the last evaluation, so an integrator that reuses them (PEC) continues
    /// exactly as the run that wrote it.
    pub fn resume(system: System<D>, scheme: Scheme<D>, t: f64, count: u64) -> Result<Self> {
        Self::start(system, scheme, t, count, true)
    }

    fn start(system: System<D>, scheme: Scheme<D>, t: f64, count: u64, rates_ready: bool) -> Result<Self> {
        let mut solver = Solver {
            system,
            scheme,
            t,
            count,
            dt: 0.0,
            rates_ready,
            timings: Timings::default(),
            last_total: Duration::ZERO,
            exchange: None,
        };
        solver.scheme.check(&mut solver.system)?;
        Ok(solver)
    }

    /// Makes the run one rank's part of a distributed run: `exchange` brings the halo up to
    /// date before every stage, and the time step is the smallest over the ranks. The system
    /// must hold this rank's particles ([`Partition::new`] leaves it so).
    ///
    /// [`Partition::new`]: crate::distributed::Partition::new
    pub fn distribute(&mut self, exchange: Box<dyn Exchange<D>>) {
        self.exchange = Some(exchange);
    }

    /// The distributed run's exchange, if the run is one.
    pub fn exchange(&self) -> Option<&dyn Exchange<D>> {
        self.exchange.as_deref()
    }

    /// The time.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Steps taken.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// The last time step taken.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The scheme.
    pub fn scheme(&self) -> &Scheme<D> {
        &self.scheme
    }

    /// Where the wall time of the steps so far went: each stage's own time (without the
    /// neighbour search it triggered), the neighbour search, the integrator (with the time
    /// step rule) and the checks.
    pub fn timings(&self) -> &Timings {
        &self.timings
    }

    /// Evaluates every stage at the current time, as the first step would: the rates, and
    /// the state the stages give sets that are not integrated (the walls' extrapolated
    /// pressure and ghost velocity), so that an output before the first step shows them. A
    /// step that starts from the rates of the previous evaluation (PEC) then takes these
    /// instead of evaluating again, so a run is the same with or without this call.
    pub fn prepare(&mut self) -> Result<()> {
        let Solver { system, scheme, t, timings, exchange, .. } = self;
        for stage in &mut scheme.stages {
            run_timed(stage.as_mut(), system, *t, 0.0, timings, exchange)?;
        }
        self.rates_ready = true;
        self.last_total = self.timings.total();
        Ok(())
    }

    /// One step, of at most `max_dt`; returns the step taken.
    pub fn step(&mut self, max_dt: f64) -> Result<f64> {
        let started = Instant::now();
        let Solver { system, scheme, t, timings, exchange, .. } = self;
        if !self.rates_ready && scheme.integrator.needs_initial_rates() {
            for stage in &mut scheme.stages {
                run_timed(stage.as_mut(), system, *t, 0.0, timings, exchange)?;
            }
        }
        self.rates_ready = true;
        let mut dt = scheme.time_step.dt(system)?.min(max_dt);
        if let Some(exchange) = exchange {
            dt = exchange.agree_on_step(dt)?;
        }
        let (stages, integrator) = (&mut scheme.stages, &scheme.integrator);
        let step = self.count + 1;
        let mut evaluate = |system: &mut System<D>, t: f64| -> Result<()> {
            for stage in stages.iter_mut() {
                // A stage that fails on a non-finite value an integrator stage made (a NaN
                // position cannot be binned) is reported as that value, with the step.
                run_timed(stage.as_mut(), system, t, dt, timings, exchange).map_err(|e| {
                    match check_finite(system, step, t) {
                        Err(non_finite) => non_finite,
                        Ok(()) => e,
                    }
                })?;
            }
            Ok(())
        };
        integrator.step(system, *t, dt, &mut evaluate)?;
        for stage in &mut scheme.post_step {
            run_timed(stage.as_mut(), system, *t + dt, dt, timings, exchange)?;
        }
        // What the stages and the search did not take is the integrator's.
        let integrated = started.elapsed();
        let evaluated = timings.total();
        self.t += dt;
        self.count += 1;
        self.dt = dt;
        let checking = Instant::now();
        check_finite(&self.system, self.count, self.t)?;
        check_motion(&self.system, self.count, self.t, dt)?;
        let timings = &mut self.timings;
        timings.add(CHECKS, checking.elapsed());
        let before = evaluated.saturating_sub(self.last_total);
        timings.add(INTEGRATOR, integrated.saturating_sub(before));
        self.last_total = timings.total();
        Ok(dt)
    }
}

/// Runs a stage (after a distributed run's halo exchange), booking its own time, the
/// exchange's and the neighbour search it triggered apart.
fn run_timed<const D: usize>(
    stage: &mut dyn Stage<D>,
    system: &mut System<D>,
    t: f64,
    dt: f64,
    timings: &mut Timings,
    exchange: &mut Option<Box<dyn Exchange<D>>>,
) -> Result<()> {
    if let Some(exchange) = exchange {
        let started = Instant::now();
        exchange.before_stage(system, stage)?;
        timings.add(HALO, started.elapsed());
    }
    let started = Instant::now();
    let done = stage.run(system, t, dt);
    let spent = started.elapsed();
    let search: Duration = system.take_neighbour_time();
    timings.add(stage.name(), spent.saturating_sub(search));
    timings.add(NEIGHBOURS, search);
    done
}
