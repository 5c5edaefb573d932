//! The run driver: any [case](crate::case::Case) with any scheme, in 2D or 3D. It builds
//! the particles (or reads them from a snapshot to restart), lets the scheme add its
//! properties, steps to the final time with snapshots, XDMF files and diagnostics at
//! regular times, shows progress, stops cleanly on Ctrl-C or a blow-up with the last good
//! snapshot on disk, and writes the summary and the case's comparison.
//!
//! A user's crate runs a case with its own scheme or model through [`run`]:
//!
//! ```no_run
//! use sph::cases::tgv2d::TaylorGreen2d;
//! use sph::driver::{Settings, run};
//! use sph_runtime::kernel::QuinticSpline;
//!
//! let case = TaylorGreen2d::new(32, 100.0);
//! let mut settings = Settings::new(0.5);
//! settings.out = Some("out/mine".into());
//! let outcome = run(&case, &settings, |p| schemes::edac::scheme(p, QuinticSpline, &schemes::Laminar))?;
//! println!("{}", outcome.summary.to_json());
//! # Ok::<(), String>(())
//! ```

pub mod directory;
mod distribute;
pub mod domain;
pub mod memory;
mod output;
mod progress;
mod summary;
mod watch;

pub use summary::{HaloReport, IterationCount, PartTime, ScalarGroup, Summary};

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use schemes::{FluidParameters, Projection, WallCondition};
use sph_runtime::dsl::System;
use sph_runtime::integrator::IntegratorKind;
use sph_runtime::io::{SolverInfo, read_snapshot};
use sph_runtime::solver::{PrescribedMotion, Scheme, Solver, TimeStep};
use sph_runtime::{KernelKind, ParticleSet};

use crate::case::{Case, Finished, Fluid, History};
use distribute::{Whole, any_rank, distribute, halo_report};
use output::Output;
use progress::Progress;
use watch::Watch;

/// The most diagnostics rows a run writes (each row is a line of `diagnostics.csv`).
pub const MAX_ROWS: u64 = 10_000_000;

/// How to run a case: everything but the case and the scheme.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// The kernel the scheme uses: the neighbour search covers its support.
    pub kernel: KernelKind,
    /// The integrator.
    pub integrator: IntegratorKind,
    /// The final time.
    pub tf: f64,
    /// Snapshots and diagnostics rows over the run (besides the one at t = 0).
    pub outputs: u64,
    /// Diagnostics rows per snapshot: `rows_per_output` − 1 rows between two snapshots.
    pub rows_per_output: u64,
    /// Where the files go; `None` writes nothing (the summary and history are returned).
    pub out: Option<PathBuf>,
    /// A snapshot of an earlier run to continue from.
    pub restart: Option<PathBuf>,
    /// Stop after this many steps.
    pub max_steps: Option<u64>,
    /// A fixed time step instead of the case's.
    pub dt: Option<f64>,
    /// No progress bar or lines.
    pub quiet: bool,
    /// The neighbour skin, as a fraction of h.
    pub skin: f64,
    /// Every pair loop one neighbour at a time (`System::set_lanes(false)`).
    pub scalar: bool,
    /// The condition at the case's walls.
    pub wall: WallCondition,
    /// How an incompressible scheme (ISPH) solves for the pressure.
    pub projection: Projection,
    /// The background pressure of the transport-velocity schemes as a multiple of ρ0 c0²
    /// (the survey's mSPH parameter); `None` keeps the case's (ρ0 c0², PySPH's).
    pub background_pressure: Option<f64>,
    /// Settings to name in the summary (the turbulence model, say).
    pub labels: Vec<(String, String)>,
    /// The run's name in the figures' titles (the scheme and its model, `edac+smagorinsky`);
    /// the scheme's name when `None`.
    pub title: Option<String>,
    /// Replace the files of another run in `out` (else such a directory is refused).
    pub overwrite: bool,
    /// The settings a restart must keep, (option, value) as the command line had them,
    /// written into every snapshot; empty for a run set up in code.
    pub record: Vec<(String, String)>,
}

