//! Turbulence models on any scheme (`--turbulence NAME`): the stages that compute the eddy
//! viscosity and the sub-particle stress, placed by each scheme after its density and before
//! its momentum group, and the force the momentum group adds; the k-ε model's transport of
//! k and ε after each step and its wall functions; and the names of the other built-in models (δ-LES-SPH's terms,
//! SPH-ε, SPH-α).

use std::fmt;
use std::str::FromStr;

use equations::gradient::{CorrectedKernelGradient, CorrectionMatrix, VelocityGradient};
use equations::rans::{
    KEpsilonConstants, KEpsilonDiffusion, KEpsilonEddyViscosity, KEpsilonProduction, KEpsilonUpdate,
    KernelMeanVelocity, LangevinClosure, LangevinConstants, LangevinIncrement, MeanVelocityGradient, WallFunction,
    WallFunctionDissipation, WallFunctionProduction, WallFunctionStress, WallLaw,
};
use equations::turbulence::{
    EddyViscosityStress, MixingLength, Sigma, Smagorinsky, SpsStress, Wale, WallDampedSmagorinsky, WallDistance,
};
use sph_runtime::Kernel;
use sph_runtime::dsl::{Equation, Group, Nothing, Stage};
use sph_runtime::solver::InitialValue;

use crate::name::by_name;
use crate::{FluidParameters, Model, WallCondition};

/// The eddy-viscosity models, by their names on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TurbulenceModel {
    /// Prandtl's mixing length as Violeau et al. (2002) use it, ν_t = L_m² √(2 S:S) (2.6), in
    /// the Monaghan–Gingold viscous term (2.5); L_m is a length of the flow the run gives.
    MixingLength,
    /// Smagorinsky, ν_t = (C_s Δ)² |S| (2.61), stress τ = 2ρν_t S (2.58).
    Smagorinsky,
    /// Rogers & Dalrymple's SPS: Smagorinsky with the isotropic stress (2.46-2.47).
    Sps,
    /// Gotoh's wall-damped Smagorinsky, length min(C_s Δ, κ d_wall) (2.24).
    WallSmagorinsky,
    /// WALE (2.54-2.55).
    Wale,
    /// The σ-model on the singular values of ∇v (2.62).
    Sigma,
    /// Smagorinsky's ν_t in the Monaghan–Cleary–Gingold viscous form (2.63).
    SmagMcg,
    /// δ-LES-SPH's closure and turbulent terms on EDAC: ν_T in the viscosity, ν_δ in a
    /// turbulent pressure diffusion (survey §2.3.1; [`crate::DeltaLesTerms`]).
    DeltaLes,
    /// Monaghan's SPH-ε: the particles move with a smoothed velocity and the momentum takes
    /// the smoothing stress (survey §2.5, (2.117-2.120); [`crate::Regularised`]).
    SphEpsilon,
    /// Monaghan's SPH-α: SPH-ε with the smoothed velocity implicit, the SPH inverse of the
    /// Helmholtz operator (Monaghan 2002; [`crate::Regularised`]).
    SphAlpha,
    /// The standard k-ε model (survey §2.4, Shao 2006): k and ε transported with the flow and
    /// stepped after each step, ν_T = C_μ k²/ε in the Monaghan–Gingold viscous term; next to
    /// no-slip walls, the standard wall functions of the log law (the wall viscosity in the
    /// fluid–wall pairs, the first layer's production and ε).
    KEpsilon,
    /// Violeau, Piccon & Chabard's generalized Langevin model (survey §2.1.2): a stochastic
    /// increment of every particle's velocity after each step, k and ε from the mixing
    /// length at equilibrium (or fixed).
    Langevin,
}

impl TurbulenceModel {
    /// Every model: the eddy-viscosity models, then δ-LES-SPH's terms, SPH-ε, SPH-α, k-ε and
    /// the Langevin model.
    pub const ALL: [TurbulenceModel; 12] = [
        TurbulenceModel::MixingLength,
        TurbulenceModel::Smagorinsky,
        TurbulenceModel::Sps,
        TurbulenceModel::WallSmagorinsky,
        TurbulenceModel::Wale,
        TurbulenceModel::Sigma,
        TurbulenceModel::SmagMcg,
        TurbulenceModel::DeltaLes,
        TurbulenceModel::SphEpsilon,
        TurbulenceModel::SphAlpha,
        TurbulenceModel::KEpsilon,
        TurbulenceModel::Langevin,
    ];

