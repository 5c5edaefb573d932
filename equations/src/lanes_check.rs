//! The lane twins of the library's pair bodies against their scalar bodies: every equation
//! that vectorises, run as a group with lanes and without on the same random particles, in 2D
//! and 3D, must write the same values to round-off (the lane sums add in another order).
//! The particles: a jittered lattice with smoothing lengths that differ (so h_ij is not the
//! destination's h), and a few far from the rest (no neighbours, or fewer than a lane's
//! width), so that chunk remainders of every length and empty lists are exercised.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use sph_runtime::dsl::{EquationList, Group, Stage, System};
use sph_runtime::kernel::{CubicSpline, QuinticSpline};
use sph_runtime::nnps::Domain;
use sph_runtime::prelude::*;
use sph_runtime::{Tensor, Vector};

use crate::basic::*;
use crate::delta::{DeltaSphArtificialViscosity, FreeSurfaceIndicator};
use crate::edac::{AveragePressure, EdacPressureEvolution, EdacPressureGradient};
use crate::gradient::{CorrectionMatrix, DensityGradient, PressureFieldGradient, VelocityGradient};
use crate::isph::VelocityDivergence;
use crate::les::{AleContinuity, AleMomentumCorrection};
use crate::rans::{KernelMeanVelocity, MeanVelocityGradient, WallFunctionStress};
use crate::regularised::SmoothedVelocity;
use crate::testing::{FLUID, system};
use crate::turbulence::SubgridStressDivergence;
use crate::tvf::{TvfArtificialStress, TvfPressureGradient, TvfViscosity};
use crate::vortex::LostVorticity;
use crate::walls::{AdamiGhostVelocity, MorrisWallViscosity, TvfWallViscosity, WallWeight};

/// Particles on a jittered lattice of `n` per side with spacing 0.1, plus 3 isolated ones:
/// every property any equation of `E` touches, random (positive scalars, so that densities
/// and volumes are).
fn particles<const D: usize, E: EquationList<D>>(n: usize, seed: u64) -> System<D> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let dx = 0.1;
    let mut x: Vec<Vector<D>> = (0..n.pow(D as u32))
        .map(|k| Vector::from_fn(|a, _| ((k / n.pow(a as u32)) % n) as f64 * dx + rng.random_range(-0.2..0.2) * dx))
        .collect();
    // Alone, and two a little apart: lists of 0 and 1 neighbours.
    x.push(Vector::repeat(3.0));
    x.push(Vector::repeat(-3.0));
    x.push(Vector::repeat(-3.0 + 0.5 * dx));
    let count = x.len();
    let mut set = ParticleSet::new(FLUID, count);
    set.set_vector("x", x).unwrap();
    for info in E::describe() {
        for access in info.access {
            if set.kind_of(access.property).is_none() {
                set.add_property(access.property, access.kind).unwrap();
            }
        }
    }
    for name in ["v", "h", "m", "rho"] {
        if set.kind_of(name).is_none() {
            set.add_property(name, if name == "v" { PropertyKind::Vector } else { PropertyKind::Scalar }).unwrap();
        }
    }
    let names: Vec<(String, PropertyKind)> =
        set.properties().filter(|(n, _)| *n != "x").map(|(n, k)| (n.to_string(), k)).collect();
    for (name, kind) in names {
        match kind {
            PropertyKind::Scalar => {
                let range = if name == "h" { 1.1 * dx..1.4 * dx } else { 0.5..1.5 };
                set.set_scalar(&name, (0..count).map(|_| rng.random_range(range.clone())).collect()).unwrap();
            }
            PropertyKind::Vector => {
                set.set_vector(
                    &name,
                    (0..count).map(|_| Vector::from_fn(|_, _| rng.random_range(-1.0..1.0))).collect(),
                )
                .unwrap();
            }
            PropertyKind::Tensor => {
                set.set_tensor(
                    &name,
                    (0..count).map(|_| Tensor::from_fn(|_, _| rng.random_range(-1.0..1.0))).collect(),
                )
                .unwrap();
            }
        }
    }
    // The search must cover the largest h: 3 h of the quintic at h up to 1.4 dx.
    system(set, Domain::new(Vector::repeat(-4.0), Vector::repeat(4.0), [false; D]).unwrap(), 3.0)
}

