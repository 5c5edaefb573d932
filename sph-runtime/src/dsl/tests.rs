//! Tests of the equation runtime: fused groups against hand-written sums, options, access
//! checks and determinism across thread counts.

use super::*;
use crate::kernel::Kernel;
use crate::nnps::Domain;
use crate::particles::{ParticleSet, Particles, PropertyKind, Tag};
use crate::{SphError, Vector, equation};

/// A smooth compactly supported weight, enough for testing the runtime (the real kernels
/// have their own tests).
#[derive(Clone, Copy)]
struct TestKernel;

impl<const D: usize> Kernel<D> for TestKernel {
    const NAME: &'static str = "test";
    fn radius_scale(&self) -> f64 {
        2.0
    }
    fn value(&self, r: f64, h: f64) -> f64 {
        let q = r / h;
        if q < 2.0 { (1.0 - q * q / 4.0).powi(3) } else { 0.0 }
    }
    fn dwdr(&self, r: f64, h: f64) -> f64 {
        let q = r / h;
        if q < 2.0 { -1.5 * q / h * (1.0 - q * q / 4.0).powi(2) } else { 0.0 }
    }
}

struct Density;

#[equation]
impl Density {
    fn initialize(&self, d_rho: &mut f64) {
        *d_rho = 0.0;
    }
    fn interact(&self, d_rho: &mut f64, s_m: f64, wij: f64) {
        *d_rho += s_m * wij;
    }
}

struct Continuity;

#[equation]
impl Continuity {
    fn initialize(&self, d_arho: &mut f64) {
        *d_arho = 0.0;
    }
    fn interact(&self, d_arho: &mut f64, s_m: f64, vij: Vector<D>, dwij: Vector<D>) {
        *d_arho += s_m * vij.dot(&dwij);
    }
}

struct Pressure {
    c0: f64,
}

#[equation]
impl Pressure {
    fn initialize(&self, d_acc: &mut Vector<D>) {
        *d_acc = Vector::zeros();
    }
    fn interact(&self, d_acc: &mut Vector<D>, d_rho: f64, s_m: f64, s_rho: f64, dwij: Vector<D>) {
        let p = |rho: f64| self.c0 * self.c0 * (rho - 1.0);
        *d_acc -= dwij * (s_m * (p(d_rho) / (d_rho * d_rho) + p(s_rho) / (s_rho * s_rho)));
    }
}

struct Viscosity {
    nu: f64,
}

#[equation]
impl Viscosity {
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        s_m: f64,
        s_rho: f64,
        xij: Vector<D>,
        vij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        *d_acc += vij * (s_m * 2.0 * self.nu / s_rho * xij.dot(&dwij) / (r2ij + 0.01 * hij * hij));
    }
}

/// Velocity gradient: a tensor written per pair.
struct Gradient;

#[equation]
impl Gradient {
    fn initialize(&self, d_gradv: &mut Tensor<D>) {
        *d_gradv = Tensor::zeros();
    }
    fn interact(&self, d_gradv: &mut Tensor<D>, s_m: f64, s_rho: f64, vij: Vector<D>, dwij: Vector<D>) {
        *d_gradv -= vij * dwij.transpose() * (s_m / s_rho);
    }
}

use crate::Tensor;

/// A jittered periodic lattice of n × n particles on the unit square.
fn lattice(n: usize) -> (Particles<2>, Domain<2>) {
    let dx = 1.0 / n as f64;
    let mut x = Vec::new();
    let mut v = Vec::new();
    for j in 0..n {
        for i in 0..n {
            // Deterministic jitter and a smooth velocity field.
            let jitter = |k: usize| 0.1 * dx * (((k * 7919) % 101) as f64 / 101.0 - 0.5);
            let p =
                Vector::<2>::new((i as f64 + 0.5) * dx + jitter(i + 3 * j), (j as f64 + 0.5) * dx + jitter(5 * i + j));
            v.push(Vector::<2>::new(
                (2.0 * std::f64::consts::PI * p.y).sin(),
                (2.0 * std::f64::consts::PI * p.x).cos(),
            ));
            x.push(p);
        }
    }
    let len = x.len();
    let mut set = ParticleSet::new("fluid", len);
    set.set_vector("x", x).unwrap();
    set.set_vector("v", v).unwrap();
    set.set_scalar("h", vec![1.2 * dx; len]).unwrap();
    set.set_scalar("m", vec![dx * dx; len]).unwrap();
    for name in ["rho", "arho"] {
        set.add_property(name, PropertyKind::Scalar).unwrap();
    }
    set.add_property("acc", PropertyKind::Vector).unwrap();
    set.add_property("gradv", PropertyKind::Tensor).unwrap();
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    (particles, Domain::periodic(Vector::zeros(), Vector::repeat(1.0)).unwrap())
}

