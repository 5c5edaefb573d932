//! `sph spectrum`: the kinetic-energy spectrum of a snapshot (survey §3.2): the velocity
//! interpolated onto a uniform grid (SPH, Shepard, MLS or remeshed M4'), its FFT summed over
//! shells, a slope fit, a CSV table and a log-log plot with the reference slope and the
//! kernel wavenumber k_R = 2π/(support radius) marked.

use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use sph_runtime::analysis::fit::fit_slope;
use sph_runtime::analysis::grid::Grid;
use sph_runtime::analysis::interpolate::{Method, ParticleField, interpolate};
use sph_runtime::analysis::spectrum::{EnergySpectrum, energy_spectrum, kernel_wavenumber};
use sph_runtime::io::{read_layout, read_snapshot};
use sph_runtime::solver::first_non_finite;
use sph_runtime::{Kernel, KernelKind, Vector, with_kernel_or_any};

use crate::cli::SpectrumArgs;
use crate::plot;

/// What one spectrum came to.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SpectrumSummary {
    /// The snapshot.
    pub snapshot: String,
    /// Interpolation rule.
    pub method: String,
    /// Grid nodes per axis.
    pub grid: usize,
    /// The time of the snapshot.
    pub t: f64,
    /// Σ E(k), the mean kinetic energy of the gridded field.
    pub total_energy: f64,
    /// The fitted slope over [k_min, k_max] (in units of the fundamental wavenumber).
    pub slope: f64,
    /// The fit range.
    pub fit_range: [f64; 2],
    /// k_R / Δk.
    pub kernel_wavenumber: f64,
    /// Seconds spent interpolating.
    pub interpolation_seconds: f64,
    /// Seconds spent in the FFT and the shell sums.
    pub fft_seconds: f64,
    /// The CSV written.
    pub csv: String,
    /// The plot written.
    pub png: String,
    /// The shells' wavenumbers k (in units of the fundamental) and energies E(k), for the
    /// studies' figures (the CSV has them too).
    #[serde(skip)]
    pub shells: Vec<(f64, f64)>,
}

/// Runs `sph spectrum` and prints its summary.
pub fn run(args: &SpectrumArgs) -> Result<(), String> {
    let summary = spectrum(args)?;
    println!("{}", serde_json::to_string_pretty(&summary).expect("summary serialises"));
    Ok(())
}

/// The spectrum of the snapshot `args.path` (a file, or the last snapshot of a directory).
pub fn spectrum(args: &SpectrumArgs) -> Result<SpectrumSummary, String> {
    let method = parse_method(&args.method)?;
    let kernel: KernelKind = args.kernel.parse().map_err(|e: sph_runtime::SphError| e.to_string())?;
    if args.grid < 4 {
        return Err(format!("--grid {}: at least 4 nodes per axis are needed", args.grid));
    }
    let file = snapshot_of(&args.path)?;
    let (layout, _) = read_layout(&file).map_err(|e| e.to_string())?;
    match layout.dimension {
        2 => with_kernel_or_any!(kernel, |k| spectrum_of::<2, _>(args, &file, method, k)),
        3 => with_kernel_or_any!(kernel, |k| spectrum_of::<3, _>(args, &file, method, k)),
        d => Err(format!("{}: a {d}D snapshot; spectra are computed in 2D and 3D", file.display())),
    }
}

