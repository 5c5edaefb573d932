//! Time integrators: Euler, PEC and EPEC (as PySPH's), RK2 (Heun), RK4 and velocity Verlet,
//! over any list of (state, rate) properties of any particle sets.
//!
//! The saved states and stage rates are properties of the sets themselves (`x0`, `v0`,
//! `rho0`, `acc_k1`, ...), so they move with the particles when the neighbour search reorders
//! them, and a snapshot holds everything a restart needs.

mod kind;
mod update;

use crate::dsl::System;
use crate::error::Result;

pub use kind::IntegratorKind;
pub use update::{Combination, axpy, combine, combine_all, copy};

/// One integrated variable: property `state` of set `set` advanced with `rate`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Integrated {
    /// The particle set.
    pub set: String,
    /// The state property (`x`, `v`, `rho`, ...).
    pub state: String,
    /// Its rate (`v`, `acc`, `arho`, ...).
    pub rate: String,
    /// For a transport velocity: the property it is built on at each stage, state = base +
    /// h · rate with the stage's step h (Adami et al. 2013: v̂ = v + h · dv̂/dt); `None` for
    /// an ordinary state advanced from its saved value.
    pub base: Option<String>,
    /// A second rate added to `rate` (positions moved at v plus a model's velocity, SPH-ε's
    /// smoothing velocity say); each step adds h · extra after h · rate, so a zero extra rate
    /// leaves the state bit for bit as without it. Every integrator keeps its order with it
    /// but Verlet, whose drift takes the extra rate of the last evaluation (first order in
    /// it). `None` for none.
    pub extra_rate: Option<String>,
}

impl Integrated {
    /// `state` of `set` advanced with `rate`.
    pub fn new(set: &str, state: &str, rate: &str) -> Self {
        Integrated { set: set.into(), state: state.into(), rate: rate.into(), base: None, extra_rate: None }
    }

    /// A transport velocity `state` = `base` + h · `rate` at every stage; it must come after
    /// `base` and before the positions that move with it in the integrator's list.
    pub fn transport(set: &str, state: &str, base: &str, rate: &str) -> Self {
        Integrated {
            set: set.into(),
            state: state.into(),
            rate: rate.into(),
            base: Some(base.into()),
            extra_rate: None,
        }
    }

    /// The variable with `extra` added to its rate.
    pub fn with_extra_rate(mut self, extra: &str) -> Self {
        self.extra_rate = Some(extra.into());
        self
    }

    /// state = (saved or base) + h · rate.
    fn advance<const D: usize>(&self, set: &mut crate::ParticleSet<D>, h: f64) -> Result<()> {
        let from = self.base.clone().unwrap_or_else(|| self.saved());
        self.step_from(set, &from, h)
    }

    /// state = `from` + h · rate (+ h · extra rate).
    fn step_from<const D: usize>(&self, set: &mut crate::ParticleSet<D>, from: &str, h: f64) -> Result<()> {
        let terms = self.terms(h);
        let terms: Vec<(f64, &str)> = terms.iter().map(|(c, b)| (*c, b.as_str())).collect();
        combine(set, &self.state, from, &terms)
    }

    /// (h, rate) and, with an extra rate, (h, extra).
    fn terms(&self, h: f64) -> Vec<(f64, String)> {
        std::iter::once(&self.rate).chain(&self.extra_rate).map(|r| (h, r.clone())).collect()
    }

    fn saved(&self) -> String {
        format!("{}0", self.state)
    }

    fn stage_rate(&self, k: usize) -> String {
        format!("{}_k{k}", self.rate)
    }
}

/// What an integrator calls to evaluate the rates at the current state, at time `t`.
pub type Evaluate<'a, const D: usize> = dyn FnMut(&mut System<D>, f64) -> Result<()> + 'a;

/// A time integrator over a list of variables.
#[derive(Debug, Clone)]
pub struct Integrator {
    kind: IntegratorKind,
    variables: Vec<Integrated>,
}

impl Integrator {
    /// An integrator of `kind` over `variables`.
    pub fn new(kind: IntegratorKind, variables: Vec<Integrated>) -> Self {
        Integrator { kind, variables }
    }

    /// The kind.
    pub fn kind(&self) -> IntegratorKind {
        self.kind
    }

    /// The variables.
    pub fn variables(&self) -> &[Integrated] {
        &self.variables
    }

    /// True when a step uses the rates left by the previous step (PEC, velocity Verlet), so
    /// the solver evaluates once before the first step.
    pub fn needs_initial_rates(&self) -> bool {
        matches!(self.kind, IntegratorKind::Pec | IntegratorKind::Verlet)
    }