fn system(n: usize) -> System<2> {
    let (particles, domain) = lattice(n);
    System::new(particles, domain, 2.0).unwrap()
}

fn scalar(system: &System<2>, name: &str) -> Vec<f64> {
    system.particles().get("fluid").unwrap().scalar(name).unwrap().to_vec()
}

fn vector(system: &System<2>, name: &str) -> Vec<Vector<2>> {
    system.particles().get("fluid").unwrap().vector(name).unwrap().to_vec()
}

#[test]
fn density_group_matches_a_hand_written_sum() {
    let mut sys = system(12);
    Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).boxed().run(&mut sys, 0.0, 0.0).unwrap();
    let set = sys.particles().get("fluid").unwrap();
    let (x, h, m) = (set.vector("x").unwrap(), set.scalar("h").unwrap(), set.scalar("m").unwrap());
    let domain = sys.domain();
    for i in 0..set.len() {
        let mut rho = 0.0;
        for j in 0..set.len() {
            let r = domain.min_image(x[i] - x[j]).norm();
            rho += m[j] * <TestKernel as Kernel<2>>::value(&TestKernel, r, 0.5 * (h[i] + h[j]));
        }
        let got = set.scalar("rho").unwrap()[i];
        assert!((got - rho).abs() < 1e-12 * rho, "particle {i}: {got} against {rho}");
    }
}

#[test]
fn one_fused_group_equals_three_groups() {
    let mut fused = system(10);
    let mut separate = system(10);
    for sys in [&mut fused, &mut separate] {
        Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).boxed().run(sys, 0.0, 0.0).unwrap();
    }
    Group::new("rates", "fluid", &["fluid"], TestKernel, (Continuity, Pressure { c0: 10.0 }, Viscosity { nu: 0.01 }))
        .boxed()
        .run(&mut fused, 0.0, 0.0)
        .unwrap();
    let mut groups: Vec<Box<dyn Stage<2>>> = vec![
        Group::new("continuity", "fluid", &["fluid"], TestKernel, (Continuity,)).boxed(),
        Group::new("pressure", "fluid", &["fluid"], TestKernel, (Pressure { c0: 10.0 },)).boxed(),
        Group::new("viscosity", "fluid", &["fluid"], TestKernel, (Viscosity { nu: 0.01 },)).boxed(),
    ];
    for g in &mut groups {
        g.run(&mut separate, 0.0, 0.0).unwrap();
    }
    assert_eq!(scalar(&fused, "arho"), scalar(&separate, "arho"));
    // Pressure and viscosity add into the same `acc`: fused, their terms interleave pair by
    // pair, so the sums agree to rounding, not bit for bit.
    let (a, b) = (vector(&fused, "acc"), vector(&separate, "acc"));
    let scale = b.iter().map(|v| v.norm()).fold(0.0, f64::max);
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).norm() <= 1e-13 * scale, "{x} against {y}");
    }
    assert!(scalar(&fused, "arho").iter().any(|a| a.abs() > 1e-3), "the velocity field compresses somewhere");
}

#[test]
fn bit_identical_for_1_2_and_4_threads() {
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut sys = system(40);
            Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).boxed().run(&mut sys, 0.0, 0.0).unwrap();
            Group::new(
                "rates",
                "fluid",
                &["fluid"],
                TestKernel,
                (Continuity, Pressure { c0: 10.0 }, Viscosity { nu: 0.01 }, Gradient),
            )
            .boxed()
            .run(&mut sys, 0.0, 0.0)
            .unwrap();
            let set = sys.particles().get("fluid").unwrap();
            let mut bits: Vec<u64> = set.scalar("arho").unwrap().iter().map(|a| a.to_bits()).collect();
            bits.extend(set.vector("acc").unwrap().iter().flat_map(|a| a.iter().map(|c| c.to_bits())));
            bits.extend(set.tensor("gradv").unwrap().iter().flat_map(|a| a.iter().map(|c| c.to_bits())));
            bits
        })
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(4));
}

