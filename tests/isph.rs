//! Incompressible SPH: the pressure equation's Laplacian and solve on lattices, what the
//! projection leaves of the divergence (or the density error), the Taylor–Green vortex against
//! the exact solution, and the command line's refusals.

use crate::common;

use common::last_snapshot;
use equations::basic::PressureGradient;
use equations::delta::FreeSurfaceIndicator;
use equations::gradient::{CorrectedKernelGradient, CorrectionMatrix, PressureFieldGradient};
use equations::isph::{ProjectVelocity, SurfacePressureForce, VelocityDivergence, WallVelocityDivergence};
use equations::walls::{MirrorWallPressureFieldGradient, MirrorWallPressureGradient};
use schemes::isph::PressurePoisson;
use schemes::{PressureEquation, Projection};
use sph::run::simulate_line;
use sph_runtime::dsl::{Group, Stage, System};
use sph_runtime::io::read_snapshot;
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::nnps::Domain;
use sph_runtime::{ParticleSet, Particles, PropertyKind, Vector};

/// An n × n lattice of spacing 1/n on the unit square (periodic or not), h = 1.2 Δx, ρ = 1,
/// `p` and `divv` zero.
fn lattice(n: usize, periodic: bool) -> System<2> {
    let dx = 1.0 / n as f64;
    let x = sph::cases::build::lattice(Vector::repeat(0.5 * dx), [n, n], dx);
    let count = x.len();
    let mut set = ParticleSet::new("fluid", count);
    set.set_vector("x", x).unwrap().set_vector("v", vec![Vector::zeros(); count]).unwrap();
    set.set_scalar("m", vec![dx * dx; count]).unwrap().set_scalar("h", vec![1.2 * dx; count]).unwrap();
    set.set_scalar("rho", vec![1.0; count]).unwrap().set_scalar("p", vec![0.0; count]).unwrap();
    set.set_scalar("divv", vec![0.0; count]).unwrap();
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    let domain = Domain::new(Vector::zeros(), Vector::repeat(1.0), [periodic; 2]).unwrap();
    System::new(particles, domain, 3.0).unwrap()
}

fn stage(projection: Projection) -> PressurePoisson<QuinticSpline> {
    PressurePoisson::new("fluid", QuinticSpline, projection, 1.0)
}

#[test]
fn the_laplacian_of_a_quadratic_field_on_a_lattice() {
    // p = x² + y²: ∇·(∇p/ρ) = 4. Cummins & Rudman's form on a regular lattice (h = 1.2 Δx) is
    // exact for it but for the lattice's second moment of the kernel and η²: measured 3.967
    // (−0.83 %) at every particle farther than the support from the edges.
    let mut system = lattice(40, false);
    let stage = stage(Projection::default());
    let matrix = stage.matrix(&mut system).unwrap();
    assert!(matrix.asymmetry() < 1e-14, "asymmetry {}", matrix.asymmetry());
    let fluid = system.particles().get("fluid").unwrap();
    let (x, m) = (fluid.vector("x").unwrap(), fluid.scalar("m").unwrap());
    let p: Vec<f64> = x.iter().map(|x| x.norm_squared()).collect();
    let mut ap = vec![0.0; p.len()];
    matrix.multiply(&p, &mut ap);
    let reach = 3.0 * 1.2 / 40.0;
    let interior = (0..p.len()).filter(|&i| x[i].iter().all(|&c| c > reach && c < 1.0 - reach));
    let mut checked = 0;
    for i in interior {
        let laplacian = -ap[i] / m[i];
        assert!((laplacian / 4.0 - 1.0).abs() < 0.012, "{laplacian} at {:?}", x[i]);
        checked += 1;
    }
    assert!(checked > 300, "{checked} interior particles");
}

