//! The plane channel at a friction Reynolds number: fluid between no-slip walls at y = 0 and
//! y = 2δ, periodic in x, driven by the uniform body force F = u_τ²/δ whose balance with the
//! wall shear fixes the friction velocity u_τ at the steady state. Units δ = 1, u_τ = 1, so
//! ν = 1/Re_τ, y⁺ = y Re_τ and u⁺ = u. Compared with the log law u⁺ = ln(y⁺)/κ + B
//! (κ = 0.41, B = 5.2) for 30 < y⁺ < 0.8 Re_τ and the viscous sublayer u⁺ = y⁺.
//!
//! It starts from Reichardt's (1951) profile, u⁺ = ln(1 + κy⁺)/κ + 7.8(1 − e^{−y⁺/11} −
//! (y⁺/11) e^{−y⁺/3}), with k and ε of the log layer's equilibrium, k = u_τ²/√C_μ and
//! ε = u_τ³/(κ y_w) at the distance y_w to the nearer wall (what a k-ε run relaxes from; a
//! run without a model ignores them), or from rest (`--start rest`), where the laminar flow
//! is Morris et al.'s start-up series, the test of the walls at low Re_τ. c0 = 10 U with U
//! the centre-line velocity expected (Reichardt's at y⁺ = Re_τ, or the laminar Re_τ/2), h = Δx,
//! the channel 12 particles long (the mean flow is one-dimensional).

use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::solver::WalledBox;
use sph_runtime::{Particles, Result, Vector};

use super::build::{PlaneChannel, fluid_set};
use super::exact::poiseuille_start_up;
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};
use equations::rans::KEpsilonConstants;

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 5] = [
    Parameter::new(
        "ny",
        "Particles across the channel (2δ)",
        "20",
        Rule::AtLeast { min: 4, what: "the channel needs at least 4 particles across" },
    ),
    Parameter::new("re_tau", "Friction Reynolds number u_τ δ / ν", "395", Rule::Positive),
    Parameter::new(
        "start",
        "Initial state: Reichardt's turbulent profile with equilibrium k and ε, or rest",
        "reichardt",
        Rule::OneOf(&["reichardt", "rest"]),
    ),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U, U the expected centre-line velocity)", Rule::Positive),
];

/// Von Kármán's constant of the log law the profile is compared with.
pub const KAPPA: f64 = 0.41;

/// The additive constant B of the log law the profile is compared with.
pub const B: f64 = 5.2;

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// Particles across the channel.
    pub ny: usize,
    /// Friction Reynolds number u_τ δ/ν.
    pub re_tau: f64,
    /// Whether it starts from rest (else from Reichardt's profile).
    pub from_rest: bool,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed, if not 10 U.
    pub c0: Option<f64>,
}

/// Reichardt's (1951) mean velocity u⁺(y⁺) of a turbulent wall layer, one formula from the
/// sublayer (u⁺ ≈ y⁺) to the log layer (u⁺ ≈ ln(y⁺)/κ + 5.2).
pub fn reichardt(y_plus: f64) -> f64 {
    (1.0 + KAPPA * y_plus).ln() / KAPPA + 7.8 * (1.0 - (-y_plus / 11.0).exp() - y_plus / 11.0 * (-y_plus / 3.0).exp())
}

/// The log law u⁺ = ln(y⁺)/κ + B.
pub fn log_law(y_plus: f64) -> f64 {
    y_plus.ln() / KAPPA + B
}

/// The mean velocity profile: per row of particles (both halves folded onto one), its mean
/// distance to the wall and its mean u.
struct Profile {
    y: Vec<f64>,
    u: Vec<f64>,
}