#[test]
fn velocity_gradient_of_a_linear_field_is_exact_in_the_interior() {
    // v = A x on a regular (non-periodic) lattice: the SPH gradient with the renormalised
    // sum is not exact, but the symmetric difference form Σ V_j (v_j - v_i) ⊗ ∇W is, up to
    // the kernel's first moment, which vanishes by symmetry at interior lattice points.
    let n = 12;
    let dx = 1.0 / n as f64;
    let a = nalgebra::Matrix2::new(0.3, -1.1, 0.7, 0.2);
    let mut x = Vec::new();
    for j in 0..n {
        for i in 0..n {
            x.push(Vector::<2>::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx));
        }
    }
    let len = x.len();
    let v: Vec<Vector<2>> = x.iter().map(|p| a * p).collect();
    let mut set = ParticleSet::new("fluid", len);
    set.set_vector("x", x).unwrap();
    set.set_vector("v", v).unwrap();
    set.set_scalar("h", vec![1.2 * dx; len]).unwrap();
    set.set_scalar("m", vec![dx * dx; len]).unwrap();
    set.set_scalar("rho", vec![1.0; len]).unwrap();
    set.add_property("gradv", PropertyKind::Tensor).unwrap();
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    let domain = Domain::new(Vector::zeros(), Vector::repeat(1.0), [false; 2]).unwrap();
    let mut sys = System::new(particles, domain, 2.0).unwrap();
    Group::new("gradient", "fluid", &["fluid"], TestKernel, (Gradient,)).boxed().run(&mut sys, 0.0, 0.0).unwrap();
    let set = sys.particles().get("fluid").unwrap();
    // The discrete gradient of a linear field on a lattice is A times the kernel's second
    // moment Σ V_j x_ji ⊗ ∇W, the same tensor at every interior point.
    let x = set.vector("x").unwrap();
    let gradv = set.tensor("gradv").unwrap();
    let interior: Vec<usize> = (0..len).filter(|&i| x[i].iter().all(|c| (0.25..0.75).contains(c))).collect();
    let reference = gradv[interior[0]];
    for &i in &interior {
        assert!((gradv[i] - reference).norm() < 1e-9, "particle {i}");
    }
    let moment = reference * a.try_inverse().unwrap();
    assert!((moment - nalgebra::Matrix2::identity() * moment[(0, 0)]).norm() < 1e-9, "isotropic moment: {moment}");
}

struct Halve;

#[equation]
impl Halve {
    fn post_loop(&self, d_rho: &mut f64) {
        *d_rho *= 0.5;
    }
    fn converged(&self, d_rho: &[f64]) -> bool {
        d_rho.iter().all(|r| r.abs() < 1e-3)
    }
}

#[test]
fn iterated_group_stops_when_converged_within_bounds() {
    let mut sys = system(8);
    sys.particles_mut().get_mut("fluid").unwrap().scalar_mut("rho").unwrap().fill(1.0);
    // 0.5^10 < 1e-3 < 0.5^9: ten iterations.
    let mut converging = Group::new("halve", "fluid", &[], TestKernel, (Halve,)).iterate(1, 100).boxed();
    converging.run(&mut sys, 0.0, 0.0).unwrap();
    assert_eq!(scalar(&sys, "rho")[0], 0.5f64.powi(10));
    // A second run from 1.5e-3: one sweep. The count keeps both.
    sys.particles_mut().get_mut("fluid").unwrap().scalar_mut("rho").unwrap().fill(1.5e-3);
    converging.run(&mut sys, 0.0, 0.0).unwrap();
    let count = converging.iterations().unwrap();
    assert_eq!(count, Iterations { runs: 2, sweeps: 11, most: 10, limit: 100, unconverged: 0 });
    assert_eq!(count.mean(), 5.5);
    sys.particles_mut().get_mut("fluid").unwrap().scalar_mut("rho").unwrap().fill(1.0);
    let mut capped = Group::new("halve", "fluid", &[], TestKernel, (Halve,)).iterate(1, 3).boxed();
    capped.run(&mut sys, 0.0, 0.0).unwrap();
    assert_eq!(scalar(&sys, "rho")[0], 0.125, "stops at max_iterations");
    assert_eq!(capped.iterations().unwrap().unconverged, 1, "and says it stopped unconverged");
    let once: Box<dyn Stage<2>> = Group::new("halve", "fluid", &[], TestKernel, (Halve,)).boxed();
    assert_eq!(once.iterations(), None, "a group that does not iterate has no account");
    sys.particles_mut().get_mut("fluid").unwrap().scalar_mut("rho").unwrap().fill(1e-6);
    Group::new("halve", "fluid", &[], TestKernel, (Halve,)).iterate(4, 10).boxed().run(&mut sys, 0.0, 0.0).unwrap();
    assert_eq!(scalar(&sys, "rho")[0], 1e-6 / 16.0, "runs at least min_iterations");
}