#[test]
fn the_pressure_solve_on_a_64_square_periodic_lattice() {
    // The right-hand side made from a known pressure, p = exp(cos 2πx + cos 2πy) less its mean
    // (every Fourier mode of the lattice in it, so not an eigenvector), through the matrix
    // itself: the solve from p = 0 must return it, its residual below the tolerance.
    // Measured: 63 iterations to 10⁻¹⁰.
    let mut system = lattice(64, true);
    let projection = Projection { tolerance: 1e-10, ..Projection::default() };
    let mut stage = stage(projection);
    let matrix = stage.matrix(&mut system).unwrap();
    let fluid = system.particles().get("fluid").unwrap();
    let (x, m) = (fluid.vector("x").unwrap().to_vec(), fluid.scalar("m").unwrap().to_vec());
    let two_pi = 2.0 * std::f64::consts::PI;
    let bump: Vec<f64> = x.iter().map(|x| ((two_pi * x.x).cos() + (two_pi * x.y).cos()).exp()).collect();
    let mean = bump.iter().sum::<f64>() / bump.len() as f64;
    let exact: Vec<f64> = bump.iter().map(|p| p - mean).collect();
    let mut ap = vec![0.0; exact.len()];
    matrix.multiply(&exact, &mut ap);
    // divv/Δt = ∇·(∇p/ρ) = −(A p)_i/m_i, with Δt = 0.01.
    let dt = 0.01;
    let divv: Vec<f64> = ap.iter().zip(&m).map(|(ap, m)| -ap / m * dt).collect();
    system.particles_mut().get_mut("fluid").unwrap().set_scalar("divv", divv).unwrap();
    stage.run(&mut system, 0.0, dt).unwrap();
    let iterations = Stage::<2>::iterations(&stage).unwrap();
    assert_eq!((iterations.runs, iterations.unconverged), (1, 0));
    assert!(iterations.sweeps <= 80, "{iterations:?}");
    let p = system.particles().get("fluid").unwrap().scalar("p").unwrap();
    let error = p.iter().zip(&exact).map(|(p, e)| (p - e).abs()).fold(0.0, f64::max);
    assert!(error < 1e-7, "max error {error}");
}

/// The rms of the divergence of the fluid's velocity in `particles`, and of `divv` (the
/// predicted velocity's, at r*, kept by the run).
fn divergences(mut particles: Particles<2>) -> (f64, f64) {
    let fluid = particles.get_mut("fluid").unwrap();
    let predicted = fluid.scalar("divv").unwrap().to_vec();
    let domain = Domain::periodic(Vector::zeros(), Vector::repeat(1.0)).unwrap();
    let mut system = System::new(particles, domain, 3.0).unwrap();
    let divergence = equations::isph::VelocityDivergence;
    Group::new("divergence", "fluid", &["fluid"], QuinticSpline, (divergence,))
        .boxed()
        .run(&mut system, 0.0, 0.0)
        .unwrap();
    let after = system.particles().get("fluid").unwrap().scalar("divv").unwrap().to_vec();
    let rms = |a: &[f64]| (a.iter().map(|a| a * a).sum::<f64>() / a.len() as f64).sqrt();
    (rms(&after), rms(&predicted))
}

#[test]
fn the_correction_leaves_a_small_part_of_the_divergence() {
    // One step of the Taylor–Green vortex at nx = 32: the predicted velocity's divergence at
    // r* is the O(Δt) strain of the moved particles; after the correction (and the shift)
    // what is left is the part the Laplacian and the divergence of the gradient disagree on.
    // Measured: 0.0141 of 0.294 (4.8 %).
    let dir = tempfile::tempdir().unwrap();
    let line =
        format!("sph run tgv2d --scheme isph --nx 32 --tf 1 --max-steps 1 --quiet --out {}", dir.path().display());
    simulate_line(&line).unwrap();
    let (particles, _) = read_snapshot::<2>(last_snapshot(dir.path())).unwrap();
    let (after, before) = divergences(particles);
    assert!(before > 0.25 && after < 0.08 * before, "rms ∇·u {after} after, {before} before");
}

