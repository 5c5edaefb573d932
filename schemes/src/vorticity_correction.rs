//! Liu et al.'s viscosity-based vorticity correction (IEEE VR 2019), survey §2.6
//! (2.121-2.126), `--vorticity-correction ALPHA`: after every step, the vorticity the
//! viscosity took is found on the particles, its stream function solved, and the velocity of
//! its curl added to v.
//!
//! It acts after the step, on v alone, so it goes with any scheme and any model: it is two
//! after-step stages appended to a built scheme ([`VorticityCorrection::add_to`]), compiled
//! once per kernel rather than once per scheme and model as a [`Model`](crate::Model) would be.
//!
//! 1. `lost vorticity` (fluid ← fluid): [`LostVorticity`], δω = α √R ω (2.121-2.124).
//! 2. `vorticity correction`: the stream function of δω and the velocity of its curl
//!    (2.125-2.126). Liu et al. sum ψ_i = Σ_j δω_j 𝒱_j G(r_ij) over all particles with the
//!    free-space Green's function of −∇² (1/4πr in 3D, as `models.md` §7.2 corrects the
//!    survey's 1/4πr², and −ln r/2π in 2D). In a box bounded along every axis (walls, no
//!    periodic axis) that sum is taken, differentiated analytically: the Biot–Savart sum of
//!    [`sph_runtime::analysis::biot_savart`], each particle a blob of radius Δx/2, N² work
//!    (the walls are not images: the sum is free space's, as the paper's). In a periodic box
//!    it is wrong (it has no images, and in 2D does not converge with them) and costs N²; the
//!    same Poisson problem −∇²Ψ = δΩ is solved instead on a grid of the particle spacing by
//!    FFT ([`StreamFunction`]), with δΩ𝒱 deposited onto it and the velocity sampled back with
//!    M4′ ([`sph_runtime::analysis::mesh`]): N log N, and the periodic Green's function
//!    exactly. In a 2D box periodic along one axis and bounded across it (a channel) the sum
//!    is over the periodic images along that axis, in closed form
//!    ([`periodic_row_velocity`]: each particle a row of blobs), N² work as the free-space
//!    sum; a 3D box periodic along some axes only is refused.
//!
//! The snapshots hold `lost_vorticity`, the δΩ restored at the last step: where the
//! correction acts.

use equations::vortex::LostVorticity;
use sph_runtime::analysis::biot_savart::{free_space_velocity, periodic_row_velocity};
use sph_runtime::analysis::mesh::{deposit, periodic_lattice, sample};
use sph_runtime::analysis::stream_function::StreamFunction;
use sph_runtime::dsl::{Access, EquationInfo, Group, PairNeeds, Phase, Phases, Side, Stage, System};
use sph_runtime::particles::names;
use sph_runtime::solver::Scheme;
use sph_runtime::{Kernel, KernelKind, PropertyKind, Result, SphError, Tensor, Vector, with_kernel_or_any};

use crate::FluidParameters;

/// The vorticity correction of strength α ≥ 0 (0 adds exactly nothing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VorticityCorrection {
    /// The strength α of (2.123).
    pub alpha: f64,
}

/// The tensor δΩ = α √R Ω [`LostVorticity`] writes.
const LOST_VORTICITY: &str = "lost_vorticity";

impl VorticityCorrection {
    /// Its two stages, with the scheme's kernel.
    pub fn stages<const D: usize, K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
        let fluid = p.fluid.as_str();
        let lost = LostVorticity { alpha: self.alpha, nu: p.nu };
        vec![
            Group::new("lost vorticity", fluid, &[fluid], kernel, (lost,)).boxed(),
            Box::new(CurlOfStreamFunction { fluid: p.fluid.clone(), dx: p.dx, solver: None }),
        ]
    }

    /// `scheme` with the correction after its own after-step stages, with the kernel named
    /// by `kernel` (compiled here once per kernel and dimension).
    pub fn add_to<const D: usize>(&self, scheme: &mut Scheme<D>, p: &FluidParameters, kernel: KernelKind)
    where
        crate::Dim<D>: crate::Compiled<D>,
    {
        scheme.post_step.extend(<crate::Dim<D> as crate::Compiled<D>>::vorticity_correction(self, p, kernel));
    }

    /// [`stages`](Self::stages) with the kernel as a value: what [`crate::Compiled`] calls.
    pub(crate) fn stages_named<const D: usize>(
        &self,
        p: &FluidParameters,
        kernel: KernelKind,
    ) -> Vec<Box<dyn Stage<D>>> {
        with_kernel_or_any!(kernel, |k| self.stages::<D, _>(p, k))
    }
}

/// The stage that solves −∇²Ψ = δΩ (on the periodic grid, or by the free-space sum in a
/// bounded box) and adds v_k = −Σ_m ∂_m Ψ_km at the particles (2.125-2.126).
struct CurlOfStreamFunction<const D: usize> {
    fluid: String,
    dx: f64,
    /// Chosen at the first run, from the domain.
    solver: Option<Solver<D>>,
}