#[test]
fn condition_and_real_options() {
    let mut sys = system(8);
    let set = sys.particles_mut().get_mut("fluid").unwrap();
    set.scalar_mut("rho").unwrap().fill(1.0);
    set.tags_mut()[0] = Tag::Boundary;
    Group::new("halve", "fluid", &[], TestKernel, (Halve,))
        .condition(|t, _| t > 1.0)
        .boxed()
        .run(&mut sys, 0.5, 0.1)
        .unwrap();
    assert_eq!(scalar(&sys, "rho")[1], 1.0, "condition false: not run");
    Group::new("halve", "fluid", &[], TestKernel, (Halve,))
        .condition(|t, _| t > 1.0)
        .boxed()
        .run(&mut sys, 1.5, 0.1)
        .unwrap();
    let rho = scalar(&sys, "rho");
    assert_eq!((rho[0], rho[1]), (1.0, 0.5), "real: the boundary particle is left alone");
    Group::new("halve", "fluid", &[], TestKernel, (Halve,)).real(false).boxed().run(&mut sys, 0.0, 0.1).unwrap();
    assert_eq!(scalar(&sys, "rho")[0], 0.5);
}

struct SmallestSpacing {
    factor: f64,
    calls: usize,
}

#[equation]
impl SmallestSpacing {
    fn reduce(&mut self, d_h: &[f64], c_dt_limit: &mut f64) {
        self.calls += 1;
        *c_dt_limit = self.factor * d_h.iter().copied().fold(f64::INFINITY, f64::min);
    }
}

#[test]
fn reduce_writes_a_set_constant() {
    let mut sys = system(8);
    sys.particles_mut().get_mut("fluid").unwrap().scalar_mut("h").unwrap()[3] = 0.01;
    let mut group = Group::new("dt", "fluid", &[], TestKernel, (SmallestSpacing { factor: 0.25, calls: 0 },));
    group.run(&mut sys, 0.0, 0.0).unwrap();
    let limit = sys.particles().get("fluid").unwrap().constant("dt_limit").unwrap()[0];
    assert_eq!(limit, 0.0025);
    assert_eq!(group.equations().0.calls, 1, "reduce may keep state in the equation (&mut self)");
}

/// Doubles the kernel gradient for the equations after it: the declared rewrite hook.
struct DoubleGradient;

#[equation]
impl DoubleGradient {
    fn interact(&self, dwij: &mut Vector<D>) {
        *dwij *= 2.0;
    }
}

#[test]
fn a_rewritten_pair_quantity_reaches_only_the_equations_after_it() {
    let mut plain = system(8);
    let mut corrected = system(8);
    // The rewrite keeps its group scalar: compare with the scalar loop, in the same order.
    plain.set_lanes(false);
    for sys in [&mut plain, &mut corrected] {
        Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).boxed().run(sys, 0.0, 0.0).unwrap();
    }
    Group::new("rates", "fluid", &["fluid"], TestKernel, (Continuity,)).boxed().run(&mut plain, 0.0, 0.0).unwrap();
    Group::new("rates", "fluid", &["fluid"], TestKernel, (DoubleGradient, Continuity))
        .boxed()
        .run(&mut corrected, 0.0, 0.0)
        .unwrap();
    let doubled: Vec<f64> = scalar(&plain, "arho").iter().map(|a| 2.0 * a).collect();
    assert_eq!(scalar(&corrected, "arho"), doubled);
    let info = <(DoubleGradient, Continuity) as EquationList<2>>::describe();
    assert_eq!(info[0].rewrites, PairNeeds::DWIJ);
}