    /// The eddy-viscosity models, which every scheme but δ-LES-SPH takes.
    pub const EDDY_VISCOSITY: [TurbulenceModel; 7] = [
        TurbulenceModel::MixingLength,
        TurbulenceModel::Smagorinsky,
        TurbulenceModel::Sps,
        TurbulenceModel::WallSmagorinsky,
        TurbulenceModel::Wale,
        TurbulenceModel::Sigma,
        TurbulenceModel::SmagMcg,
    ];

    /// The model's constant, as its paper names it, and its default, for the eddy-viscosity
    /// models that have one: C_s of the Smagorinsky family, C_w of WALE, C_σ of the σ-model.
    pub fn constant(self) -> Option<(&'static str, f64)> {
        match self {
            TurbulenceModel::Smagorinsky | TurbulenceModel::Sps | TurbulenceModel::SmagMcg => {
                Some(("C_s", Smagorinsky::new(1.0).cs))
            }
            TurbulenceModel::WallSmagorinsky => Some(("C_s", WallDampedSmagorinsky::new(1.0).cs)),
            TurbulenceModel::Wale => Some(("C_w", Wale::new(1.0).cw)),
            TurbulenceModel::Sigma => Some(("C_σ", Sigma::new(1.0).c_sigma)),
            _ => None,
        }
    }

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            TurbulenceModel::MixingLength => "mixing-length",
            TurbulenceModel::Smagorinsky => "smagorinsky",
            TurbulenceModel::Sps => "sps",
            TurbulenceModel::WallSmagorinsky => "wall-smagorinsky",
            TurbulenceModel::Wale => "wale",
            TurbulenceModel::Sigma => "sigma",
            TurbulenceModel::SmagMcg => "smag-mcg",
            TurbulenceModel::DeltaLes => "delta-les",
            TurbulenceModel::SphEpsilon => "sph-eps",
            TurbulenceModel::SphAlpha => "sph-alpha",
            TurbulenceModel::KEpsilon => "k-epsilon",
            TurbulenceModel::Langevin => "langevin",
        }
    }

    /// How the model's stress acts on the momentum; `None` for a model with no subgrid stress
    /// (SPH-ε and SPH-α, which smooth the velocity that moves the particles instead, and the
    /// Langevin model, which draws the velocity's fluctuation).
    pub fn force(self) -> Option<SubgridForce> {
        match self {
            TurbulenceModel::SmagMcg | TurbulenceModel::MixingLength | TurbulenceModel::KEpsilon => {
                Some(SubgridForce::MonaghanClearyGingold)
            }
            TurbulenceModel::DeltaLes => Some(SubgridForce::DeltaLes),
            TurbulenceModel::SphEpsilon | TurbulenceModel::SphAlpha | TurbulenceModel::Langevin => None,
            _ => Some(SubgridForce::StressDivergence),
        }
    }
}

impl fmt::Display for TurbulenceModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TurbulenceModel {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name(s, &TurbulenceModel::ALL, TurbulenceModel::name, "turbulence model", "the models are none,")
    }
}

/// How a model's sub-particle stress enters the momentum equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SubgridForce {
    /// The symmetric divergence of τ (2.37), τ from an earlier stage.
    StressDivergence,
    /// ν_t in the Monaghan–Cleary–Gingold viscous term (2.63), no stress.
    MonaghanClearyGingold,
    /// ν_T in δ-LES-SPH's Monaghan–Gingold term, with the turbulent pressure diffusion
    /// beside it (EDAC only).
    DeltaLes,
}

/// The filter width Δ of the models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FilterWidth {
    /// Δ = Δx, the particle spacing: the width the survey's formulas write (2.24, 2.39, 2.47,
    /// 2.54), GPUSPH's, and the one the literature constants were used with. The default.
    #[default]
    Spacing,
    /// Δ = Δx/√d, DualSPHysics' choice (Δx/√2 in 2D, Δx/√3 in 3D).
    DualSphysics,
    /// Δ = h, the smoothing length.
    SmoothingLength,
}