fn spectrum_of<const D: usize, K: Kernel<D>>(
    args: &SpectrumArgs,
    file: &Path,
    method: Method,
    kernel: K,
) -> Result<SpectrumSummary, String> {
    let (particles, info) = read_snapshot::<D>(file).map_err(|e| e.to_string())?;
    let set = particles.get(&args.set).map_err(|e| e.to_string())?;
    for property in ["x", args.property.as_str()] {
        if let Some((particle, value)) = set.data(property).ok().and_then(first_non_finite) {
            return Err(format!(
                "{}: property `{property}` of set `{}` is {value} at particle {particle}: the snapshot is of a run \
                 that blew up; take an earlier one",
                file.display(),
                set.name()
            ));
        }
    }
    let (lo, hi) = box_of(set, args)?;
    grid_fits::<D>(args.grid)?;
    let bounded = crate::driver::domain::stored(set).is_some_and(|d| d.periodic_axes().contains(&false));
    let field = ParticleField::from_set(set, &args.property).map_err(|e| e.to_string())?;
    eprintln!("interpolating {} particles onto {}^{D} nodes ({}) ...", field.len(), args.grid, method.name());
    let started = Instant::now();
    let gridded = if bounded {
        if matches!(method, Method::Mls | Method::M4) {
            eprintln!(
                "note: the box has walls; {} overshoots where the particles lie on one side only (at walls and \
                 bodies), which raises E(k): --method sph or shepard keep the energy (docs/validation.md)",
                method.name()
            );
        }
        one_period(&field, args.grid, lo, hi, method, &kernel)?
    } else {
        let grid = Grid::new([args.grid; D], lo, hi, true).map_err(|e| e.to_string())?;
        interpolate(&field, &grid, method, &kernel).map_err(|e| e.to_string())?
    };
    let interpolation_seconds = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let spectrum = energy_spectrum(&gridded.field).map_err(|e| e.to_string())?;
    let fft_seconds = started.elapsed().as_secs_f64();
    if gridded.empty_nodes > 0 {
        eprintln!("warning: {} grid nodes had no particle in reach and were set to zero", gridded.empty_nodes);
    }
    let shells = spectrum.shell_numbers();
    let [k_min, k_max] = match args.fit.as_deref() {
        Some(&[a, b]) => [a, b],
        _ => [2.0, (spectrum.complete_shells as f64 / 2.0).max(3.0)],
    };
    let fit = fit_slope(&shells, &spectrum.energy, k_min, k_max).map_err(|e| e.to_string())?;
    let k_r = kernel_wavenumber(kernel.support(field.h_max())) / spectrum.dk;
    let out_dir = args.out.clone().unwrap_or_else(|| file.parent().map(Path::to_path_buf).unwrap_or_default());
    fs::create_dir_all(&out_dir).map_err(|e| format!("--out {}: cannot write there: {e}", out_dir.display()))?;
    let stem =
        format!("{}_spectrum_{}", file.file_stem().and_then(|s| s.to_str()).unwrap_or("snapshot"), method.name());
    let csv = out_dir.join(format!("{stem}.csv"));
    write_csv(&csv, &spectrum)?;
    let png = out_dir.join(format!("{stem}.png"));
    let reference = if D == 2 { -3.0 } else { -5.0 / 3.0 };
    let title = format!(
        "{}, t = {:.3}, {} on {}^{D}",
        file.file_name().and_then(|s| s.to_str()).unwrap_or(""),
        info.t,
        method.name(),
        args.grid
    );
    plot::spectrum(&png, &spectrum, &fit, reference, k_r, &title)?;
    Ok(SpectrumSummary {
        snapshot: file.display().to_string(),
        method: method.name().into(),
        grid: args.grid,
        t: info.t,
        total_energy: spectrum.total(),
        slope: fit.slope,
        fit_range: [k_min, k_max],
        kernel_wavenumber: k_r,
        interpolation_seconds,
        fft_seconds,
        csv: csv.display().to_string(),
        png: png.display().to_string(),
        shells: shells.iter().copied().zip(spectrum.energy.iter().copied()).collect(),
    })
}

/// On a box with bounded axes (walls): the field on `n` nodes per axis over [lo, hi), the
/// interpolation not wrapping across the box, taken as one period of its continuation. It is
/// interpolated on the bounded grid of n + 1 nodes, both ends included, and the last node of
/// each axis is dropped: the periodic layout the FFT expects. The continuation is continuous
/// when the field vanishes at the ends (no-slip walls, or the walls' region left empty: the
/// fluid set alone is interpolated, so nodes inside the walls are zero), and the spectrum then
/// has no leakage from a jump, only from the kinks at the walls.
fn one_period<const D: usize, K: Kernel<D>>(
    field: &ParticleField<D>,
    n: usize,
    lo: Vector<D>,
    hi: Vector<D>,
    method: Method,
    kernel: &K,
) -> Result<sph_runtime::analysis::interpolate::Interpolated<D>, String> {
    let bounded = Grid::new([n + 1; D], lo, hi, false).map_err(|e| e.to_string())?;
    let mut gridded = interpolate(field, &bounded, method, kernel).map_err(|e| e.to_string())?;
    let periodic = Grid::new([n; D], lo, hi, true).map_err(|e| e.to_string())?;
    let components = std::array::from_fn(|c| {
        (0..periodic.len()).map(|lin| gridded.field.components[c][bounded.linear(periodic.multi(lin))]).collect()
    });
    gridded.field =
        sph_runtime::analysis::VectorField::from_components(periodic, components).map_err(|e| e.to_string())?;
    Ok(gridded)
}

