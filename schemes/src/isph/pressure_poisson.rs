//! The pressure Poisson equation of the projection, assembled once per step from the fluid's
//! neighbour list and solved by the conjugate gradient.

use equations::walls::mirror_pressure_difference;
use rayon::prelude::*;
use sph_runtime::dsl::{Access, EquationInfo, Iterations, PairNeeds, Phase, Phases, Side, Stage, System};
use sph_runtime::linear::{NullSpace, SolverSettings, SparseRows, conjugate_gradient};
use sph_runtime::particles::names;
use sph_runtime::{Kernel, ParticleSet, PropertyKind, Result, SphError, Vector};

use super::{PressureEquation, Projection};

/// Fluid rows per task of the walls' right-hand-side terms (a few dozen wall pairs each).
const ROWS_PER_TASK: usize = 256;
/// The property the divergence-free right-hand side reads: (∇·u*)_i.
pub const VELOCITY_DIVERGENCE: &str = "divv";
/// The pressure.
const PRESSURE: &str = "p";
/// A wall particle's acceleration, which its Neumann condition balances as the body force.
const WALL_ACCELERATION: &str = "acc";
/// How full the support is: λ of the free-surface indicator.
const SURFACE_INDICATOR: &str = "lambda";
/// The number density Σ_j W_ij at r*, which the relaxed divergence-free form reads.
const NUMBER_DENSITY: &str = "V";

/// Solves ∇·(∇p/ρ)_i = b_i for the fluid's pressure, with the Laplacian of Cummins & Rudman
/// (1999; `../shared/formulas/models.md` §9.3),
///
/// ∇·(∇p/ρ)_i = Σ_j 8 m_j/(ρ_i + ρ_j)² (p_i − p_j) (x_ij · ∇_i W_ij)/(r_ij² + η²),
/// η² = 0.01 h_ij²,
///
/// and the right-hand side b_i = (∇·u*)_i/Δt (divergence-free, Cummins & Rudman; with
/// Asai et al.'s 2012 relaxation α (n₀ − n*_i)/(n₀ Δt²) added when α > 0, n*_i = Σ_j W_ij
/// at r* and n₀ the same sum over the undisturbed lattice, [`lattice_number_density`]) or
/// (ρ0 − ρ*_i)/(ρ0 Δt²) (density-invariant, Shao & Lo 2003). Row i multiplied by −m_i makes
/// the matrix symmetric (its entries 8 m_i m_j/(ρ_i + ρ_j)² … are the same both ways) and
/// positive semi-definite, with the constants as its null space in a periodic box: the
/// Jacobi-preconditioned conjugate gradient solves it from the last step's pressure, the
/// right-hand side's mean removed and the pressure's mean set to zero after it.
///
/// Walls ([`PressurePoisson::with_walls`]) impose the Neumann condition ∂p/∂n = ρ(g − a_w)·n
/// pair by pair: a wall particle w within reach of fluid particle i has, in i's Laplacian,
/// i's pressure continued hydrostatically to it
/// ([`mirror_pressure_difference`]), so its term Σ_w c_iw (p_w|_i − p_i) is known and goes to
/// the right-hand side; the matrix keeps the fluid–fluid entries alone, symmetric, with the
/// constants its null space in a closed box as in a periodic one. The divergence takes the
/// walls with their velocity advanced by the body force
/// ([`WallVelocityDivergence`](equations::isph::WallVelocityDivergence)), so that the flux
/// this condition holds is not counted twice. The correction's wall force
/// ([`MirrorWallPressureGradient`](equations::walls::MirrorWallPressureGradient)) sees the
/// same wall pressure.
pub struct PressurePoisson<K> {
    fluid: String,
    sources: Vec<String>,
    kernel: K,
    projection: Projection,
    rho0: f64,
    walls: Vec<String>,
    body_force: Vec<f64>,
    ramp: f64,
    surface: Option<f64>,
    lattice_number_density: f64,
    iterations: Iterations,
}