#[test]
fn the_density_invariant_correction_brings_the_density_back() {
    // A periodic 32² lattice compressed and stretched along x, x ← x + ε sin(2πx)/2π, so the
    // summed density varies as −ε cos 2πx: the density-invariant pressure and its correction
    // (Δx = −Δt² ∇p/ρ) spread the particles back. Measured: the rms deviation of the summed
    // density from its mean fell from 1.39e-2 to 2.1e-4.
    use equations::basic::SummationDensity;
    use equations::isph::ProjectVelocity;
    let mut system = lattice(32, true);
    let epsilon = 0.02;
    let two_pi = 2.0 * std::f64::consts::PI;
    let fluid = system.particles_mut().get_mut("fluid").unwrap();
    fluid.add_property("V", sph_runtime::PropertyKind::Scalar).unwrap();
    fluid.add_property("acc", sph_runtime::PropertyKind::Vector).unwrap();
    for x in fluid.vector_mut("x").unwrap() {
        x.x += epsilon * (two_pi * x.x).sin() / two_pi;
    }
    system.update_neighbours().unwrap();
    let deviation = |system: &mut System<2>| {
        let density = Group::new("density", "fluid", &["fluid"], QuinticSpline, (SummationDensity,));
        density.boxed().run(system, 0.0, 0.0).unwrap();
        let rho = system.particles().get("fluid").unwrap().scalar("rho").unwrap();
        let mean = rho.iter().sum::<f64>() / rho.len() as f64;
        (rho.iter().map(|r| (r - mean) * (r - mean)).sum::<f64>() / rho.len() as f64).sqrt()
    };
    let before = deviation(&mut system);
    let dt = 0.01;
    let projection = Projection { equation: PressureEquation::DensityInvariant, ..Projection::default() };
    stage(projection).run(&mut system, 0.0, dt).unwrap();
    let gradient = Group::new("pressure gradient", "fluid", &["fluid"], QuinticSpline, (PressureGradient,));
    gradient.boxed().run(&mut system, 0.0, dt).unwrap();
    Group::new("correction", "fluid", &[], QuinticSpline, (ProjectVelocity,))
        .update_nnps(true)
        .boxed()
        .run(&mut system, 0.0, dt)
        .unwrap();
    let after = deviation(&mut system);
    assert!(before > 0.01 && after < 0.05 * before, "rms density deviation {before} before, {after} after");
}

/// Walls of `layers` rows of particles around the lattice of [`lattice`] (whose particles
/// stand at Δx, 2Δx, …, 1 on each axis), on the same lattice, at rest, ρ = 1; the rows above
/// it (the lid) only with `lid`.
fn walls_around(system: &System<2>, n: usize, layers: usize, lid: bool) -> ParticleSet<2> {
    let dx = 1.0 / n as f64;
    let t = layers as f64 * dx;
    let inside = |x: &Vector<2>| x.iter().all(|&c| c > 0.5 * dx && c < 1.0 + 0.5 * dx);
    let x: Vec<Vector<2>> = sph::cases::build::lattice(Vector::repeat(0.5 * dx - t), [n + 2 * layers; 2], dx)
        .into_iter()
        .filter(|x| !inside(x) && (lid || x.y < 1.0 + 0.5 * dx))
        .collect();
    let count = x.len();
    let mut wall = ParticleSet::new("wall", count);
    wall.set_vector("x", x).unwrap().set_vector("v", vec![Vector::zeros(); count]).unwrap();
    wall.set_vector("acc", vec![Vector::zeros(); count]).unwrap();
    let h = system.particles().get("fluid").unwrap().scalar("h").unwrap()[0];
    wall.set_scalar("m", vec![dx * dx; count]).unwrap().set_scalar("h", vec![h; count]).unwrap();
    wall.set_scalar("rho", vec![1.0; count]).unwrap().set_scalar("p", vec![0.0; count]).unwrap();
    wall
}

/// The lattice of [`lattice`] (n × n, not periodic) in a box of four wall layers, with the
/// lid above it only with `lid`.
fn column(n: usize, lid: bool) -> System<2> {
    let fluid = lattice(n, false);
    let wall = walls_around(&fluid, n, 4, lid);
    let mut particles = fluid.particles().clone();
    particles.add(wall).unwrap();
    let (dx, t) = (1.0 / n as f64, 4.0 / n as f64);
    let top = if lid { 1.0 + 0.5 * dx + t } else { 2.0 };
    let domain = Domain::new(Vector::repeat(0.5 * dx - t), Vector::repeat(top), [false; 2]).unwrap();
    System::new(particles, domain, 3.0).unwrap()
}