impl FilterWidth {
    /// Every choice.
    pub const ALL: [FilterWidth; 3] = [FilterWidth::Spacing, FilterWidth::DualSphysics, FilterWidth::SmoothingLength];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            FilterWidth::Spacing => "dx",
            FilterWidth::DualSphysics => "dx-sqrt-d",
            FilterWidth::SmoothingLength => "h",
        }
    }

    /// Δ for spacing `dx`, smoothing length `h`, in `dimension` dimensions.
    pub fn width(self, dx: f64, h: f64, dimension: usize) -> f64 {
        match self {
            FilterWidth::Spacing => dx,
            FilterWidth::DualSphysics => dx / (dimension as f64).sqrt(),
            FilterWidth::SmoothingLength => h,
        }
    }
}

impl fmt::Display for FilterWidth {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for FilterWidth {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name(s, &FilterWidth::ALL, FilterWidth::name, "filter width", "the widths are")
    }
}

/// A turbulence model and its settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    /// The model.
    pub model: TurbulenceModel,
    /// The filter width Δ.
    pub filter_width: FilterWidth,
    /// The mixing length L_m of [`TurbulenceModel::MixingLength`] and of the Langevin
    /// model's closure, a length of the flow with no default ([`Turbulence::check`]).
    pub mixing_length: Option<f64>,
    /// Whether the velocity gradient uses the Bonet–Lok corrected kernel gradient
    /// (2.110-2.111), exact for linear fields, at the cost of one more sweep.
    pub corrected_gradient: bool,
    /// The smoothing ε of [`TurbulenceModel::SphEpsilon`] and [`TurbulenceModel::SphAlpha`],
    /// in [0, 1].
    pub epsilon: f64,
    /// The k of [`TurbulenceModel::KEpsilon`] where the case sets none; `None` takes
    /// [`Turbulence::DEFAULT_INTENSITY`].
    pub initial_k: Option<f64>,
    /// The ε of [`TurbulenceModel::KEpsilon`] where the case sets none; `None` takes
    /// [`Turbulence::DEFAULT_VISCOSITY_RATIO`].
    pub initial_epsilon: Option<f64>,
    /// The seed of the Langevin model's random draws.
    pub seed: u64,
    /// The model's constant ([`TurbulenceModel::constant`]) where it is not the default.
    pub constant: Option<f64>,
}

impl Turbulence {
    /// The regularised models' ε unless told otherwise: Monaghan 2017's 0.8 for SPH-ε (the
    /// one value the abstracts of the papers give, `../shared/formulas/walls-and-cases.md`
    /// §3; SPH-α's paper gives none that could be read).
    pub const DEFAULT_EPSILON: f64 = 0.8;

    /// The turbulence intensity I of k-ε's initial k = 3/2 (I U)², U the case's velocity
    /// scale: 5 %, the customary free-stream default of RANS codes.
    pub const DEFAULT_INTENSITY: f64 = 0.05;

    /// The ratio ν_T/ν of k-ε's initial ε = C_μ k²/(10 ν): 10, the customary default beside
    /// [`Self::DEFAULT_INTENSITY`].
    pub const DEFAULT_VISCOSITY_RATIO: f64 = 10.0;

    /// `model` with the default settings: Δ = Δx, plain gradient, ε = 0.8.
    pub fn new(model: TurbulenceModel) -> Self {
        Turbulence {
            model,
            filter_width: FilterWidth::default(),
            mixing_length: None,
            corrected_gradient: false,
            epsilon: Self::DEFAULT_EPSILON,
            initial_k: None,
            initial_epsilon: None,
            seed: 1,
            constant: None,
        }
    }

    /// The k and ε the k-ε model starts from where the case sets none: the given ones, or
    /// k = 3/2 (I U)² and ε = C_μ k²/(ν_T/ν · ν) with the defaults.
    pub fn initial_k_epsilon(&self, p: &FluidParameters) -> (f64, f64) {
        let k = self.initial_k.unwrap_or(1.5 * (Self::DEFAULT_INTENSITY * p.velocity_scale).powi(2));
        let constants = KEpsilonConstants::STANDARD;
        let epsilon = self.initial_epsilon.unwrap_or(constants.c_mu * k * k / (Self::DEFAULT_VISCOSITY_RATIO * p.nu));
        (k, epsilon)
    }