impl Channel {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(Channel {
            ny: values.integer("ny") as usize,
            re_tau: values.real("re_tau"),
            from_rest: values.text("start") == "rest",
            hdx: values.real("hdx"),
            c0: values.optional_real("c0"),
        })
    }

    /// Particle spacing, 2δ/ny.
    pub fn dx(&self) -> f64 {
        2.0 / self.ny as f64
    }

    fn h(&self) -> f64 {
        self.hdx * self.dx()
    }

    /// Kinematic viscosity ν = u_τ δ/Re_τ.
    pub fn nu(&self) -> f64 {
        1.0 / self.re_tau
    }

    /// The centre-line velocity the flow is expected to reach: Reichardt's at y⁺ = Re_τ, or
    /// from rest the laminar F δ²/(2ν) = Re_τ/2.
    pub fn velocity_scale(&self) -> f64 {
        if self.from_rest { 0.5 * self.re_tau } else { reichardt(self.re_tau) }
    }

    fn sound_speed(&self) -> f64 {
        self.c0.unwrap_or(10.0 * self.velocity_scale())
    }

    /// The lattice and the walls: 12 columns (the mean flow is one-dimensional), 2δ wide.
    fn channel(&self) -> PlaneChannel {
        PlaneChannel { along: 12, width: 2.0, dx: self.dx(), h: self.h() }
    }

    /// The laminar start-up u(y, t) from rest: Morris et al.'s series in a channel of width 2δ.
    pub fn laminar_velocity(&self, y: f64, t: f64) -> f64 {
        poiseuille_start_up(1.0, self.nu(), 2.0, y, t)
    }

    /// The rows of the fluid folded onto the lower half.
    fn profile(&self, system: &System<2>) -> Result<Profile> {
        let fluid = system.particles().get("fluid")?;
        let (x, v) = (fluid.vector("x")?, fluid.vector("v")?);
        let rows = self.ny.div_ceil(2);
        let (mut y, mut u, mut count) = (vec![0.0; rows], vec![0.0; rows], vec![0usize; rows]);
        for (x, v) in x.iter().zip(v) {
            let distance = x.y.min(2.0 - x.y).max(0.0);
            let row = ((distance / self.dx()) as usize).min(rows - 1);
            y[row] += distance;
            u[row] += v.x;
            count[row] += 1;
        }
        let kept: Vec<usize> = (0..rows).filter(|&r| count[r] > 0).collect();
        Ok(Profile {
            y: kept.iter().map(|&r| y[r] / count[r] as f64).collect(),
            u: kept.iter().map(|&r| u[r] / count[r] as f64).collect(),
        })
    }

    /// The rms of u⁺ minus the log law over the rows with 30 < y⁺ < 0.8 Re_τ; NaN with none.
    fn log_law_error(&self, profile: &Profile) -> f64 {
        let errors: Vec<f64> = profile
            .y
            .iter()
            .zip(&profile.u)
            .map(|(y, u)| (y * self.re_tau, u))
            .filter(|(y_plus, _)| *y_plus > 30.0 && *y_plus < 0.8 * self.re_tau)
            .map(|(y_plus, u)| u - log_law(y_plus))
            .collect();
        if errors.is_empty() {
            return f64::NAN;
        }
        (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt()
    }

    /// Centre-line velocity (the rows within Δx of y = δ), bulk velocity (the mean u, the
    /// particles having equal masses), the log-law error, and from rest the mean |u − u_exact|
    /// over the laminar centre-line velocity Re_τ/2.
    fn measure(&self, system: &System<2>, t: f64) -> Result<Vec<f64>> {
        let fluid = system.particles().get("fluid")?;
        let (x, v) = (fluid.vector("x")?, fluid.vector("v")?);
        let central: Vec<f64> =
            x.iter().zip(v).filter(|(x, _)| (x.y - 1.0).abs() < self.dx()).map(|(_, v)| v.x).collect();
        let centreline = central.iter().sum::<f64>() / central.len().max(1) as f64;
        let bulk = v.iter().map(|v| v.x).sum::<f64>() / v.len() as f64;
        let mut values = vec![centreline, bulk, self.log_law_error(&self.profile(system)?)];
        if self.from_rest {
            let error = x.iter().zip(v).map(|(x, v)| (v.x - self.laminar_velocity(x.y, t)).abs()).sum::<f64>();
            values.push(error / x.len() as f64 / (0.5 * self.re_tau));
        }
        Ok(values)
    }
}