/// Σ_j W(|x_j|, h) over the lattice x_j = Δx k, k ∈ ℤ^D: the number density of the undisturbed
/// particles, which the relaxed right-hand side takes as its reference.
pub fn lattice_number_density<const D: usize, K: Kernel<D>>(kernel: &K, dx: f64, h: f64) -> f64 {
    let reach = (kernel.support(h) / dx).ceil() as i64;
    let side = (2 * reach + 1) as usize;
    (0..side.pow(D as u32))
        .map(|mut index| {
            let mut r2 = 0.0;
            for _ in 0..D {
                let k = (index % side) as i64 - reach;
                index /= side;
                r2 += (k as f64 * dx).powi(2);
            }
            kernel.value(r2.sqrt(), h)
        })
        .sum()
}

impl<K> PressurePoisson<K> {
    /// The stage for the set `fluid` of reference density `rho0`.
    pub fn new(fluid: &str, kernel: K, projection: Projection, rho0: f64) -> Self {
        PressurePoisson {
            fluid: fluid.into(),
            sources: vec![fluid.into()],
            kernel,
            projection,
            rho0,
            walls: Vec::new(),
            body_force: Vec::new(),
            ramp: 0.0,
            surface: None,
            lattice_number_density: f64::NAN,
            iterations: Iterations { limit: projection.max_iterations as u64, ..Iterations::default() },
        }
    }

    /// The particles' spacing Δx and smoothing length h, which fix the reference number
    /// density of the density relaxation ([`lattice_number_density`]).
    pub fn with_lattice<const D: usize>(mut self, dx: f64, h: f64) -> Self
    where
        K: Kernel<D>,
    {
        self.lattice_number_density = lattice_number_density(&self.kernel, dx, h);
        self
    }

    /// The fluid bounded by the solid sets `solids`, under the body force `body_force` per
    /// unit mass (its components; switched on over `ramp` as the fluid's).
    pub fn with_walls(mut self, solids: &[&str], body_force: &[f64], ramp: f64) -> Self {
        self.sources.extend(solids.iter().map(|s| s.to_string()));
        self.walls = solids.iter().map(|s| s.to_string()).collect();
        self.body_force = body_force.into();
        self.ramp = ramp;
        self
    }

    /// A fluid with a free surface: the particles whose support is emptier than `threshold`
    /// (the least eigenvalue λ of [`FreeSurfaceIndicator`](equations::delta::FreeSurfaceIndicator),
    /// 1 inside the fluid, about ½ on a flat surface) have p = 0 (Dirichlet), and the
    /// matrix is definite. The density relaxation then counts an excess of the number density
    /// only (n* > n₀, a particle pressed into a wall or its neighbours): the truncated support
    /// of the particles near the surface reads as a deficit, and relaxing it made the dam
    /// break's pressure −1.2 ρg·2a where the flow's is 0 to 0.8 (docs/validation.md).
    pub fn with_free_surface(mut self, threshold: f64) -> Self {
        self.surface = Some(threshold);
        self
    }

    /// The density relaxation α; the caller resolves the flow's default.
    fn relaxation(&self) -> f64 {
        self.projection.density_relaxation.unwrap_or(0.0)
    }
}

/// The Laplacian's coefficient of the pair i, j times m_i: 8 m_i m_j/(ρ_i + ρ_j)²
/// (x_ij · ∇_i W_ij)/(r_ij² + η²), η² = 0.01 h_ij², with m_i m_j formed first so that it is
/// the same both ways.
#[allow(clippy::too_many_arguments)]
fn coefficient<const D: usize, K: Kernel<D>>(
    kernel: &K,
    xij: Vector<D>,
    mi: f64,
    mj: f64,
    rhoi: f64,
    rhoj: f64,
    hi: f64,
    hj: f64,
) -> f64 {
    let r2 = xij.norm_squared();
    let r = r2.sqrt();
    let hij = 0.5 * (hi + hj);
    let rho_sum = rhoi + rhoj;
    // x_ij · ∇_i W_ij = r dW/dr.
    8.0 * (mi * mj) / (rho_sum * rho_sum) * r * kernel.dwdr(r, hij) / (r2 + 0.01 * hij * hij)
}

const fn read(property: &'static str, kind: PropertyKind) -> Access {
    Access { phase: Phase::Reduce, side: Side::Dst, property, kind, write: false }
}

const WRITES_PRESSURE: Access =
    Access { phase: Phase::Reduce, side: Side::Dst, property: PRESSURE, kind: PropertyKind::Scalar, write: true };
