//! Liu et al.'s vorticity correction (`--vorticity-correction ALPHA`, survey §2.6): one
//! correction of a Taylor–Green field is the field scaled by α √R, a uniform flow is left as
//! it is, α = 0 is the scheme bit for bit, the enstrophy at t = 1 grows with α, restarts and
//! thread counts change nothing, every scheme takes it, pinned numbers and the errors.

use std::f64::consts::PI;

use super::regularised::{final_fluid, restart_and_threads, run, sig8};
use schemes::{FluidParameters, VorticityCorrection, WallCondition};
use sph::case::Case;
use sph::cases::tgv2d::TaylorGreen2d;
use sph::run::simulate_line;
use sph_runtime::dsl::System;
use sph_runtime::integrator::IntegratorKind;
use sph_runtime::kernel::{Kernel, QuinticSpline};
use sph_runtime::nnps::Domain;
use sph_runtime::solver::TimeStep;
use sph_runtime::{ParticleSet, Particles, PropertyKind, Vector};

/// tgv2d's fluid at `nx`, Re 100 (ν = 0.01), with velocity `velocity`, and the parameters
/// of its scheme.
fn taylor_green(nx: usize, velocity: Option<Vector<2>>) -> (System<2>, FluidParameters) {
    let case = TaylorGreen2d::new(nx, 100.0);
    let mut set = case.fluid_set().unwrap();
    if let Some(velocity) = velocity {
        set.vector_mut("v").unwrap().fill(velocity);
    }
    set.add_property("lost_vorticity", PropertyKind::Tensor).unwrap();
    set.add_property("viscous_acc", PropertyKind::Vector).unwrap();
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    let system = System::new(particles, case.domain().unwrap(), Kernel::<2>::radius_scale(&QuinticSpline)).unwrap();
    let dx = 1.0 / nx as f64;
    let parameters = FluidParameters {
        fluid: "fluid".into(),
        rho0: 1.0,
        c0: 10.0,
        nu: 0.01,
        background_pressure: 100.0,
        artificial_viscosity: 0.0,
        velocity_scale: 1.0,
        dx,
        h: dx,
        body_force: Vec::new(),
        body_force_ramp: 0.0,
        forcing: None,
        solids: Vec::new(),
        wall: WallCondition::NoSlip,
        free_surface: false,
        integrator: IntegratorKind::Pec,
        time_step: TimeStep::Fixed(0.25 * dx / 11.0),
        projection: schemes::Projection::default(),
    };
    (system, parameters)
}

/// The positions and velocities after one correction of strength `alpha` with step `dt` (in
/// the order the neighbour search left the particles).
fn corrected(mut system: System<2>, p: &FluidParameters, alpha: f64, dt: f64) -> (Vec<Vector<2>>, Vec<Vector<2>>) {
    for mut stage in (VorticityCorrection { alpha }).stages::<2, _>(p, QuinticSpline) {
        stage.check(&mut system).unwrap();
        stage.run(&mut system, 0.0, dt).unwrap();
    }
    let fluid = system.particles().get("fluid").unwrap();
    (fluid.vector("x").unwrap().to_vec(), fluid.vector("v").unwrap().to_vec())
}

#[test]
fn one_correction_of_a_taylor_green_field_scales_it_by_alpha_root_r() {
    // Its viscous loss is the same fraction everywhere, a_ν = −ν k² v with k² = 8π², so
    // δω = α √R ω with one R = 1 − (1 − ν k² Δt)², and the velocity of δω is α √R v: the
    // whole chain (SPH vorticity and Laplacian, deposit, FFT, sample) to its
    // discretisation error at 32 cells.
    let (system, p) = taylor_green(32, None);
    let (alpha, dt) = (0.5, 1e-3);
    let (x, after) = corrected(system, &p, alpha, dt);
    let before: Vec<Vector<2>> = x.iter().map(|x| TaylorGreen2d::new(32, 100.0).velocity(x, 0.0)).collect();
    let decay = 1.0 - p.nu * 8.0 * PI * PI * dt;
    let scale = alpha * (1.0 - decay * decay).sqrt();
    let (mut error, mut size) = (0.0f64, 0.0f64);
    for (v, w) in before.iter().zip(&after) {
        error = error.max(((w - v) - v * scale).norm());
        size = size.max(v.norm() * scale);
    }
    eprintln!("largest δv {size:e}, largest error {error:e} ({:.3})", error / size);
    assert!(error < 0.06 * size, "δv differs from α √R v by {error:e}, {:.3} of {size:e}", error / size);
}

#[test]
fn a_uniform_flow_is_left_as_it_is() {
    let uniform = Vector::<2>::new(0.3, -1.2);
    let (system, p) = taylor_green(16, Some(uniform));
    let (_, after) = corrected(system, &p, 1.0, 1e-3);
    assert!(after.iter().all(|v| *v == uniform));
}

#[test]
fn with_zero_alpha_the_run_is_its_scheme_bit_for_bit() {
    // With a skin the correction's own neighbour search (after the step) would rebuild the
    // lists at other steps and reorder the sums to round-off: without one, nothing differs.
    for scheme in ["edac", "wcsph"] {
        let line = format!("sph run tgv2d --scheme {scheme} --nx 16 --re 100 --max-steps 20 --outputs 1 --skin 0");
        let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let plain = final_fluid(&line, a.path());
        let corrected = final_fluid(&format!("{line} --vorticity-correction 0"), b.path());
        for property in ["x", "v"] {
            assert!(plain.vector(property).unwrap() == corrected.vector(property).unwrap(), "{scheme}: {property}");
        }
        assert!(plain.scalar("rho").unwrap() == corrected.scalar("rho").unwrap(), "{scheme}: rho");
    }
}