impl Case<2> for Channel {
    fn name(&self) -> &str {
        "channel"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("ny", Value::Integer(self.ny as i64)),
            ("re_tau", Value::Real(self.re_tau)),
            ("start", Value::Text(if self.from_rest { "rest" } else { "reichardt" }.into())),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.sound_speed())),
        ])
    }

    fn fluid(&self) -> Fluid {
        let mut fluid = Fluid::new(1.0, self.sound_speed(), self.nu(), self.velocity_scale(), self.dx(), self.h());
        fluid.body_force = vec![1.0, 0.0];
        fluid.solids = vec!["wall".into()];
        fluid
    }

    fn domain(&self) -> Result<Domain<2>> {
        self.channel().domain()
    }

    fn walled_box(&self) -> Option<WalledBox<2>> {
        Some(self.channel().walled_box())
    }

    fn particles(&self) -> Result<Particles<2>> {
        let channel = self.channel();
        let x = channel.fluid_points();
        let n = x.len();
        let wall_distance: Vec<f64> = x.iter().map(|x| x.y.min(2.0 - x.y)).collect();
        let v = if self.from_rest {
            vec![Vector::zeros(); n]
        } else {
            wall_distance.iter().map(|y| Vector::<2>::new(reichardt(y * self.re_tau), 0.0)).collect()
        };
        let mut fluid = fluid_set(x, v, self.dx() * self.dx(), self.h(), vec![1.0; n], vec![0.0; n])?;
        if !self.from_rest {
            let c_mu = KEpsilonConstants::STANDARD.c_mu;
            fluid.set_scalar("k", vec![1.0 / c_mu.sqrt(); n])?;
            fluid.set_scalar("epsilon", wall_distance.iter().map(|y| 1.0 / (KAPPA * y)).collect())?;
        }
        channel.particles(fluid)
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.sound_speed() + self.velocity_scale())).min(0.125 * h * h / self.nu())
    }

    fn columns(&self) -> Vec<&'static str> {
        let mut columns = vec!["centreline_velocity", "bulk_velocity", "log_law_rms_error"];
        if self.from_rest {
            columns.push("laminar_l1_error");
        }
        columns
    }

    fn diagnostics(&self, system: &System<2>, t: f64) -> Result<Vec<f64>> {
        self.measure(system, t)
    }

    /// The last row's centre-line and bulk velocity and log-law error, the bulk velocity's
    /// relative change over the last fifth of the run (how steady it has become), from rest
    /// the laminar error, and `channel.png`.
    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let last = |name: &str| run.history.last(name).unwrap_or(f64::NAN);
        let (times, bulk) = (run.history.times(), run.history.column("bulk_velocity"));
        let earlier = times.iter().position(|&t| t >= 0.8 * run.t).map_or(f64::NAN, |k| bulk[k]);
        if let Some(dir) = run.dir {
            self.plot(&dir.join("channel.png"), run)?;
        }
        let mut report = vec![
            ("centreline_velocity".into(), last("centreline_velocity")),
            ("bulk_velocity".into(), last("bulk_velocity")),
            ("log_law_rms_error".into(), last("log_law_rms_error")),
            ("bulk_velocity_drift".into(), (last("bulk_velocity") - earlier) / last("bulk_velocity")),
        ];
        if self.from_rest {
            report.push(("laminar_l1_error".into(), last("laminar_l1_error")));
        }
        Ok(report)
    }
}

