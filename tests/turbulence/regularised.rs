//! The regularised models (SPH-ε, SPH-α) from the command line: with ε = 0 each is its scheme
//! bit for bit, its Lagrangian's energy is conserved without dissipation at the integrator's
//! order, restarts and thread counts change nothing, the settings and errors, pinned numbers.

use std::path::Path;

use crate::common::{self, last_snapshot};
use sph::driver::Summary;
use sph::run::simulate_line;
use sph_runtime::io::read_snapshot;
use sph_runtime::kernel::{Kernel, QuinticSpline};
use sph_runtime::particles::ParticleSet;

pub(crate) fn run(line: &str) -> Summary {
    simulate_line(line).unwrap_or_else(|e| panic!("{line}: {e}"))
}

/// The fluid set of the snapshot `path`.
pub(crate) fn fluid(path: &Path) -> ParticleSet<2> {
    read_snapshot::<2>(path).unwrap().0.get("fluid").unwrap().clone()
}

/// The final fluid set of `line` run into `dir`.
pub(crate) fn final_fluid(line: &str, dir: &Path) -> ParticleSet<2> {
    run(&format!("{line} --out {}", dir.display()));
    fluid(&last_snapshot(dir))
}

#[test]
fn with_zero_epsilon_the_models_are_their_scheme_bit_for_bit() {
    for (scheme, model) in [("wcsph", "sph-eps"), ("delta-plus", "sph-eps"), ("wcsph", "sph-alpha")] {
        // One neighbour at a time: the model's groups have scalar bodies (a `match`), so with
        // lanes their sums would come in another order than the plain scheme's.
        let line = format!("sph run tgv2d --scheme {scheme} --nx 16 --re 100 --max-steps 20 --outputs 1 --scalar");
        let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let plain = final_fluid(&line, a.path());
        let smoothed = final_fluid(&format!("{line} --turbulence {model} --epsilon 0"), b.path());
        for property in ["x", "v"] {
            assert!(
                plain.vector(property).unwrap() == smoothed.vector(property).unwrap(),
                "{scheme} {model}: {property}"
            );
        }
        for property in ["rho", "p"] {
            assert!(
                plain.scalar(property).unwrap() == smoothed.scalar(property).unwrap(),
                "{scheme} {model}: {property}"
            );
        }
    }
}

/// The conserved energy of the model and the plain Σ m (½ |v|² + u(ρ)) of a tgv2d snapshot
/// (unit box, ρ0 = 1, c0 = 10, Tait's u), with v̂ computed here from the state by direct sums
/// over every pair (minimum image), not taken from the last evaluation:
/// - SPH-ε: v̂ = v + ε Σ_j c_ij (v_j − v_i), c_ij = (m_j/ρ0) W_ij, and E = Σ m (½ v·v̂ + u);
/// - SPH-α: v̂ = v + ε Σ_j c_ij (v̂_j − v̂_i) by fixed-point iteration, and
///   E = Σ m (½ |v̂|² + u) + (ε/4) Σ_ij m_i c_ij |v̂_ij|² (the Hamiltonian of its Lagrangian).
fn energies(fluid: &ParticleSet<2>, model: &str, epsilon: f64) -> (f64, f64) {
    let (x, v) = (fluid.vector("x").unwrap(), fluid.vector("v").unwrap());
    let (m, rho, h) = (fluid.scalar("m").unwrap(), fluid.scalar("rho").unwrap(), fluid.scalar("h").unwrap());
    let (rho0, c0) = (1.0f64, 10.0);
    let stiffness = rho0 * c0 * c0 / 7.0;
    let internal =
        |rho: f64| stiffness * ((rho.powi(6) - rho0.powi(6)) / (6.0 * rho0.powi(7)) + 1.0 / rho - 1.0 / rho0);
    let n = x.len();
    let weights: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let mut r = x[i] - x[j];
                    r.apply(|c| *c -= c.round());
                    m[j] / rho0 * Kernel::<2>::value(&QuinticSpline, r.norm(), h[i])
                })
                .collect()
        })
        .collect();
    let smooth = |from: &[sph_runtime::Vector<2>]| -> Vec<sph_runtime::Vector<2>> {
        (0..n)
            .map(|i| {
                v[i] + (0..n).map(|j| (from[j] - from[i]) * (epsilon * weights[i][j])).sum::<sph_runtime::Vector<2>>()
            })
            .collect()
    };
    let internal_energy: f64 = (0..n).map(|i| m[i] * internal(rho[i])).sum();
    let plain = internal_energy + (0..n).map(|i| 0.5 * m[i] * v[i].norm_squared()).sum::<f64>();
    let conserved = match model {
        "sph-eps" => {
            let vhat = smooth(v);
            internal_energy + (0..n).map(|i| 0.5 * m[i] * v[i].dot(&vhat[i])).sum::<f64>()
        }
        _ => {
            let mut vhat = v.to_vec();
            for _ in 0..100 {
                vhat = smooth(&vhat);
            }
            let stress: f64 = (0..n)
                .map(|i| (0..n).map(|j| m[i] * weights[i][j] * (vhat[i] - vhat[j]).norm_squared()).sum::<f64>())
                .sum();
            internal_energy + (0..n).map(|i| 0.5 * m[i] * vhat[i].norm_squared()).sum::<f64>() + 0.25 * epsilon * stress
        }
    };
    (conserved, plain)
}