#[test]
fn the_reference_number_density_is_the_kernels_lattice_sum() {
    // The quintic's sum over a square lattice is 1/Δx² to 10⁻³ at h = Δx
    // and 1.3 Δx, and equals the sum a lattice of particles gives an interior particle.
    let dx = 0.05;
    for hdx in [1.0, 1.3] {
        let n0 = schemes::isph::lattice_number_density::<2, _>(&QuinticSpline, dx, hdx * dx);
        assert!((n0 * dx * dx - 1.0).abs() < 1e-3, "h = {hdx} Δx: n₀ Δx² = {}", n0 * dx * dx);
    }
    let mut system = lattice(20, true);
    system.particles_mut().get_mut("fluid").unwrap().add_property("V", PropertyKind::Scalar).unwrap();
    Group::new("number density", "fluid", &["fluid"], QuinticSpline, (equations::basic::NumberDensity,))
        .boxed()
        .run(&mut system, 0.0, 0.0)
        .unwrap();
    let summed = system.particles().get("fluid").unwrap().scalar("V").unwrap()[0];
    let n0 = schemes::isph::lattice_number_density::<2, _>(&QuinticSpline, 1.0 / 20.0, 1.2 / 20.0);
    assert!((summed - n0).abs() < 1e-9 * n0, "summed {summed}, lattice sum {n0}");
}

#[test]
fn a_closed_column_under_gravity_stays_at_rest() {
    // Fluid at rest in a closed box under g = −ŷ, four layers of wall around it, one
    // projection: the predictor's u* = −gΔt ŷ, its divergence (zero: against the walls it
    // counts u* − u_w − Δt g, the Neumann condition holding the rest), the pressure, the
    // correction with the mirrored walls.
    // The pressure is hydrostatic, p = ρ g (c − y) (the mean fixed at zero: g (ȳ − y)),
    // exactly: each wall particle's mirrored pressure is the line continued to it and the
    // Laplacian of a linear field over a full symmetric support is zero (1.7·10⁻¹² of ρgH
    // when written); the corrected velocity is zero to the symmetric gradient's lattice error
    // (6.2·10⁻⁴ of gΔt).
    let (n, g, dt) = (30, 1.0, 0.01);
    let mut system = column(n, true);
    let fluid = system.particles_mut().get_mut("fluid").unwrap();
    fluid.add_property("acc", PropertyKind::Vector).unwrap();
    let count = fluid.len();
    fluid.set_vector("v", vec![Vector::<2>::new(0.0, -g * dt); count]).unwrap();
    let wall_divergence = WallVelocityDivergence { g: Vector::<2>::new(0.0, -g), ramp: 0.0 };
    Group::new("divergence", "fluid", &["fluid"], QuinticSpline, (VelocityDivergence,))
        .with_sources(&["wall"], (wall_divergence,))
        .boxed()
        .run(&mut system, 0.0, dt)
        .unwrap();
    let mut stage =
        stage(Projection { tolerance: 1e-10, ..Projection::default() }).with_walls(&["wall"], &[0.0, -g], 0.0);
    Stage::<2>::check(&stage, &mut system).unwrap();
    stage.run(&mut system, 0.0, dt).unwrap();
    let mirror = MirrorWallPressureGradient { g: Vector::<2>::new(0.0, -g), ramp: 0.0 };
    Group::new("pressure gradient", "fluid", &["fluid"], QuinticSpline, (PressureGradient,))
        .boxed()
        .run(&mut system, 0.0, dt)
        .unwrap();
    Group::new("walls", "fluid", &["wall"], QuinticSpline, (mirror,)).boxed().run(&mut system, 0.0, dt).unwrap();
    Group::new("correction", "fluid", &[], QuinticSpline, (ProjectVelocity,))
        .boxed()
        .run(&mut system, 0.0, dt)
        .unwrap();
    let set = system.particles().get("fluid").unwrap();
    let (x, p, v) = (set.vector("x").unwrap(), set.scalar("p").unwrap(), set.vector("v").unwrap());
    let mean_y = x.iter().map(|x| x.y).sum::<f64>() / x.len() as f64;
    let worst = x.iter().zip(p).map(|(x, p)| (p - g * (mean_y - x.y)).abs()).fold(0.0, f64::max);
    let fastest = v.iter().map(|v| v.norm()).fold(0.0, f64::max);
    assert!(worst < 1e-9 * g, "the pressure is off the hydrostatic line by up to {worst} of ρgH");
    assert!(fastest < 2e-3 * g * dt, "the corrected velocity reaches {fastest} of gΔt = {}", g * dt);
}

