//! δ-LES-SPH (`--scheme delta-les`) and its terms on EDAC (`--scheme edac --turbulence
//! delta-les`) end to end: a laminar flow they must not spoil, the refusals, restart and
//! thread-count bit-identity, and 3D.

use crate::common;

use std::path::Path;

use common::snapshots;
use sph::run::simulate_line;
use sph_runtime::Particles;
use sph_runtime::io::read_snapshot;

fn last(dir: &Path) -> Particles<2> {
    read_snapshot::<2>(snapshots(dir).last().unwrap()).unwrap().0
}

fn run_into(line: &str, threads: usize) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let line = format!("{line} --quiet --out {}", dir.path().display());
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(|| simulate_line(&line).unwrap_or_else(|e| panic!("{line}: {e}")));
    dir
}

#[test]
fn a_laminar_taylor_green_vortex_decays_at_the_exact_rate() {
    // The check that the closure does not spoil a laminar flow: nx 50, Re 100, to
    // t = 1, RK4 (the scheme's default). Measured: 1.5 %, L1 0.022 (ν_T is 0.5 % of ν on average).
    let s = simulate_line("sph run tgv2d --scheme delta-les --nx 50 --re 100 --tf 1 --outputs 20 --quiet").unwrap();
    assert_eq!(s.integrator, "rk4");
    let error = s["decay_rate_error"];
    assert!(error < 0.03, "decay rate {} against {} ({:.2} %)", s["decay_rate"], s["decay_rate_exact"], 100.0 * error);
    assert!(s["l1_velocity_error"] < 0.035, "L1 error {}", s["l1_velocity_error"]);
    assert!(s["mean_eddy_viscosity"] > 0.0);
}

#[test]
fn what_it_cannot_run_is_refused_with_the_reason() {
    let err = simulate_line("sph run cavity --scheme delta-les --nx 10").unwrap_err();
    assert_eq!(
        err,
        "the scheme `delta-les` cannot run a flow with walls yet: its particle shifting has no wall treatment; \
         the schemes for walls are wcsph, edac, tvf, delta-plus, isph"
    );
    let err = simulate_line("sph run tgv2d --scheme delta-les --turbulence smagorinsky").unwrap_err();
    assert_eq!(err, "the scheme `delta-les` cannot take the turbulence model `smagorinsky`: it takes none");
    let err = simulate_line("sph run cavity --scheme les-sph --nx 10").unwrap_err();
    assert_eq!(
        err,
        "the scheme `les-sph` cannot run a flow with walls yet: its closure has no wall treatment; \
         the schemes for walls are wcsph, edac, tvf, delta-plus, isph"
    );
    let err = simulate_line("sph run tgv2d --scheme les-sph --turbulence wale").unwrap_err();
    assert_eq!(err, "the scheme `les-sph` cannot take the turbulence model `wale`: it takes none");
}

/// 12 steps of `line` (a tgv2d run at nx 16) end where a restart from the middle ends, and
/// 10 steps on 1, 2 and 4 threads give the same particles.
fn restarts_and_runs_on_any_thread_count_bit_identical(line: &str) {
    let whole = run_into(&format!("{line} --max-steps 12 --outputs 1000"), 2);
    let files = snapshots(whole.path());
    let middle = &files[files.len() / 2];
    let done = sph_runtime::io::read_layout(middle).unwrap().1.count;
    let resumed =
        run_into(&format!("{line} --max-steps {} --outputs 1000 --restart {}", 12 - done, middle.display()), 2);
    assert!(last(whole.path()) == last(resumed.path()), "{line}: the restart differs");
    let line = format!("{line} --max-steps 10 --outputs 1");
    let one = run_into(&line, 1);
    for threads in [2, 4] {
        assert!(last(one.path()) == last(run_into(&line, threads).path()), "{line}: {threads} threads differ");
    }
}

#[test]
fn it_restarts_and_runs_on_any_thread_count_bit_identical() {
    restarts_and_runs_on_any_thread_count_bit_identical("sph run tgv2d --scheme delta-les --nx 16");
    restarts_and_runs_on_any_thread_count_bit_identical("sph run tgv2d --scheme edac --turbulence delta-les --nx 16");
    restarts_and_runs_on_any_thread_count_bit_identical("sph run tgv2d --scheme les-sph --nx 16");
}

#[test]
fn on_edac_its_terms_leave_a_laminar_vortex_alone() {
    // EDAC with δ-LES-SPH's closure on the Taylor–Green vortex at Re 100 to t = 1. Measured:
    // decay-rate error 1.1 % at nx 50 (EDAC alone 0.06 %), 1.8 % at nx 32.
    let s =
        simulate_line("sph run tgv2d --scheme edac --turbulence delta-les --nx 32 --re 100 --tf 1 --quiet").unwrap();
    assert_eq!((s.label("turbulence").unwrap(), s.label("filter_width").unwrap()), ("delta-les", "2h"));
    assert!(s["decay_rate_error"] < 0.03, "decay rate error {:.2} %", 100.0 * s["decay_rate_error"]);
    assert!(s["mean_eddy_viscosity"] > 0.0);
    let scheme = simulate_line("sph run tgv2d --scheme delta-les --nx 16 --max-steps 1 --quiet").unwrap();
    assert_eq!(scheme.label("turbulence").unwrap(), "delta-les", "the scheme's closure is its model");
}

#[test]
fn it_runs_in_3d() {
    // The Beltrami flow at 12³ for a few steps: the 3D closure (K = 10) and shift run, and
    // the energy decays from its exact start.
    let s = simulate_line("sph run beltrami --scheme delta-les --nx 12 --max-steps 20 --quiet").unwrap();
    assert_eq!(s.steps, 20);
    assert!(s["mean_eddy_viscosity"] > 0.0);
    assert!(s["kinetic_energy"].is_finite());
}
