//! Orders of convergence on the harmonic oscillator x'' = −x, x(0) = 1, v(0) = 0.

use super::*;
use crate::dsl::Group;
use crate::nnps::Domain;
use crate::particles::{ParticleSet, Particles, PropertyKind};
use crate::{Vector, equation};

struct Spring;

#[equation]
impl Spring {
    fn post_loop(&self, d_x: Vector<D>, d_acc: &mut Vector<D>) {
        *d_acc = -d_x;
    }
}

#[derive(Clone, Copy)]
struct NoKernel;

impl<const D: usize> crate::Kernel<D> for NoKernel {
    const NAME: &'static str = "none";
    fn radius_scale(&self) -> f64 {
        1.0
    }
    fn value(&self, _: f64, _: f64) -> f64 {
        0.0
    }
    fn dwdr(&self, _: f64, _: f64) -> f64 {
        0.0
    }
}

/// The drift e = `rate` · x: with it as the extra rate of x, the positions move at v + e.
struct Drift {
    rate: f64,
}

#[equation]
impl Drift {
    fn post_loop(&self, d_x: Vector<D>, d_drift: &mut Vector<D>) {
        *d_drift = d_x * self.rate;
    }
}

/// x(1) of x' = v (+ e), v' = −x, x(0) = 1, v(0) = 0 in `steps` steps, with the drift
/// e = `drift` · x as x's extra rate when `drift` is given.
fn oscillator(kind: IntegratorKind, steps: usize, drift: Option<f64>) -> f64 {
    let mut set = ParticleSet::<1>::new("mass", 1);
    set.set_vector("x", vec![Vector::<1>::new(1.0)]).unwrap();
    set.set_scalar("h", vec![0.1]).unwrap();
    for name in ["v", "acc", "drift"] {
        set.add_property(name, PropertyKind::Vector).unwrap();
    }
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    let domain = Domain::new(Vector::repeat(-10.0), Vector::repeat(10.0), [false]).unwrap();
    let mut system = System::new(particles, domain, 1.0).unwrap();
    let mut positions = Integrated::new("mass", "x", "v");
    let mut stage = match drift {
        Some(rate) => {
            positions = positions.with_extra_rate("drift");
            Group::new("spring", "mass", &[], NoKernel, (Spring, Drift { rate })).boxed()
        }
        None => Group::new("spring", "mass", &[], NoKernel, (Spring,)).boxed(),
    };
    let mut evaluate = |s: &mut System<1>, t: f64| stage.run(s, t, 0.0);
    let integrator = Integrator::new(kind, vec![positions, Integrated::new("mass", "v", "acc")]);
    if integrator.needs_initial_rates() {
        evaluate(&mut system, 0.0).unwrap();
    }
    let dt = 1.0 / steps as f64;
    for n in 0..steps {
        integrator.step(&mut system, n as f64 * dt, dt, &mut evaluate).unwrap();
    }
    system.particles().get("mass").unwrap().vector("x").unwrap()[0][0]
}

/// |x(T) − cos T| after integrating to T = 1 with `steps` steps.
fn error(kind: IntegratorKind, steps: usize) -> f64 {
    (oscillator(kind, steps, None) - 1f64.cos()).abs()
}

fn order(kind: IntegratorKind) -> f64 {
    (error(kind, 40) / error(kind, 80)).log2()
}

#[test]
fn euler_is_first_order() {
    assert!((order(IntegratorKind::Euler) - 1.0).abs() < 0.1, "{}", order(IntegratorKind::Euler));
}

#[test]
fn pec_epec_rk2_and_verlet_are_second_order() {
    for kind in [IntegratorKind::Pec, IntegratorKind::Epec, IntegratorKind::Rk2, IntegratorKind::Verlet] {
        let p = order(kind);
        assert!((p - 2.0).abs() < 0.15, "{kind}: order {p}");
    }
}

#[test]
fn rk4_is_fourth_order() {
    let p = order(IntegratorKind::Rk4);
    assert!((p - 4.0).abs() < 0.2, "order {p}");
}

#[test]
fn names_round_trip_and_unknown_names_list_the_choices() {
    for kind in IntegratorKind::ALL {
        assert_eq!(kind.name().parse::<IntegratorKind>().unwrap(), kind);
    }
    assert_eq!(
        "leapfrog".parse::<IntegratorKind>().unwrap_err(),
        "unknown integrator `leapfrog`: the integrators are euler, pec, epec, rk2, rk4, verlet"
    );
}

#[test]
fn an_extra_rate_keeps_each_integrators_order_and_a_zero_one_changes_nothing() {
    // x' = v − x/2, v' = −x against RK4 at 4000 steps. Verlet's drift reuses the extra rate
    // of the last evaluation, so it is first order in it (said at `Integrated::extra_rate`).
    let exact = oscillator(IntegratorKind::Rk4, 4000, Some(-0.5));
    for (kind, expected) in [
        (IntegratorKind::Euler, 1.0),
        (IntegratorKind::Pec, 2.0),
        (IntegratorKind::Epec, 2.0),
        (IntegratorKind::Rk2, 2.0),
        (IntegratorKind::Rk4, 4.0),
        (IntegratorKind::Verlet, 1.0),
    ] {
        let error = |steps| (oscillator(kind, steps, Some(-0.5)) - exact).abs();
        let order = (error(40) / error(80)).log2();
        assert!((order - expected).abs() < 0.2, "{kind}: order {order}, expected {expected}");
        let (zero, plain) = (oscillator(kind, 40, Some(0.0)), oscillator(kind, 40, None));
        assert_eq!(zero.to_bits(), plain.to_bits(), "{kind}: a zero extra rate changed x");
    }
}