const COMMON: [Access; 5] = [
    read(names::POSITION, PropertyKind::Vector),
    read(names::MASS, PropertyKind::Scalar),
    read(names::DENSITY, PropertyKind::Scalar),
    read(names::SMOOTHING_LENGTH, PropertyKind::Scalar),
    WRITES_PRESSURE,
];
const DIVERGENCE_FREE: [Access; 6] =
    [COMMON[0], COMMON[1], COMMON[2], COMMON[3], COMMON[4], read(VELOCITY_DIVERGENCE, PropertyKind::Scalar)];
/// What the density relaxation reads at the fluid.
const RELAXATION_READS: [Access; 1] = [read(NUMBER_DENSITY, PropertyKind::Scalar)];

/// What the walls' terms read at the wall particles.
const WALL_READS: [Access; 5] = [
    read_source(names::POSITION, PropertyKind::Vector),
    read_source(WALL_ACCELERATION, PropertyKind::Vector),
    read_source(names::MASS, PropertyKind::Scalar),
    read_source(names::DENSITY, PropertyKind::Scalar),
    read_source(names::SMOOTHING_LENGTH, PropertyKind::Scalar),
];

const fn read_source(property: &'static str, kind: PropertyKind) -> Access {
    Access { phase: Phase::Reduce, side: Side::Src, property, kind, write: false }
}

/// What the free surface reads at the fluid.
const SURFACE_READS: [Access; 1] = [read(SURFACE_INDICATOR, PropertyKind::Scalar)];

/// An error unless `set` has the property of `access`.
fn has<const D: usize>(set: &ParticleSet<D>, access: &Access) -> Result<()> {
    match access.kind {
        PropertyKind::Scalar => set.scalar(access.property).map(drop),
        PropertyKind::Vector => set.vector(access.property).map(drop),
        PropertyKind::Tensor => set.tensor(access.property).map(drop),
    }
}

impl<K> PressurePoisson<K> {
    /// The matrix of the equation for the fluid as it is now: row i is −m_i times the
    /// Laplacian's, entries 8 m_i m_j/(ρ_i + ρ_j)² (x_ij · ∇_i W_ij)/(r_ij² + η²) off the
    /// diagonal (in the neighbour list's order) and minus their sum on it, so (A p)_i =
    /// −m_i ∇·(∇p/ρ)_i.
    pub fn matrix<const D: usize>(&self, system: &mut System<D>) -> Result<SparseRows>
    where
        K: Kernel<D>,
    {
        let surface = self.surface_particles(system.particles().get(&self.fluid)?)?;
        self.assemble(system, surface.as_deref())
    }

    /// [`PressurePoisson::matrix`] with the free-surface particles `surface` (p = 0) known.
    fn assemble<const D: usize>(&self, system: &mut System<D>, surface: Option<&[bool]>) -> Result<SparseRows>
    where
        K: Kernel<D>,
    {
        let dst = system.set_index(&self.fluid)?;
        system.ensure_neighbours(dst, &[dst])?;
        let (particles, lists, domain) = system.split();
        let set = particles.get(&self.fluid)?;
        let list = lists.get(dst, dst).expect("the neighbour list was ensured");
        let (x, m, rho, h) = (
            set.vector(names::POSITION)?,
            set.scalar(names::MASS)?,
            set.scalar(names::DENSITY)?,
            set.scalar(names::SMOOTHING_LENGTH)?,
        );
        let kernel = self.kernel;
        let on_surface = |i: usize| surface.is_some_and(|s| s[i]);
        Ok(SparseRows::assemble(set.len(), |i, entries| {
            let mut diagonal = 0.0;
            for &j in list.neighbours(i) {
                let j = j as usize;
                if j == i {
                    continue;
                }
                let xij = domain.min_image(x[i] - x[j]);
                let coefficient = coefficient(&kernel, xij, m[i], m[j], rho[i], rho[j], h[i], h[j]);
                // A surface particle's pressure is known (0): its row decouples and its column
                // leaves the others' rows, which keeps the matrix symmetric.
                if coefficient != 0.0 && !on_surface(i) && !on_surface(j) {
                    entries.push((j as u32, coefficient));
                }
                diagonal -= coefficient;
            }
            // A particle on its own (no neighbour in reach) can only be on the surface.
            if diagonal == 0.0 { 1.0 } else { diagonal }
        }))
    }