/// Refuses a grid whose field and transform would not fit in the memory the machine has.
fn grid_fits<const D: usize>(grid: usize) -> Result<(), String> {
    // The gridded field (D components), its complex transform and the shell sums: about
    // 4 D complex values per node.
    let nodes = (grid as f64).powi(D as i32);
    let bytes = nodes * 4.0 * D as f64 * 16.0;
    match crate::driver::memory::available() {
        Some(available) if bytes > available => Err(format!(
            "--grid {grid}: {grid}^{D} nodes need about {:.3} GB, more than the {:.3} GB of memory available",
            bytes / 1e9,
            available / 1e9
        )),
        _ => Ok(()),
    }
}

fn parse_method(name: &str) -> Result<Method, String> {
    Method::ALL.into_iter().find(|m| m.name() == name).ok_or_else(|| {
        let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
        format!("unknown interpolation `{name}`: the methods are {}", names.join(", "))
    })
}

/// A snapshot file, or the one with the largest step count of the run in a directory
/// ([`snapshots::of_run`](crate::snapshots::of_run): the snapshots of one run only).
pub fn snapshot_of(path: &Path) -> Result<PathBuf, String> {
    if path.is_file() {
        return Ok(path.to_path_buf());
    }
    let last = crate::snapshots::of_run(path)?.pop().expect("of_run finds at least one");
    Ok(last.path)
}

/// The periodic box: `--lo`/`--hi` if given, else the domain the run stored with the set.
fn box_of<const D: usize>(
    set: &sph_runtime::ParticleSet<D>,
    args: &SpectrumArgs,
) -> Result<(Vector<D>, Vector<D>), String> {
    let from = |given: Option<f64>, stored: Option<&[f64]>, name: &str| -> Result<Vector<D>, String> {
        match (given, stored) {
            (Some(v), _) => Ok(Vector::repeat(v)),
            (None, Some(s)) if s.len() == D => Ok(Vector::from_column_slice(s)),
            _ => Err(format!(
                "the snapshot does not say its domain (constant `domain_{name}` of set `{}`): give --lo and --hi",
                set.name()
            )),
        }
    };
    let lo = from(args.lo, set.constant("domain_lo"), "lo")?;
    let hi = from(args.hi, set.constant("domain_hi"), "hi")?;
    let x = set.vector("x").map_err(|e| e.to_string())?;
    for axis in 0..D {
        let (a, b) = (lo[axis], hi[axis]);
        if !(a.is_finite() && b.is_finite() && b > a && (b - a).is_finite()) {
            return Err(format!(
                "--lo {a:e} --hi {b:e}: the box must be of finite size, its upper corner above the lower"
            ));
        }
        // A box far larger than the particles' extent is a grid of empty nodes (and a cell
        // list too large to allocate), not their spectrum.
        let (min, max) =
            x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(m, n), p| (m.min(p[axis]), n.max(p[axis])));
        if max >= min && b - a > 10.0 * (max - min).max(f64::MIN_POSITIVE) {
            return Err(format!(
                "--lo {a:e} --hi {b:e}: the box is {:e} across on axis {axis}, the particles {:e}: a periodic box is about \
                 the extent of its particles",
                b - a,
                max - min
            ));
        }
    }
    Ok((lo, hi))
}

fn write_csv(path: &Path, spectrum: &EnergySpectrum) -> Result<(), String> {
    let mut text = String::from("shell,k,energy,modes\n");
    for (m, ((k, e), n)) in spectrum.k.iter().zip(&spectrum.energy).zip(&spectrum.modes).enumerate() {
        text += &format!("{m},{k:e},{e:e},{n}\n");
    }
    fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