impl Settings {
    /// The diagnostics rows over the run, `None` past [`MAX_ROWS`].
    pub fn rows(&self) -> Option<u64> {
        self.outputs.checked_mul(self.rows_per_output).filter(|&rows| rows <= MAX_ROWS)
    }

    /// The defaults to time `tf`: quintic spline, PEC, 20 outputs, a skin of 0.2 h, no files.
    pub fn new(tf: f64) -> Self {
        Settings {
            kernel: KernelKind::QuinticSpline,
            integrator: IntegratorKind::Pec,
            tf,
            outputs: 20,
            rows_per_output: 1,
            out: None,
            restart: None,
            max_steps: None,
            dt: None,
            quiet: true,
            skin: 0.2,
            scalar: false,
            wall: WallCondition::default(),
            projection: Projection::default(),
            background_pressure: None,
            labels: Vec::new(),
            title: None,
            overwrite: false,
            record: Vec::new(),
        }
    }

    /// Checks the settings; the error is one line naming the option.
    pub fn check(&self) -> Result<(), String> {
        if !(self.tf.is_finite() && self.tf > 0.0) {
            return Err(format!("--tf {}: must be a positive number", self.tf));
        }
        if self.outputs == 0 {
            return Err("--outputs 0: at least one output is needed".into());
        }
        if self.rows_per_output == 0 {
            return Err("--rows-per-output 0: every snapshot has its diagnostics row, so at least 1".into());
        }
        if self.max_steps == Some(0) {
            return Err("--max-steps 0: at least one step (leave the option out to run to --tf)".into());
        }
        if self.rows().is_none() {
            return Err(format!(
                "--outputs {} with --rows-per-output {}: more than {MAX_ROWS} diagnostics rows",
                self.outputs, self.rows_per_output
            ));
        }
        if !(self.skin >= 0.0 && self.skin <= 1.0) {
            return Err(format!("--skin {}: the neighbour skin is a fraction of h in [0, 1]", self.skin));
        }
        if let Some(dt) = self.dt
            && !(dt.is_finite() && dt > 0.0)
        {
            return Err(format!("--dt {dt}: must be a positive number"));
        }
        if let Some(file) = &self.restart
            && !file.is_file()
        {
            return Err(format!("--restart {}: no such snapshot file", file.display()));
        }
        if let Some(dir) = &self.out {
            ensure_writable(dir)?;
        }
        Ok(())
    }
}

/// A finished run: its summary and its diagnostics at every output.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// What `summary.json` holds.
    pub summary: Summary,
    /// What `diagnostics.csv` holds.
    pub history: History,
}

/// The columns every run writes besides the case's: before them, the kinetic energy and
/// max |v| of the fluid; after them, the mean and largest eddy viscosity ν_t (zero without
/// a model, and before the first step).
const LEADING: [&str; 2] = ["kinetic_energy", "max_velocity"];
const TRAILING: [&str; 2] = ["mean_eddy_viscosity", "max_eddy_viscosity"];

/// What the driver's own diagnostics read besides the equations.
const READ_BY_THE_DRIVER: &[&str] = &["nut"];

/// The scheme's parameters for the case's fluid and the settings.
pub fn fluid_parameters(fluid: &Fluid, time_step: f64, settings: &Settings) -> FluidParameters {
    FluidParameters {
        fluid: fluid.set.clone(),
        rho0: fluid.rho0,
        c0: fluid.c0,
        nu: fluid.nu,
        background_pressure: settings
            .background_pressure
            .map_or(fluid.background_pressure, |factor| factor * fluid.rho0 * fluid.c0 * fluid.c0),
        artificial_viscosity: fluid.artificial_viscosity,
        velocity_scale: fluid.velocity_scale,
        dx: fluid.dx,
        h: fluid.h,
        body_force: fluid.body_force.clone(),
        body_force_ramp: fluid.body_force_ramp,
        forcing: fluid.forcing,
        solids: fluid.solids.clone(),
        wall: settings.wall,
        free_surface: fluid.free_surface,
        integrator: settings.integrator,
        time_step: TimeStep::Fixed(settings.dt.unwrap_or(time_step)),
        projection: settings.projection,
    }
}

