//! `sph run`: validates the arguments, builds the case and the scheme, runs the solver with
//! snapshots at regular times, and writes the summary and the plot.

use std::fs;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use schemes::{FluidParameters, SchemeName, Turbulence, TurbulenceModel};
use sph_runtime::dsl::System;
use sph_runtime::integrator::IntegratorKind;
use sph_runtime::io::{
    SolverInfo, XdmfSnapshot, read_snapshot, snapshot_file_name, write_snapshot, write_xdmf, write_xdmf_series,
};
use sph_runtime::solver::{Solver, TimeStep};
use sph_runtime::{KernelKind, Particles, with_kernel};

use crate::cases::tgv2d::{Diagnostics, TaylorGreen2d, fitted_decay_rate};
use crate::cli::RunArgs;
use crate::plot;

/// The cases `sph run` knows.
const CASES: &[&str] = &["tgv2d"];

/// The run's settings, validated.
struct Config {
    case: TaylorGreen2d,
    scheme: SchemeName,
    turbulence: Option<Turbulence>,
    kernel: KernelKind,
    integrator: IntegratorKind,
    tf: f64,
    outputs: u64,
    out: Option<PathBuf>,
    restart: Option<PathBuf>,
    max_steps: Option<u64>,
    dt: Option<f64>,
    quiet: bool,
    /// Neighbour skin as a fraction of h.
    skin: f64,
}

/// Runs `sph run` and prints the summary; the error is one line for the user.
pub fn run(args: &RunArgs) -> Result<(), String> {
    let summary = match args.threads {
        Some(0) => return Err("--threads 0: at least one thread is needed".into()),
        Some(threads) => rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| format!("--threads {threads}: {e}"))?
            .install(|| simulate(args))?,
        None => simulate(args)?,
    };
    println!("{}", serde_json::to_string_pretty(&summary).expect("summary serialises"));
    Ok(())
}

/// Runs the case of `args` and returns its summary (also written to the output directory).
pub fn simulate(args: &RunArgs) -> Result<Summary, String> {
    Ok(simulate_with_history(args)?.0)
}

/// Runs the case of `args` and returns its summary and the diagnostics at every output.
pub fn simulate_with_history(args: &RunArgs) -> Result<(Summary, Vec<Diagnostics>), String> {
    run_tgv2d(&validate(args)?)
}

fn validate(args: &RunArgs) -> Result<Config, String> {
    if !CASES.contains(&args.case.as_str()) {
        return Err(format!("unknown case `{}`: the cases are {}", args.case, CASES.join(", ")));
    }
    let scheme: SchemeName = args.scheme.parse()?;
    let kernel: KernelKind = args.kernel.parse().map_err(|e: sph_runtime::SphError| e.to_string())?;
    let integrator: IntegratorKind = args.integrator.parse()?;
    if args.nx < 2 {
        return Err(format!("--nx {}: the resolution must be at least 2 particles per side", args.nx));
    }
    let positive = |name: &str, value: f64| {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(format!("--{name} {value}: must be a positive number"))
        }
    };
    let re = positive("re", args.re)?;
    let tf = positive("tf", args.tf)?;
    let hdx = positive("hdx", args.hdx)?;
    if !(0.0..1.0).contains(&args.perturb) {
        return Err(format!("--perturb {}: the displacement is a fraction of Δx in [0, 1)", args.perturb));
    }
    let turbulence = turbulence(args)?;
    schemes::check(scheme, turbulence.as_ref())?;
    if !(args.skin >= 0.0 && args.skin <= 1.0) {
        return Err(format!("--skin {}: the neighbour skin is a fraction of h in [0, 1]", args.skin));
    }
    if args.outputs == 0 {
        return Err("--outputs 0: at least one output is needed".into());
    }
    let mut case = TaylorGreen2d::new(args.nx as usize, re);
    case.hdx = hdx;
    case.perturb = args.perturb;
    case.seed = args.seed;
    if let Some(c0) = args.c0 {
        case.c0 = positive("c0", c0)?;
    }
    if let Some(dir) = &args.out {
        ensure_writable(dir)?;
    }
    if let Some(file) = &args.restart
        && !file.is_file()
    {
        return Err(format!("--restart {}: no such snapshot file", file.display()));
    }
    Ok(Config {
        case,
        scheme,
        turbulence,
        kernel,
        integrator,
        tf,
        outputs: args.outputs,
        out: args.out.clone(),
        restart: args.restart.clone(),
        max_steps: args.max_steps,
        dt: args.dt.map(|dt| positive("dt", dt)).transpose()?,
        quiet: args.quiet,
        skin: args.skin,
    })
}