    /// Whether the model has what it needs on the flow of `p`: the mixing length its length,
    /// k-ε positive initial values (the defaults need a moving, viscous flow) and, next to
    /// no-slip walls, a viscosity for its wall functions. An error saying
    /// what is missing and how to give it.
    pub fn check(&self, p: &FluidParameters) -> Result<(), String> {
        match self.model {
            TurbulenceModel::MixingLength if self.mixing_length.is_none() => Err(
                "`--turbulence mixing-length` needs its mixing length: give --mixing-length L_m, a length of the flow \
                 (Prandtl's κ y near a wall, about 0.09 of a shear layer's width; Violeau et al. 2002 take it from the \
                 flow, not from the particle spacing)"
                    .into(),
            ),
            TurbulenceModel::Langevin => match (self.mixing_length, self.initial_k, self.initial_epsilon) {
                (Some(_), None, None) | (None, Some(_), Some(_)) => Ok(()),
                _ => Err("`--turbulence langevin` takes its k and ε either from the mixing length at equilibrium \
                          (give --mixing-length L_m) or fixed (give --initial-k K and --initial-epsilon E, no mixing \
                          length)"
                    .into()),
            },
            TurbulenceModel::KEpsilon => {
                if has_wall_functions(p) && !(p.nu > 0.0 && p.nu.is_finite()) {
                    return Err(format!(
                        "k-ε's wall functions need a viscosity ν > 0 (the log law's y⁺ = u_k y/ν), and the case has ν = \
                         {}: give the case a viscosity (its Reynolds number), or run its walls with --wall free-slip",
                        p.nu
                    ));
                }
                let (k, epsilon) = self.initial_k_epsilon(p);
                let fine = |x: f64| x.is_finite() && x > 0.0;
                if !fine(k) {
                    return Err(format!(
                        "k-ε's initial k is {k}: the default 3/2 (I U)² needs a velocity scale U > 0 (the case has {}); \
                         give --initial-k K > 0",
                        p.velocity_scale
                    ));
                }
                if !fine(epsilon) {
                    return Err(format!(
                        "k-ε's initial ε is {epsilon}: the default C_μ k²/(10 ν) needs a viscosity ν > 0 (the case has {}); \
                         give --initial-epsilon E > 0",
                        p.nu
                    ));
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }
}

/// An eddy-viscosity model as a [`Model`] of a scheme: its stages compute ν_t and the
/// sub-particle stress, and `force` (the stress divergence, or the Monaghan–Cleary–Gingold
/// term) goes into the rates group.
#[derive(Debug, Clone)]
pub struct EddyViscosity<F> {
    /// The model and its settings.
    pub turbulence: Turbulence,
    /// The force of its stress.
    pub force: F,
}

impl<const D: usize, F: Equation<D> + Clone + 'static> Model<D> for EddyViscosity<F> {
    type Rates = F;

    fn name(&self) -> String {
        self.turbulence.model.name().into()
    }

    fn stages<K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
        stages(&self.turbulence, p, kernel)
    }

    fn rates(&self, _: &FluidParameters) -> F {
        self.force.clone()
    }

    /// k-ε's k and ε where the case sets none.
    fn initial(&self, p: &FluidParameters) -> Vec<InitialValue> {
        if self.turbulence.model != TurbulenceModel::KEpsilon {
            return Vec::new();
        }
        let (k, epsilon) = self.turbulence.initial_k_epsilon(p);
        let value = |property: &str, value| InitialValue { set: p.fluid.clone(), property: property.into(), value };
        vec![value("k", k), value("epsilon", epsilon)]
    }

    /// k-ε's wall-function stress against no-slip walls.
    fn after_rates<K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
        if self.turbulence.model != TurbulenceModel::KEpsilon || !has_wall_functions(p) {
            return Vec::new();
        }
        let walls: Vec<&str> = p.solids.iter().map(String::as_str).collect();
        let stress = WallFunctionStress { nu: p.nu };
        vec![Group::new("wall function stress", p.fluid.as_str(), &walls, kernel, (stress,)).boxed()]
    }

    /// k-ε's step of k and ε after each step: its sources, then the update.
    fn post_step<K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
        if self.turbulence.model != TurbulenceModel::KEpsilon {
            return Vec::new();
        }
        k_epsilon_transport(self.turbulence.corrected_gradient, p, kernel)
    }
}