#[test]
fn the_enstrophy_at_t_1_grows_with_alpha() {
    // tgv2d at Re 10⁴ on edac, 24 cells: the correction restores some of what the numerical
    // and physical viscosity take, more for a larger α. (Its √R makes it strong: α ~ 0.01 at
    // this step; `docs/models/regularised.md` shows the runs.)
    let line = "sph run tgv2d --scheme edac --nx 24 --re 1e4 --tf 1 --outputs 1";
    let enstrophy: Vec<f64> = ["", " --vorticity-correction 0.01", " --vorticity-correction 0.03"]
        .iter()
        .map(|extra| run(&format!("{line}{extra}"))["enstrophy"])
        .collect();
    eprintln!("enstrophy at t = 1 for α = none, 0.01, 0.03: {enstrophy:?}");
    assert!(enstrophy[1] > 1.03 * enstrophy[0] && enstrophy[2] > 1.03 * enstrophy[1], "{enstrophy:?}");
}

#[test]
fn the_correction_restarts_and_runs_on_any_thread_count_bit_identical() {
    restart_and_threads(
        "sph run tgv2d --scheme edac --nx 16 --re 1e4 --tf 0.02 --outputs 2 --vorticity-correction 0.05",
    );
}

#[test]
fn every_scheme_takes_the_correction_and_twenty_steps_are_pinned() {
    let mut pinned = String::new();
    for scheme in ["wcsph", "edac", "tvf", "delta-plus", "delta-les", "les-sph"] {
        let line = format!("sph run tgv2d --scheme {scheme} --nx 16 --re 10000 --max-steps 20");
        let (plain, corrected) = (run(&line), run(&format!("{line} --vorticity-correction 0.05")));
        assert_eq!(corrected.label("vorticity_correction").unwrap(), "0.05");
        assert!(
            corrected["enstrophy"] > plain["enstrophy"],
            "{scheme}: {} against {}",
            corrected["enstrophy"],
            plain["enstrophy"]
        );
        pinned += &format!(
            "{scheme}: kinetic energy = {}, enstrophy = {} (without: {})\n",
            sig8(corrected["kinetic_energy"]),
            sig8(corrected["enstrophy"]),
            sig8(plain["enstrophy"])
        );
    }
    insta::assert_snapshot!(pinned);
}

#[test]
fn bad_correction_settings_are_one_line_errors() {
    let e = simulate_line("sph run tgv2d --nx 16 --max-steps 1 --vorticity-correction -1").unwrap_err();
    assert_eq!(e, "--vorticity-correction -1: the strength α must be 0 or more (0: none)");
    // A 3D box periodic along some axes only: neither the FFT nor a row sum applies.
    let (_, p) = taylor_green(8, None);
    let mut set = ParticleSet::<3>::new("fluid", 1);
    set.add_property("lost_vorticity", PropertyKind::Tensor).unwrap();
    set.add_property("viscous_acc", PropertyKind::Vector).unwrap();
    set.set_vector("x", vec![Vector::<3>::repeat(0.5)]).unwrap();
    set.set_vector("v", vec![Vector::<3>::zeros()]).unwrap();
    set.set_scalar("h", vec![0.1]).unwrap();
    set.set_scalar("m", vec![1.0]).unwrap();
    set.set_scalar("rho", vec![1.0]).unwrap();
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    let domain = Domain::new(Vector::<3>::zeros(), Vector::<3>::repeat(1.0), [true, false, false]).unwrap();
    let mut duct = System::new(particles, domain, 3.0).unwrap();
    let stage = (VorticityCorrection { alpha: 0.1 }).stages::<3, _>(&p, QuinticSpline).pop().unwrap();
    let e = stage.check(&mut duct).unwrap_err().to_string();
    assert!(
        e.starts_with("--vorticity-correction: the correction solves its stream function by FFT on a periodic lattice"),
        "{e}"
    );
    assert!(e.ends_with("periodic along some axes only, in 3D"), "{e}");
}

/// `line` with α = 0 is `line` without the correction bit for bit in `measure`; with α = 0.05
/// `measure` grows (the vorticity the viscosity took is put back).
fn restores_vorticity(line: &str, measure: &str) {
    let plain = run(line);
    let zero = run(&format!("{line} --vorticity-correction 0"));
    assert_eq!(plain[measure], zero[measure]);
    let corrected = run(&format!("{line} --vorticity-correction 0.05"));
    assert!(corrected[measure].is_finite());
    assert!(corrected[measure] > plain[measure], "{measure}: {} against {}", corrected[measure], plain[measure]);
}

#[test]
fn in_a_channel_the_row_sum_restores_vorticity() {
    // The channel (periodic along x, walls across): the stream function is the sum over
    // each particle's row of images; in the start-up from rest the flow gets faster.
    restores_vorticity("sph run channel --ny 10 --start rest --re-tau 10 --tf 0.5 --skin 0", "bulk_velocity");
}

#[test]
fn in_a_box_bounded_on_every_side_the_free_space_sum_restores_vorticity() {
    // The lid-driven cavity (no periodic axis): the correction's stream function is the
    // Biot–Savart sum, and the flow keeps more energy. (Without a skin, so that the
    // after-step search leaves the rebuilds alone and α = 0 is the scheme bit for bit.)
    restores_vorticity("sph run cavity --nx 16 --re 1000 --tf 0.5 --skin 0", "kinetic_energy");
}