/// The turbulence model of the arguments, `None` for `--turbulence none`.
fn turbulence(args: &RunArgs) -> Result<Option<Turbulence>, String> {
    if args.turbulence == "none" {
        return Ok(None);
    }
    let model: TurbulenceModel = args.turbulence.parse()?;
    let mut turbulence = Turbulence::new(model);
    turbulence.filter_width = args.filter_width.parse()?;
    turbulence.corrected_gradient = args.gradient_correction;
    if let Some(length) = args.mixing_length {
        if model != TurbulenceModel::MixingLength {
            return Err(format!("--mixing-length is a setting of `--turbulence mixing-length`, not of `{model}`"));
        }
        if !(length.is_finite() && length > 0.0) {
            return Err(format!("--mixing-length {length}: must be a positive length"));
        }
        turbulence.mixing_length = Some(length);
    }
    match model {
        TurbulenceModel::Sigma => {
            eprintln!("note: the σ-model is identically zero in 2D (σ₃ = 0): the run is the laminar one")
        }
        TurbulenceModel::WallSmagorinsky => eprintln!(
            "note: tgv2d has no walls, so d_wall is beyond reach and the wall-damped model is \
             Smagorinsky with C_s = 0.1"
        ),
        _ => {}
    }
    Ok(Some(turbulence))
}

fn ensure_writable(dir: &Path) -> Result<(), String> {
    let fail = |e: std::io::Error| format!("--out {}: cannot write there: {e}", dir.display());
    fs::create_dir_all(dir).map_err(fail)?;
    let probe = dir.join(".sph-write-test");
    fs::write(&probe, b"").map_err(fail)?;
    fs::remove_file(&probe).map_err(fail)
}

/// What `summary.json` holds.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Summary {
    pub case: String,
    pub scheme: String,
    pub turbulence: String,
    pub filter_width: String,
    pub kernel: String,
    pub integrator: String,
    pub nx: usize,
    pub re: f64,
    pub hdx: f64,
    pub c0: f64,
    pub perturb: f64,
    pub particles: usize,
    pub steps: u64,
    pub t_final: f64,
    pub dt: f64,
    pub threads: usize,
    pub wall_seconds: f64,
    pub ms_per_step: f64,
    /// The neighbour skin, as a fraction of h.
    pub skin: f64,
    /// Rebuilds of the neighbour search (binning and reordering) in this run.
    pub rebuilds: u64,
    pub decay_rate: f64,
    pub decay_rate_exact: f64,
    pub decay_rate_error: f64,
    pub l1_velocity_error: f64,
    pub kinetic_energy: f64,
    pub max_velocity: f64,
    pub l1_pressure_error: f64,
    pub linf_decay_error: f64,
    pub mean_eddy_viscosity: f64,
    pub max_eddy_viscosity: f64,
    pub stopped_early: bool,
    /// Where the wall time went: each stage, the neighbour search, the integrator, the checks
    /// and the output, in seconds and as a share of `wall_seconds`.
    pub seconds_by_part: Vec<PartTime>,
}

/// The wall time of one part of a run.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PartTime {
    pub part: String,
    pub seconds: f64,
    pub share: f64,
}

