//! What the cases build their particle sets from: lattices, fluid sets with the physical
//! properties a scheme starts from, and solid sets in layers that fill any kernel's support.

use sph_runtime::nnps::Domain;
use sph_runtime::solver::WalledBox;
use sph_runtime::{KernelKind, ParticleSet, Particles, Result, Vector};

/// The points of a lattice of spacing `dx` with `counts` points along each axis, the first at
/// `origin` + Δx/2 on every axis (cell centred), in x-fastest order.
pub fn lattice<const D: usize>(origin: Vector<D>, counts: [usize; D], dx: f64) -> Vec<Vector<D>> {
    let total: usize = counts.iter().product();
    (0..total)
        .map(|mut k| {
            let mut x = origin;
            for (axis, count) in counts.iter().enumerate() {
                x[axis] += (k % count) as f64 * dx + 0.5 * dx;
                k /= count;
            }
            x
        })
        .collect()
}

/// The layers of solid particles a wall needs so that every kernel of the library sees a full
/// support through it at smoothing length `h` (3h for the quintic spline and the Gaussian).
pub fn wall_layers(h: f64, dx: f64) -> usize {
    let support = KernelKind::ALL.iter().map(|k| k.radius_scale()).fold(0.0, f64::max) * h;
    (support / dx - 1e-9).ceil() as usize
}

/// A plane channel of `along` columns of spacing `dx`, periodic in x, between flat walls at
/// y = 0 and y = `width`: its domain, which holds the walls' layers, and the particle sets,
/// `fluid` and the solid `wall` at rest (ρ0 = 1) in [`wall_layers`] rows under and over it.
pub struct PlaneChannel {
    /// Columns of particles along x.
    pub along: usize,
    /// The distance between the walls.
    pub width: f64,
    /// Particle spacing.
    pub dx: f64,
    /// Smoothing length.
    pub h: f64,
}

impl PlaneChannel {
    /// The domain: periodic in x over `along` Δx, from under the lower wall's layers to over
    /// the upper's.
    pub fn domain(&self) -> Result<Domain<2>> {
        let thickness = wall_layers(self.h, self.dx) as f64 * self.dx;
        let length = self.along as f64 * self.dx;
        Domain::new(Vector::<2>::new(0.0, -thickness), Vector::<2>::new(length, self.width + thickness), [true, false])
    }

    /// The box the fluid fills between the walls (for remeshing).
    pub fn walled_box(&self) -> WalledBox<2> {
        WalledBox { lo: Vector::zeros(), hi: Vector::<2>::new(self.along as f64 * self.dx, self.width) }
    }

    /// The fluid lattice's points, `width`/Δx rows from y = Δx/2.
    pub fn fluid_points(&self) -> Vec<Vector<2>> {
        lattice(Vector::zeros(), [self.along, (self.width / self.dx).round() as usize], self.dx)
    }

    /// The particles: `fluid` and the wall.
    pub fn particles(&self, fluid: ParticleSet<2>) -> Result<Particles<2>> {
        let (dx, layers) = (self.dx, wall_layers(self.h, self.dx));
        let mut walls = lattice(Vector::<2>::new(0.0, -(layers as f64) * dx), [self.along, layers], dx);
        walls.extend(lattice(Vector::<2>::new(0.0, self.width), [self.along, layers], dx));
        let wall = solid_set("wall", walls.clone(), vec![Vector::zeros(); walls.len()], 1.0, dx, self.h)?;
        let mut particles = Particles::new();
        particles.add(fluid)?;
        particles.add(wall)?;
        Ok(particles)
    }
}

/// A fluid set `fluid` at `x` with velocities `v`, pressures `p`, densities `rho`, each
/// particle of mass `m` and smoothing length `h`, and `id`, its index at t = 0 (a lasting
/// identity: the neighbour search reorders particles, and FTLE follows them).
pub fn fluid_set<const D: usize>(
    x: Vec<Vector<D>>,
    v: Vec<Vector<D>>,
    m: f64,
    h: f64,
    rho: Vec<f64>,
    p: Vec<f64>,
) -> Result<ParticleSet<D>> {
    let n = x.len();
    let mut fluid = ParticleSet::new("fluid", n);
    fluid
        .set_vector("x", x)?
        .set_vector("v", v)?
        .set_scalar("m", vec![m; n])?
        .set_scalar("h", vec![h; n])?
        .set_scalar("rho", rho)?
        .set_scalar("p", p)?
        .set_scalar("id", (0..n).map(|i| i as f64).collect())?;
    Ok(fluid)
}