#[test]
fn the_models_energy_is_conserved_at_the_integrators_order() {
    // tgv2d, ν ≈ 0 (Re 1e12), no artificial viscosity, ε = 0.5, to t = 0.1 with dt and dt/2:
    // the change of the model's energy falls 4× (PEC is second order), while Σ m(½|v|² + u),
    // which neither model conserves, changes by about the same amount at either step.
    let epsilon = 0.5;
    for model in ["sph-eps", "sph-alpha"] {
        let line = format!(
            "sph run tgv2d --scheme wcsph --nx 16 --re 1e12 --tf 0.1 --outputs 1 --turbulence {model} --epsilon {epsilon}"
        );
        let mut changes = Vec::new();
        for dt in [0.001, 0.0005] {
            let dir = tempfile::tempdir().unwrap();
            let end = energies(&final_fluid(&format!("{line} --dt {dt}"), dir.path()), model, epsilon);
            let start = energies(&fluid(&common::snapshots(dir.path())[0]), model, epsilon);
            changes.push(((end.0 / start.0 - 1.0).abs(), (end.1 / start.1 - 1.0).abs()));
        }
        eprintln!("{model}: relative changes (model's, plain) at dt and dt/2: {changes:?}");
        let order = (changes[0].0 / changes[1].0).log2();
        assert!(order > 1.7, "{model}: its energy's change falls at order {order}: {changes:?}");
        assert!(changes[1].1 > 30.0 * changes[1].0, "{model}: the plain energy is not its invariant: {changes:?}");
        assert!(
            (changes[0].1 / changes[1].1 - 1.0).abs() < 0.1,
            "{model}: its change does not fall with dt: {changes:?}"
        );
    }
}

/// SPH-α's summary says how its implicit smoothing converged (the explicit SPH-ε has no such
/// account); a solve that stops at its limit is a warning (the group's own test).
#[test]
fn sph_alpha_reports_its_iterations() {
    let line = "sph run tgv2d --scheme wcsph --nx 16 --re 1e4 --tf 0.01 --turbulence";
    let summary = run(&format!("{line} sph-alpha --epsilon 0.5"));
    let [count] = summary.iterations.as_slice() else { panic!("one iterated group: {:?}", summary.iterations) };
    assert_eq!((count.group.as_str(), count.limit), ("smoothed velocity", 60));
    assert!(count.runs >= summary.steps && count.unconverged == 0, "{count:?}");
    assert!(count.mean_sweeps > 2.0 && count.most_sweeps < 60, "{count:?}");
    assert!(summary.warnings.is_empty(), "{:?}", summary.warnings);
    let json: serde_json::Value = serde_json::from_str(&summary.to_json()).unwrap();
    assert_eq!(json["iterations"][0]["group"], "smoothed velocity");
    let explicit = run(&format!("{line} sph-eps --epsilon 0.5"));
    assert!(explicit.iterations.is_empty());
    assert!(serde_json::from_str::<serde_json::Value>(&explicit.to_json()).unwrap().get("iterations").is_none());
}

/// Eight significant digits.
pub(crate) fn sig8(x: f64) -> String {
    format!("{x:.7e}")
}

#[test]
fn twenty_steps_of_the_regularised_models_are_pinned() {
    // tgv2d at Re 10⁴, nx = 16, ε = 0.8 (the default) on both schemes that take them.
    let mut pinned = String::new();
    for (scheme, model) in
        [("wcsph", "sph-eps"), ("delta-plus", "sph-eps"), ("wcsph", "sph-alpha"), ("delta-plus", "sph-alpha")]
    {
        let s = run(&format!("sph run tgv2d --scheme {scheme} --nx 16 --re 10000 --max-steps 20 --turbulence {model}"));
        assert_eq!((s.steps, s.label("epsilon").unwrap()), (20, "0.8"));
        pinned += &format!(
            "{scheme} + {model}: kinetic energy = {}, max velocity = {}, l1 velocity error = {}\n",
            sig8(s["kinetic_energy"]),
            sig8(s["max_velocity"]),
            sig8(s["l1_velocity_error"])
        );
    }
    insta::assert_snapshot!(pinned);
}

