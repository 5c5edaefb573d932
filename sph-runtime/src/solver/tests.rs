//! The solver's own checks, on a few particles.

use super::*;
use crate::dsl::EquationInfo;
use crate::integrator::{Integrated, Integrator, IntegratorKind};
use crate::nnps::Domain;
use crate::particles::{ParticleSet, Particles, PropertyKind};
use crate::{SphError, Vector};

/// A stage that lists every set's neighbours (so that it bins the positions) and, at any
/// time after the start, writes a NaN into the acceleration of particle 2: the integrator
/// carries it into the positions, which the next evaluation cannot bin.
struct Poison;

impl Stage<2> for Poison {
    fn name(&self) -> &str {
        "poison"
    }
    fn destination(&self) -> &str {
        "fluid"
    }
    fn sources(&self) -> &[String] {
        &[]
    }
    fn describe(&self) -> Vec<EquationInfo> {
        Vec::new()
    }
    fn check(&self, _: &mut System<2>) -> Result<()> {
        Ok(())
    }
    fn run(&mut self, system: &mut System<2>, t: f64, _: f64) -> Result<()> {
        system.ensure_neighbours(0, &[0])?;
        if t > 0.0 {
            system.particles_mut().get_mut("fluid")?.vector_mut("acc")?[2] = Vector::repeat(f64::NAN);
        }
        Ok(())
    }
}

#[test]
fn a_nan_position_made_inside_a_step_names_the_step_the_time_and_the_property() {
    let mut set = ParticleSet::<2>::new("fluid", 4);
    set.set_vector("x", (0..4).map(|i| Vector::<2>::new(0.1 + 0.2 * i as f64, 0.5)).collect()).unwrap();
    set.set_scalar("h", vec![0.2; 4]).unwrap();
    set.add_property("v", PropertyKind::Vector).unwrap();
    set.add_property("acc", PropertyKind::Vector).unwrap();
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    let domain = Domain::periodic(Vector::zeros(), Vector::repeat(1.0)).unwrap();
    let system = System::new(particles, domain, 2.0).unwrap();
    // RK4: the NaN acceleration of the second evaluation reaches the positions of the fourth.
    let integrator = Integrator::new(
        IntegratorKind::Rk4,
        vec![Integrated::new("fluid", "x", "v"), Integrated::new("fluid", "v", "acc")],
    );
    let scheme = Scheme::new("poisoned", vec![Box::new(Poison)], integrator, TimeStep::Fixed(0.01));
    let mut solver = Solver::new(system, scheme).unwrap();
    let err = solver.step(1.0).unwrap_err();
    let SphError::NonFinite { step, t, ref set, particle, value, .. } = err else {
        panic!("not a non-finite value: {err}")
    };
    assert_eq!((step, set.as_str(), particle), (1, "fluid", 2), "{err}");
    assert!((t - 0.01).abs() < 1e-12 && value.is_nan(), "{err}");
    assert!(err.to_string().starts_with("step 1, t = 0.01: property `"), "{err}");
}