#[test]
fn an_open_column_under_gravity_has_the_hydrostatic_pressure_below_its_free_surface() {
    // The column of the test above with the lid taken away: the particles whose support is
    // emptier than λ = 0.75 have p = 0 (Dirichlet), the matrix is definite, and below them
    // the pressure is the hydrostatic line ρ g (y_s − y) through them.
    let (n, g, dt) = (30, 1.0, 0.01);
    let mut system = column(n, false);
    let set = system.particles_mut().get_mut("fluid").unwrap();
    set.add_property("lsurface", PropertyKind::Tensor).unwrap();
    set.add_property("gradc", PropertyKind::Vector).unwrap();
    set.add_property("lambda", PropertyKind::Scalar).unwrap();
    Group::new("free surface", "fluid", &["fluid", "wall"], QuinticSpline, (FreeSurfaceIndicator,))
        .boxed()
        .run(&mut system, 0.0, dt)
        .unwrap();
    let mut stage = stage(Projection { tolerance: 1e-10, ..Projection::default() })
        .with_walls(&["wall"], &[0.0, -g], 0.0)
        .with_free_surface(0.75);
    Stage::<2>::check(&stage, &mut system).unwrap();
    stage.run(&mut system, 0.0, dt).unwrap();
    let set = system.particles().get("fluid").unwrap();
    let (x, p, lambda) = (set.vector("x").unwrap(), set.scalar("p").unwrap(), set.scalar("lambda").unwrap());
    let surface: Vec<usize> = (0..x.len()).filter(|&i| lambda[i] < 0.75).collect();
    // The top row, y = 1, and only it.
    assert_eq!(surface.len(), n);
    assert!(surface.iter().all(|&i| (x[i].y - 1.0).abs() < 1e-12 && p[i] == 0.0));
    // 0.0096 ρgH when written: the line sits a little above ρ g (1 − y).
    let worst = (0..x.len()).map(|i| (p[i] - g * (1.0 - x[i].y)).abs()).fold(0.0, f64::max);
    assert!(worst < 0.02 * g, "the pressure is off the hydrostatic line by up to {worst} of ρgH");
}