#[test]
fn the_models_restart_and_run_on_any_thread_count_bit_identical() {
    for model in ["sph-eps", "sph-alpha"] {
        restart_and_threads(&format!(
            "sph run tgv2d --scheme wcsph --nx 16 --re 100 --tf 0.02 --outputs 2 --turbulence {model} --epsilon 0.5"
        ));
    }
}

pub(crate) fn restart_and_threads(base: &str) {
    let whole = tempfile::tempdir().unwrap();
    let uninterrupted = final_fluid(base, whole.path());
    let middle = common::snapshot_at(whole.path(), 0.01);
    let resumed = tempfile::tempdir().unwrap();
    let restarted = final_fluid(&format!("{base} --restart {}", middle.display()), resumed.path());
    assert!(uninterrupted == restarted, "the restarted run differs");
    let one = tempfile::tempdir().unwrap();
    let on_one_thread = final_fluid(&format!("{base} --threads 1"), one.path());
    assert!(uninterrupted == on_one_thread, "one thread differs from two");
}

#[test]
fn bad_regularised_settings_are_one_line_errors() {
    let line = "sph run tgv2d --nx 16 --max-steps 1";
    for (extra, expected) in [
        (
            "--scheme edac --turbulence sph-eps",
            "the scheme `edac` cannot take the turbulence model `sph-eps`: it takes mixing-length, smagorinsky, sps, \
             wall-smagorinsky, wale, sigma, smag-mcg, delta-les, k-epsilon, langevin (the regularised models move the \
             particles with their smoothed velocity, and this scheme moves them with a velocity of its own: `--scheme \
             wcsph` or `--scheme delta-plus`)",
        ),
        (
            "--scheme delta-les --turbulence sph-alpha",
            "the scheme `delta-les` cannot take the turbulence model `sph-alpha`: it takes none (the regularised models \
             move the particles with their smoothed velocity, and this scheme moves them with a velocity of its own: \
             `--scheme wcsph` or `--scheme delta-plus`)",
        ),
        (
            "--scheme wcsph --turbulence sph-eps --epsilon 1.5",
            "--epsilon 1.5: the smoothing of `sph-eps` must be in [0, 1] (0: none, 1: the most)",
        ),
        (
            "--scheme wcsph --turbulence wale --epsilon 0.5",
            "--epsilon is a setting of `--turbulence sph-eps` and `sph-alpha`, not of `wale`",
        ),
        (
            "--scheme wcsph --epsilon 0.5",
            "--epsilon is a setting of a turbulence model, and the run has none: give --turbulence MODEL (`sph run CASE --help` lists them)",
        ),
        (
            "--scheme wcsph --turbulence sph-eps --filter-width h",
            "--filter-width h: `sph-eps` smooths over the kernel's support; it has no filter width",
        ),
        (
            "--scheme wcsph --turbulence sph-eps --gradient-correction",
            "--gradient-correction: `sph-eps` takes no velocity gradient",
        ),
    ] {
        let e = simulate_line(&format!("{line} {extra}")).unwrap_err();
        assert_eq!(e, expected);
    }
}

#[test]
fn msph_takes_its_background_pressure_from_the_command_line() {
    // The survey's mSPH is the transport-velocity scheme, its parameter the background
    // pressure p_b (here a multiple of ρ0 c0², PySPH's 1 by default): giving the default
    // changes nothing, another value changes the run, and the other schemes refuse it.
    let line = "sph run tgv2d --scheme tvf --nx 16 --re 100 --max-steps 10";
    let (default, same, half) =
        (run(line), run(&format!("{line} --background-pressure 1")), run(&format!("{line} --background-pressure 0.5")));
    assert_eq!(default["kinetic_energy"], same["kinetic_energy"]);
    assert_ne!(default["kinetic_energy"], half["kinetic_energy"]);
    assert_eq!(half.label("background_pressure").unwrap(), "0.5 rho0 c0^2");
    for (extra, expected) in [
        (
            "--scheme wcsph --background-pressure 1",
            "--background-pressure is a setting of the transport-velocity schemes (edac, tvf), not of `wcsph`",
        ),
        (
            "--scheme edac --background-pressure -1",
            "--background-pressure -1: must be a multiple of ρ0 c0² that is 0 or more",
        ),
    ] {
        assert_eq!(simulate_line(&format!("sph run tgv2d --nx 16 --max-steps 1 {extra}")).unwrap_err(), expected);
    }
}
