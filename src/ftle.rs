//! `sph ftle`: the finite-time Lyapunov exponent between two snapshots of a run (Sun,
//! Colagrossi, Marrone & Zhang 2016, method 1: the renormalised deformation gradient from the
//! positions at both times, `sph_runtime::analysis::ftle`). `--from` is the reference
//! configuration: forward FTLE when `--to` is later, backward when it is earlier. Writes the
//! field (HDF5, PySPH layout: the reference positions, `ftle` and `id`) and a PNG.

use std::fs;
use std::path::{Path, PathBuf};

use sph_runtime::analysis::ftle::{deformation_gradient, ftle_field};
use sph_runtime::io::{SolverInfo, read_layout, read_snapshot, write_snapshot};
use sph_runtime::nnps::NeighbourSearch;
use sph_runtime::solver::REMESHINGS;
use sph_runtime::{Kernel, KernelKind, ParticleSet, Particles, with_kernel_or_any};

use crate::cli::FtleArgs;
use crate::plot;

/// What `sph ftle` computed.
#[derive(Debug, Clone, serde::Serialize)]
pub struct FtleSummary {
    /// The reference snapshot and its time.
    pub from: (String, f64),
    /// The deformed snapshot and its time.
    pub to: (String, f64),
    /// "forward" or "backward".
    pub direction: String,
    /// Largest FTLE.
    pub max: f64,
    /// Mean FTLE.
    pub mean: f64,
    /// Particles whose deformation gradient is undefined (too few neighbours).
    pub undefined: usize,
    /// The HDF5 file written.
    pub hdf5: String,
    /// The plot written.
    pub png: String,
}

/// Runs `sph ftle` and prints its summary.
pub fn run(args: &FtleArgs) -> Result<(), String> {
    let summary = ftle(args)?;
    println!("{}", serde_json::to_string_pretty(&summary).expect("summary serialises"));
    Ok(())
}

/// The FTLE field between the snapshots of `args.dir` nearest to `--from` and `--to`.
pub fn ftle(args: &FtleArgs) -> Result<FtleSummary, String> {
    let kernel: KernelKind = args.kernel.parse().map_err(|e: sph_runtime::SphError| e.to_string())?;
    for (option, t) in [("--from", args.from), ("--to", args.to)] {
        if !t.is_finite() {
            return Err(format!("{option} {t}: must be a finite time"));
        }
    }
    let snapshots = snapshots(&args.dir)?;
    let from = nearest(&snapshots, args.from)?;
    let to = nearest(&snapshots, args.to)?;
    if from.1 == to.1 {
        return Err(format!(
            "--from {} and --to {} pick the same snapshot (t = {}): FTLE needs two times",
            args.from, args.to, from.1
        ));
    }
    let (layout, _) = read_layout(&from.0).map_err(|e| e.to_string())?;
    match layout.dimension {
        2 => with_kernel_or_any!(kernel, |k| ftle_of::<2, _>(args, &from, &to, k)),
        3 => with_kernel_or_any!(kernel, |k| ftle_of::<3, _>(args, &from, &to, k)),
        d => Err(format!("{}: a {d}D snapshot; FTLE is computed in 2D and 3D", from.0.display())),
    }
}

