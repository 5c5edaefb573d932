//! Which pair bodies of the library have a lane twin (run several neighbours at once), and
//! why the others stay scalar: `#[equation]`'s verdict for every equation, pinned.

use sph_runtime::dsl::{EquationInfo, Phases};

#[test]
fn which_pair_bodies_vectorise() {
    let mut all = vec![
        EquationInfo::of::<2, equations::walls::MorrisWallViscosity>(),
        EquationInfo::of::<2, equations::walls::TvfWallViscosity>(),
        EquationInfo::of::<2, equations::walls::InverseTaitEquationOfState>(),
        EquationInfo::of::<2, equations::walls::InverseLinearEquationOfState>(),
        EquationInfo::of::<2, equations::walls::MirrorWallPressureGradient<2>>(),
        EquationInfo::of::<2, equations::walls::MirrorWallPressureFieldGradient<2>>(),
        EquationInfo::of::<2, equations::walls::WallWeight>(),
        EquationInfo::of::<2, equations::walls::AdamiWallPressure<2>>(),
        EquationInfo::of::<2, equations::walls::AdamiGhostVelocity>(),
        EquationInfo::of::<2, equations::turbulence::EddyViscosityStress>(),
        EquationInfo::of::<2, equations::turbulence::SubgridStressDivergence>(),
        EquationInfo::of::<2, equations::turbulence::Sigma>(),
        EquationInfo::of::<2, equations::turbulence::WallDampedSmagorinsky>(),
        EquationInfo::of::<2, equations::turbulence::WallDistance>(),
        EquationInfo::of::<2, equations::turbulence::Smagorinsky>(),
        EquationInfo::of::<2, equations::turbulence::SpsStress>(),
        EquationInfo::of::<2, equations::turbulence::MixingLength>(),
        EquationInfo::of::<2, equations::turbulence::McgEddyViscosity>(),
        EquationInfo::of::<2, equations::turbulence::Wale>(),
        EquationInfo::of::<2, equations::les::LesViscosity>(),
        EquationInfo::of::<2, equations::les::TurbulentDensityDiffusion>(),
        EquationInfo::of::<2, equations::les::LesShiftingVelocity<2>>(),
        EquationInfo::of::<2, equations::les::AleMomentumCorrection>(),
        EquationInfo::of::<2, equations::les::AleContinuity>(),
        EquationInfo::of::<2, equations::les::DeltaLesClosure>(),
        EquationInfo::of::<2, equations::les::EdacLesTerms>(),
        EquationInfo::of::<2, equations::regularised::ImplicitSmoothing>(),
        EquationInfo::of::<2, equations::regularised::SmoothingRates>(),
        EquationInfo::of::<2, equations::regularised::SmoothedVelocity>(),
        EquationInfo::of::<2, equations::edac::AveragePressure>(),
        EquationInfo::of::<2, equations::edac::EdacPressureEvolution>(),
        EquationInfo::of::<2, equations::edac::EdacPressureGradient>(),
        EquationInfo::of::<2, equations::gradient::CorrectionMatrix>(),
        EquationInfo::of::<2, equations::gradient::CorrectedKernelGradient>(),
        EquationInfo::of::<2, equations::gradient::VelocityGradient>(),
        EquationInfo::of::<2, equations::gradient::PressureFieldGradient>(),
        EquationInfo::of::<2, equations::gradient::DensityGradient>(),
        EquationInfo::of::<2, equations::delta::DeltaSphArtificialViscosity>(),
        EquationInfo::of::<2, equations::delta::DeltaSphDensityDiffusion>(),
        EquationInfo::of::<2, equations::delta::DeltaPlusShifting<2>>(),
        EquationInfo::of::<2, equations::delta::ApplyShifting>(),
        EquationInfo::of::<2, equations::delta::DeltaSphPressureGradient>(),
        EquationInfo::of::<2, equations::delta::FreeSurfaceIndicator>(),
        EquationInfo::of::<2, equations::delta::FreeSurfaceShifting>(),
        EquationInfo::of::<2, equations::isph::ResetAcceleration>(),
        EquationInfo::of::<2, equations::isph::ProjectVelocity>(),
        EquationInfo::of::<2, equations::isph::SurfacePressureForce>(),
        EquationInfo::of::<2, equations::isph::ShiftWithVelocity>(),
        EquationInfo::of::<2, equations::isph::VelocityDivergence>(),
        EquationInfo::of::<2, equations::isph::WallVelocityDivergence<2>>(),
        EquationInfo::of::<2, equations::vortex::LostVorticity>(),
        EquationInfo::of::<2, equations::tvf::TvfViscosity>(),
        EquationInfo::of::<2, equations::tvf::TvfArtificialStress>(),
        EquationInfo::of::<2, equations::tvf::TvfPressureGradient>(),
        EquationInfo::of::<2, equations::rans::KEpsilonEddyViscosity>(),
        EquationInfo::of::<2, equations::rans::KEpsilonDiffusion>(),
        EquationInfo::of::<2, equations::rans::KEpsilonProduction>(),
        EquationInfo::of::<2, equations::rans::KEpsilonUpdate>(),
        EquationInfo::of::<2, equations::rans::WallFunction>(),
        EquationInfo::of::<2, equations::rans::WallFunctionStress>(),
        EquationInfo::of::<2, equations::rans::WallFunctionProduction>(),
        EquationInfo::of::<2, equations::rans::WallFunctionDissipation>(),
        EquationInfo::of::<2, equations::rans::KernelMeanVelocity>(),
        EquationInfo::of::<2, equations::rans::MeanVelocityGradient>(),
        EquationInfo::of::<2, equations::rans::LangevinClosure>(),
        EquationInfo::of::<2, equations::rans::LangevinIncrement>(),
        EquationInfo::of::<2, equations::basic::BodyForce<2>>(),
        EquationInfo::of::<2, equations::basic::MorrisViscosity>(),
        EquationInfo::of::<2, equations::basic::ShepardDensityFilter>(),
        EquationInfo::of::<2, equations::basic::TaitEquationOfState>(),
        EquationInfo::of::<2, equations::basic::LinearEquationOfState>(),
        EquationInfo::of::<2, equations::basic::SummationDensity>(),
        EquationInfo::of::<2, equations::basic::NumberDensity>(),
        EquationInfo::of::<2, equations::basic::ContinuityEquation>(),
        EquationInfo::of::<2, equations::basic::XSPHCorrection>(),
        EquationInfo::of::<2, equations::basic::PressureGradient>(),
        EquationInfo::of::<2, equations::basic::MonaghanArtificialViscosity>(),
    ];
    all.sort_by_key(|e| e.name);
    let report: String = all
        .iter()
        .filter(|e| e.phases.contains(Phases::INTERACT))
        .map(|e| {
            format!("{}: {}\n", e.name, e.scalar_because.map_or("lanes".to_string(), |why| format!("scalar ({why})")))
        })
        .collect();
    insta::assert_snapshot!(report);
}