#[test]
fn the_renormalised_gradient_holds_a_film_one_particle_thick_on_the_floor() {
    // One row of fluid particles on a floor (periodic in x), all on the surface (p = 0): the
    // symmetric gradient against the mirrored wall pressure sums half a support and holds
    // half their weight; the renormalised one (the surface particles' force in the
    // scheme) is exact for the linear mirrored pressure and holds all of it.
    let (n, g, dt) = (20, 1.0, 0.01);
    let dx = 1.0 / n as f64;
    let mut fluid = ParticleSet::new("fluid", n);
    let x: Vec<Vector<2>> = (0..n).map(|i| Vector::<2>::new((i as f64 + 0.5) * dx, 0.5 * dx)).collect();
    fluid.set_vector("x", x).unwrap().set_vector("v", vec![Vector::zeros(); n]).unwrap();
    fluid.set_scalar("m", vec![dx * dx; n]).unwrap().set_scalar("h", vec![1.3 * dx; n]).unwrap();
    fluid.set_scalar("rho", vec![1.0; n]).unwrap().set_scalar("p", vec![0.0; n]).unwrap();
    let floor = sph::cases::build::lattice(Vector::<2>::new(0.0, -4.0 * dx), [n, 4], dx);
    let count = floor.len();
    let mut wall = ParticleSet::new("wall", count);
    wall.set_vector("x", floor).unwrap().set_vector("v", vec![Vector::zeros(); count]).unwrap();
    wall.set_vector("acc", vec![Vector::zeros(); count]).unwrap();
    wall.set_scalar("m", vec![dx * dx; count]).unwrap().set_scalar("h", vec![1.3 * dx; count]).unwrap();
    wall.set_scalar("rho", vec![1.0; count]).unwrap();
    let mut particles = Particles::new();
    particles.add(fluid).unwrap();
    particles.add(wall).unwrap();
    let domain = Domain::new(Vector::<2>::new(0.0, -4.0 * dx), Vector::<2>::new(1.0, 1.0), [true, false]).unwrap();
    let mut system = System::new(particles, domain, 3.0).unwrap();
    let set = system.particles_mut().get_mut("fluid").unwrap();
    for (name, kind) in [
        ("acc", PropertyKind::Vector),
        ("lsurface", PropertyKind::Tensor),
        ("lmat", PropertyKind::Tensor),
        ("gradc", PropertyKind::Vector),
        ("gradp", PropertyKind::Vector),
        ("lambda", PropertyKind::Scalar),
    ] {
        set.add_property(name, kind).unwrap();
    }
    let gravity = Vector::<2>::new(0.0, -g);
    let mut run = |mut stage: Box<dyn Stage<2>>| stage.run(&mut system, 0.0, dt).unwrap();
    run(Group::new(
        "free surface",
        "fluid",
        &["fluid", "wall"],
        QuinticSpline,
        (FreeSurfaceIndicator, CorrectionMatrix),
    )
    .boxed());
    run(Group::new("pressure gradient", "fluid", &["fluid"], QuinticSpline, (PressureGradient,)).boxed());
    let mirror = MirrorWallPressureGradient { g: gravity, ramp: 0.0 };
    run(Group::new("walls", "fluid", &["wall"], QuinticSpline, (mirror,)).boxed());
    let symmetric = system.particles().get("fluid").unwrap().vector("acc").unwrap()[0];
    let gradient = MirrorWallPressureFieldGradient { g: gravity, ramp: 0.0 };
    let mut run = |mut stage: Box<dyn Stage<2>>| stage.run(&mut system, 0.0, dt).unwrap();
    run(Group::new(
        "surface gradient",
        "fluid",
        &["fluid"],
        QuinticSpline,
        (CorrectedKernelGradient, PressureFieldGradient),
    )
    .with_sources(&["wall"], (CorrectedKernelGradient, gradient))
    .boxed());
    run(Group::new("surface force", "fluid", &[], QuinticSpline, (SurfacePressureForce { surface: 0.75 },)).boxed());
    let set = system.particles().get("fluid").unwrap();
    let (acc, lambda) = (set.vector("acc").unwrap(), set.scalar("lambda").unwrap());
    assert!(lambda.iter().all(|&l| l < 0.75), "a row on a floor is all surface: λ = {}", lambda[0]);
    // The symmetric form held 0.5003 of the weight when written.
    assert!(symmetric.y < 0.6 * g, "the symmetric form held {} g", symmetric.y);
    for a in acc {
        assert!((a - Vector::<2>::new(0.0, g)).norm() < 1e-9 * g, "the renormalised force is {a}, not g ŷ");
    }
}

/// The summary of `sph run tgv2d --scheme isph ...` with `options`.
fn tgv2d(options: &str) -> sph::driver::Summary {
    let line = format!("sph run tgv2d --scheme isph --re 100 --quiet {options}");
    simulate_line(&line).unwrap_or_else(|e| panic!("{line}: {e}"))
}

