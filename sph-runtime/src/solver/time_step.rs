//! The time-step rule: fixed, or the smallest of the CFL, viscous and force limits.

use crate::dsl::System;
use crate::error::{Result, SphError};
use crate::particles::{Tag, names};

/// The acceleration the force limit reads.
const FORCE_RATE: &str = "acc";

/// How the time step is chosen.
#[derive(Debug, Clone, PartialEq)]
pub enum TimeStep {
    /// The same step every time.
    Fixed(f64),
    /// The smallest of the limits that are set, over every particle of the listed sets:
    /// CFL `cfl · h / (c0 + |v|)`, viscous `viscous · h² / ν`, force `force · √(h / |acc|)`
    /// (Morris et al. 1997; Monaghan 1992; PySPH's factors 0.25, 0.125, 0.25).
    Adaptive {
        /// The sets whose particles limit the step.
        sets: Vec<String>,
        /// The reference sound speed c0.
        c0: f64,
        /// The kinematic viscosity ν (0: no viscous limit).
        nu: f64,
        /// CFL factor.
        cfl: f64,
        /// Viscous factor.
        viscous: f64,
        /// Force factor (0: no force limit).
        force: f64,
    },
}

impl TimeStep {
    /// The (set, property) pairs the rule reads: h and v of its sets, and `acc` with a force
    /// limit.
    pub fn reads(&self) -> Vec<(&str, &str)> {
        let TimeStep::Adaptive { sets, force, .. } = self else { return Vec::new() };
        let mut reads = Vec::new();
        for set in sets {
            reads.extend([(set.as_str(), names::SMOOTHING_LENGTH), (set.as_str(), names::VELOCITY)]);
            if *force > 0.0 {
                reads.push((set.as_str(), FORCE_RATE));
            }
        }
        reads
    }

    /// The step for the system as it is now, over the particles of this run (not the halo
    /// copies of a distributed run's other ranks: their rates are not computed here).
    pub fn dt<const D: usize>(&self, system: &System<D>) -> Result<f64> {
        let (sets, c0, nu, cfl, viscous, force) = match self {
            TimeStep::Fixed(dt) => return positive(*dt),
            TimeStep::Adaptive { sets, c0, nu, cfl, viscous, force } => (sets, *c0, *nu, *cfl, *viscous, *force),
        };
        let mut dt = f64::INFINITY;
        for name in sets {
            let set = system.particles().get(name)?;
            let h = set.scalar(names::SMOOTHING_LENGTH)?;
            let v = set.vector(names::VELOCITY)?;
            let own = set.tags().iter().map(|&tag| tag != Tag::Remote);
            for ((h, v), _) in h.iter().zip(v).zip(own.clone()).filter(|(_, own)| *own) {
                dt = dt.min(cfl * h / (c0 + v.norm()));
                if nu > 0.0 {
                    dt = dt.min(viscous * h * h / nu);
                }
            }
            if force > 0.0 {
                let acc = set.vector(FORCE_RATE)?;
                for ((h, a), _) in h.iter().zip(acc).zip(own).filter(|(_, own)| *own) {
                    let a = a.norm();
                    if a > 0.0 {
                        dt = dt.min(force * (h / a).sqrt());
                    }
                }
            }
        }
        positive(dt)
    }
}

fn positive(dt: f64) -> Result<f64> {
    if dt.is_finite() && dt > 0.0 {
        Ok(dt)
    } else {
        Err(SphError::BadSetting { what: "time step".into(), reason: format!("{dt} is not a positive finite step") })
    }
}
