//! A scheme: the ordered stages that compute the rates, the integrator that uses them and the
//! time-step rule.

use crate::dsl::{Side, Stage, System};
use crate::error::{Result, SphError};
use crate::integrator::Integrator;
use crate::particles::{Particles, PropertyKind, names};

use super::time_step::TimeStep;

/// Stages, integrator and time-step rule; built by the `schemes` crate.
pub struct Scheme<const D: usize> {
    /// The scheme's name (`edac`, `wcsph`, ...).
    pub name: String,
    /// The stages that compute the rates, in order.
    pub stages: Vec<Box<dyn Stage<D>>>,
    /// The integrator.
    pub integrator: Integrator,
    /// The time-step rule.
    pub time_step: TimeStep,
    /// Stages run once after every step (particle shifting, say), after the integrator.
    pub post_step: Vec<Box<dyn Stage<D>>>,
    /// Scalar states a model integrates and a case need not know of (k and ε, say), with the
    /// value each starts from where the set lacks it.
    pub initial: Vec<InitialValue>,
}

/// A scalar property of a set and the value it starts from when the set lacks it.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialValue {
    /// The particle set.
    pub set: String,
    /// The property.
    pub property: String,
    /// Its value on every particle.
    pub value: f64,
}

impl<const D: usize> Scheme<D> {
    /// A scheme.
    pub fn new(name: &str, stages: Vec<Box<dyn Stage<D>>>, integrator: Integrator, time_step: TimeStep) -> Self {
        Scheme { name: name.into(), stages, integrator, time_step, post_step: Vec::new(), initial: Vec::new() }
    }

    /// Adds to the sets, as zeros, every property the scheme writes there and they lack:
    /// what an equation writes at the destinations of its stage, and the transport
    /// velocities the integrator builds; and, at their [`InitialValue`]s, the states a model
    /// integrates. A case then sets only the physical properties (x, v, m, h, rho, p, ...),
    /// and a model's own properties come with it. What is only read must be there already:
    /// [`Scheme::check`] names what is missing.
    pub fn add_properties(&self, particles: &mut Particles<D>) -> Result<()> {
        for initial in &self.initial {
            let set = particles.get_mut(&initial.set)?;
            if !set.has(&initial.property) {
                set.set_scalar(&initial.property, vec![initial.value; set.len()])?;
            }
        }
        for stage in self.stages.iter().chain(&self.post_step) {
            let set = particles.get_mut(stage.destination())?;
            for equation in stage.describe() {
                for access in equation.access.iter().filter(|a| a.write && a.side == Side::Dst) {
                    set.add_property(access.property, access.kind)?;
                }
            }
        }
        for variable in self.integrator.variables().iter().filter(|v| v.base.is_some()) {
            let set = particles.get_mut(&variable.set)?;
            let kind = set.kind_of(&variable.rate).unwrap_or(PropertyKind::Vector);
            set.add_property(&variable.state, kind)?;
        }
        Ok(())
    }

    /// Checks every stage against the particle sets, and, when the system keeps neighbour
    /// lists with a skin, that nothing changes the smoothing lengths (the lists would miss
    /// pairs when h grows).
    pub fn check(&self, system: &mut System<D>) -> Result<()> {
        self.stages.iter().chain(&self.post_step).try_for_each(|s| s.check(system))?;
        if system.neighbour_skin() > 0.0 {
            self.check_constant_h()?;
        }
        Ok(())
    }

    /// Fails when a stage or the integrator writes the smoothing length.
    fn check_constant_h(&self) -> Result<()> {
        let h = names::SMOOTHING_LENGTH;
        let fail = |who: String| SphError::BadSetting {
            what: format!("scheme `{}` with a neighbour skin", self.name),
            reason: format!(
                "{who} changes the smoothing length `{h}`, and neighbour lists kept over several \
                 steps need it constant: run without a skin (skin 0)"
            ),
        };
        for stage in self.stages.iter().chain(&self.post_step) {
            for equation in stage.describe() {
                if equation.access.iter().any(|a| a.write && a.side == Side::Dst && a.property == h) {
                    return Err(fail(format!("`{}` of group `{}`", equation.name, stage.name())));
                }
            }
        }
        if let Some(v) = self.integrator.variables().iter().find(|v| v.state == h) {
            return Err(fail(format!("the integrator (variable `{}` of set `{}`)", v.state, v.set)));
        }
        Ok(())
    }

    /// Runs every stage once: the rates at time `t`.
    pub fn evaluate(&mut self, system: &mut System<D>, t: f64) -> Result<()> {
        for stage in &mut self.stages {
            stage.run(system, t, 0.0)?;
        }
        Ok(())
    }
}
