//! The command line: `sph run CASE [options]`, the analysis commands and `sph study`.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

/// Smoothed particle hydrodynamics for turbulence research.
#[derive(Debug, Parser)]
#[command(name = "sph", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Runs a benchmark case: `sph run CASE [options]`; `sph run CASE --help` lists the
    /// case's parameters with their defaults.
    Run(RunCommand),
    /// Lists the cases, one line each.
    Cases,
    /// The kinetic-energy spectrum of a snapshot (a file, or the last one in a directory).
    Spectrum(SpectrumArgs),
    /// The finite-time Lyapunov exponent between two snapshots of a run.
    Ftle(FtleArgs),
    /// Every model of a family side by side on its benchmarks: plots and tables.
    #[command(subcommand)]
    Study(Study),
}

/// The studies of `sph study`.
#[derive(Debug, Clone, Subcommand)]
pub enum Study {
    /// Every eddy-viscosity model on the chosen schemes, on tgv2d at a turbulent and a laminar
    /// Reynolds number.
    EddyViscosity(EddyViscosityArgs),
    /// The Lagrangian LES family (δ-LES-SPH, Di Mascio's LES-SPH), δ⁺-SPH, EDAC and EDAC with
    /// every eddy-viscosity model on forced-tgv2d at each Reynolds number and on shear-layer.
    ///
    /// The runs by default: delta-les, les-sph, delta-plus, edac, edac with every LES
    /// eddy-viscosity model but σ (zero in 2D) and edac+delta-les.
    Les(LesStudyArgs),
    /// The regularised and vortex-based models (SPH-ε, SPH-α, mSPH, vorticity correction,
    /// remeshed SPH) beside their base schemes on tgv2d, shear-layer and driven-box, at two
    /// resolutions: does a model at 2Δx keep the large scales of the base scheme at Δx?
    ///
    /// The runs by default: delta-plus (the reference), delta-plus+sph-eps at ε = 0.2, 0.5
    /// and 0.8, delta-plus+sph-alpha at ε = 0.5, tvf (mSPH) at background pressure 1,
    /// delta-plus with the vorticity correction α = 0.01, wcsph, and wcsph remeshed every step.
    Regularised(RegularisedStudyArgs),
}

/// The options every family study shares: which runs, to when, how many rows, threads.
#[derive(Debug, Clone, Args)]
pub struct StudyRuns {
    /// The runs, comma-separated: a scheme (`delta-les`), a scheme and its model
    /// (`edac+smagorinsky`), either followed by further options of `sph run` as `@flag=value`
    /// (`delta-plus+sph-eps@epsilon=0.2`, `wcsph@remesh-every=1`); the first is the
    /// reference of the resolution comparison (default: the family's, listed above).
    #[arg(long)]
    pub entries: Option<String>,
    /// Final time of every run (default: each case's, or the family's for a case it runs
    /// shorter: driven-box to 5 in `regularised`).
    #[arg(long)]
    pub tf: Option<f64>,
    /// Diagnostics rows over each run (the snapshots are four: the spectra and vorticity
    /// figures use the last).
    #[arg(long, default_value_t = 60)]
    pub rows: u64,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true, value_parser = threads)]
    pub threads: Option<usize>,
}

/// `sph study les`.
#[derive(Debug, Clone, Args)]
pub struct LesStudyArgs {
    /// Particles per side of every run; several, comma-separated, for the resolution
    /// comparison.
    #[arg(long, default_value = "64")]
    pub nx: String,
    /// The Reynolds numbers of forced-tgv2d, comma-separated.
    #[arg(long, default_value = "1e4,1e5,1e6")]
    pub re: String,
    /// The cases, comma-separated: forced-tgv2d, shear-layer.
    #[arg(long, default_value = "forced-tgv2d,shear-layer")]
    pub cases: String,
    /// Where the plots, the tables and every run's own directory (`runs/`) go. A run whose
    /// directory holds the record of the same command is not run again: a stopped study
    /// continues where it was.
    #[arg(long, default_value = "out/study-les")]
    pub out: PathBuf,
    /// The runs and their settings.
    #[command(flatten)]
    pub runs: StudyRuns,
}