/// Runs `case` with the scheme `build` makes from the case's parameters, and writes every
/// output the command line writes when `settings.out` is set.
pub fn run<const D: usize, C: Case<D> + ?Sized>(
    case: &C,
    settings: &Settings,
    build: impl FnOnce(&FluidParameters) -> Scheme<D>,
) -> Result<Outcome, String> {
    if let Some(size) = crate::ranks::started_without_transport() {
        return Err(format!(
            "this process is one of {size} that mpirun started, but this sph was built without MPI, so each would \
             run the whole case alone: build it with `cargo build --release --features mpi` (the README's third \
             command)"
        ));
    }
    // Of a run over several processes, the first writes the files and shows the progress.
    let quiet_rank;
    let settings = if crate::ranks::is_lead() {
        settings
    } else {
        quiet_rank = Settings { out: None, quiet: true, ..settings.clone() };
        &quiet_rank
    };
    // A run that fails before writing anything leaves no directory it made.
    let made = settings.out.as_deref().and_then(directory::first_missing);
    let outcome = run_in(case, settings, build);
    if let (Err(_), Some(made)) = (&outcome, made) {
        directory::remove_empty(&made);
    }
    outcome
}

fn run_in<const D: usize, C: Case<D> + ?Sized>(
    case: &C,
    settings: &Settings,
    build: impl FnOnce(&FluidParameters) -> Scheme<D>,
) -> Result<Outcome, String> {
    settings.check()?;
    // Held to the end of the run, on every path out of this function.
    let _claim = settings
        .out
        .as_deref()
        .map(|dir| directory::claim(dir, settings.restart.as_deref(), settings.overwrite))
        .transpose()?;
    let err = |e: sph_runtime::SphError| e.to_string();
    let fluid = case.fluid();
    let parameters = fluid_parameters(&fluid, case.time_step(), settings);
    let mut scheme = build(&parameters);
    // A step given on the command line is every scheme's, also one that sets its own (ISPH's
    // incompressible limits).
    if let Some(dt) = settings.dt {
        scheme.time_step = TimeStep::Fixed(dt);
    }
    // Bodies move first in every evaluation, and again after the step, so that an output
    // shows them where they are at its time.
    for (set, motion) in case.motions() {
        scheme.stages.insert(0, Box::new(PrescribedMotion::new(&set, motion)));
    }
    for (set, motion) in case.motions() {
        scheme.post_step.push(Box::new(PrescribedMotion::new(&set, motion)));
    }
    // A property an equation writes and nothing reads is most often a misspelt name: the
    // model ran and did nothing. Said on every run, and kept in the summary.
    let mut warnings: Vec<String> =
        scheme.unread_properties(READ_BY_THE_DRIVER).iter().map(ToString::to_string).collect();
    for warning in &warnings {
        eprintln!("warning: {warning}");
    }
    let moving_bodies = !case.motions().is_empty();
    // A density the scheme integrates (continuity) is the fluid's; a summed one counts
    // particles, and its bounds say nothing of the compressibility.
    let density_integrated = scheme
        .integrator
        .variables()
        .iter()
        .any(|v| v.set == fluid.set && v.state == sph_runtime::particles::names::DENSITY);
    let domain = case.domain().map_err(err)?;
    let empty = History::new(LEADING.iter().chain(&case.columns()).chain(&TRAILING).copied());
    let (mut particles, start, mut history) = match &settings.restart {
        Some(file) => {
            let (particles, info) = read_snapshot::<D>(file).map_err(err)?;
            let csv = file.parent().map(|d| d.join("diagnostics.csv")).unwrap_or_default();
            let history = empty.read_until(&csv, info.t).unwrap_or_else(|| empty.clone());
            (particles, info, history)
        }
        None => {
            memory::before_particles(&domain, fluid.dx).check(memory::available(), &format!("`{}`", case.name()))?;
            let mut particles = case.particles().map_err(err)?;
            // The domain travels with the snapshots, for the analysis commands.
            for set in particles.sets_mut() {
                domain::store(set, &domain);
            }
            (particles, SolverInfo { t: 0.0, dt: 0.0, count: 0, rebuilds: 0 }, empty)
        }
    };
    scheme.add_properties(&mut particles).map_err(err)?;
    let memory =
        memory::of_run(&particles, settings.kernel.radius_scale() * fluid.h, settings.skin * fluid.h, fluid.dx);
    memory.check(memory::available(), &format!("`{}` with {}", case.name(), scheme.name))?;
    let mut system = System::new(particles, domain, settings.kernel.radius_scale()).map_err(err)?;
    system.set_neighbour_skin(settings.skin * fluid.h).map_err(err)?;
    system.set_lanes(!settings.scalar);
    let scheme_name = scheme.name.clone();
    let mut solver = if settings.restart.is_some() {
        Solver::resume(system, scheme, start.t, start.count)
    } else {
        Solver::new(system, scheme)
    }
    .map_err(err)?;
    if let Some(world) = crate::ranks::world() {
        distribute(case, &fluid, &mut solver, world, settings.skin * fluid.h)?;
    }

    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // A second handler cannot be installed (tests run several runs in one process): then
        // Ctrl-C simply ends the process as usual.
        let _ = ctrlc::set_handler(move || stop.store(true, Ordering::SeqCst));
    }
    let tf = settings.tf;
    if settings.restart.is_some() && solver.time() >= tf * (1.0 - 1e-9) {
        return Err(format!(
            "--restart: the snapshot is at t = {}, at or past --tf {tf}: nothing to run",
            solver.time()
        ));
    }
    let mut watch = Watch::new(&fluid, &*Whole::of(&solver).map_err(err)?, moving_bodies, density_integrated);
    // A restart is watched against the start of its run.
    if let Some(first) = history.rows().first() {
        watch.started_with(first[1]);
    }
    let mut output = Output::new(settings.out.clone(), case.name(), settings.record.clone());
    if let Some(file) = &settings.restart {
        output = output.continuing(file, &start)?;
    }
    // The diagnostics rows; every `rows_per_output`-th is also a snapshot.
    let rows = settings.rows().expect("validated");
    let mut stations: Vec<f64> = case.times().into_iter().filter(|t| t.is_finite() && *t > 0.0 && *t < tf).collect();
    stations.sort_by(f64::total_cmp);
    let eps = 1e-9 * tf;
    let mut measure = |system: &System<D>, solver: &Solver<D>, history: &mut History| -> Result<(), String> {
        let row = diagnostics(case, system, &fluid.set, solver.time()).map_err(err)?;
        for warning in watch.look(system, &fluid.set, row[0], solver.count(), solver.time()) {
            eprintln!("warning: {warning}");
            warnings.push(warning);
        }
        history.push(solver.time(), &row);
        Ok(())
    };
    if settings.restart.is_none() {
        // The rates and the walls' state at t = 0, for the first output.
        solver.prepare().map_err(err)?;
        let whole = Whole::of(&solver).map_err(err)?;
        measure(&whole, &solver, &mut history)?;
        output.write(&whole, &solver, &history)?;
    }
    let progress = Progress::new(tf, solver.time(), settings.quiet);
    let started = Instant::now();
    let first_step = solver.count();
    let mut stopped_early = false;
    let mut failure = None;
    let mut output_time = Duration::ZERO;
    while solver.time() < tf - eps {
        let row = next_row(solver.time() + eps, tf, rows);
        let regular = tf * row as f64 / rows as f64;
        // A time of the case's own before the next regular row: a row there, no snapshot.
        let station = stations.iter().copied().find(|&s| s > solver.time() + eps && s < regular - eps);
        let next = station.unwrap_or(regular);
        if let Err(e) = solver.step(next - solver.time()) {
            if let Some(exchange) = solver.exchange() {
                // The other ranks wait in the next exchange: the process ends, and mpirun with it.
                return Err(format!("rank {}: {e}", exchange.rank()));
            }
            let last = output.last_snapshot().map(|f| format!("; the last good snapshot is {f}")).unwrap_or_default();
            failure = Some(format!("{e}{last}"));
            stopped_early = true;
            break;
        }
        progress.update(solver.time(), solver.count());
        let at_row = (solver.time() - next).abs() <= eps;
        let at_output = at_row && station.is_none() && row.is_multiple_of(settings.rows_per_output);
        let interrupted = any_rank(
            &solver,
            stop.load(Ordering::SeqCst) || settings.max_steps.is_some_and(|m| solver.count() - first_step >= m),
        )
        .map_err(err)?;
        if at_row || interrupted {
            let writing = Instant::now();
            let whole = Whole::of(&solver).map_err(err)?;
            measure(&whole, &solver, &mut history)?;
            if at_output || interrupted {
                output.write(&whole, &solver, &history)?;
                progress.line(&history, solver.count());
            } else {
                output.write_history(&history)?;
            }
            output_time += writing.elapsed();
        }
        if interrupted {
            stopped_early = true;
            break;
        }
    }
    progress.finish();
    let wall_seconds = started.elapsed().as_secs_f64();
    let steps = solver.count() - first_step;
    if history.is_empty() {
        return Err(failure.unwrap_or_else(|| "no output was written".into()));
    }
    let title = settings.title.clone().unwrap_or_else(|| scheme_name.clone());
    let whole = Whole::of(&solver).map_err(err)?;
    let finished = Finished { system: &whole, history: &history, t: solver.time(), scheme: &title, dir: output.dir() };
    // A failed run's particles are not a result to compare: its summary has the last good row.
    let compared = if failure.is_none() { case.report(&finished)? } else { Vec::new() };
    let last = history.rows().last().expect("not empty");
    let results =
        history.columns().iter().zip(last).skip(1).filter(|(name, _)| !case.columns().contains(&name.as_str()));
    let mut results: Vec<(String, f64)> = results.map(|(name, value)| (name.clone(), *value)).collect();
    results.extend(compared);
    // An implicit solve's account, and a warning where it stopped unconverged.
    let scheme = solver.scheme();
    let iterations: Vec<IterationCount> = scheme
        .stages
        .iter()
        .chain(&scheme.post_step)
        .filter_map(|stage| Some(IterationCount::of(stage.name(), stage.iterations()?)))
        .collect();
    let scalar_groups: Vec<ScalarGroup> = scheme
        .stages
        .iter()
        .chain(&scheme.post_step)
        .filter_map(|stage| Some(ScalarGroup { group: stage.name().into(), because: stage.scalar_because()? }))
        .collect();
    for warning in iterations.iter().filter_map(IterationCount::warning) {
        eprintln!("warning: {warning}");
        warnings.push(warning);
    }
    let summary = Summary {
        case: case.name().into(),
        dimension: D,
        scheme: scheme_name,
        labels: settings.labels.clone(),
        kernel: settings.kernel.to_string(),
        integrator: settings.integrator.to_string(),
        parameters: case.parameters().iter().map(|(name, value)| (name.to_string(), value.clone())).collect(),
        particles: whole.particles().sets().iter().map(ParticleSet::len).sum(),
        bytes_per_particle: memory.bytes_per_particle,
        steps: solver.count(),
        t_final: solver.time(),
        dt: solver.dt(),
        threads: rayon::current_num_threads(),
        wall_seconds,
        ms_per_step: 1e3 * wall_seconds / steps.max(1) as f64,
        skin: settings.skin,
        rebuilds: output.rebuilds(solver.system.rebuilds()),
        results,
        warnings,
        stopped_early,
        failed: failure.clone(),
        seconds_by_part: solver
            .timings()
            .parts()
            .iter()
            .map(|(part, time)| (part.as_str(), *time))
            .chain([("output", output_time)])
            .map(|(part, time)| PartTime {
                part: part.into(),
                seconds: time.as_secs_f64(),
                share: time.as_secs_f64() / wall_seconds,
            })
            .collect(),
        iterations,
        scalar_groups,
        halo: halo_report(&solver, steps),
    };
    if let Some(dir) = output.dir() {
        fs::write(dir.join("summary.json"), summary.to_json() + "\n")
            .map_err(|e| format!("cannot write summary.json: {}", sph_runtime::io::write_failure(&e)))?;
    }
    if let Some(failure) = failure {
        return Err(failure);
    }
    if stopped_early && stop.load(Ordering::SeqCst) {
        let last = output.last_snapshot().unwrap_or_default();
        return Err(format!(
            "stopped at t = {} after {} steps; the last snapshot is {last}",
            solver.time(),
            solver.count()
        ));
    }
    Ok(Outcome { summary, history })
}