    /// Advances the system from `t` to `t + dt`; `evaluate` computes the rates at the
    /// current state. Positions moved by a stage are wrapped and rebinned before the next
    /// evaluation.
    pub fn step<const D: usize>(
        &self,
        system: &mut System<D>,
        t: f64,
        dt: f64,
        evaluate: &mut Evaluate<'_, D>,
    ) -> Result<()> {
        match self.kind {
            IntegratorKind::Euler => {
                evaluate(system, t)?;
                self.save(system)?;
                self.advance(system, dt)
            }
            IntegratorKind::Pec => {
                self.save(system)?;
                self.advance(system, 0.5 * dt)?;
                evaluate(system, t + 0.5 * dt)?;
                self.advance(system, dt)
            }
            IntegratorKind::Epec => {
                self.save(system)?;
                evaluate(system, t)?;
                self.advance(system, 0.5 * dt)?;
                evaluate(system, t + 0.5 * dt)?;
                self.advance(system, dt)
            }
            IntegratorKind::Rk2 => {
                self.save(system)?;
                evaluate(system, t)?;
                self.keep_rates(system, 1)?;
                self.advance(system, dt)?;
                evaluate(system, t + dt)?;
                self.each(system, |set, v| {
                    if v.base.is_some() {
                        return v.advance(set, dt);
                    }
                    let mut terms = vec![(0.5 * dt, v.stage_rate(1))];
                    terms.extend(v.terms(0.5 * dt));
                    let terms: Vec<(f64, &str)> = terms.iter().map(|(c, b)| (*c, b.as_str())).collect();
                    combine(set, &v.state, &v.saved(), &terms)
                })?;
                system.update_neighbours()
            }
            IntegratorKind::Rk4 => {
                self.save(system)?;
                evaluate(system, t)?;
                self.keep_rates(system, 1)?;
                self.advance(system, 0.5 * dt)?;
                evaluate(system, t + 0.5 * dt)?;
                self.keep_rates(system, 2)?;
                self.advance(system, 0.5 * dt)?;
                evaluate(system, t + 0.5 * dt)?;
                self.keep_rates(system, 3)?;
                self.advance(system, dt)?;
                evaluate(system, t + dt)?;
                let sixth = dt / 6.0;
                self.each(system, |set, v| {
                    if v.base.is_some() {
                        return v.advance(set, dt);
                    }
                    let mut terms =
                        vec![(sixth, v.stage_rate(1)), (2.0 * sixth, v.stage_rate(2)), (2.0 * sixth, v.stage_rate(3))];
                    terms.extend(v.terms(sixth));
                    let terms: Vec<(f64, &str)> = terms.iter().map(|(c, b)| (*c, b.as_str())).collect();
                    combine(set, &v.state, &v.saved(), &terms)
                })?;
                system.update_neighbours()
            }
            IntegratorKind::Verlet => {
                // Kick-drift-kick: the variables whose rate is itself integrated (x with rate
                // v) drift; the others (v with acc, ρ with dρ/dt) are kicked, and a transport
                // velocity is rebuilt from its base after each kick.
                let drifts = |v: &Integrated| {
                    v.base.is_none() && self.variables.iter().any(|o| o.set == v.set && o.state == v.rate)
                };
                let kick = |set: &mut crate::ParticleSet<D>, v: &Integrated| match &v.base {
                    Some(_) => v.advance(set, 0.5 * dt),
                    None if drifts(v) => Ok(()),
                    None => v.step_from(set, &v.state, 0.5 * dt),
                };
                self.each(system, kick)?;
                self.each(system, |set, v| if drifts(v) { v.step_from(set, &v.state, dt) } else { Ok(()) })?;
                system.update_neighbours()?;
                evaluate(system, t + dt)?;
                self.each(system, kick)
            }
        }
    }

    fn each<const D: usize>(
        &self,
        system: &mut System<D>,
        mut f: impl FnMut(&mut crate::ParticleSet<D>, &Integrated) -> Result<()>,
    ) -> Result<()> {
        for v in &self.variables {
            f(system.particles_mut().get_mut(&v.set)?, v)?;
        }
        Ok(())
    }

    /// Applies the combination `f` gives each variable, one pass per set over its particles
    /// with the variables in order ([`combine_all`]).
    fn apply<const D: usize>(
        &self,
        system: &mut System<D>,
        f: impl Fn(&Integrated) -> Option<Combination>,
    ) -> Result<()> {
        let mut sets: Vec<(&str, Vec<Combination>)> = Vec::new();
        for v in &self.variables {
            let Some(c) = f(v) else { continue };
            match sets.iter_mut().find(|(set, _)| *set == v.set) {
                Some((_, combinations)) => combinations.push(c),
                None => sets.push((&v.set, vec![c])),
            }
        }
        for (set, combinations) in sets {
            combine_all(system.particles_mut().get_mut(set)?, &combinations)?;
        }
        Ok(())
    }

    /// state0 = state, for every variable but transport velocities.
    fn save<const D: usize>(&self, system: &mut System<D>) -> Result<()> {
        self.apply(system, |v| {
            v.base.is_none().then(|| Combination { out: v.saved(), a: v.state.clone(), terms: vec![] })
        })
    }

    /// rate_k = rate (+ extra rate), for every variable.
    fn keep_rates<const D: usize>(&self, system: &mut System<D>, k: usize) -> Result<()> {
        self.apply(system, |v| {
            let terms = v.extra_rate.iter().map(|extra| (1.0, extra.clone())).collect();
            Some(Combination { out: v.stage_rate(k), a: v.rate.clone(), terms })
        })
    }

    /// state = state0 + h · rate for every variable (in order; a transport velocity from its
    /// base), then rebin.
    fn advance<const D: usize>(&self, system: &mut System<D>, h: f64) -> Result<()> {
        self.apply(system, |v| {
            let a = v.base.clone().unwrap_or_else(|| v.saved());
            Some(Combination { out: v.state.clone(), a, terms: v.terms(h) })
        })?;
        system.update_neighbours()
    }
}

#[cfg(test)]
mod tests;
