//! `sph run CASE [options]`: parses the options of the case, validates them, builds the
//! scheme named on the command line with its turbulence model, and hands both to the run
//! driver.

use clap::{Arg, ArgMatches, Args, Command, FromArgMatches};
use schemes::{
    BOUNDED_DENSITY_RELAXATION, PressureEquation, Projection, SchemeName, Turbulence, TurbulenceModel,
    VorticityCorrection, WallCondition,
};
use sph_runtime::solver::Remesh;

mod restart;

use crate::case::{Case, Values};
use crate::cases::{self, CaseEntry};
use crate::cli::RunArgs;
use crate::driver::{self, Outcome, Settings, Summary};

/// A run as the command line asked for it, parsed and checked.
pub struct Request {
    /// The case.
    pub case: &'static CaseEntry,
    /// The values of its parameters.
    pub values: Values,
    /// The scheme, its model and the settings.
    pub launch: Launch,
    /// Worker threads, when not all cores.
    pub threads: Option<usize>,
}

/// What the command line chose besides the case: the scheme, the turbulence model and the
/// driver's settings.
#[derive(Debug, Clone)]
pub struct Launch {
    /// The scheme.
    pub scheme: SchemeName,
    /// The turbulence model, if any.
    pub turbulence: Option<Turbulence>,
    /// The driver's settings.
    pub settings: Settings,
    /// Whether `--wall` was given (an error for a case without walls).
    pub wall_given: bool,
    /// The vorticity correction after every step, if any.
    pub vorticity_correction: Option<VorticityCorrection>,
    /// Remesh the fluid every this many steps, if given.
    pub remesh_every: Option<u64>,
    /// The mesh Smagorinsky constant of the remeshing, if any.
    pub remesh_smagorinsky: Option<f64>,
}

/// Why the words of `sph run` were not a run.
#[derive(Debug)]
pub enum ParseError {
    /// Help was asked for, or clap refused the words: clap prints it (`e.exit()`).
    Clap(clap::Error),
    /// `sph run` without a case: the general help, with the list of cases.
    Help(String),
    /// A value was wrong: one line for the user.
    Invalid(String),
}

impl std::fmt::Display for ParseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParseError::Clap(e) => write!(f, "{}", e.render().to_string().trim_end()),
            ParseError::Help(text) => f.write_str(text.trim_end()),
            ParseError::Invalid(message) => f.write_str(message),
        }
    }
}

/// The command of `sph run CASE`: the options every case has, with the case's defaults of
/// `--scheme` and `--tf`, and the case's parameters.
pub fn command(case: &CaseEntry) -> Command {
    let mut command = RunArgs::augment_args(Command::new(format!("sph run {}", case.name)))
        .about(case.about)
        .after_help("`sph cases` lists the cases.")
        .mut_arg("scheme", |a| a.default_value(case.default_scheme).required(false))
        .mut_arg("tf", |a| a.default_value(case.default_tf).required(false))
        .mut_arg("rows_per_output", |a| a.default_value(case.default_rows_per_output));
    for parameter in case.parameters {
        let mut arg = Arg::new(parameter.name)
            .long(parameter.flag())
            .help(parameter.help)
            .value_name(parameter.flag().to_uppercase())
            .allow_negative_numbers(true)
            .help_heading(format!("Parameters of {}", case.name));
        if let Some(default) = parameter.default {
            arg = arg.default_value(default);
        }
        command = command.arg(arg);
    }
    command
}

/// The general help of `sph run`, with the list of cases.
fn general_help() -> String {
    format!(
        "Runs a benchmark case.\n\nUsage: sph run CASE [OPTIONS]\n\n`sph run CASE --help` lists the case's options \
         and parameters with their defaults.\n\nCases:\n{}",
        cases::list()
    )
}

/// Parses the words after `sph run`.
pub fn parse(args: &[String]) -> Result<Request, ParseError> {
    let Some(name) = args.first().filter(|a| !a.starts_with('-')) else {
        return Err(ParseError::Help(general_help()));
    };
    let case = cases::find(name).map_err(ParseError::Invalid)?;
    let matches_of = |words: &[String]| {
        command(case)
            .try_get_matches_from(std::iter::once(format!("sph run {name}")).chain(words.iter().cloned()))
            .map_err(ParseError::Clap)
    };
    let mut matches = matches_of(&args[1..])?;
    if let Some(file) = matches.get_one::<std::path::PathBuf>("restart").filter(|f| f.is_file()).cloned() {
        let words = restart::continued(case, &args[1..], &matches, &file).map_err(ParseError::Invalid)?;
        matches = matches_of(&words)?;
    }
    let run = RunArgs::from_arg_matches(&matches).map_err(ParseError::Clap)?;
    let values = case_values(case, &matches).map_err(ParseError::Invalid)?;
    let mut launch = launch_of(&run).map_err(ParseError::Invalid)?;
    launch.settings.record = restart::record(case, &matches, launch.settings.integrator.name());
    Ok(Request { case, values, launch, threads: run.threads })
}