#[test]
fn isph_decays_at_the_exact_rate() {
    // Measured at nx = 32, t = 2: decay-rate error 0.07 %, L1 |v| 0.025, 44.6 iterations per
    // solve (docs/validation.md: nx = 50 and 100).
    let s = tgv2d("--nx 32 --tf 2 --outputs 20");
    assert!(s["decay_rate_error"] < 0.012, "decay rate {} ({:.2} %)", s["decay_rate"], 100.0 * s["decay_rate_error"]);
    assert!(s["l1_velocity_error"] < 0.04, "L1 {}", s["l1_velocity_error"]);
    let solve = s.iterations.iter().find(|i| i.group == "pressure").expect("the solve's account");
    assert_eq!(solve.unconverged, 0);
    assert!(solve.mean_sweeps > 5.0 && solve.mean_sweeps < 60.0, "{solve:?}");
}

#[test]
fn the_cavity_with_walls_reaches_ghias_centre_lines() {
    // 30 × 30 to t = 5, the default density relaxation (0.05 with walls): 0.0261 U and
    // 0.0176 U when written; 50 × 50 to t = 10 reaches 0.0111 U and 0.0049 U (docs/validation.md).
    let line = "sph run cavity --scheme isph --nx 30 --re 100 --tf 5 --quiet";
    let s = simulate_line(line).unwrap_or_else(|e| panic!("{line}: {e}"));
    assert!(s["ghia_rms_error_u"] < 0.032, "rms error of u {}", s["ghia_rms_error_u"]);
    assert!(s["ghia_rms_error_v"] < 0.022, "rms error of v {}", s["ghia_rms_error_v"]);
}

#[test]
fn the_dam_break_front_runs_within_the_experiments_scatter() {
    // nx = 20, Re = 100 (δ⁺'s artificial viscosity is Re ≈ 90), to T = 3, with and without
    // Smagorinsky's model: relative rms of Z against all the experimental points 4.0 % when
    // written (4.1 % at nx = 30, 4.3 % at 60: docs/validation.md); the experiments differ by
    // up to 6.6 %, the bound.
    for model in ["none", "smagorinsky"] {
        let line =
            format!("sph run dam-break --scheme isph --nx 20 --re 100 --outputs 44 --turbulence {model} --quiet");
        let s = simulate_line(&line).unwrap_or_else(|e| panic!("{line}: {e}"));
        assert!(s["front_rms_relative_error"] < 0.066, "{model}: {}", s["front_rms_relative_error"]);
        assert!(s["front_rms_error"] < 0.2, "{model}: {} a", s["front_rms_error"]);
        assert_eq!(model == "none", s["mean_eddy_viscosity"] == 0.0, "{model}: ν_t {}", s["mean_eddy_viscosity"]);
    }
}

#[test]
fn twenty_dam_break_steps_are_pinned() {
    // The free surface's parts: λ and the correction matrix at r*, p = 0 on the surface,
    // the excess-only density relaxation, the renormalised force on the surface particles,
    // the shift's free-surface filter, the walls' extrapolated pressure.
    let line = "sph run dam-break --scheme isph --nx 12 --re 100 --max-steps 20 --quiet";
    let s = simulate_line(line).unwrap_or_else(|e| panic!("{line}: {e}"));
    assert_eq!(s.steps, 20);
    insta::assert_snapshot!(format!(
        "t = {:.7e}, kinetic energy = {:.7e}, max|v| = {:.7e}\n",
        s.t_final, s["kinetic_energy"], s["max_velocity"]
    ));
}

#[test]
fn twenty_cavity_steps_with_and_without_a_model_are_pinned() {
    // The walls' terms in every stage: ghost velocity, divergence, the Neumann condition's
    // right-hand side, the mirrored pressure gradient, the shift against the walls, and the
    // density relaxation a walled flow takes by default.
    let mut pinned = String::new();
    for model in ["none", "wall-smagorinsky"] {
        let line = format!("sph run cavity --scheme isph --nx 12 --max-steps 20 --turbulence {model} --quiet");
        let s = simulate_line(&line).unwrap_or_else(|e| panic!("{line}: {e}"));
        assert_eq!(s.steps, 20);
        pinned += &format!(
            "{model}: t = {:.7e}, kinetic energy = {:.7e}, max|v| = {:.7e}, rms u − Ghia = {:.7e}\n",
            s.t_final, s["kinetic_energy"], s["max_velocity"], s["ghia_rms_error_u"]
        );
    }
    insta::assert_snapshot!(pinned);
}