/// One row of diagnostics after `t`: the kinetic energy and max |v| of the fluid, the
/// case's own, and the fluid's eddy viscosity.
/// The first of the rows at times `tf·k/rows`, k = 0…rows, after `time` (`rows` if none).
fn next_row(time: f64, tf: f64, rows: u64) -> u64 {
    let at = |k: u64| tf * k as f64 / rows as f64;
    let mut k = ((time / tf * rows as f64).floor().max(0.0) as u64).min(rows);
    while k > 0 && at(k - 1) > time {
        k -= 1;
    }
    while k < rows && at(k) <= time {
        k += 1;
    }
    k
}

fn diagnostics<const D: usize, C: Case<D> + ?Sized>(
    case: &C,
    system: &System<D>,
    fluid: &str,
    t: f64,
) -> sph_runtime::Result<Vec<f64>> {
    let set = system.particles().get(fluid)?;
    let (v, m) = (set.vector("v")?, set.scalar("m")?);
    let kinetic_energy = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum();
    let max_velocity = v.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let nut = if set.has("nut") { set.scalar("nut")? } else { &[] };
    let mean_nut = if nut.is_empty() { 0.0 } else { nut.iter().sum::<f64>() / nut.len() as f64 };
    let max_nut = nut.iter().copied().fold(0.0, f64::max);
    let mut row = vec![kinetic_energy, max_velocity];
    row.extend(case.diagnostics(system, t)?);
    row.extend([mean_nut, max_nut]);
    Ok(row)
}

fn ensure_writable(dir: &Path) -> Result<(), String> {
    let fail = |e: std::io::Error| format!("--out {}: cannot write there: {e}", dir.display());
    fs::create_dir_all(dir).map_err(fail)?;
    let probe = dir.join(".sph-write-test");
    fs::write(&probe, b"").map_err(fail)?;
    fs::remove_file(&probe).map_err(fail)
}

#[cfg(test)]
mod tests {
    use super::next_row;

    #[test]
    fn the_next_row_is_the_first_after_the_time() {
        let (tf, rows) = (2.0, 8);
        assert_eq!(next_row(1e-9, tf, rows), 1);
        assert_eq!(next_row(0.5 + 1e-9, tf, rows), 3);
        assert_eq!(next_row(0.49, tf, rows), 2);
        assert_eq!(next_row(2.0, tf, rows), rows);
        assert_eq!(next_row(5.0, tf, rows), rows);
    }
}