/// The periodic lattice of `n^D` cell centres of spacing `dx` filled with the velocity and
/// pressure of an exact solution at t = 0, ρ = ρ0 + p/c0² (ρ0 = 1): the particles of the
/// periodic benchmarks in 3D.
pub fn exact_fluid<const D: usize>(
    n: usize,
    dx: f64,
    h: f64,
    c0: f64,
    velocity: impl Fn(&Vector<D>) -> Vector<D>,
    pressure: impl Fn(&Vector<D>) -> f64,
) -> Result<sph_runtime::Particles<D>> {
    let x = lattice(Vector::zeros(), [n; D], dx);
    let v = x.iter().map(&velocity).collect();
    let p: Vec<f64> = x.iter().map(&pressure).collect();
    let rho = p.iter().map(|p| 1.0 + p / (c0 * c0)).collect();
    let mut particles = sph_runtime::Particles::new();
    particles.add(fluid_set(x, v, dx.powi(D as i32), h, rho, p)?)?;
    Ok(particles)
}

/// A solid set `name` at `x` moving with `v` (the wall's prescribed velocity; zero
/// acceleration), each particle of the fluid's reference density `rho0`, mass ρ0 Δx^D
/// (Adami et al.'s and TrixiParticles' choice) and smoothing length `h`, pressure 0 until the
/// scheme extrapolates it, and an `id`.
pub fn solid_set<const D: usize>(
    name: &str,
    x: Vec<Vector<D>>,
    v: Vec<Vector<D>>,
    rho0: f64,
    dx: f64,
    h: f64,
) -> Result<ParticleSet<D>> {
    let n = x.len();
    let mut solid = ParticleSet::new(name, n);
    solid
        .set_vector("x", x)?
        .set_vector("v", v)?
        .set_vector("acc", vec![Vector::zeros(); n])?
        .set_scalar("m", vec![rho0 * dx.powi(D as i32); n])?
        .set_scalar("h", vec![h; n])?
        .set_scalar("rho", vec![rho0; n])?
        .set_scalar("p", vec![0.0; n])?
        .set_scalar("id", (0..n).map(|i| i as f64).collect())?;
    Ok(solid)
}

/// A solid disc (a cylinder in 2D) of radius `radius` about `centre`, as rings of particles
/// about Δx apart at radii R − (k + ½)Δx, k = 0..`layers` (the support's thickness; the
/// middle stays empty, since no fluid reaches it): a round surface, where a disc cut out of
/// the lattice would leave steps of Δx. Each particle stands for about Δx² of the disc.
pub fn disc(centre: Vector<2>, radius: f64, dx: f64, layers: usize) -> Vec<Vector<2>> {
    let mut x = Vec::new();
    for k in 0..layers {
        let r = radius - (k as f64 + 0.5) * dx;
        if r <= 0.0 {
            x.push(centre);
            break;
        }
        let count = ((2.0 * std::f64::consts::PI * r / dx).round() as usize).max(1);
        for i in 0..count {
            let angle = 2.0 * std::f64::consts::PI * (i as f64 + 0.5 * (k % 2) as f64) / count as f64;
            x.push(centre + Vector::<2>::new(r * angle.cos(), r * angle.sin()));
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattices_and_layers() {
        let x = lattice(Vector::<2>::new(0.0, -1.0), [3, 2], 0.5);
        assert_eq!(x.len(), 6);
        assert_eq!((x[0].x, x[0].y), (0.25, -0.75));
        assert_eq!((x[2].x, x[2].y), (1.25, -0.75));
        assert_eq!((x[5].x, x[5].y), (1.25, -0.25));
        assert_eq!(wall_layers(0.1, 0.1), 3);
        assert_eq!(wall_layers(0.15, 0.1), 5);
    }

    #[test]
    fn a_disc_is_rings_a_spacing_apart() {
        let (centre, dx) = (Vector::<2>::new(0.5, 0.5), 0.02);
        let x = disc(centre, 0.1, dx, 3);
        let radii: Vec<f64> = x.iter().map(|p| (p - centre).norm()).collect();
        assert!(radii.iter().all(|r| *r < 0.1 && *r > 0.1 - 3.0 * dx));
        // About one particle per Δx² of the annulus it stands for.
        let area = std::f64::consts::PI * (0.1f64.powi(2) - (0.1 - 3.0 * dx).powi(2));
        assert!((x.len() as f64 * dx * dx / area - 1.0).abs() < 0.05, "{} particles", x.len());
    }
}
