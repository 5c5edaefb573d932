//! What the equations' unit tests share: particle sets built from positions, a system around
//! them, one group run on them, and properties read back in the order the particles were
//! given (the neighbour search may reorder a set, so every set carries an `id`).

use sph_runtime::dsl::EquationList;
use sph_runtime::nnps::Domain;
use sph_runtime::prelude::*;

/// The name of the set the tests build.
pub const FLUID: &str = "fluid";

/// A set `fluid` at positions `x`, with `h`, `m` and `rho` the same for every particle, zero
/// velocity, an `id` per particle and, of zeros, every property in `extra`.
pub fn fluid<const D: usize>(
    x: Vec<Vector<D>>,
    h: f64,
    m: f64,
    rho: f64,
    extra: &[(&str, PropertyKind)],
) -> ParticleSet<D> {
    let n = x.len();
    let mut set = ParticleSet::new(FLUID, n);
    set.set_vector("x", x).unwrap();
    set.set_vector("v", vec![Vector::zeros(); n]).unwrap();
    set.set_scalar("h", vec![h; n]).unwrap();
    set.set_scalar("m", vec![m; n]).unwrap();
    set.set_scalar("rho", vec![rho; n]).unwrap();
    set.set_scalar("id", (0..n).map(|i| i as f64).collect()).unwrap();
    for &(name, kind) in extra {
        set.add_property(name, kind).unwrap();
    }
    set
}

/// A system of the one set `set` in `domain`, its search covering `radius_scale` h.
pub fn system<const D: usize>(set: ParticleSet<D>, domain: Domain<D>, radius_scale: f64) -> System<D> {
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    System::new(particles, domain, radius_scale).unwrap()
}

/// A domain with no periodic axis around everything the tests place.
pub fn open<const D: usize>() -> Domain<D> {
    Domain::new(Vector::repeat(-100.0), Vector::repeat(100.0), [false; D]).unwrap()
}

/// The unit box, periodic along every axis.
pub fn periodic<const D: usize>() -> Domain<D> {
    Domain::periodic(Vector::zeros(), Vector::repeat(1.0)).unwrap()
}

/// Runs `equations` once as one group on `fluid` with `fluid` as its source.
pub fn run<const D: usize, K: Kernel<D>, E: EquationList<D> + 'static>(
    system: &mut System<D>,
    kernel: K,
    equations: E,
) {
    Group::new("test", FLUID, &[FLUID], kernel, equations).boxed().run(system, 0.0, 0.0).unwrap();
}

/// As [`run`], with the step `dt` the equations see.
pub fn run_with_dt<const D: usize, K: Kernel<D>, E: EquationList<D> + 'static>(
    system: &mut System<D>,
    kernel: K,
    equations: E,
    dt: f64,
) {
    Group::new("test", FLUID, &[FLUID], kernel, equations).boxed().run(system, 0.0, dt).unwrap();
}

/// Writes `values` (in the order the particles were given) into scalar `name`.
pub fn set_scalar<const D: usize>(system: &mut System<D>, name: &str, values: &[f64]) {
    let set = system.particles_mut().get_mut(FLUID).unwrap();
    let ids = ids(set);
    let column = set.scalar_mut(name).unwrap();
    for (k, &id) in ids.iter().enumerate() {
        column[k] = values[id];
    }
}

/// Writes `values` (in the order the particles were given) into vector `name`.
pub fn set_vector<const D: usize>(system: &mut System<D>, name: &str, values: &[Vector<D>]) {
    let set = system.particles_mut().get_mut(FLUID).unwrap();
    let ids = ids(set);
    let column = set.vector_mut(name).unwrap();
    for (k, &id) in ids.iter().enumerate() {
        column[k] = values[id];
    }
}

/// Scalar `name`, in the order the particles were given.
pub fn scalar<const D: usize>(system: &System<D>, name: &str) -> Vec<f64> {
    let set = system.particles().get(FLUID).unwrap();
    in_given_order(&ids(set), set.scalar(name).unwrap())
}

/// Vector `name`, in the order the particles were given.
pub fn vector<const D: usize>(system: &System<D>, name: &str) -> Vec<Vector<D>> {
    let set = system.particles().get(FLUID).unwrap();
    in_given_order(&ids(set), set.vector(name).unwrap())
}

/// Tensor `name`, in the order the particles were given.
pub fn tensor<const D: usize>(system: &System<D>, name: &str) -> Vec<Tensor<D>> {
    let set = system.particles().get(FLUID).unwrap();
    in_given_order(&ids(set), set.tensor(name).unwrap())
}

fn ids<const D: usize>(set: &ParticleSet<D>) -> Vec<usize> {
    set.scalar("id").unwrap().iter().map(|&id| id as usize).collect()
}

fn in_given_order<T: Clone>(ids: &[usize], values: &[T]) -> Vec<T> {
    let mut out = values.to_vec();
    for (k, &id) in ids.iter().enumerate() {
        out[id] = values[k].clone();
    }
    out
}

/// A deterministic number in [-1/2, 1/2) from an integer (a hash, for jitter).
pub fn noise(k: usize) -> f64 {
    let mut z = (k as u64).wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
}

/// An n × n lattice of spacing 1/n filling the unit square (cell centred), each point moved
/// by up to `jitter` · dx/2 along each axis.
pub fn square_lattice(n: usize, jitter: f64) -> Vec<Vector<2>> {
    let dx = 1.0 / n as f64;
    let mut x = Vec::with_capacity(n * n);
    for j in 0..n {
        for i in 0..n {
            let k = 2 * (j * n + i);
            x.push(Vector::<2>::new(
                (i as f64 + 0.5 + jitter * noise(k)) * dx,
                (j as f64 + 0.5 + jitter * noise(k + 1)) * dx,
            ));
        }
    }
    x
}

/// The largest |a_k| over `values`, for scales of round-off.
pub fn max_norm<const D: usize>(values: &[Vector<D>]) -> f64 {
    values.iter().map(|v| v.norm()).fold(0.0, f64::max)
}

/// Asserts |a - b| ≤ tol (1 + |b|).
#[track_caller]
pub fn assert_close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol * (1.0 + b.abs()), "{a} against {b} (difference {:e})", a - b);
}

/// Σ_n Δx² W(|r_n|) cos(k x_n) over the offsets r_n = Δx (i, j) of a square lattice: the
/// kernel's Fourier transform at (k, 0) as a lattice sum makes it (aliasing included), what a
/// kernel-weighted sum does to a mode on a lattice.
pub fn lattice_transform<K: Kernel<2>>(kernel: K, dx: f64, h: f64, k: f64) -> f64 {
    let reach = (kernel.support(h) / dx).ceil() as i64;
    let mut sum = 0.0;
    for i in -reach..=reach {
        for j in -reach..=reach {
            let (x, y) = (i as f64 * dx, j as f64 * dx);
            sum += dx * dx * kernel.value((x * x + y * y).sqrt(), h) * (k * x).cos();
        }
    }
    sum
}
