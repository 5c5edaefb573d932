//! Remeshed SPH (`--remesh-every N`, survey §2.6) from the command line: it keeps the
//! Taylor–Green vortex where plain WCSPH loses it to particle disorder, restarts and thread
//! counts change nothing (the steps since the last remeshing are in the snapshot), every
//! scheme takes it, pinned numbers and the errors. The transfer itself (mass and momentum to
//! round-off, a uniform flow exactly, third order) is tested in `sph-runtime`'s `remesh`.

use crate::regularised::{restart_and_threads, run, sig8};
use sph::run::simulate_line;

#[test]
fn remeshing_keeps_the_taylor_green_vortex_that_plain_wcsph_loses() {
    // Re 10⁴, 24 cells, to t = 0.5: remeshed every step the velocity error is a small
    // fraction of plain WCSPH's.
    let line = "sph run tgv2d --scheme wcsph --nx 24 --re 1e4 --tf 0.5 --outputs 1";
    let (plain, remeshed) = (run(line), run(&format!("{line} --remesh-every 1")));
    let (plain, remeshed) = (plain["l1_velocity_error"], remeshed["l1_velocity_error"]);
    eprintln!("l1 velocity error at t = 0.5: plain {plain:e}, remeshed every step {remeshed:e}");
    assert!(remeshed < 0.2 * plain, "plain {plain:e}, remeshed {remeshed:e}");
}

#[test]
fn remeshing_restarts_and_runs_on_any_thread_count_bit_identical() {
    restart_and_threads("sph run tgv2d --scheme wcsph --nx 16 --re 1e4 --tf 0.02 --outputs 2 --remesh-every 3");
}

#[test]
fn every_scheme_takes_remeshing_and_twenty_steps_are_pinned() {
    let mut pinned = String::new();
    for scheme in ["wcsph", "edac", "tvf", "delta-plus", "delta-les", "les-sph"] {
        let s = run(&format!("sph run tgv2d --scheme {scheme} --nx 16 --re 10000 --max-steps 20 --remesh-every 5"));
        assert_eq!((s.steps, s.label("remesh_every").unwrap()), (20, "5"));
        pinned += &format!(
            "{scheme}: kinetic energy = {}, l1 velocity error = {}, enstrophy = {}\n",
            sig8(s["kinetic_energy"]),
            sig8(s["l1_velocity_error"]),
            sig8(s["enstrophy"])
        );
    }
    insta::assert_snapshot!(pinned);
}

#[test]
fn bad_remeshing_settings_are_one_line_errors() {
    let e = simulate_line("sph run tgv2d --nx 16 --max-steps 1 --remesh-every 0").unwrap_err();
    assert_eq!(e, "--remesh-every 0: remeshing needs a period of at least one step");
    // (A domain that is not periodic is refused by the stage: `sph-runtime`'s remesh tests.)
    let e = simulate_line("sph run driven-box --nx 16 --max-steps 1 --remesh-every 1").unwrap_err();
    assert!(
        e.starts_with("--remesh-every: the case `driven-box` has bodies or walls that are not the faces of a box"),
        "{e}"
    );
    let e = simulate_line("sph run dam-break --nx 10 --max-steps 1 --remesh-every 1").unwrap_err();
    assert!(e.starts_with("--remesh-every: the case `dam-break` has a free surface"), "{e}");
}

#[test]
fn in_walled_boxes_the_lattice_stops_at_the_walls() {
    // The channel from rest (periodic x, walls across), remeshed every 5 steps: still the
    // start-up series; the lid-driven cavity on δ⁺-SPH, remeshed every 5 steps, keeps its
    // energy near the plain run's (the scheme whose density diffusion answers the mass the
    // remeshing moves: `docs/models/regularised.md`).
    let channel = run("sph run channel --start rest --re-tau 10 --ny 10 --tf 0.5 --remesh-every 5");
    assert!(channel["laminar_l1_error"] < 0.012, "{}", channel["laminar_l1_error"]);
    let line = "sph run cavity --scheme delta-plus --nx 16 --re 100 --tf 0.5";
    let (plain, remeshed) = (run(line), run(&format!("{line} --remesh-every 5")));
    let ratio = remeshed["kinetic_energy"] / plain["kinetic_energy"];
    assert!((0.9..1.1).contains(&ratio), "{} against {}", remeshed["kinetic_energy"], plain["kinetic_energy"]);
}