#[test]
fn a_missing_property_names_equation_property_set_and_kind() {
    let mut sys = system(8);
    let err = Group::new("gradient", "fluid", &["fluid"], TestKernel, (Continuity, Gradient))
        .boxed()
        .check(&mut {
            let (mut particles, domain) = lattice(8);
            let set = particles.get_mut("fluid").unwrap();
            set.remove_particles(&[]).unwrap();
            let mut bare = ParticleSet::new("fluid", set.len());
            for name in ["x", "v"] {
                bare.set_vector(name, set.vector(name).unwrap().to_vec()).unwrap();
            }
            for name in ["h", "m", "rho", "arho"] {
                bare.set_scalar(name, set.scalar(name).unwrap().to_vec()).unwrap();
            }
            bare.add_property("gradv", PropertyKind::Vector).unwrap();
            let mut p = Particles::new();
            p.add(bare).unwrap();
            let _ = &mut sys;
            System::new(p, domain, 2.0).unwrap()
        })
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "equation `Gradient` needs tensor property `gradv` on particle set `fluid`: the set stores it as a vector"
    );
    let err =
        Group::new("g", "fluid", &["wall"], TestKernel, (Continuity,)).boxed().run(&mut sys, 0.0, 0.0).unwrap_err();
    assert_eq!(err.to_string(), "no particle set named `wall` (there are: fluid)");
}

/// Writes a destination property that [`ReadsNeighbourDensity`] reads at the sources.
struct WritesDensity;

#[equation]
impl WritesDensity {
    fn interact(&self, d_rho: &mut f64, wij: f64) {
        *d_rho += wij;
    }
}

struct ReadsNeighbourDensity;

#[equation]
impl ReadsNeighbourDensity {
    fn interact(&self, d_arho: &mut f64, s_rho: f64) {
        *d_arho += s_rho;
    }
}

#[test]
fn writing_what_a_neighbour_reads_in_the_same_sweep_is_refused() {
    let mut sys = system(8);
    let err = Group::new("bad", "fluid", &["fluid"], TestKernel, (WritesDensity, ReadsNeighbourDensity))
        .boxed()
        .run(&mut sys, 0.0, 0.0)
        .unwrap_err();
    assert!(matches!(err, SphError::AccessConflict { .. }));
    assert_eq!(
        err.to_string(),
        "access conflict in group `bad`: `WritesDensity` writes `d_rho` in its pair phase while \
         `ReadsNeighbourDensity` reads `s_rho` of the same set `fluid`; a neighbour would see a value \
         that depends on the order of the sweep: put them in two groups"
    );
}

/// Reads the density in its pair phase: after [`Density`] has summed it, in a later group.
struct ReadsOwnDensity;

#[equation]
impl ReadsOwnDensity {
    fn interact(&self, d_arho: &mut f64, d_rho: f64, wij: f64) {
        *d_arho += d_rho * wij;
    }
}

#[test]
fn reading_a_partial_sum_of_another_equation_is_refused() {
    let mut sys = system(8);
    let err = Group::new("partial", "fluid", &["fluid"], TestKernel, (Density, ReadsOwnDensity))
        .boxed()
        .run(&mut sys, 0.0, 0.0)
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "access conflict in group `partial`: `ReadsOwnDensity` reads `d_rho` in its pair phase while `Density` \
         accumulates `d_rho` in the same traversal, so it would see a partial sum: put `ReadsOwnDensity` in a later group"
    );
    // Both adding into the same property is fine.
    Group::new("rates", "fluid", &["fluid"], TestKernel, (Pressure { c0: 1.0 }, Viscosity { nu: 0.1 }))
        .boxed()
        .run(&mut sys, 0.0, 0.0)
        .unwrap();
}