/// The k-ε model's after-step stages: `k-epsilon sources` (fluid ← fluid), the diffusion's
/// gains and loss rates and the production from the velocity gradient (Bonet–Lok corrected
/// when `corrected`, the diffusion before the correction so that it keeps its symmetric
/// pair coefficient), then `k-epsilon update`, the positivity-preserving step of k and ε
/// with the step's Δt; next to no-slip walls, the first layer's production and ε by the wall
/// functions. After the step, so that k and ε advance once per step whatever the
/// integrator's number of rate evaluations; first order in time, as GPUSPH's update.
fn k_epsilon_transport<const D: usize, K: Kernel<D>>(
    corrected: bool,
    p: &FluidParameters,
    kernel: K,
) -> Vec<Box<dyn Stage<D>>> {
    let fluid = p.fluid.as_str();
    let constants = KEpsilonConstants::STANDARD;
    let (diffusion, production) = (KEpsilonDiffusion { constants, nu: p.nu }, KEpsilonProduction { constants });
    let mut stages = Vec::new();
    if corrected {
        stages.push(Group::new("correction matrix", fluid, &[fluid], kernel, (CorrectionMatrix,)).boxed());
        let equations = (diffusion, CorrectedKernelGradient, VelocityGradient, production);
        stages.push(Group::new("k-epsilon sources", fluid, &[fluid], kernel, equations).boxed());
    } else {
        let equations = (diffusion, VelocityGradient, production);
        stages.push(Group::new("k-epsilon sources", fluid, &[fluid], kernel, equations).boxed());
    }
    let update = KEpsilonUpdate { constants };
    if has_wall_functions(p) {
        let (law, layer) = (wall_law(p), p.dx);
        let equations = (WallFunctionProduction { law, layer }, update, WallFunctionDissipation { law, layer });
        stages.push(Group::new("k-epsilon update", fluid, &[], kernel, equations).boxed());
    } else {
        stages.push(Group::new("k-epsilon update", fluid, &[], kernel, (update,)).boxed());
    }
    stages
}

/// Whether k-ε applies wall functions on the flow of `p`: next to no-slip solids.
fn has_wall_functions(p: &FluidParameters) -> bool {
    !p.solids.is_empty() && p.wall == WallCondition::NoSlip
}

/// The log law of k-ε's wall functions on the flow of `p`: κ = 0.41, E = 9.8.
fn wall_law(p: &FluidParameters) -> WallLaw {
    WallLaw::standard(p.nu)
}

/// The stages of the fluid's turbulence model: [d_wall,] [correction,] then one sweep of the
/// velocity gradient with ν_t and τ in its `post_loop`. The wall distance is measured to the
/// solids of `p` (beyond reach without any).
fn stages<const D: usize, K: Kernel<D>>(
    turbulence: &Turbulence,
    p: &FluidParameters,
    kernel: K,
) -> Vec<Box<dyn Stage<D>>> {
    let fluid = p.fluid.as_str();
    let delta = turbulence.filter_width.width(p.dx, p.h, D);
    let mut stages = Vec::new();
    if turbulence.model == TurbulenceModel::WallSmagorinsky {
        let walls: Vec<&str> = p.solids.iter().map(String::as_str).collect();
        let distance = WallDistance { beyond: kernel.support(p.h), surface: 0.5 * p.dx };
        stages.push(Group::new("wall distance", fluid, &walls, kernel, (distance,)).boxed());
    }
    if turbulence.corrected_gradient {
        stages.push(Group::new("correction matrix", fluid, &[fluid], kernel, (CorrectionMatrix,)).boxed());
    }
    let corrected = turbulence.corrected_gradient;
    let (sps, stress) = (SpsStress::new(delta), EddyViscosityStress);
    let default = turbulence.model.constant().map_or(f64::NAN, |(_, c)| c);
    let constant = turbulence.constant.unwrap_or(default);
    let smagorinsky = Smagorinsky { cs: constant, ..Smagorinsky::new(delta) };
    let stage = match turbulence.model {
        TurbulenceModel::MixingLength => {
            let length = turbulence.mixing_length.expect("the mixing length, which `Turbulence::check` requires");
            gradient_stage(fluid, kernel, corrected, MixingLength { length }, Nothing)
        }
        TurbulenceModel::Smagorinsky => gradient_stage(fluid, kernel, corrected, smagorinsky, stress),
        TurbulenceModel::Sps => gradient_stage(fluid, kernel, corrected, smagorinsky, sps),
        TurbulenceModel::WallSmagorinsky => {
            let model = WallDampedSmagorinsky { cs: constant, ..WallDampedSmagorinsky::new(delta) };
            gradient_stage(fluid, kernel, corrected, model, stress)
        }
        TurbulenceModel::Wale => gradient_stage(fluid, kernel, corrected, Wale { cw: constant, delta }, stress),
        TurbulenceModel::Sigma => gradient_stage(fluid, kernel, corrected, Sigma { c_sigma: constant, delta }, stress),
        TurbulenceModel::SmagMcg => gradient_stage(fluid, kernel, corrected, smagorinsky, Nothing),
        TurbulenceModel::DeltaLes => return Model::<D>::stages(&crate::DeltaLesTerms, p, kernel),
        TurbulenceModel::SphEpsilon => {
            return Model::<D>::stages(&crate::Regularised::sph_epsilon(turbulence.epsilon), p, kernel);
        }
        TurbulenceModel::SphAlpha => {
            return Model::<D>::stages(&crate::Regularised::sph_alpha(turbulence.epsilon), p, kernel);
        }
        TurbulenceModel::KEpsilon => {
            if has_wall_functions(p) {
                let walls: Vec<&str> = p.solids.iter().map(String::as_str).collect();
                let law = WallFunction { law: wall_law(p), beyond: kernel.support(p.h), surface: 0.5 * p.dx };
                stages.push(Group::new("wall function", fluid, &walls, kernel, (law,)).boxed());
            }
            let viscosity = KEpsilonEddyViscosity { constants: KEpsilonConstants::STANDARD };
            Group::new("eddy viscosity", fluid, &[], kernel, (viscosity,)).boxed()
        }
        // After the step only ([`langevin`]).
        TurbulenceModel::Langevin => return stages,
    };
    stages.push(stage);
    stages
}