#[test]
fn isph_takes_the_eddy_viscosity_models() {
    for model in ["smagorinsky", "wall-smagorinsky", "wale"] {
        let s = tgv2d(&format!("--nx 16 --tf 0.2 --turbulence {model}"));
        assert!(s["mean_eddy_viscosity"] > 0.0, "{model}: ν_t {}", s["mean_eddy_viscosity"]);
        assert!(s["kinetic_energy"] < 0.25 && s["kinetic_energy"] > 0.15, "{model}: E_k {}", s["kinetic_energy"]);
    }
}

#[test]
fn what_isph_cannot_run_is_refused_with_the_reason() {
    let refused = |line: &str, expected: &[&str]| {
        let e = simulate_line(line).err().unwrap_or_else(|| panic!("{line} ran"));
        for part in expected {
            assert!(e.contains(part), "{line}: {e}");
        }
    };
    refused("sph run tgv2d --scheme isph --integrator pec", &["--integrator pec", "`--integrator euler` only"]);
    refused("sph run dam-break --scheme isph", &["cannot run an inviscid free surface", "`--re`"]);
    refused("sph run tgv2d --scheme isph --density-relaxation 1.5", &["between 0 (none) and 1"]);
    refused(
        "sph run tgv2d --scheme isph --pressure-equation density-invariant --density-relaxation 0.1",
        &["the density-invariant form is there already"],
    );
    refused("sph run cavity --scheme edac --density-relaxation 0.1", &["--density-relaxation", "`--scheme isph`"]);
    refused("sph run tgv2d --scheme edac --pressure-tolerance 1e-6", &["--pressure-tolerance", "`--scheme isph`"]);
    refused("sph run tgv2d --scheme isph --pressure-tolerance 2", &["between 0 and 1"]);
    refused("sph run tgv2d --scheme isph --pressure-equation exact", &["divergence-free, density-invariant"]);
    refused("sph run tgv2d --scheme isph --turbulence k-epsilon", &["cannot take the turbulence model"]);
    assert_eq!("density-invariant".parse::<PressureEquation>(), Ok(PressureEquation::DensityInvariant));
}

/// The last snapshot's particles of `sph run tgv2d --scheme isph` with `options`, on
/// `threads` threads.
fn last_particles(options: &str, threads: usize) -> Particles<2> {
    let dir = tempfile::tempdir().unwrap();
    let line = format!("sph run tgv2d --scheme isph --nx 16 --tf 1 --quiet --out {} {options}", dir.path().display());
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| simulate_line(&line)).unwrap_or_else(|e| panic!("{line}: {e}"));
    read_snapshot::<2>(last_snapshot(dir.path())).unwrap().0
}

#[test]
fn the_solve_and_the_run_are_bit_identical_on_1_2_and_4_threads_and_on_restart() {
    let options = "--max-steps 10 --outputs 1000 --turbulence smagorinsky";
    let one = last_particles(options, 1);
    for threads in [2, 4] {
        assert!(last_particles(options, threads) == one, "{threads} threads differ");
    }
    // Five steps, then five more from the fifth's snapshot.
    let dir = tempfile::tempdir().unwrap();
    let first = format!("sph run tgv2d --scheme isph --nx 16 --tf 1 --quiet --out {} {options}", dir.path().display());
    simulate_line(&first.replace("--max-steps 10", "--max-steps 5")).unwrap();
    let middle = last_snapshot(dir.path());
    let rest = tempfile::tempdir().unwrap();
    let line = format!(
        "sph run tgv2d --scheme isph --nx 16 --tf 1 --quiet --out {} --restart {} {}",
        rest.path().display(),
        middle.display(),
        options.replace("--max-steps 10", "--max-steps 5")
    );
    simulate_line(&line).unwrap_or_else(|e| panic!("{line}: {e}"));
    let resumed = read_snapshot::<2>(last_snapshot(rest.path())).unwrap().0;
    assert!(resumed == one, "the restart differs");
}
