//! Remeshed SPH (`--remesh-every N`, survey §2.6) from the command line: it keeps the
//! Taylor–Green vortex where plain WCSPH loses it to particle disorder, restarts and thread
//! counts change nothing (the steps since the last remeshing are in the snapshot), every
//! scheme takes it, pinned numbers and the errors. The transfer itself (mass and momentum to
//! round-off, a uniform flow exactly, third order) is tested in `sph-runtime`'s `remesh`.

use super::regularised::{restart_and_threads, run, sig8};
use crate::common::last_snapshot;
use sph::run::simulate_line;
use sph_runtime::Vector;
use sph_runtime::io::read_snapshot;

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
    let e = simulate_line("sph run tgv2d --nx 16 --max-steps 1 --remesh-smagorinsky 0.1").unwrap_err();
    assert_eq!(e, "--remesh-smagorinsky 0.1: the mesh diffusion acts at each remeshing; give --remesh-every N too");
    let e = simulate_line("sph run tgv2d --nx 16 --max-steps 1 --remesh-every 1 --remesh-smagorinsky -1").unwrap_err();
    assert_eq!(e, "--remesh-smagorinsky -1: the constant C_s must be 0 or more");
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

#[test]
fn around_a_moving_body_no_particle_is_put_inside_it() {
    // The driven box (walls, and a cylinder of radius 0.1 on its path), δ⁺-SPH remeshed every
    // 5 steps: the nodes the cylinder covers get no particle, the fluid's mass is kept.
    let dir = tempfile::tempdir().unwrap();
    let line = "sph run driven-box --scheme delta-plus --nx 20 --tf 0.2 --remesh-every 5";
    run(&format!("{line} --out {}", dir.path().display()));
    let start = read_snapshot::<2>(&dir.path().join("driven-box_0.hdf5")).unwrap().0;
    let end = read_snapshot::<2>(&last_snapshot(dir.path())).unwrap().0;
    let mass = |p: &sph_runtime::Particles<2>| p.get("fluid").unwrap().scalar("m").unwrap().iter().sum::<f64>();
    assert!((mass(&end) / mass(&start) - 1.0).abs() < 1e-12, "{} → {}", mass(&start), mass(&end));
    let cylinder = end.get("cylinder").unwrap().vector("x").unwrap();
    let centre = cylinder.iter().sum::<Vector<2>>() / cylinder.len() as f64;
    let nearest =
        end.get("fluid").unwrap().vector("x").unwrap().iter().map(|x| (x - centre).norm()).fold(f64::MAX, f64::min);
    assert!(nearest > 0.1 - 0.5 / 20.0, "a fluid particle {nearest} from the cylinder's centre");
}

#[test]
fn the_mesh_smagorinsky_diffusion_takes_energy_and_nothing_at_zero() {
    // tgv2d at Re 10⁴, remeshed every 5 steps: C_s = 0 is the plain remeshing bit for bit,
    // C_s = 0.2 takes energy (its dissipation is positive), and restarts keep it (the time
    // since the last remeshing is in the snapshot).
    let line = "sph run tgv2d --scheme wcsph --nx 16 --re 1e4 --tf 0.1 --outputs 1 --remesh-every 5";
    let plain = run(line);
    let zero = run(&format!("{line} --remesh-smagorinsky 0"));
    assert_eq!(plain["kinetic_energy"], zero["kinetic_energy"]);
    let model = run(&format!("{line} --remesh-smagorinsky 0.2"));
    assert_eq!(model.label("remesh_smagorinsky"), Some("0.2"));
    assert!(
        model["kinetic_energy"] < plain["kinetic_energy"],
        "{} against {}",
        model["kinetic_energy"],
        plain["kinetic_energy"]
    );
    restart_and_threads(
        "sph run tgv2d --scheme wcsph --nx 16 --re 1e4 --tf 0.02 --outputs 2 --remesh-every 3 --remesh-smagorinsky 0.2",
    );
}
