//! The 3D cases from the command line and through the library: the Beltrami flow against its
//! exact decay and its initial particle field, and the 3D Taylor–Green vortex against the DNS.

use sph::case::Case;
use sph::cases::beltrami::Beltrami;
use sph::run::simulate_line;
use sph_runtime::analysis::gradient::velocity_gradient;
use sph_runtime::kernel::QuinticSpline;

#[test]
fn the_initial_beltrami_field_is_divergence_free_to_the_sph_gradients_error() {
    // The corrected SPH gradient of the lattice's velocities at 16³: its trace against its
    // size, both averaged over the particles (measured 7.6e-5: the lattice's symmetry cancels most of the
    // gradient's error in the trace).
    let case = Beltrami { nx: 16, re: 100.0, hdx: 1.0, c0: 16.0 };
    let particles = case.particles().unwrap();
    let gradients = velocity_gradient(&QuinticSpline, &case.domain().unwrap(), &particles, "fluid").unwrap();
    let n = gradients.len() as f64;
    let divergence = gradients.iter().map(|g| g.trace().abs()).sum::<f64>() / n;
    let size = gradients.iter().map(|g| g.norm()).sum::<f64>() / n;
    assert!(divergence < 1e-3 * size, "mean |∇·u| {divergence} against mean |∇u| {size}");
}

#[test]
fn the_beltrami_flow_decays_as_the_exact_solution() {
    // 16³, Re = 100, to t = 0.2 with edac: the decay rate of the velocity from E_k against
    // −3νk², and the L1 error of |v| at the end (measured 5.0 % and 4.2 %; at 32³ to t = 1, 1.7 % and 2.3 %).
    let s = simulate_line("sph run beltrami --nx 16 --tf 0.2 --quiet").unwrap();
    assert!(s["decay_rate_error"] < 0.08, "decay rate {} against {}", s["decay_rate"], s["decay_rate_exact"]);
    assert!(s["l1_velocity_error"] < 0.06, "L1 {}", s["l1_velocity_error"]);
}

#[test]
fn the_3d_taylor_green_vortex_follows_the_dns_energy_at_first() {
    // 24³, Re = 1600, to t = 1 with edac (the laminar stretching, long before the
    // breakdown; t = 1 keeps the test to seconds): E_k against the 512³ DNS, rms over the
    // rows, relative to E_k(0) = 1/8. Measured 0.36 % (0.30 % to t = 2): E_k oscillates by
    // ±0.3 % about the DNS's as the initial pressure field settles.
    let s = simulate_line("sph run tgv3d --nx 24 --tf 1 --outputs 1 --rows-per-output 5 --quiet").unwrap();
    assert!(s["energy_rms_error"] < 0.01, "{}", s["energy_rms_error"]);
}

#[test]
fn a_run_larger_than_the_memory_is_refused_before_it_allocates() {
    // 10¹⁵ particles: refused from the domain's volume before the case builds one.
    let err = simulate_line("sph run tgv3d --nx 100000 --quiet").unwrap_err();
    assert!(err.starts_with("`tgv3d` needs about 80000000.000 GB (1.000e15 particles at 80 bytes each)"), "{err}");
    // A small run fits, and its summary gives what a particle costs in 3D.
    let s = simulate_line("sph run tgv3d --nx 8 --max-steps 1 --quiet").unwrap();
    assert!(s.bytes_per_particle > 1000.0 && s.bytes_per_particle < 4000.0, "{}", s.bytes_per_particle);
}

#[test]
fn the_initial_isotropic_field_has_the_measured_spectrum_and_no_divergence() {
    use sph::cases::isotropic3d::Isotropic3d;
    let case = Isotropic3d::new(16, 1).unwrap();
    let particles = case.particles().unwrap();
    let fluid = particles.get("fluid").unwrap();
    let (v, m) = (fluid.vector("v").unwrap(), fluid.scalar("m").unwrap());
    // E_k is the sum of the prescribed shells 1..=7 (the lattice is the FFT's grid: exact).
    let energy = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum::<f64>() / m.iter().sum::<f64>();
    let prescribed: f64 = (1..=7).map(|k| case.initial_shell_energy(k)).sum();
    assert!((energy / prescribed - 1.0).abs() < 1e-12, "{energy} against {prescribed}");
    // The spectrum of the particles' velocities on their own lattice is the prescribed one
    // shell by shell.
    let grid = sph_runtime::analysis::Grid::<3>::cube(16, 0.5 * case.dx(), 2.0 * std::f64::consts::PI, true).unwrap();
    let mut field = sph_runtime::analysis::VectorField::zeros(grid);
    for (x, v) in fluid.vector("x").unwrap().iter().zip(v) {
        let index = [0, 1, 2].map(|a| ((x[a] - 0.5 * case.dx()) / case.dx()).round() as usize);
        let node = grid.linear(index);
        for a in 0..3 {
            field.components[a][node] = v[a];
        }
    }
    let spectrum = sph_runtime::analysis::energy_spectrum(&field).unwrap();
    for k in 1..=7 {
        let e = case.initial_shell_energy(k);
        assert!((spectrum.energy[k] / e - 1.0).abs() < 1e-11, "shell {k}: {} against {e}", spectrum.energy[k]);
    }
    // Divergence-free to the SPH gradient's error, as the Beltrami field.
    let gradients = velocity_gradient(&QuinticSpline, &case.domain().unwrap(), &particles, "fluid").unwrap();
    let n = gradients.len() as f64;
    let divergence = gradients.iter().map(|g| g.trace().abs()).sum::<f64>() / n;
    let size = gradients.iter().map(|g| g.norm()).sum::<f64>() / n;
    assert!(divergence < 0.05 * size, "mean |∇·u| {divergence} against mean |∇u| {size}");
}