/// How the stream function is solved.
enum Solver<const D: usize> {
    /// By FFT on the periodic lattice of the particle spacing.
    Periodic(StreamFunction<D>),
    /// By the free-space Biot–Savart sum over the particles.
    FreeSpace,
    /// In 2D, by the sum over the particles and their images along the periodic `axis`.
    Row {
        /// The periodic axis.
        axis: usize,
        /// The period.
        period: f64,
    },
}

/// What the stage reads and writes, for the scheme's checks.
const ACCESS: &[Access] = &[
    Access {
        phase: Phase::Reduce,
        side: Side::Dst,
        property: LOST_VORTICITY,
        kind: PropertyKind::Tensor,
        write: false,
    },
    Access { phase: Phase::Reduce, side: Side::Dst, property: names::MASS, kind: PropertyKind::Scalar, write: false },
    Access {
        phase: Phase::Reduce,
        side: Side::Dst,
        property: names::DENSITY,
        kind: PropertyKind::Scalar,
        write: false,
    },
    Access {
        phase: Phase::Reduce,
        side: Side::Dst,
        property: names::VELOCITY,
        kind: PropertyKind::Vector,
        write: true,
    },
];

impl<const D: usize> CurlOfStreamFunction<D> {
    /// How the box's periodicity has the stream function solved: by FFT in a box periodic
    /// along every axis, by the free-space sum in one periodic along none, by the row sum in
    /// a 2D one periodic along one axis; an error otherwise.
    fn solver(&self, system: &System<D>) -> Result<Solver<D>> {
        let domain = system.domain();
        let periodic = domain.periodic_axes();
        let refuse = |reason: String| SphError::BadSetting {
            what: "--vorticity-correction".into(),
            reason: format!(
                "the correction solves its stream function by FFT on a periodic lattice in a box periodic along \
                 every axis, by the free-space sum in one periodic along none, or by the sum over a row of images \
                 in a 2D box periodic along one axis, and {reason}"
            ),
        };
        let periodic_axes: Vec<usize> = (0..D).filter(|&a| periodic[a]).collect();
        match periodic_axes.as_slice() {
            [] => Ok(Solver::FreeSpace),
            &[axis] if D == 2 => Ok(Solver::Row { axis, period: domain.length()[axis] }),
            axes if axes.len() == D => {
                let grid = periodic_lattice(domain, self.dx).map_err(refuse)?;
                Ok(Solver::Periodic(StreamFunction::new(grid)?))
            }
            _ => Err(refuse(format!("the domain is {}: periodic along some axes only, in 3D", domain.describe()))),
        }
    }
}

impl<const D: usize> Stage<D> for CurlOfStreamFunction<D> {
    fn whole_field_because(&self) -> Option<String> {
        Some("its stream function is solved over the whole field at once".into())
    }

    fn name(&self) -> &str {
        "vorticity correction"
    }

    fn destination(&self) -> &str {
        &self.fluid
    }

    fn sources(&self) -> &[String] {
        &[]
    }

    fn describe(&self) -> Vec<EquationInfo> {
        vec![EquationInfo {
            name: "CurlOfStreamFunction",
            access: ACCESS,
            pair: PairNeeds::NONE,
            rewrites: PairNeeds::NONE,
            phases: Phases::REDUCE,
            scalar_because: None,
        }]
    }

    fn check(&self, system: &mut System<D>) -> Result<()> {
        self.solver(system)?;
        let set = system.particles().get(&self.fluid)?;
        set.tensor(LOST_VORTICITY)?;
        set.scalar(names::MASS)?;
        set.scalar(names::DENSITY)?;
        Ok(())
    }

    fn run(&mut self, system: &mut System<D>, _: f64, _: f64) -> Result<()> {
        if self.solver.is_none() {
            self.solver = Some(self.solver(system)?);
        }
        let set = system.particles().get(&self.fluid)?;
        let (x, m, rho) = (set.vector(names::POSITION)?, set.scalar(names::MASS)?, set.scalar(names::DENSITY)?);
        let lost = set.tensor(LOST_VORTICITY)?;
        // δΩ 𝒱 per volume `per`.
        let amounts = |per: f64| -> Vec<Tensor<D>> {
            lost.iter().zip(m.iter().zip(rho)).map(|(w, (m, rho))| w * (m / rho / per)).collect()
        };
        let correction = match self.solver.as_ref().expect("chosen above") {
            Solver::Periodic(solver) => {
                let grid = solver.grid();
                // Per cell volume: the nodes get the vorticity's density.
                let nodes = deposit(grid, x, &amounts(grid.cell_volume()), Tensor::zeros())?;
                let velocity = solver.velocity(&nodes)?;
                sample(grid, &velocity, x, Vector::zeros())?
            }
            Solver::FreeSpace => free_space_velocity(x, x, &amounts(1.0), 0.5 * self.dx),
            &Solver::Row { axis, period } => periodic_row_velocity(x, x, &amounts(1.0), 0.5 * self.dx, axis, period),
        };
        let set = system.particles_mut().get_mut(&self.fluid)?;
        for (v, dv) in set.vector_mut(names::VELOCITY)?.iter_mut().zip(&correction) {
            *v += dv;
        }
        Ok(())
    }
}