fn run_tgv2d(config: &Config) -> Result<(Summary, Vec<Diagnostics>), String> {
    let case = &config.case;
    let parameters = FluidParameters {
        fluid: "fluid".into(),
        rho0: case.rho0,
        c0: case.c0,
        nu: case.nu(),
        background_pressure: case.rho0 * case.c0 * case.c0,
        velocity_scale: case.u,
        dx: case.dx(),
        h: case.h(),
        integrator: config.integrator,
        time_step: TimeStep::Fixed(config.dt.unwrap_or(case.time_step())),
        turbulence: config.turbulence.clone(),
    };
    let err = |e: sph_runtime::SphError| e.to_string();
    let (particles, start, mut history) = match &config.restart {
        Some(file) => {
            let (particles, info) = read_snapshot::<2>(file).map_err(err)?;
            (particles, info, earlier_history(file, info.t))
        }
        None => {
            let mut particles = case.particles().map_err(err)?;
            let fluid = particles.get_mut("fluid").map_err(err)?;
            schemes::add_properties(config.scheme, config.turbulence.as_ref(), fluid).map_err(err)?;
            // The domain travels with the snapshots, for the analysis commands.
            let domain = case.domain().map_err(err)?;
            fluid.set_constant("domain_lo", domain.lo().as_slice().to_vec());
            fluid.set_constant("domain_hi", domain.hi().as_slice().to_vec());
            (particles, SolverInfo { t: 0.0, dt: 0.0, count: 0 }, Vec::new())
        }
    };
    let mut system = System::new(particles, case.domain().map_err(err)?, config.kernel.radius_scale()).map_err(err)?;
    system.set_neighbour_skin(config.skin * case.h()).map_err(err)?;
    let scheme = with_kernel!(config.kernel, |k| schemes::build::<2, _>(config.scheme, &parameters, k));
    let mut solver = if config.restart.is_some() {
        Solver::resume(system, scheme, start.t, start.count)
    } else {
        Solver::new(system, scheme)
    }
    .map_err(err)?;

    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // A second handler cannot be installed (tests run several runs in one process): then
        // Ctrl-C simply ends the process as usual.
        let _ = ctrlc::set_handler(move || stop.store(true, Ordering::SeqCst));
    }
    let mut output = Output::new(config)?;
    let output_times: Vec<f64> = (0..=config.outputs).map(|k| config.tf * k as f64 / config.outputs as f64).collect();
    let eps = 1e-9 * config.tf;
    if config.restart.is_none() {
        output.write(&mut solver, case, &mut history)?;
    }
    let progress = Progress::new(config.tf, solver.time(), config.quiet);
    let started = Instant::now();
    let first_step = solver.count();
    let mut stopped_early = false;
    let mut output_time = std::time::Duration::ZERO;
    while solver.time() < config.tf - eps {
        let next = output_times.iter().copied().find(|&t| t > solver.time() + eps).unwrap_or(config.tf);
        if let Err(e) = solver.step(next - solver.time()) {
            let last = output.last_snapshot().map(|f| format!("; the last good snapshot is {f}")).unwrap_or_default();
            return Err(format!("{e}{last}"));
        }
        progress.update(solver.time(), solver.count());
        let at_output = (solver.time() - next).abs() <= eps;
        let interrupted =
            stop.load(Ordering::SeqCst) || config.max_steps.is_some_and(|m| solver.count() - first_step >= m);
        if at_output || interrupted {
            let writing = Instant::now();
            output.write(&mut solver, case, &mut history)?;
            output_time += writing.elapsed();
            progress.line(history.last().expect("just written"), solver.count());
        }
        if interrupted {
            stopped_early = true;
            break;
        }
    }
    progress.finish();
    let wall_seconds = started.elapsed().as_secs_f64();
    let steps = solver.count() - first_step;
    let last = *history.last().ok_or("no output was written")?;
    let decay_rate = fitted_decay_rate(&history);
    let summary = Summary {
        case: "tgv2d".into(),
        scheme: config.scheme.to_string(),
        turbulence: config.turbulence.as_ref().map_or("none".into(), |t| t.model.to_string()),
        filter_width: config.turbulence.as_ref().map_or("none".into(), |t| t.filter_width.to_string()),
        kernel: config.kernel.to_string(),
        integrator: config.integrator.to_string(),
        nx: case.nx,
        re: case.re,
        hdx: case.hdx,
        c0: case.c0,
        perturb: case.perturb,
        particles: solver.system.particles().sets().iter().map(|s| s.len()).sum(),
        steps: solver.count(),
        t_final: solver.time(),
        dt: solver.dt(),
        threads: rayon::current_num_threads(),
        wall_seconds,
        ms_per_step: 1e3 * wall_seconds / steps.max(1) as f64,
        skin: config.skin,
        rebuilds: solver.system.rebuilds(),
        decay_rate,
        decay_rate_exact: case.decay_rate(),
        decay_rate_error: (decay_rate / case.decay_rate() - 1.0).abs(),
        l1_velocity_error: last.l1_velocity,
        kinetic_energy: last.kinetic_energy,
        max_velocity: last.max_velocity,
        l1_pressure_error: last.l1_pressure,
        linf_decay_error: history
            .iter()
            .map(|d| (d.max_velocity / d.max_velocity_exact - 1.0).abs())
            .fold(0.0, f64::max),
        mean_eddy_viscosity: last.mean_eddy_viscosity,
        max_eddy_viscosity: last.max_eddy_viscosity,
        stopped_early,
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
    };
    output.finish(&summary, &history, case)?;
    if stopped_early && stop.load(Ordering::SeqCst) {
        let last = output.last_snapshot().unwrap_or_default();
        return Err(format!(
            "stopped at t = {} after {} steps; the last snapshot is {last}",
            solver.time(),
            solver.count()
        ));
    }
    Ok((summary, history))
}