/// A system of `n`² jittered particles, each with its original index as `id`, with a
/// neighbour skin of `skin` h.
fn jittered(n: usize, skin: f64) -> System<2> {
    let (mut particles, domain) = lattice(n);
    let set = &mut particles.sets_mut()[0];
    let ids: Vec<f64> = (0..set.len()).map(|i| i as f64).collect();
    set.set_scalar("id", ids).unwrap();
    let mut sys = System::new(particles, domain, 2.0).unwrap();
    jostle(&mut sys, n, 0.2, 0);
    sys.set_neighbour_skin(skin * 1.2 / n as f64).unwrap();
    sys
}

/// Moves every particle by up to `step` · Δx per axis, by a function of its `id` and `seed`
/// (so the same particle moves alike in systems that ordered their particles differently),
/// and marks the neighbours stale.
fn jostle(sys: &mut System<2>, n: usize, step: f64, seed: u64) {
    let dx = 1.0 / n as f64;
    let set = sys.particles_mut().get_mut("fluid").unwrap();
    let ids = set.scalar("id").unwrap().to_vec();
    for (x, id) in set.vector_mut("x").unwrap().iter_mut().zip(ids) {
        let phase = id * 12.9898 + seed as f64 * 78.233;
        *x += Vector::<2>::new(phase.sin(), (1.7 * phase).cos()) * (step * dx);
    }
    sys.update_neighbours().unwrap();
}

/// Σ_j m_j W_ij of every particle, in the order of `id`.
fn densities_by_id(sys: &mut System<2>) -> Vec<(f64, f64)> {
    Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).boxed().run(sys, 0.0, 0.0).unwrap();
    let set = sys.particles().get("fluid").unwrap();
    let mut by_id: Vec<(f64, f64)> =
        set.scalar("id").unwrap().iter().copied().zip(set.scalar("rho").unwrap().iter().copied()).collect();
    by_id.sort_by(|a, b| a.0.total_cmp(&b.0));
    by_id
}

#[test]
fn lists_with_a_skin_give_the_sums_of_fresh_lists() {
    let n = 24;
    let (mut fresh, mut kept) = (jittered(n, 0.0), jittered(n, 0.3));
    for step in 0..8 {
        // Moves of up to 0.04 Δx per axis: under half the skin (0.18 Δx) for the first few,
        // beyond it later, so the kept lists are both reused and rebuilt.
        let (a, b) = (densities_by_id(&mut fresh), densities_by_id(&mut kept));
        assert_eq!(a.len(), b.len());
        for ((ida, ra), (idb, rb)) in a.iter().zip(&b) {
            assert_eq!(ida, idb, "step {step}");
            // The same pairs; only the order of the sum may differ.
            assert!((ra - rb).abs() <= 1e-14 * ra, "step {step}: {ra} against {rb}");
        }
        // The same direction field every time: the displacements add up.
        jostle(&mut fresh, n, 0.04, 1);
        jostle(&mut kept, n, 0.04, 1);
    }
    assert_eq!(fresh.rebuilds(), 8);
    assert_eq!(kept.neighbour_skin(), 0.3 * 1.2 / n as f64);
    assert!(kept.rebuilds() >= 2 && kept.rebuilds() <= 4, "{} rebuilds", kept.rebuilds());
}

#[test]
fn a_bad_skin_is_an_error() {
    let mut sys = system(8);
    for skin in [-0.1, f64::NAN, f64::INFINITY] {
        let err = sys.set_neighbour_skin(skin).unwrap_err().to_string();
        assert!(err.contains("skin") && err.contains("must be finite and not negative"), "{err}");
    }
}

/// Grows h: not allowed with lists kept over several steps.
struct GrowH;

#[equation]
impl GrowH {
    fn post_loop(&self, d_h: &mut f64) {
        *d_h *= 1.001;
    }
}

#[test]
fn a_scheme_that_changes_h_cannot_keep_neighbour_lists() {
    use crate::integrator::{Integrated, Integrator, IntegratorKind};
    use crate::solver::{Scheme, Solver, TimeStep};
    let scheme = || {
        let stages = vec![Group::new("grow", "fluid", &[], TestKernel, (GrowH,)).boxed()];
        let integrator = Integrator::new(IntegratorKind::Euler, vec![Integrated::new("fluid", "x", "v")]);
        Scheme::new("growing", stages, integrator, TimeStep::Fixed(1e-3))
    };
    let mut sys = system(8);
    sys.set_neighbour_skin(0.01).unwrap();
    let err = Solver::new(sys, scheme()).err().expect("refused").to_string();
    assert!(err.contains("`GrowH` of group `grow` changes the smoothing length `h`"), "{err}");
    assert!(Solver::new(system(8), scheme()).is_ok(), "without a skin h may change");
}

