//! What the library's schemes write and never read, with and without each turbulence model
//! (a misspelt property name in a scheme or an equation would show here), and the guide's
//! model, which writes `nu_t`, on the library's stress, which reads `nut`; and what EDAC's groups
//! read at sources, which a distributed run's halos carry.

use schemes::{FluidParameters, SchemeName, Turbulence, TurbulenceModel, VorticityCorrection, WallCondition};
use sph_runtime::integrator::IntegratorKind;
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::solver::TimeStep;
use sph_runtime::{KernelKind, Tensor};

/// No model, then every model with the plain and with the corrected velocity gradient.
fn turbulence_options() -> Vec<Option<Turbulence>> {
    let mut options = vec![None];
    for model in TurbulenceModel::ALL {
        for corrected_gradient in [false, true] {
            // The mixing length has no default length.
            let mixing_length = Some(0.01);
            options.push(Some(Turbulence { corrected_gradient, mixing_length, ..Turbulence::new(model) }));
        }
    }
    options
}

/// The Taylor-Green vortex's parameters at nx = 32, Re = 100.
fn parameters() -> FluidParameters {
    let dx = 1.0 / 32.0;
    FluidParameters {
        fluid: "fluid".into(),
        rho0: 1.0,
        c0: 10.0,
        nu: 0.01,
        background_pressure: 100.0,
        artificial_viscosity: 0.0,
        velocity_scale: 1.0,
        dx,
        h: dx,
        body_force: Vec::new(),
        body_force_ramp: 0.0,
        forcing: None,
        solids: Vec::new(),
        wall: WallCondition::NoSlip,
        free_surface: false,
        integrator: IntegratorKind::Pec,
        time_step: TimeStep::Fixed(0.25 * dx / 11.0),
        projection: schemes::Projection::default(),
    }
}

#[test]
fn the_schemes_leave_nothing_unread() {
    for name in SchemeName::ALL {
        for turbulence in turbulence_options() {
            if turbulence.as_ref().is_some_and(|t| !name.turbulence_models().contains(&t.model)) {
                continue;
            }
            let label = format!("{name} with {turbulence:?}");
            let scheme = schemes::build::<2, _>(name, &parameters(), QuinticSpline, turbulence.as_ref());
            // The Langevin closure's ν_T is for the diagnostics alone, which the driver reads.
            let langevin = turbulence.as_ref().is_some_and(|t| t.model == TurbulenceModel::Langevin);
            let read_elsewhere: &[&str] = if langevin { &["nut"] } else { &[] };
            let unread: Vec<String> =
                scheme.unread_properties(read_elsewhere).iter().map(ToString::to_string).collect();
            assert!(unread.is_empty(), "{label}: {unread:?}");
        }
    }
}

#[test]
fn the_vorticity_correction_leaves_nothing_unread() {
    for name in SchemeName::ALL {
        let mut scheme = schemes::build::<2, _>(name, &parameters(), QuinticSpline, None);
        VorticityCorrection { alpha: 0.1 }.add_to(&mut scheme, &parameters(), KernelKind::QuinticSpline);
        let unread: Vec<String> = scheme.unread_properties(&[]).iter().map(ToString::to_string).collect();
        assert!(unread.is_empty(), "{name} with the vorticity correction: {unread:?}");
    }
}

/// The guide's Vreman model (docs/writing-equations.md), which writes `nu_t`.
struct VremanViscosity {
    c: f64,
    delta: f64,
}

#[sph_runtime::equation]
impl VremanViscosity {
    fn post_loop(&self, d_gradv: Tensor<D>, d_nu_t: &mut f64) {
        let beta = d_gradv * d_gradv.transpose() * (self.delta * self.delta);
        let mut b_beta = 0.0;
        for i in 0..D {
            for j in i + 1..D {
                b_beta += beta[(i, i)] * beta[(j, j)] - beta[(i, j)] * beta[(i, j)];
            }
        }
        let alpha2 = d_gradv.norm_squared();
        *d_nu_t = if alpha2 > 0.0 { self.c * (b_beta.max(0.0) / alpha2).sqrt() } else { 0.0 };
    }
}

#[test]
fn the_guides_model_on_the_librarys_stress_is_reported() {
    use equations::gradient::VelocityGradient;
    use equations::turbulence::{EddyViscosityStress, SubgridStressDivergence};
    use sph_runtime::dsl::Group;
    use sph_runtime::integrator::{Integrated, Integrator};
    use sph_runtime::solver::Scheme;

    let (k, model) = (QuinticSpline, VremanViscosity { c: 0.07, delta: 1.0 / 32.0 });
    let stages = vec![
        Group::new("eddy viscosity", "fluid", &["fluid"], k, (VelocityGradient, model, EddyViscosityStress)).boxed(),
        Group::new("rates", "fluid", &["fluid"], k, (SubgridStressDivergence,)).boxed(),
    ];
    let variables = vec![Integrated::new("fluid", "v", "acc"), Integrated::new("fluid", "x", "v")];
    let scheme =
        Scheme::<2>::new("guide", stages, Integrator::new(IntegratorKind::Pec, variables), TimeStep::Fixed(1e-3));
    let unread: Vec<String> = scheme.unread_properties(&[]).iter().map(ToString::to_string).collect();
    assert_eq!(
        unread,
        ["`nu_t` of set `fluid` is written by `VremanViscosity` (group `eddy viscosity`) and read by nothing; \
          is `nu_t` a misspelling of `nut`, which `EddyViscosityStress` reads?"]
    );
}

/// What a rank of a distributed run would receive of its halo before each of EDAC's groups:
/// what the group reads at sources (`sph_runtime::decomposition::halo_properties`), the
/// figures behind the scaling model of `docs/ARCHITECTURE.md`.
#[test]
fn edacs_halos_carry_what_its_groups_read_at_sources() {
    let scheme = schemes::build::<3, _>(SchemeName::Edac, &parameters(), QuinticSpline, None);
    let halos: Vec<String> = scheme
        .stages
        .iter()
        .map(|stage| format!("{}: {:?}", stage.name(), sph_runtime::decomposition::halo_properties(stage.as_ref())))
        .collect();
    // The density group's summation is V = Σ W, no mass: x and h for the pairs, p for the
    // average pressure. The rates read the volume and density the density group has just
    // made, so a step exchanges twice.
    let expected = [r#"density: ["h", "p", "x"]"#, r#"rates: ["V", "h", "m", "p", "rho", "v", "vhat", "x"]"#];
    assert_eq!(halos, expected);
}