/// One sweep of the velocity gradient (after the corrected kernel gradient when `corrected`),
/// with the model's ν_t and then the stress in its `post_loop`.
fn gradient_stage<const D: usize, K: Kernel<D>, M: Equation<D> + 'static, S: Equation<D> + 'static>(
    fluid: &str,
    kernel: K,
    corrected: bool,
    model: M,
    stress: S,
) -> Box<dyn Stage<D>> {
    if corrected {
        let equations = (CorrectedKernelGradient, VelocityGradient, model, stress);
        Group::new("eddy viscosity", fluid, &[fluid], kernel, equations).boxed()
    } else {
        Group::new("eddy viscosity", fluid, &[fluid], kernel, (VelocityGradient, model, stress)).boxed()
    }
}

/// The Langevin model added to `scheme` (built without a model): its k and ε where fixed, and
/// after each step `kernel mean velocity` (fluid ← fluid, ⟨v⟩), `mean velocity gradient`
/// (fluid ← fluid, ∇⟨v⟩ and, with a mixing length, the closure's ν_T, k and ε) and
/// `langevin increment` (the stochastic step of v). After the step, so that the increment is
/// drawn once per step whatever the integrator; the pressure gradient of (2.10) is the
/// scheme's. The stages are compiled once per kernel, not once per scheme.
pub(crate) fn langevin<const D: usize, K: Kernel<D>>(
    mut scheme: sph_runtime::solver::Scheme<D>,
    turbulence: &Turbulence,
    p: &FluidParameters,
    kernel: K,
) -> sph_runtime::solver::Scheme<D> {
    let fluid = p.fluid.as_str();
    let mean = Group::new("kernel mean velocity", fluid, &[fluid], kernel, (KernelMeanVelocity,)).boxed();
    let gradient = match turbulence.mixing_length {
        Some(length) => {
            let closure = LangevinClosure { length, c_mu: KEpsilonConstants::STANDARD.c_mu };
            Group::new("mean velocity gradient", fluid, &[fluid], kernel, (MeanVelocityGradient, closure)).boxed()
        }
        None => {
            let (k, epsilon) = turbulence.initial_k_epsilon(p);
            let value = |property: &str, value| InitialValue { set: p.fluid.clone(), property: property.into(), value };
            scheme.initial.extend([value("k", k), value("epsilon", epsilon)]);
            Group::new("mean velocity gradient", fluid, &[fluid], kernel, (MeanVelocityGradient,)).boxed()
        }
    };
    let increment = LangevinIncrement { constants: LangevinConstants::STANDARD, seed: turbulence.seed };
    scheme.post_step.extend([
        mean,
        gradient,
        Group::new("langevin increment", fluid, &[], kernel, (increment,)).boxed(),
    ]);
    scheme
}