/// Every property of the fluid, as flat numbers in particle order.
fn values<const D: usize>(system: &System<D>) -> Vec<(String, Vec<f64>)> {
    let set = system.particles().get(FLUID).unwrap();
    let mut out: Vec<(String, Vec<f64>)> = set
        .properties()
        .map(|(name, kind)| {
            let flat = match kind {
                PropertyKind::Scalar => set.scalar(name).unwrap().to_vec(),
                PropertyKind::Vector => set.vector(name).unwrap().iter().flat_map(|v| v.iter().copied()).collect(),
                PropertyKind::Tensor => set.tensor(name).unwrap().iter().flat_map(|t| t.iter().copied()).collect(),
            };
            (name.to_string(), flat)
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

/// Runs `equations` with kernel `K` once with lanes and once without on the same particles,
/// and compares what they wrote: equal to 1e-12 of each property's largest magnitude.
fn same_with_and_without_lanes<const D: usize, K: Kernel<D>, E: EquationList<D> + Clone + 'static>(
    kernel: K,
    equations: E,
    name: &str,
) {
    assert!(E::VECTORISED, "{name} should vectorise");
    let run = |lanes: bool| {
        let mut system = particles::<D, E>(if D == 2 { 9 } else { 5 }, 7);
        let mut group = Group::new("check", FLUID, &[FLUID], kernel, equations.clone()).lanes(lanes);
        assert_eq!(group.vectorised(), lanes);
        group.run(&mut system, 0.3, 0.01).unwrap();
        values(&system)
    };
    let (with, without) = (run(true), run(false));
    for ((property, a), (_, b)) in with.iter().zip(&without) {
        let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1e-300);
        let worst = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0f64, f64::max);
        assert!(worst <= 1e-12 * scale, "{name}, {D}D: `{property}` differs by {worst:e} (scale {scale:e})");
    }
    // Something was computed: the equation wrote values that are not all zero.
    assert!(with.iter().any(|(_, v)| v.iter().any(|x| *x != 0.0)), "{name}: nothing written");
}

macro_rules! check {
    ($($equations:expr),* $(,)?) => {
        $(
            same_with_and_without_lanes::<2, _, _>(QuinticSpline, $equations, stringify!($equations));
            same_with_and_without_lanes::<3, _, _>(QuinticSpline, $equations, stringify!($equations));
        )*
    };
}

#[test]
fn every_lane_twin_gives_the_scalar_bodys_values() {
    check!(
        (SummationDensity, AveragePressure),
        (NumberDensity,),
        (ContinuityEquation,),
        (PressureGradient,),
        (MorrisViscosity { nu: 0.01 },),
        (MonaghanArtificialViscosity { alpha: 0.1, beta: 0.2 },),
        (XSPHCorrection { eps: 0.5 },),
        (ShepardDensityFilter,),
        (DeltaSphArtificialViscosity { alpha: 0.02, c0: 10.0, rho0: 1.0 },),
        (FreeSurfaceIndicator,),
        (
            EdacPressureGradient { pb: 2.0 },
            TvfViscosity { nu: 0.01 },
            TvfArtificialStress,
            EdacPressureEvolution::new(10.0, 0.12)
        ),
        (TvfPressureGradient { pb: 1.0 },),
        (CorrectionMatrix,),
        (DensityGradient, PressureFieldGradient, VelocityGradient),
        (VelocityDivergence,),
        (AleContinuity, AleMomentumCorrection { rho0: 1.0 }),
        (KernelMeanVelocity,),
        (MeanVelocityGradient,),
        (WallFunctionStress { nu: 0.01 },),
        (SmoothedVelocity { epsilon: 0.5, rho0: 1.0 },),
        (SubgridStressDivergence,),
        (LostVorticity { alpha: 0.5, nu: 0.01 },),
        (AdamiGhostVelocity, WallWeight),
        (MorrisWallViscosity { nu: 0.01 }, TvfWallViscosity { nu: 0.01 }),
    );
}

#[test]
fn a_kernel_without_a_packed_form_goes_lane_by_lane() {
    // The cubic spline's lanes call its scalar value and slope lane by lane.
    same_with_and_without_lanes::<2, _, _>(CubicSpline, (SummationDensity,), "cubic");
    same_with_and_without_lanes::<3, _, _>(CubicSpline, (PressureGradient,), "cubic");
}
