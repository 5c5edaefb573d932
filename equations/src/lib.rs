//! The library of SPH equations, each written with the `#[equation]` DSL of `sph-runtime`:
//! one equation per file (or tight cluster), named for its physics, with the formula, the
//! survey's equation number, the paper and the defaults in its doc comment. Every equation is
//! generic in the dimension.
//!
//! | family | equations |
//! |---|---|
//! | [`basic`] | continuity, summation and number density, Tait and linear state equations, symmetric pressure gradient, Morris viscosity, Monaghan's artificial viscosity, a body force, XSPH, Shepard filter |
//! | [`edac`] | EDAC pressure evolution, average pressure, EDAC/TVF pressure gradient |
//! | [`tvf`] | transport-velocity pressure gradient, artificial stress, viscosity |
//! | [`delta`] | δ-SPH density diffusion, artificial viscosity and pressure gradient with the tensile-instability control, δ⁺-SPH particle shifting |
//! | [`les`] | δ-LES-SPH: the closure ν_T and ν_δ, the shifting velocity, continuity and momentum with its ALE terms, the turbulent density diffusion and viscosity |
//! | [`isph`] | the projection of incompressible SPH: the predictor's reset, the velocity divergence, the velocity correction and the shift that carries the velocity |
//! | [`gradient`] | Bonet–Lok correction matrix and corrected kernel gradient, velocity and density gradients |
//! | [`sph_runtime::terms`] (in the runtime) | the pair factors several of them share: the volume factor, the harmonic mean, Morris' factor |
//! | [`walls`] | Adami's wall pressure, ghost velocity and kernel weight, the inverse state equations, the viscosities against a no-slip wall |
//! | [`regularised`] | SPH-ε's smoothed velocity, SPH-α's implicit smoothing, their smoothing stress and continuity at v̂ |
//! | [`vortex`] | the vorticity the viscosity took, for Liu et al.'s vorticity correction |
//! | [`rans`] | the k-ε model: ν_T = C_μk²/ε, the diffusion of k and ε, the production, the positivity-preserving update |
//!| [`turbulence`] | eddy-viscosity models (mixing length, Smagorinsky, wall-damped Smagorinsky, WALE, σ), the SPS and Boussinesq stresses, the stress divergence and the Monaghan–Cleary–Gingold form |
//!
//! Property names: `x` position, `v` velocity, `acc` acceleration dv/dt, `m` mass, `h`
//! smoothing length, `rho` density, `arho` its rate dρ/dt, `p` pressure, `ap` its rate
//! dp/dt, `cs` sound speed, `V` number density Σ_j W_ij (PySPH's; the volume is 1/V),
//! `vhat` advection (transport or XSPH) velocity, `vsmooth` the regularised models'
//! smoothing velocity v̂ − v, `acchat` the extra acceleration of the transport velocity,
//! `gradv` velocity gradient G_kl = ∂v_k/∂x_l, `gradrho` density gradient, `lmat` kernel-gradient correction matrix, `pavg` average neighbour pressure,
//! `shift` shifting displacement, `divv` velocity divergence, `vshift` shifting velocity δu, `nut` eddy viscosity ν_t,
//! `nudelta` turbulent density diffusivity ν_δ, `tau` sub-particle stress,
//! `wall_distance` distance to the nearest wall particle, `k` and `epsilon` the k-ε model's
//! turbulent kinetic energy and its dissipation rate, `k_production` its production, `lost_vorticity` the vorticity
//! tensor the correction restores, `viscous_acc` the laminar viscous acceleration it measures; on wall particles `vg` the ghost
//! velocity, `acc` the prescribed acceleration, `wsum` the fluid's kernel weight Σ_f W_wf;
//! scratch sums: `nnbr`, `rho_shepard`, `w_shepard`, SPH-α's `alpha_sum`, `alpha_weight`
//! and `alpha_change`, k-ε's `k_gain`, `k_loss_rate`, `epsilon_gain` and `epsilon_loss_rate`.
#![deny(missing_docs)]

pub mod basic;
pub mod delta;
pub mod edac;
pub mod gradient;
pub mod isph;
pub mod les;
pub mod rans;
pub mod regularised;
pub mod turbulence;
pub mod tvf;
pub mod vortex;
pub mod walls;

#[cfg(test)]
mod testing;

#[cfg(test)]
mod lanes_check;