fn ftle_of<const D: usize, K: Kernel<D>>(
    args: &FtleArgs,
    from: &(PathBuf, f64),
    to: &(PathBuf, f64),
    kernel: K,
) -> Result<FtleSummary, String> {
    eprintln!("FTLE from t = {} to t = {} ...", from.1, to.1);
    let reference = by_id::<D>(&from.0, &args.set)?;
    let deformed = by_id::<D>(&to.0, &args.set)?;
    let remeshings = |set: &ParticleSet<D>| set.constant(REMESHINGS).and_then(|c| c.first().copied()).unwrap_or(0.0);
    if remeshings(&reference) != remeshings(&deformed) {
        return Err(format!(
            "set `{}` was remeshed between t = {} and t = {} (its particles were replaced by new ones), so there is \
             no flow map to follow: take two snapshots between remeshings",
            args.set, from.1, to.1
        ));
    }
    if reference.len() != deformed.len() {
        return Err(format!(
            "set `{}` has {} particles at t = {} and {} at t = {}",
            args.set,
            reference.len(),
            from.1,
            deformed.len(),
            to.1
        ));
    }
    let err = |e: sph_runtime::SphError| e.to_string();
    let Some(domain) = crate::driver::domain::stored(&reference) else {
        return Err(format!(
            "{}: the snapshot does not say its domain (constants domain_lo, domain_hi)",
            from.0.display()
        ));
    };
    // Bounded axes are not wrapped: a particle near one wall is no neighbour of one near the
    // opposite wall.
    let (lo, hi) = (*domain.lo(), *domain.hi());
    let h = reference.scalar("h").map_err(err)?.iter().copied().fold(0.0, f64::max);
    let volume: Vec<f64> = reference
        .scalar("m")
        .map_err(err)?
        .iter()
        .zip(reference.scalar("rho").map_err(err)?)
        .map(|(m, rho)| m / rho)
        .collect();
    let mut particles = Particles::new();
    particles.add(reference.clone()).map_err(err)?;
    let mut search = NeighbourSearch::new(domain.clone(), kernel.radius_scale()).map_err(err)?;
    search.rebuild_in_place(&particles).map_err(err)?;
    let list = search.neighbour_list(&particles, 0, 0);
    let x0 = reference.vector("x").map_err(err)?;
    let x1 = deformed.vector("x").map_err(err)?;
    let f = deformation_gradient(
        &kernel,
        h,
        x0,
        x1,
        &volume,
        |i, visit: &mut dyn FnMut(usize)| list.neighbours(i).iter().for_each(|&j| visit(j as usize)),
        |a, b| domain.min_image(a - b),
    )
    .map_err(err)?;
    let values = ftle_field(&f.f, (to.1 - from.1).abs());
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let max = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mean = finite.iter().sum::<f64>() / finite.len().max(1) as f64;
    let direction = if to.1 > from.1 { "forward" } else { "backward" };

    let out_dir = args.out.clone().unwrap_or_else(|| args.dir.clone());
    fs::create_dir_all(&out_dir).map_err(|e| format!("--out {}: cannot write there: {e}", out_dir.display()))?;
    let stem = format!("ftle_{direction}_{:.4}_{:.4}", from.1, to.1);
    let mut field = ParticleSet::new("ftle", x0.len());
    field
        .set_vector("x", x0.to_vec())
        .and_then(|s| s.set_scalar("ftle", values.clone()))
        .and_then(|s| s.set_scalar("id", reference.scalar("id").expect("sorted by it").to_vec()))
        .map_err(err)?;
    let mut out = Particles::new();
    out.add(field).map_err(err)?;
    let hdf5 = out_dir.join(format!("{stem}.hdf5"));
    write_snapshot(&hdf5, &out, &SolverInfo { t: from.1, dt: to.1 - from.1, count: 0, rebuilds: 0 }).map_err(err)?;
    let png = out_dir.join(format!("{stem}.png"));
    let points: Vec<(f64, f64, f64)> = x0.iter().zip(&values).map(|(x, v)| (x[0], x[1.min(D - 1)], *v)).collect();
    plot::scalar_field(
        &png,
        &points,
        (lo[0], hi[0]),
        (lo[1.min(D - 1)], hi[1.min(D - 1)]),
        &format!("{direction} FTLE, t = {} to {}", from.1, to.1),
    )?;
    Ok(FtleSummary {
        from: (from.0.display().to_string(), from.1),
        to: (to.0.display().to_string(), to.1),
        direction: direction.into(),
        max,
        mean,
        undefined: f.singular.len(),
        hdf5: hdf5.display().to_string(),
        png: png.display().to_string(),
    })
}

/// The set of a snapshot, its particles sorted by their lasting `id`.
fn by_id<const D: usize>(file: &Path, set: &str) -> Result<ParticleSet<D>, String> {
    let (particles, _) = read_snapshot::<D>(file).map_err(|e| e.to_string())?;
    let mut set = particles.get(set).map_err(|e| e.to_string())?.clone();
    let ids = set.scalar("id").map_err(|_| {
        format!(
            "{}: set `{}` carries no particle `id`, so its particles cannot be followed between snapshots",
            file.display(),
            set.name()
        )
    })?;
    let mut order: Vec<usize> = (0..ids.len()).collect();
    order.sort_by(|&a, &b| ids[a].total_cmp(&ids[b]));
    set.permute(&order).map_err(|e| e.to_string())?;
    Ok(set)
}

/// Every snapshot of a run directory with its time.
fn snapshots(dir: &Path) -> Result<Vec<(PathBuf, f64)>, String> {
    let mut found: Vec<(PathBuf, f64)> = crate::snapshots::of_run(dir)?.into_iter().map(|s| (s.path, s.t)).collect();
    found.sort_by(|a, b| a.1.total_cmp(&b.1));
    Ok(found)
}

/// The snapshot nearest to time `t`; an error when none is within 1 % of the run's span.
fn nearest(snapshots: &[(PathBuf, f64)], t: f64) -> Result<(PathBuf, f64), String> {
    let span = snapshots.last().map_or(0.0, |s| s.1) - snapshots[0].1;
    let best = snapshots.iter().min_by(|a, b| (a.1 - t).abs().total_cmp(&(b.1 - t).abs())).expect("not empty");
    if (best.1 - t).abs() > 0.01 * span.max(f64::MIN_POSITIVE) {
        let times: Vec<String> = snapshots.iter().map(|s| format!("{}", s.1)).collect();
        return Err(format!("no snapshot at t = {t}: the snapshots are at t = {}", times.join(", ")));
    }
    Ok(best.clone())
}