/// `sph study regularised`.
#[derive(Debug, Clone, Args)]
pub struct RegularisedStudyArgs {
    /// Particles per side of every run, comma-separated: the resolution comparison sets the
    /// coarsest against the finest.
    #[arg(long, default_value = "64,32")]
    pub nx: String,
    /// The Reynolds numbers of tgv2d, comma-separated (shear-layer and driven-box keep
    /// their own).
    #[arg(long, default_value = "1e4")]
    pub re: String,
    /// The cases, comma-separated: tgv2d, shear-layer, driven-box.
    #[arg(long, default_value = "tgv2d,shear-layer,driven-box")]
    pub cases: String,
    /// Where the plots, the tables and every run's own directory (`runs/`) go. A run whose
    /// directory holds the record of the same command is not run again: a stopped study
    /// continues where it was.
    #[arg(long, default_value = "out/study-regularised")]
    pub out: PathBuf,
    /// The runs and their settings.
    #[command(flatten)]
    pub runs: StudyRuns,
}

/// `sph study eddy-viscosity`.
#[derive(Debug, Clone, Args)]
pub struct EddyViscosityArgs {
    /// The schemes, comma-separated.
    #[arg(long, default_value = "edac,tvf")]
    pub schemes: String,
    /// Particles per side.
    #[arg(long, default_value_t = 64)]
    pub nx: u64,
    /// The turbulent Reynolds number.
    #[arg(long, default_value_t = 10000.0)]
    pub re: f64,
    /// The laminar Reynolds number, for the models' effect on a laminar vortex.
    #[arg(long, default_value_t = 100.0)]
    pub laminar_re: f64,
    /// The mixing length L_m of the mixing-length runs: by default 0.045, Escudier's 0.09 of a
    /// free shear flow's width with the vortex cell's 0.5 as the width.
    #[arg(long, default_value_t = 0.045)]
    pub mixing_length: f64,
    /// Final time.
    #[arg(long, default_value_t = 2.0)]
    pub tf: f64,
    /// Diagnostics rows over each run.
    #[arg(long, default_value_t = 40)]
    pub outputs: u64,
    /// Where the plots and tables go.
    #[arg(long, default_value = "out/study-eddy-viscosity")]
    pub out: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true, value_parser = threads)]
    pub threads: Option<usize>,
}