impl Channel {
    /// u⁺ against log₁₀ y⁺ with the log law and the sublayer (and from rest the laminar
    /// series); the centre-line and bulk velocities against time; k/u_τ² across the channel
    /// where a model has evolved it.
    fn plot(&self, path: &std::path::Path, run: &Finished<2>) -> std::result::Result<(), String> {
        let err = |e: sph_runtime::SphError| e.to_string();
        let profile = self.profile(run.system).map_err(err)?;
        let computed: Vec<(f64, f64)> =
            profile.y.iter().zip(&profile.u).map(|(y, u)| ((y * self.re_tau).log10(), *u)).collect();
        let curve = |from: f64, to: f64, f: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
            (0..=60).map(|k| from * (to / from).powf(k as f64 / 60.0)).map(|y| (y.log10(), f(y))).collect()
        };
        let top = self.re_tau.max(40.0);
        let mut series = vec![
            Series::new(format!("exact log law, κ = {KAPPA}, B = {B}"), curve(11.0, top, &log_law), Mark::Line),
            Series::new("exact sublayer u+ = y+", curve(1.0, 11.0_f64.min(top), &|y| y), Mark::Line),
        ];
        if self.from_rest {
            let laminar = |y_plus: f64| self.laminar_velocity(y_plus / self.re_tau, run.t);
            series.push(Series::new("exact laminar start-up", curve(1.0, self.re_tau, &laminar), Mark::Line));
        }
        series.push(Series::new(run.scheme, computed, Mark::Dots));
        let times = run.history.times();
        let history = |name: &str| times.iter().copied().zip(run.history.column(name)).collect::<Vec<_>>();
        let mut charts = vec![
            Chart {
                title: format!(
                    "channel, {}, ny = {}, Re_tau = {}: u+(y+) at t = {:.2}",
                    run.scheme, self.ny, self.re_tau, run.t
                ),
                x_label: "log10 y+".into(),
                y_label: "u+".into(),
                series,
            },
            Chart {
                title: "centre-line and bulk velocity".into(),
                x_label: "t u_tau / delta".into(),
                y_label: "u / u_tau".into(),
                series: vec![
                    Series::new("centre line", history("centreline_velocity"), Mark::Line),
                    Series::new("bulk", history("bulk_velocity"), Mark::Line),
                ],
            },
        ];
        let fluid = run.system.particles().get("fluid").map_err(err)?;
        let evolved = |k: &[f64]| k.iter().any(|&value| value != k[0]);
        if let (Ok(k), Ok(x)) = (fluid.scalar("k"), fluid.vector("x"))
            && evolved(k)
        {
            let equilibrium = 1.0 / KEpsilonConstants::STANDARD.c_mu.sqrt();
            charts.push(Chart {
                title: "turbulent kinetic energy".into(),
                x_label: "y / delta".into(),
                y_label: "k / u_tau^2".into(),
                series: vec![
                    Series::new(
                        "exact log layer 1/sqrt(C_mu)",
                        vec![(0.0, equilibrium), (2.0, equilibrium)],
                        Mark::Line,
                    ),
                    Series::new(run.scheme, x.iter().zip(k).map(|(x, k)| (x.y, *k)).collect(), Mark::Dots),
                ],
            });
        }
        plot::charts(path, &charts)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case(from_rest: bool) -> Channel {
        Channel { ny: 20, re_tau: 395.0, from_rest, hdx: 1.0, c0: None }
    }

    #[test]
    fn reichardt_joins_the_sublayer_to_the_log_law() {
        // u⁺ → y⁺ at the wall; far from it ln(κy⁺)/κ + 7.8, the log law with B = 5.63, 0.43
        // above the B = 5.2 of the comparison.
        assert!((reichardt(0.5) / 0.5 - 1.0).abs() < 0.05, "{}", reichardt(0.5));
        for y_plus in [100.0, 300.0, 1000.0] {
            let asymptote = (KAPPA * y_plus).ln() / KAPPA + 7.8;
            assert!((reichardt(y_plus) - asymptote).abs() < 0.07, "{y_plus}: {}", reichardt(y_plus));
            assert!((reichardt(y_plus) - log_law(y_plus) - 0.43).abs() < 0.06, "{y_plus}: {}", reichardt(y_plus));
        }
    }

    #[test]
    fn the_laminar_series_starts_at_rest_and_ends_on_the_parabola() {
        let channel = Channel { re_tau: 10.0, ..case(true) };
        for y in [0.1, 0.7, 1.0, 1.6] {
            assert!(channel.laminar_velocity(y, 0.0).abs() < 1e-5);
            let steady = 0.5 * channel.re_tau * y * (2.0 - y);
            assert!((channel.laminar_velocity(y, 1e3) - steady).abs() < 1e-9 * steady);
        }
    }

    #[test]
    fn the_profile_on_the_log_law_has_no_error() {
        let channel = case(false);
        let y: Vec<f64> = (0..10).map(|r| (r as f64 + 0.5) * channel.dx()).collect();
        let u = y.iter().map(|y| log_law(y * channel.re_tau)).collect();
        assert!(channel.log_law_error(&Profile { y: y.clone(), u }) < 1e-12);
        let shifted = y.iter().map(|y| log_law(y * channel.re_tau) + 0.5).collect();
        assert!((channel.log_law_error(&Profile { y, u: shifted }) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn the_walls_fill_the_support_and_the_start_is_the_equilibrium() {
        let channel = case(false);
        let particles = channel.particles().unwrap();
        let (fluid, wall) = (particles.get("fluid").unwrap(), particles.get("wall").unwrap());
        assert_eq!(fluid.len(), 12 * 20);
        assert_eq!(wall.len(), 2 * 3 * 12);
        let k = fluid.scalar("k").unwrap();
        assert!(k.iter().all(|&k| (k - 1.0 / 0.09f64.sqrt()).abs() < 1e-12));
        assert!(case(true).particles().unwrap().get("fluid").unwrap().scalar("k").is_err());
    }
}