#[test]
fn isotropic_turbulence_starts_at_the_measured_energy_and_decays() {
    // 16³ for 40 steps with edac: E_k at t = 0 is the measured energy of shells 1 to 7, and
    // it falls.
    let s = simulate_line("sph run isotropic3d --nx 16 --max-steps 40 --outputs 2 --quiet").unwrap();
    assert!((s["energy_ratio_station1"] - 1.0).abs() < 1e-12, "{}", s["energy_ratio_station1"]);
    // The whole box's kinetic energy: 737.145 at t = 0.
    assert!(s["kinetic_energy"] < 0.99 * 737.145, "{}", s["kinetic_energy"]);
}

#[test]
fn a_precursors_field_is_rescaled_to_the_measured_spectrum() {
    use sph::case::Values;
    use sph::cases::isotropic3d::{Isotropic3d, PARAMETERS};
    // A precursor of 10 steps at 16³ from the random field of seed 2, then the case (seed 1 by
    // default) started from it.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display();
    simulate_line(&format!("sph run isotropic3d --nx 16 --seed 2 --max-steps 10 --outputs 1 --quiet --out {out}"))
        .unwrap();
    let snapshot = dir.path().join("isotropic3d_10.hdf5");
    let path = snapshot.to_str().unwrap();
    let values = Values::parse(&PARAMETERS, [("nx", "16"), ("from", path)]).unwrap();
    let case = Isotropic3d::from_values(&values).unwrap();
    let particles = case.particles().unwrap();
    let fluid = particles.get("fluid").unwrap();
    // On the lattice, the FFT's grid, every shell 1..=7 has the measured energy exactly.
    let grid = sph_runtime::analysis::Grid::<3>::cube(16, 0.5 * case.dx(), 2.0 * std::f64::consts::PI, true).unwrap();
    let mut field = sph_runtime::analysis::VectorField::zeros(grid);
    for (x, v) in fluid.vector("x").unwrap().iter().zip(fluid.vector("v").unwrap()) {
        let index = [0, 1, 2].map(|a| ((x[a] - 0.5 * case.dx()) / case.dx()).round() as usize);
        for a in 0..3 {
            field.components[a][grid.linear(index)] = v[a];
        }
    }
    let spectrum = sph_runtime::analysis::energy_spectrum(&field).unwrap();
    for k in 1..=7 {
        let e = case.initial_shell_energy(k);
        assert!((spectrum.energy[k] / e - 1.0).abs() < 1e-11, "shell {k}: {} against {e}", spectrum.energy[k]);
    }
    // The phases are the precursor's: 10 steps on from the random field of seed 2, the
    // rescaled field is still that field but for the interpolation and the steps, and owes
    // nothing to the seed-1 field the case would draw without `--from`.
    let correlation = |a: &[sph_runtime::Vector<3>], b: &[sph_runtime::Vector<3>]| {
        let dot: f64 = a.iter().zip(b).map(|(a, b)| a.dot(b)).sum();
        let norm = |v: &[sph_runtime::Vector<3>]| v.iter().map(|v| v.norm_squared()).sum::<f64>().sqrt();
        dot / (norm(a) * norm(b))
    };
    let rescaled = fluid.vector("v").unwrap();
    let random = |seed| {
        Isotropic3d::new(16, seed).unwrap().particles().unwrap().get("fluid").unwrap().vector("v").unwrap().to_vec()
    };
    let (own, other) = (correlation(rescaled, &random(2)), correlation(rescaled, &random(1)));
    assert!(own > 0.95, "correlation with the precursor's start {own}");
    assert!(other.abs() < 0.1, "correlation with the field of another seed {other}");
    // A snapshot of another case is refused.
    simulate_line(&format!("sph run tgv3d --nx 8 --max-steps 1 --outputs 1 --quiet --out {out}/tgv")).unwrap();
    let other = dir.path().join("tgv/tgv3d_1.hdf5");
    let values = Values::parse(&PARAMETERS, [("nx", "16"), ("from", other.to_str().unwrap())]).unwrap();
    let err = Isotropic3d::from_values(&values).unwrap_err();
    assert!(err.contains("the snapshot is of a `tgv3d` run, not of an isotropic3d run"), "{err}");
}

#[test]
fn bad_isotropic_settings_are_one_line_errors() {
    let err = simulate_line("sph run isotropic3d --nx 16 --shells 8 --quiet").unwrap_err();
    assert_eq!(err, "--shells 8: the lattice of nx = 16 carries shells up to 7 (one below its Nyquist, nx/2)");
    let err = simulate_line("sph run isotropic3d --nx 16 --from /no/such.hdf5 --quiet").unwrap_err();
    assert!(err.contains("--from /no/such.hdf5: no such file"), "{err}");
}