/// `sph ftle`.
#[derive(Debug, Clone, Args)]
pub struct FtleArgs {
    /// The run directory.
    pub dir: PathBuf,
    /// Time of the reference snapshot.
    #[arg(long, allow_negative_numbers = true)]
    pub from: f64,
    /// Time of the deformed snapshot (later: forward FTLE; earlier: backward).
    #[arg(long, allow_negative_numbers = true)]
    pub to: f64,
    /// The kernel of the deformation gradient.
    #[arg(long, default_value = "quintic")]
    pub kernel: String,
    /// The particle set.
    #[arg(long, default_value = "fluid")]
    pub set: String,
    /// Where the field and the PNG go (default: the run directory).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `sph spectrum`.
#[derive(Debug, Clone, Args)]
pub struct SpectrumArgs {
    /// A snapshot file, or a run directory (its last snapshot).
    pub path: PathBuf,
    /// Interpolation onto the grid: sph, shepard, mls, m4.
    #[arg(long, default_value = "mls")]
    pub method: String,
    /// Grid nodes per axis.
    #[arg(long, default_value_t = 128)]
    pub grid: usize,
    /// The kernel of the SPH, Shepard and MLS interpolation (the run's, normally).
    #[arg(long, default_value = "quintic")]
    pub kernel: String,
    /// The particle set.
    #[arg(long, default_value = "fluid")]
    pub set: String,
    /// The vector property.
    #[arg(long, default_value = "v")]
    pub property: String,
    /// Lower corner of the periodic box, on every axis (default: as the run stored it).
    #[arg(long, allow_negative_numbers = true)]
    pub lo: Option<f64>,
    /// Upper corner of the periodic box, on every axis.
    #[arg(long, allow_negative_numbers = true)]
    pub hi: Option<f64>,
    /// Fit range of the slope, in shells: K_MIN K_MAX (default 2 to half the complete shells).
    #[arg(long, num_args = 2, value_names = ["K_MIN", "K_MAX"])]
    pub fit: Option<Vec<f64>>,
    /// Where the CSV and the PNG go (default: beside the snapshot).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// A count option's value: a whole number ≥ 0, with a message that says so (not clap's tip
/// about `--` for a negative one).
pub fn count(text: &str) -> Result<u64, String> {
    text.parse().map_err(|_| format!("must be a whole number ≥ 0, not `{}`", shortened(text)))
}

/// A thread count: a whole number ≥ 1.
pub fn threads(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(0) => Err("at least one thread is needed".into()),
        Ok(n) => Ok(n),
        Err(_) => Err(format!("must be a whole number ≥ 1, not `{}`", shortened(text))),
    }
}

/// At most 40 characters of `text`, for messages that echo a value.
fn shortened(text: &str) -> String {
    match text.char_indices().nth(40) {
        Some((end, _)) => format!("{}…", &text[..end]),
        None => text.to_string(),
    }
}

/// `sph run CASE ...` as typed: the case decides which options there are, so the words are
/// parsed by [`crate::run::parse`] once the case is known.
#[derive(Debug, Clone, Args)]
#[command(disable_help_flag = true)]
pub struct RunCommand {
    /// The case and its options.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true, num_args = 0..)]
    pub args: Vec<String>,
}

/// The options of `sph run` that every case has; the case adds its own parameters, and sets
/// the defaults of `--scheme` and `--tf`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// The scheme: wcsph, edac, tvf, delta-plus, delta-les, les-sph, isph.
    #[arg(long)]
    pub scheme: String,
    /// Final time.
    #[arg(long, allow_negative_numbers = true)]
    pub tf: f64,
    /// Smoothing kernel: cubic, quintic, wendland-c2, wendland-c4, wendland-c6, gaussian.
    #[arg(long, default_value = "quintic")]
    pub kernel: String,
    /// A fixed time step instead of the case's.
    #[arg(long, allow_negative_numbers = true)]
    pub dt: Option<f64>,
    /// Turbulence model: none, mixing-length, smagorinsky, sps, wall-smagorinsky, wale, sigma,
    /// smag-mcg, delta-les (on edac), sph-eps and sph-alpha (on wcsph and delta-plus),
    /// k-epsilon, langevin.
    #[arg(long, default_value = "none")]
    pub turbulence: String,
    /// Filter width Δ of the turbulence model: dx (the particle spacing, the default),
    /// dx-sqrt-d (DualSPHysics' Δx/√d) or h.
    #[arg(long)]
    pub filter_width: Option<String>,
    /// The model's constant: C_s of smagorinsky, sps and smag-mcg (default 0.12) and of
    /// wall-smagorinsky (0.1), C_w of wale (0.325), C_σ of sigma (1.35).
    #[arg(long, allow_negative_numbers = true)]
    pub model_constant: Option<f64>,
    /// Mixing length L_m of the mixing-length model, a length of the flow (required by it).
    #[arg(long, allow_negative_numbers = true)]
    pub mixing_length: Option<f64>,
    /// The k-ε model's initial k where the case sets none (default 3/2 (I U)², I = 5 %); with
    /// --initial-epsilon, the Langevin model's fixed k.
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub initial_k: Option<f64>,
    /// The k-ε model's initial ε where the case sets none (default C_μ k²/(10 ν)).
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    pub initial_epsilon: Option<f64>,
    /// The seed of the Langevin model's random draws (default 1).
    #[arg(long, value_name = "S")]
    pub langevin_seed: Option<u64>,
    /// The smoothing ε of SPH-ε and SPH-α, in [0, 1] (default 0.8, Monaghan 2017's for SPH-ε).
    #[arg(long, allow_negative_numbers = true)]
    pub epsilon: Option<f64>,
    /// Use the Bonet–Lok corrected kernel gradient for the model's velocity gradient.
    #[arg(long)]
    pub gradient_correction: bool,
    /// The background pressure of edac and tvf (the survey's mSPH) as a multiple of ρ0 c0²
    /// (default 1, PySPH's p_b = ρ0 c0²).
    #[arg(long, allow_negative_numbers = true)]
    pub background_pressure: Option<f64>,
    /// Liu et al.'s vorticity correction of strength ALPHA ≥ 0 after every step, on any
    /// scheme (its stream function by FFT in periodic boxes, by the free-space Biot–Savart sum
    /// in boxes bounded on every side, by the sum over a row of images in a 2D channel).
    #[arg(long, value_name = "ALPHA", allow_negative_numbers = true)]
    pub vorticity_correction: Option<f64>,
    /// Remeshed SPH: every N steps, replace the fluid particles by the nodes of a lattice of
    /// the particle spacing, mass and momentum carried with M4′ (periodic boxes, and boxes
    /// with plane walls, bodies inside or not).
    #[arg(long, value_name = "N")]
    pub remesh_every: Option<u64>,
    /// With --remesh-every: Obeidat & Bordas's mesh Smagorinsky diffusion of the velocity on
    /// the lattice at each remeshing, with constant C_s.
    #[arg(long, value_name = "CS", allow_negative_numbers = true)]
    pub remesh_smagorinsky: Option<f64>,
    /// The condition at the case's walls: no-slip or free-slip (cases with walls only).
    #[arg(long)]
    pub wall: Option<String>,
    /// Integrator: euler, pec, epec, rk2, rk4, verlet (default: the scheme's, pec; rk4 for
    /// delta-les and les-sph; isph takes euler only).
    #[arg(long)]
    pub integrator: Option<String>,
    /// The right-hand side of isph's pressure equation: divergence-free (Cummins & Rudman,
    /// the default) or density-invariant (Shao & Lo).
    #[arg(long)]
    pub pressure_equation: Option<String>,
    /// The relative residual at which isph's pressure solve stops (default 1e-8).
    #[arg(long, allow_negative_numbers = true)]
    pub pressure_tolerance: Option<f64>,
    /// α of isph's divergence-free pressure equation relaxed toward density invariance
    /// (Asai et al. 2012): (∇·u*)/Δt + α (n₀ − n*)/(n₀ Δt²), n the number density; 0 for none (default 0.05 with
    /// walls or a free surface, 0 in a periodic box).
    #[arg(long, value_name = "ALPHA", allow_negative_numbers = true)]
    pub density_relaxation: Option<f64>,
    /// Output directory (snapshots, summary.json, plots).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Number of snapshots and diagnostics rows over the run.
    #[arg(long, default_value_t = 20, allow_negative_numbers = true, value_parser = count)]
    pub outputs: u64,
    /// Diagnostics rows per snapshot (rows between snapshots, for histories finer than the
    /// snapshots: 3D snapshots are large).
    #[arg(long, default_value_t = 1, allow_negative_numbers = true, value_parser = count)]
    pub rows_per_output: u64,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true, value_parser = threads)]
    pub threads: Option<usize>,
    /// Continue from a snapshot written by an earlier run: its settings are the run's (an
    /// option that contradicts one is an error).
    #[arg(long)]
    pub restart: Option<PathBuf>,
    /// Replace the files of another run in `--out` (a directory holding them is refused
    /// otherwise, unless the run continues that run with `--restart`).
    #[arg(long)]
    pub overwrite: bool,
    /// No progress bar or progress lines (for studies that run many cases).
    #[arg(long)]
    pub quiet: bool,
    /// Stop after this many steps (for benchmarks and tests).
    #[arg(long, allow_negative_numbers = true, value_parser = count)]
    pub max_steps: Option<u64>,
    /// Neighbour skin, as a fraction of h: neighbour lists reach this much farther than the
    /// support and are kept until a particle has moved half of it (0: rebuilt every step).
    #[arg(long, default_value_t = 0.2, allow_negative_numbers = true)]
    pub skin: f64,
    /// Run every pair loop one neighbour at a time, as the equations are written, instead of
    /// four at once where they allow it (the results differ by round-off: for comparison).
    #[arg(long)]
    pub scalar: bool,
}