/// The diagnostics of the run a restart continues, from `diagnostics.csv` beside its snapshot.
fn earlier_history(snapshot: &Path, t: f64) -> Vec<Diagnostics> {
    let Some(csv) = snapshot.parent().map(|d| d.join("diagnostics.csv")) else {
        return Vec::new();
    };
    let Ok(text) = fs::read_to_string(csv) else {
        return Vec::new();
    };
    text.lines()
        .skip(1)
        .filter_map(|line| {
            let v: Vec<f64> = line.split(',').map(|c| c.trim().parse().ok()).collect::<Option<_>>()?;
            // Tables before the turbulence models had six columns.
            let v = if v.len() == 6 { [v, vec![0.0, 0.0]].concat() } else { v };
            (v.len() == 8 && v[0] <= t * (1.0 + 1e-12)).then(|| Diagnostics {
                t: v[0],
                kinetic_energy: v[1],
                max_velocity: v[2],
                max_velocity_exact: v[3],
                l1_velocity: v[4],
                l1_pressure: v[5],
                mean_eddy_viscosity: v[6],
                max_eddy_viscosity: v[7],
            })
        })
        .collect()
}

/// Snapshots, XDMF files and the diagnostics table in the output directory.
struct Output {
    dir: Option<PathBuf>,
    series: Vec<XdmfSnapshot>,
    last: Option<String>,
}

impl Output {
    fn new(config: &Config) -> Result<Self, String> {
        Ok(Output { dir: config.out.clone(), series: Vec::new(), last: None })
    }

    fn last_snapshot(&self) -> Option<String> {
        self.last.clone()
    }

    /// Diagnostics now; with an output directory, also a snapshot, its XDMF file, the series
    /// and the table, so a stopped run loses nothing written so far.
    fn write(
        &mut self,
        solver: &mut Solver<2>,
        case: &TaylorGreen2d,
        history: &mut Vec<Diagnostics>,
    ) -> Result<(), String> {
        let err = |e: sph_runtime::SphError| e.to_string();
        let fluid = solver.system.particles().get("fluid").map_err(err)?;
        history.push(case.diagnostics(fluid, solver.time()).map_err(err)?);
        let Some(dir) = &self.dir else { return Ok(()) };
        let info = SolverInfo { t: solver.time(), dt: solver.dt(), count: solver.count() };
        let particles: &Particles<2> = solver.system.particles();
        let name = snapshot_file_name("tgv2d", info.count);
        let file = dir.join(&name);
        write_snapshot(&file, particles, &info).map_err(err)?;
        write_xdmf(file.with_extension("xdmf"), &name, particles, &info).map_err(err)?;
        self.series.push(XdmfSnapshot::of(name, particles, &info));
        write_xdmf_series(dir.join("tgv2d.xdmf"), &self.series).map_err(err)?;
        write_table(&dir.join("diagnostics.csv"), history)?;
        self.last = Some(file.display().to_string());
        Ok(())
    }

    fn finish(&self, summary: &Summary, history: &[Diagnostics], case: &TaylorGreen2d) -> Result<(), String> {
        let Some(dir) = &self.dir else { return Ok(()) };
        let json = serde_json::to_string_pretty(summary).expect("summary serialises");
        fs::write(dir.join("summary.json"), json + "\n").map_err(|e| format!("cannot write summary.json: {e}"))?;
        plot::tgv2d(&dir.join("tgv2d.png"), history, case, &summary.scheme)
    }
}

fn write_table(path: &Path, history: &[Diagnostics]) -> Result<(), String> {
    let mut text = String::from(
        "t,kinetic_energy,max_velocity,max_velocity_exact,l1_velocity,l1_pressure,mean_eddy_viscosity,max_eddy_viscosity\n",
    );
    for d in history {
        text += &format!(
            "{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e}\n",
            d.t,
            d.kinetic_energy,
            d.max_velocity,
            d.max_velocity_exact,
            d.l1_velocity,
            d.l1_pressure,
            d.mean_eddy_viscosity,
            d.max_eddy_viscosity
        );
    }
    fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// A progress bar on a terminal; plain lines at each output when piped.
struct Progress {
    bar: Option<ProgressBar>,
    tf: f64,
    quiet: bool,
}

impl Progress {
    fn new(tf: f64, t: f64, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::new(1000);
            bar.set_style(
                ProgressStyle::with_template("{bar:40} t = {msg} [{elapsed} < {eta}]").expect("valid template"),
            );
            bar.set_position((1000.0 * t / tf) as u64);
            bar
        });
        Progress { bar, tf, quiet }
    }

    fn update(&self, t: f64, step: u64) {
        if let Some(bar) = &self.bar {
            bar.set_position((1000.0 * t / self.tf) as u64);
            bar.set_message(format!("{t:.4} / {} (step {step})", self.tf));
        }
    }

    fn line(&self, d: &Diagnostics, step: u64) {
        if self.bar.is_none() && !self.quiet {
            let mut out = std::io::stderr();
            let _ = writeln!(
                out,
                "t = {:.4} / {} step {step}: max|v| = {:.6} (exact {:.6}), L1 |v| = {:.3e}",
                d.t, self.tf, d.max_velocity, d.max_velocity_exact, d.l1_velocity
            );
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