    /// Which fluid particles are on the free surface, where p = 0: λ below the threshold of
    /// [`PressurePoisson::with_free_surface`]; `None` without a free surface.
    fn surface_particles<const D: usize>(&self, set: &ParticleSet<D>) -> Result<Option<Vec<bool>>> {
        let Some(threshold) = self.surface else { return Ok(None) };
        Ok(Some(set.scalar(SURFACE_INDICATOR)?.iter().map(|&lambda| lambda < threshold).collect()))
    }
}

impl<K> PressurePoisson<K> {
    /// Takes the walls' known terms to the right-hand side `rhs` of the rows −m_i ∇·(∇p/ρ)_i:
    /// −Σ_w c_iw (p_w|_i − p_i) for every wall particle w in reach of fluid particle i (none
    /// on the free surface, whose rows are p = 0).
    fn add_wall_terms<const D: usize>(&self, system: &mut System<D>, rhs: &mut [f64], t: f64) -> Result<()>
    where
        K: Kernel<D>,
    {
        if self.walls.is_empty() {
            return Ok(());
        }
        let g = Vector::<D>::from_fn(|k, _| self.body_force.get(k).copied().unwrap_or(0.0))
            * equations::basic::ramp_factor(t, self.ramp);
        let dst = system.set_index(&self.fluid)?;
        let solids: Vec<usize> = self.walls.iter().map(|s| system.set_index(s)).collect::<Result<_>>()?;
        system.ensure_neighbours(dst, &solids)?;
        let (particles, lists, domain) = system.split();
        let set = particles.get(&self.fluid)?;
        let (x, m, rho, h) = (
            set.vector(names::POSITION)?,
            set.scalar(names::MASS)?,
            set.scalar(names::DENSITY)?,
            set.scalar(names::SMOOTHING_LENGTH)?,
        );
        for (&index, name) in solids.iter().zip(&self.walls) {
            let wall = particles.get(name)?;
            let (xw, accw, mw, rhow, hw) = (
                wall.vector(names::POSITION)?,
                wall.vector(WALL_ACCELERATION)?,
                wall.scalar(names::MASS)?,
                wall.scalar(names::DENSITY)?,
                wall.scalar(names::SMOOTHING_LENGTH)?,
            );
            let list = lists.get(dst, index).expect("the neighbour list was ensured");
            // Row by row in parallel, each row's sum in its neighbour list's order: the same
            // bits for any number of threads.
            rhs.par_iter_mut().enumerate().with_min_len(ROWS_PER_TASK).for_each(|(i, rhs)| {
                for &w in list.neighbours(i) {
                    let w = w as usize;
                    let xiw = domain.min_image(x[i] - xw[w]);
                    let c = coefficient(&self.kernel, xiw, m[i], mw[w], rho[i], rhow[w], h[i], hw[w]);
                    *rhs -= c * mirror_pressure_difference(g, accw[w], rho[i], xiw);
                }
            });
        }
        Ok(())
    }
}

impl<const D: usize, K: Kernel<D>> Stage<D> for PressurePoisson<K> {
    fn whole_field_because(&self) -> Option<String> {
        Some("it solves one linear system for the pressure of every particle".into())
    }

    fn name(&self) -> &str {
        "pressure"
    }

    fn destination(&self) -> &str {
        &self.fluid
    }

    fn sources(&self) -> &[String] {
        &self.sources
    }