fn case_values(case: &CaseEntry, matches: &ArgMatches) -> Result<Values, String> {
    let given: Vec<(&str, &str)> = case
        .parameters
        .iter()
        .filter_map(|p| matches.get_one::<String>(p.name).map(|v| (p.name, v.as_str())))
        .collect();
    Values::parse(case.parameters, given)
}

fn launch_of(args: &RunArgs) -> Result<Launch, String> {
    let scheme: SchemeName = args.scheme.parse()?;
    if matches!(scheme, SchemeName::DeltaLes | SchemeName::LesSph) && args.filter_width.is_some() {
        return Err(format!("--filter-width: the scheme `{scheme}` has its own length, l = 2h"));
    }
    if let Some(factor) = args.background_pressure {
        if !matches!(scheme, SchemeName::Edac | SchemeName::Tvf) {
            return Err(format!(
                "--background-pressure is a setting of the transport-velocity schemes (edac, tvf), not of `{scheme}`"
            ));
        }
        if !(factor.is_finite() && factor >= 0.0) {
            return Err(format!("--background-pressure {factor}: must be a multiple of ρ0 c0² that is 0 or more"));
        }
    }
    let kernel = args.kernel.parse().map_err(|e: sph_runtime::SphError| e.to_string())?;
    let integrator = match &args.integrator {
        Some(name) => name.parse()?,
        None => scheme.default_integrator(),
    };
    if !scheme.takes_integrator(integrator) {
        return Err(format!(
            "--integrator {integrator}: the scheme `{scheme}` is a fractional step of its own (predictor, pressure \
             equation, correction), first order in time, and runs with `--integrator {}` only",
            scheme.default_integrator()
        ));
    }
    let projection = projection(scheme, args)?;
    let turbulence = turbulence(args)?;
    let wall: WallCondition = args.wall.as_deref().map(str::parse).transpose()?.unwrap_or_default();
    let mut settings = Settings::new(args.tf);
    settings.kernel = kernel;
    settings.integrator = integrator;
    settings.outputs = args.outputs;
    settings.rows_per_output = args.rows_per_output;
    settings.out = args.out.clone();
    settings.restart = args.restart.clone();
    settings.overwrite = args.overwrite;
    settings.max_steps = args.max_steps;
    settings.dt = args.dt;
    settings.quiet = args.quiet;
    settings.skin = args.skin;
    settings.scalar = args.scalar;
    settings.wall = wall;
    settings.projection = projection;
    settings.background_pressure = args.background_pressure;
    // δ-LES-SPH's closure, as a scheme or as EDAC's model, has the length l = 2h, not Δ.
    let closure = matches!(scheme, SchemeName::DeltaLes | SchemeName::LesSph)
        || turbulence.as_ref().is_some_and(|t| t.model == TurbulenceModel::DeltaLes);
    if closure {
        settings.labels = vec![("turbulence".into(), "delta-les".into()), ("filter_width".into(), "2h".into())];
    } else if let Some(t) =
        turbulence.as_ref().filter(|t| matches!(t.model, TurbulenceModel::SphEpsilon | TurbulenceModel::SphAlpha))
    {
        settings.labels = vec![
            ("turbulence".into(), t.model.to_string()),
            ("filter_width".into(), "none".into()),
            ("epsilon".into(), t.epsilon.to_string()),
        ];
    } else if let Some(t) = &turbulence {
        settings.labels =
            vec![("turbulence".into(), t.model.to_string()), ("filter_width".into(), t.filter_width.to_string())];
    } else {
        settings.labels = vec![("turbulence".into(), "none".into()), ("filter_width".into(), "none".into())];
    }
    if scheme == SchemeName::Isph {
        settings.labels.push(("pressure_equation".into(), projection.equation.to_string()));
        settings.labels.push(("pressure_tolerance".into(), projection.tolerance.to_string()));
        let relaxation = match projection.density_relaxation {
            Some(alpha) => alpha.to_string(),
            None => format!("{BOUNDED_DENSITY_RELAXATION} with walls or a free surface, else 0"),
        };
        settings.labels.push(("density_relaxation".into(), relaxation));
    }
    if let Some(constant) = turbulence.as_ref().and_then(|t| t.constant) {
        settings.labels.push(("model_constant".into(), constant.to_string()));
    }
    if let Some(factor) = args.background_pressure {
        settings.labels.push(("background_pressure".into(), format!("{factor} rho0 c0^2")));
    }
    settings.title = turbulence.as_ref().map(|t| format!("{scheme}+{}", t.model));
    let vorticity_correction = match args.vorticity_correction {
        None => None,
        Some(alpha) if alpha.is_finite() && alpha >= 0.0 => {
            settings.labels.push(("vorticity_correction".into(), alpha.to_string()));
            let title = settings.title.take().unwrap_or_else(|| scheme.to_string());
            settings.title = Some(format!("{title}, vorticity correction {alpha}"));
            Some(VorticityCorrection { alpha })
        }
        Some(alpha) => {
            return Err(format!("--vorticity-correction {alpha}: the strength α must be 0 or more (0: none)"));
        }
    };
    if let Some(every) = args.remesh_every {
        if every == 0 {
            return Err("--remesh-every 0: remeshing needs a period of at least one step".into());
        }
        settings.labels.push(("remesh_every".into(), every.to_string()));
        let title = settings.title.take().unwrap_or_else(|| scheme.to_string());
        settings.title = Some(format!("{title}, remeshed every {every}"));
    }
    match (args.remesh_smagorinsky, args.remesh_every) {
        (Some(cs), _) if !(cs.is_finite() && cs >= 0.0) => {
            return Err(format!("--remesh-smagorinsky {cs}: the constant C_s must be 0 or more"));
        }
        (Some(cs), None) => {
            return Err(format!(
                "--remesh-smagorinsky {cs}: the mesh diffusion acts at each remeshing; give --remesh-every N too"
            ));
        }
        (Some(cs), Some(_)) => settings.labels.push(("remesh_smagorinsky".into(), cs.to_string())),
        (None, _) => {}
    }
    Ok(Launch {
        scheme,
        turbulence,
        settings,
        wall_given: args.wall.is_some(),
        vorticity_correction,
        remesh_every: args.remesh_every,
        remesh_smagorinsky: args.remesh_smagorinsky,
    })
}