/// The pairs of [`Density`] without its `initialize`: for sources added to a group.
struct DensityPairs;

#[equation]
impl DensityPairs {
    fn interact(&self, d_rho: &mut f64, s_m: f64, wij: f64) {
        *d_rho += s_m * wij;
    }
}

/// The lattice of [`lattice`] cut in two sets: `fluid`, the first half of the particles, and
/// `wall`, the second.
fn two_sets(n: usize) -> System<2> {
    let (particles, domain) = lattice(n);
    let all = particles.get("fluid").unwrap();
    let half = all.len() / 2;
    let mut cut = Particles::new();
    for (name, range) in [("fluid", 0..half), ("wall", half..all.len())] {
        let mut set = ParticleSet::new(name, range.len());
        set.set_vector("x", all.vector("x").unwrap()[range.clone()].to_vec()).unwrap();
        set.set_vector("v", all.vector("v").unwrap()[range.clone()].to_vec()).unwrap();
        set.set_scalar("h", all.scalar("h").unwrap()[range.clone()].to_vec()).unwrap();
        set.set_scalar("m", all.scalar("m").unwrap()[range].to_vec()).unwrap();
        set.add_property("rho", PropertyKind::Scalar).unwrap();
        cut.add(set).unwrap();
    }
    System::new(cut, domain, 2.0).unwrap()
}

#[test]
fn equations_added_for_some_sources_sum_as_one_list_of_all_pairs() {
    let mut one = two_sets(12);
    let mut blocks = two_sets(12);
    // The blocks' pairs run one by one: compare the scalar loops, in the same order.
    one.set_lanes(false);
    blocks.set_lanes(false);
    Group::new("density", "fluid", &["fluid", "wall"], TestKernel, (Density,)).boxed().run(&mut one, 0.0, 0.0).unwrap();
    let group =
        Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).with_sources(&["wall"], (DensityPairs,));
    let mut stage = group.boxed();
    assert_eq!(stage.sources(), ["fluid", "wall"]);
    assert_eq!(stage.describe().iter().map(|e| e.name).collect::<Vec<_>>(), ["Density", "DensityPairs"]);
    stage.run(&mut blocks, 0.0, 0.0).unwrap();
    assert_eq!(scalar(&one, "rho"), scalar(&blocks, "rho"), "the same sums in the same order");
    // The wall's pairs are in it: without them the fluid's density is smaller near the cut.
    let mut alone = two_sets(12);
    Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).boxed().run(&mut alone, 0.0, 0.0).unwrap();
    assert!(scalar(&alone, "rho").iter().zip(scalar(&one, "rho")).any(|(a, b)| a < &b));
}

#[test]
fn equations_added_for_some_sources_run_their_pairs_only() {
    // The same equation among the group's own and for the wall: its `initialize` runs once,
    // its pairs over both, as one equation with both sources.
    let mut one = two_sets(12);
    let mut both = two_sets(12);
    one.set_lanes(false);
    both.set_lanes(false);
    Group::new("density", "fluid", &["fluid", "wall"], TestKernel, (Density,)).boxed().run(&mut one, 0.0, 0.0).unwrap();
    let group = Group::new("density", "fluid", &["fluid"], TestKernel, (Density,)).with_sources(&["wall"], (Density,));
    group.boxed().run(&mut both, 0.0, 0.0).unwrap();
    assert_eq!(scalar(&one, "rho"), scalar(&both, "rho"));
    // Alone for the wall, its `initialize` would never run.
    let group =
        Group::new("density", "fluid", &["fluid"], TestKernel, (DensityPairs,)).with_sources(&["wall"], (Density,));
    let e = group.boxed().run(&mut both, 0.0, 0.0).unwrap_err().to_string();
    assert_eq!(
        e,
        "group `density`: `Density`, added for the sources wall, has phases besides its pair phase, and only its \
         pairs run there: put it among the group's own equations too, where its other phases run once"
    );
}