    fn describe(&self) -> Vec<EquationInfo> {
        let access: &'static [Access] = match self.projection.equation {
            PressureEquation::DivergenceFree => &DIVERGENCE_FREE,
            PressureEquation::DensityInvariant => &COMMON,
        };
        let info = |name, access| EquationInfo {
            name,
            access,
            pair: PairNeeds::NONE,
            rewrites: PairNeeds::NONE,
            phases: Phases::REDUCE,
            scalar_because: None,
        };
        let mut equations = vec![info("PressurePoisson", access)];
        if self.relaxation() > 0.0 {
            equations.push(info("PressurePoisson (density relaxation)", &RELAXATION_READS));
        }
        if !self.walls.is_empty() {
            equations.push(info("PressurePoisson (walls)", &WALL_READS));
        }
        if self.surface.is_some() {
            equations.push(info("PressurePoisson (free surface)", &SURFACE_READS));
        }
        equations
    }

    fn check(&self, system: &mut System<D>) -> Result<()> {
        if self.relaxation() > 0.0 && !self.lattice_number_density.is_finite() {
            return Err(SphError::BadSetting {
                what: "the pressure equation's density relaxation".into(),
                reason: "it needs the lattice's number density: build the stage `with_lattice(dx, h)`".into(),
            });
        }
        // What every part reads: at the fluid, or at each wall set for the walls' terms.
        let fluid = system.particles().get(&self.fluid)?;
        for access in <Self as Stage<D>>::describe(self).iter().flat_map(|e| e.access) {
            match access.side {
                Side::Dst => has(fluid, access)?,
                Side::Src => {
                    for wall in &self.walls {
                        has(system.particles().get(wall)?, access)?;
                    }
                }
                // The stage reads no constants.
                Side::Const => {}
            }
        }
        Ok(())
    }

    fn run(&mut self, system: &mut System<D>, t: f64, dt: f64) -> Result<()> {
        if dt.is_nan() || dt <= 0.0 {
            return Err(SphError::BadSetting {
                what: "the pressure equation".into(),
                reason: format!("it needs the step Δt > 0 of the projection, and was run with {dt}"),
            });
        }
        let surface = self.surface_particles(system.particles().get(&self.fluid)?)?;
        let matrix = self.assemble(system, surface.as_deref())?;
        let set = system.particles().get(&self.fluid)?;
        let m = set.scalar(names::MASS)?;
        let mut rhs: Vec<f64> = match self.projection.equation {
            PressureEquation::DivergenceFree if self.relaxation() > 0.0 => {
                let (divv, number_density) = (set.scalar(VELOCITY_DIVERGENCE)?, set.scalar(NUMBER_DENSITY)?);
                let alpha = self.relaxation();
                // Against the lattice's own number density: the kernel's sum over a lattice is
                // not exactly 1/Δx^D, and that bias over Δt² would be a pressure.
                let reference = self.lattice_number_density;
                // With a free surface only an excess counts: the truncated support near the
                // surface reads as a deficit that is no density error.
                let free_surface = self.surface.is_some();
                let density_error = |i: usize| {
                    let deficit = reference - number_density[i];
                    let deficit = if free_surface { deficit.min(0.0) } else { deficit };
                    deficit / (reference * dt * dt)
                };
                (0..set.len()).map(|i| -m[i] * (divv[i] / dt + alpha * density_error(i))).collect()
            }
            PressureEquation::DivergenceFree => {
                let divv = set.scalar(VELOCITY_DIVERGENCE)?;
                (0..set.len()).map(|i| -m[i] * divv[i] / dt).collect()
            }
            PressureEquation::DensityInvariant => {
                let rho = set.scalar(names::DENSITY)?;
                (0..set.len()).map(|i| -m[i] * (self.rho0 - rho[i]) / (self.rho0 * dt * dt)).collect()
            }
        };
        self.add_wall_terms(system, &mut rhs, t)?;
        if let Some(surface) = &surface {
            for (rhs, _) in rhs.iter_mut().zip(surface).filter(|(_, on)| **on) {
                *rhs = 0.0;
            }
        }
        let settings =
            SolverSettings { tolerance: self.projection.tolerance, max_iterations: self.projection.max_iterations };
        let pressure = system.particles_mut().get_mut(&self.fluid)?.scalar_mut(PRESSURE)?;
        // Constants are the null space of a periodic or closed box; p = 0 on a free surface
        // fixes them.
        let null_space = if surface.is_some() { NullSpace::None } else { NullSpace::Constants };
        let solve = conjugate_gradient(&matrix, &rhs, pressure, null_space, settings);
        if let Some(surface) = &surface {
            for (p, _) in pressure.iter_mut().zip(surface).filter(|(_, on)| **on) {
                *p = 0.0;
            }
        }
        self.iterations.record(solve.iterations as u64, solve.converged);
        Ok(())
    }

    fn iterations(&self) -> Option<Iterations> {
        Some(self.iterations)
    }
}