/// How ISPH solves for the pressure, from `--pressure-equation` and `--pressure-tolerance`
/// (settings of isph alone).
fn projection(scheme: SchemeName, args: &RunArgs) -> Result<Projection, String> {
    let mut projection = Projection::default();
    let given = [
        (args.pressure_equation.is_some(), "--pressure-equation"),
        (args.pressure_tolerance.is_some(), "--pressure-tolerance"),
        (args.density_relaxation.is_some(), "--density-relaxation"),
    ];
    if scheme != SchemeName::Isph {
        if let Some((_, option)) = given.iter().find(|(given, _)| *given) {
            return Err(format!(
                "{option} is a setting of the incompressible scheme's pressure solve (`--scheme isph`), not of `{scheme}`"
            ));
        }
        return Ok(projection);
    }
    if let Some(name) = &args.pressure_equation {
        projection.equation = name.parse()?;
    }
    if let Some(tolerance) = args.pressure_tolerance {
        if !(tolerance.is_finite() && tolerance > 0.0 && tolerance < 1.0) {
            return Err(format!(
                "--pressure-tolerance {tolerance}: the relative residual at which the solve stops, between 0 and 1 (1e-8 by default)"
            ));
        }
        projection.tolerance = tolerance;
    }
    if let Some(alpha) = args.density_relaxation {
        if !(alpha.is_finite() && (0.0..=1.0).contains(&alpha)) {
            return Err(format!(
                "--density-relaxation {alpha}: the relaxation α of the density error is between 0 (none) and 1"
            ));
        }
        if projection.equation == PressureEquation::DensityInvariant && alpha > 0.0 {
            return Err(format!(
                "--density-relaxation {alpha} relaxes the divergence-free pressure equation toward density \
                 invariance; the density-invariant form is there already"
            ));
        }
        projection.density_relaxation = Some(alpha);
    }
    Ok(projection)
}

