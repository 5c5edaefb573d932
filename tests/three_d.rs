//! The 3D cases from the command line and through the library: the Beltrami flow against its
//! exact decay, and its initial particle field.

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
