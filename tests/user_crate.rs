//! What a user's crate does: an equation and a model of its own, in the library's schemes, on
//! the library's cases, with every output and a restart, through `sph::driver::run`.

use crate::common;

use common::{last_snapshot, snapshot_at};
use schemes::{FluidParameters, Model, SchemeName};
use sph::cases::tgv2d::TaylorGreen2d;
use sph::driver::{Outcome, Settings, run};
use sph_runtime::dsl::Nothing;
use sph_runtime::integrator::Integrated;
use sph_runtime::io::read_snapshot;
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::prelude::*;
use sph_runtime::solver::InitialValue;

/// Molteni & Colagrossi's density diffusion (2009, doi:10.1016/j.cpc.2008.12.004):
/// dρ_i/dt += δ h c0 Σ_j 2 (ρ_i − ρ_j) (x_ij · ∇_i W_ij)/(r_ij² + 0.01 h²) m_j/ρ_j.
struct MolteniColagrossi {
    /// δ h c0.
    coefficient: f64,
    /// 0.01 h².
    eta2: f64,
}

#[equation]
impl MolteniColagrossi {
    fn interact(&self, d_arho: &mut f64, d_rho: f64, s_rho: f64, s_m: f64, xij: Vector<D>, r2ij: f64, dwij: Vector<D>) {
        *d_arho += self.coefficient * 2.0 * (d_rho - s_rho) * xij.dot(&dwij) / (r2ij + self.eta2) * s_m / s_rho;
    }
}

/// The term as a model: no stages, one term in the rates group.
struct DensityDiffusion {
    delta: f64,
}

impl<const D: usize> Model<D> for DensityDiffusion {
    type Rates = MolteniColagrossi;
    fn name(&self) -> String {
        "molteni-colagrossi".into()
    }
    fn stages<K: Kernel<D>>(&self, _: &FluidParameters, _: K) -> Vec<Box<dyn Stage<D>>> {
        Vec::new()
    }
    fn rates(&self, p: &FluidParameters) -> MolteniColagrossi {
        MolteniColagrossi { coefficient: self.delta * p.h * p.c0, eta2: 0.01 * p.h * p.h }
    }
}

fn wcsph_with(delta: f64, settings: &Settings) -> Outcome {
    let case = TaylorGreen2d::new(16, 100.0);
    run(&case, settings, |p| schemes::build_with(SchemeName::Wcsph, p, QuinticSpline, &DensityDiffusion { delta }))
        .unwrap()
}

#[test]
fn an_outside_term_in_a_built_in_scheme_runs_and_restarts_bit_identical() {
    let whole = tempfile::tempdir().unwrap();
    let mut settings = Settings::new(0.02);
    settings.outputs = 2;
    settings.out = Some(whole.path().into());
    let with = wcsph_with(0.1, &settings);
    for file in ["summary.json", "diagnostics.csv", "tgv2d.png", "tgv2d.xdmf", "tgv2d_0.hdf5"] {
        assert!(whole.path().join(file).is_file(), "{file}");
    }
    // The term acts: the density field differs from the scheme's without it.
    let mut plain_settings = settings.clone();
    plain_settings.out = None;
    let without = wcsph_with(0.0, &plain_settings);
    assert_ne!(with.summary["l1_pressure_error"], without.summary["l1_pressure_error"]);

    let middle = snapshot_at(whole.path(), 0.01);
    let resumed = tempfile::tempdir().unwrap();
    settings.out = Some(resumed.path().into());
    settings.restart = Some(middle);
    wcsph_with(0.1, &settings);
    let (a, _) = read_snapshot::<2>(last_snapshot(whole.path())).unwrap();
    let (b, _) = read_snapshot::<2>(last_snapshot(resumed.path())).unwrap();
    assert!(a == b, "the restart with the outside term differs from the uninterrupted run");
}

#[test]
fn an_outside_term_where_nothing_reads_it_is_a_warning() {
    // A continuity term has a rate to go to in the continuity schemes only; in the others
    // `arho` is not integrated, and the run says so rather than running it for nothing.
    for (scheme, integrated) in
        [(SchemeName::Wcsph, true), (SchemeName::DeltaPlus, true), (SchemeName::Edac, false), (SchemeName::Tvf, false)]
    {
        let case = TaylorGreen2d::new(8, 100.0);
        let mut settings = Settings::new(0.01);
        settings.max_steps = Some(2);
        let outcome =
            run(&case, &settings, |p| schemes::build_with(scheme, p, QuinticSpline, &DensityDiffusion { delta: 0.1 }))
                .unwrap();
        let expected: &[&str] = if integrated {
            &[]
        } else {
            &["`arho` of set `fluid` is written by `MolteniColagrossi` (group `rates`) and read by nothing"]
        };
        assert_eq!(outcome.summary.warnings, expected, "{scheme}");
    }
}

/// dτ/dt = 1: the particle's age τ, integrated with the flow.
struct Ageing;

#[equation]
impl Ageing {
    fn post_loop(&self, d_aage: &mut f64) {
        *d_aage = 1.0;
    }
}

/// Counts the steps a particle has lived through, once after each.
struct StepCount;

#[equation]
impl StepCount {
    fn post_loop(&self, d_steps_lived: &mut f64) {
        *d_steps_lived += 1.0;
    }
}

/// A model with state of its own: an integrated age (as k-ε integrates k and ε) and an
/// after-step stage (as a vorticity correction runs after the step).
struct Age;

impl<const D: usize> Model<D> for Age {
    type Rates = Nothing;
    fn name(&self) -> String {
        "age".into()
    }
    fn stages<K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
        vec![Group::new("ageing", &p.fluid, &[], kernel, (Ageing,)).boxed()]
    }
    fn rates(&self, _: &FluidParameters) -> Nothing {
        Nothing
    }
    fn integrated(&self, p: &FluidParameters) -> Vec<Integrated> {
        vec![Integrated::new(&p.fluid, "age", "aage")]
    }
    fn initial(&self, p: &FluidParameters) -> Vec<InitialValue> {
        vec![InitialValue { set: p.fluid.clone(), property: "age".into(), value: 0.0 }]
    }
    fn post_step<K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
        vec![Group::new("step count", &p.fluid, &[], kernel, (StepCount,)).boxed()]
    }
}

#[test]
fn a_model_integrates_its_own_variables_and_runs_after_each_step_in_every_scheme() {
    for scheme in SchemeName::ALL {
        let case = TaylorGreen2d::new(8, 100.0);
        let dir = tempfile::tempdir().unwrap();
        let mut settings = Settings::new(0.01);
        settings.max_steps = Some(3);
        // One step size for all: ISPH's own would pass t = 0.01 in one.
        settings.dt = Some(0.001);
        settings.outputs = 1;
        settings.out = Some(dir.path().into());
        let outcome = run(&case, &settings, |p| schemes::build_with(scheme, p, QuinticSpline, &Age)).unwrap();
        assert_eq!(outcome.summary.steps, 3);
        let (particles, info) = read_snapshot::<2>(last_snapshot(dir.path())).unwrap();
        let fluid = particles.get("fluid").unwrap();
        for (age, steps) in fluid.scalar("age").unwrap().iter().zip(fluid.scalar("steps_lived").unwrap()) {
            assert!((age - info.t).abs() < 1e-12, "{scheme}: age {age} at t = {}", info.t);
            assert_eq!(*steps, 3.0, "{scheme}");
        }
    }
}