/// The turbulence model of the arguments, `None` for `--turbulence none`.
fn turbulence(args: &RunArgs) -> Result<Option<Turbulence>, String> {
    if args.turbulence == "none" {
        // A model's setting without the model would be ignored: the run would not be the one
        // asked for.
        let given = [
            (args.filter_width.is_some(), "--filter-width"),
            (args.model_constant.is_some(), "--model-constant"),
            (args.mixing_length.is_some(), "--mixing-length"),
            (args.initial_k.is_some(), "--initial-k"),
            (args.initial_epsilon.is_some(), "--initial-epsilon"),
            (args.langevin_seed.is_some(), "--langevin-seed"),
            (args.epsilon.is_some(), "--epsilon"),
            (args.gradient_correction, "--gradient-correction"),
        ];
        if let Some((_, option)) = given.iter().find(|(given, _)| *given) {
            return Err(format!(
                "{option} is a setting of a turbulence model, and the run has none: give --turbulence MODEL (`sph run CASE --help` lists them)"
            ));
        }
        return Ok(None);
    }
    let model: TurbulenceModel = args.turbulence.parse()?;
    let mut turbulence = Turbulence::new(model);
    if let Some(width) = &args.filter_width {
        match model {
            TurbulenceModel::DeltaLes => {
                return Err(format!("--filter-width {width}: δ-LES-SPH's terms have their own length, l = 2h"));
            }
            TurbulenceModel::SphEpsilon | TurbulenceModel::SphAlpha => {
                return Err(format!(
                    "--filter-width {width}: `{model}` smooths over the kernel's support; it has no filter width"
                ));
            }
            _ => turbulence.filter_width = width.parse()?,
        }
    }
    if let Some(value) = args.model_constant {
        let Some((name, default)) = model.constant() else {
            let with: Vec<&str> =
                TurbulenceModel::ALL.iter().filter(|m| m.constant().is_some()).map(|m| m.name()).collect();
            return Err(format!(
                "--model-constant {value}: `{model}` has no constant to set (the models with one: {})",
                with.join(", ")
            ));
        };
        if !(value.is_finite() && value > 0.0) {
            return Err(format!("--model-constant {value}: {name} of `{model}` must be positive (default {default})"));
        }
        turbulence.constant = Some(value);
    }
    let regularised = matches!(model, TurbulenceModel::SphEpsilon | TurbulenceModel::SphAlpha);
    if args.gradient_correction && regularised {
        return Err(format!("--gradient-correction: `{model}` takes no velocity gradient"));
    }
    turbulence.corrected_gradient = args.gradient_correction;
    if let Some(epsilon) = args.epsilon {
        if !regularised {
            return Err(format!("--epsilon is a setting of `--turbulence sph-eps` and `sph-alpha`, not of `{model}`"));
        }
        if !(0.0..=1.0).contains(&epsilon) {
            return Err(format!(
                "--epsilon {epsilon}: the smoothing of `{model}` must be in [0, 1] (0: none, 1: the most)"
            ));
        }
        turbulence.epsilon = epsilon;
    }
    if let Some(length) = args.mixing_length {
        if !matches!(model, TurbulenceModel::MixingLength | TurbulenceModel::Langevin) {
            return Err(format!(
                "--mixing-length is a setting of `--turbulence mixing-length` and `langevin`, not of `{model}`"
            ));
        }
        if !(length.is_finite() && length > 0.0) {
            return Err(format!("--mixing-length {length}: must be a positive length"));
        }
        turbulence.mixing_length = Some(length);
    }
    for (value, option, what) in
        [(args.initial_k, "--initial-k", "k"), (args.initial_epsilon, "--initial-epsilon", "ε")]
    {
        let Some(value) = value else { continue };
        if !matches!(model, TurbulenceModel::KEpsilon | TurbulenceModel::Langevin) {
            return Err(format!("{option} is a setting of `--turbulence k-epsilon` and `langevin`, not of `{model}`"));
        }
        if !(value.is_finite() && value > 0.0) {
            return Err(format!("{option} {value}: the initial {what} must be positive (k-ε divides by both)"));
        }
    }
    turbulence.initial_k = args.initial_k;
    turbulence.initial_epsilon = args.initial_epsilon;
    if let Some(seed) = args.langevin_seed {
        if model != TurbulenceModel::Langevin {
            return Err(format!("--langevin-seed is a setting of `--turbulence langevin`, not of `{model}`"));
        }
        turbulence.seed = seed;
    }
    if model == TurbulenceModel::Sigma {
        eprintln!("note: the σ-model is identically zero in 2D (σ₃ = 0): the run is the laminar one")
    }
    Ok(Some(turbulence))
}

/// Runs `case` with the scheme and model of `launch`: what every entry of
/// [`cases::ALL`] calls.
pub fn launch<const D: usize, C: Case<D>>(case: &C, launch: &Launch) -> Result<Outcome, String>
where
    schemes::Dim<D>: schemes::Compiled<D>,
{
    let fluid = case.fluid();
    if launch.wall_given && fluid.solids.is_empty() {
        return Err(format!("--wall: the case `{}` has no walls", case.name()));
    }
    let walled_box = if fluid.solids.is_empty() { None } else { case.walled_box() };
    if launch.remesh_every.is_some() {
        if fluid.free_surface {
            return Err(format!(
                "--remesh-every: the case `{}` has a free surface, where M4′'s negative lobe would drop mass and the \
                 lattice would blur the surface (remeshing takes flows that fill a periodic or walled box)",
                case.name()
            ));
        }
        if !fluid.solids.is_empty() && walled_box.is_none() {
            return Err(format!(
                "--remesh-every: the case `{}` has walls that are not the faces of a box, and the lattice would put \
                 fluid particles inside them (remeshing takes flows in a periodic box or in a box with plane walls \
                 that the case names, with bodies inside or not)",
                case.name()
            ));
        }
    }
    if let Some(t) = &launch.turbulence
        && t.model == TurbulenceModel::WallSmagorinsky
        && fluid.solids.is_empty()
    {
        eprintln!(
            "note: {} has no walls, so d_wall is beyond reach and the wall-damped model is Smagorinsky with C_s = 0.1",
            case.name()
        );
    }
    let mut settings = launch.settings.clone();
    if !fluid.solids.is_empty() {
        settings.labels.push(("wall".into(), settings.wall.to_string()));
    }
    let parameters = driver::fluid_parameters(&fluid, case.time_step(), &settings);
    schemes::check(launch.scheme, &parameters, launch.turbulence.as_ref())?;
    let (scheme, turbulence, kernel) = (launch.scheme, launch.turbulence.as_ref(), settings.kernel);
    let (correction, remesh_every, smagorinsky) =
        (launch.vorticity_correction, launch.remesh_every, launch.remesh_smagorinsky);
    driver::run(case, &settings, |p| {
        let mut built = schemes::build_named::<D>(scheme, p, kernel, turbulence);
        if let Some(correction) = &correction {
            correction.add_to(&mut built, p, kernel);
        }
        if let Some(every) = remesh_every {
            let mut remesh = Remesh::new(&p.fluid, every, p.dx);
            if let Some(cs) = smagorinsky {
                remesh = remesh.with_mesh_smagorinsky(cs);
            }
            built.post_step.push(Box::new(match walled_box {
                // The solids inside the box are bodies; the walls beyond it, the lattice's fold.
                Some(walls) => remesh.within(walls).around(p.solids.clone()),
                None => remesh,
            }));
        }
        built
    })
}

/// Runs a parsed request (on the global thread pool).
pub fn simulate(request: &Request) -> Result<Outcome, String> {
    (request.case.launch)(&request.values, &request.launch)
}

/// Runs the command line `line` ("sph run tgv2d --nx 16 ...") and returns its summary: the
/// tests' and the studies' way in. A parse error is its message.
pub fn simulate_line(line: &str) -> Result<Summary, String> {
    Ok(simulate_line_with_history(line)?.summary)
}

/// As [`simulate_line`], with the diagnostics at every output.
pub fn simulate_line_with_history(line: &str) -> Result<Outcome, String> {
    let words: Vec<String> = line.split_whitespace().map(str::to_owned).collect();
    let Some(start) = words.iter().position(|w| w == "run") else {
        return Err(format!("not a run command: {line}"));
    };
    let request = parse(&words[start + 1..]).map_err(|e| e.to_string())?;
    simulate(&request)
}

/// `sph run` from the command line: parses (clap prints help and its own errors), runs on
/// the thread pool asked for, and prints the summary.
pub fn run(args: &[String]) -> Result<(), String> {
    let request = match parse(args) {
        Ok(request) => request,
        Err(ParseError::Clap(e)) => e.exit(),
        Err(ParseError::Help(text)) => {
            print!("{text}");
            return Ok(());
        }
        Err(ParseError::Invalid(message)) => return Err(message),
    };
    let outcome = match request.threads {
        Some(threads) => rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| format!("--threads {threads}: {e}"))?
            .install(|| simulate(&request))?,
        None => simulate(&request)?,
    };
    if crate::ranks::is_lead() {
        println!("{}", outcome.summary.to_json());
    }
    Ok(())
}
