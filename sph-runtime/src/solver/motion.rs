//! Bodies that move as prescribed: each particle of a body set gets its position, velocity and
//! acceleration from functions of time, before every evaluation of the rates and after every
//! step. The walls' pressure condition then sees the body's acceleration (Adami, Hu & Adams
//! 2012), its ghost velocity the body's velocity.

use crate::dsl::{EquationInfo, Stage, System};
use crate::error::Result;
use crate::particles::{PropertyKind, names};
use crate::types::Vector;

/// The property that holds each body particle's position at t = 0, which its motion maps to
/// the position at t: a property, so that it moves with the particle when the neighbour
/// search reorders the set, and a restart has it.
pub const REFERENCE_POSITION: &str = "x_ref";

/// The kinematics of a body.
pub trait Motion<const D: usize>: Send + Sync {
    /// The position, velocity and acceleration at time `t` of the body point that is at `x0`
    /// at t = 0.
    fn state(&self, x0: &Vector<D>, t: f64) -> [Vector<D>; 3];
}

/// A start that ramps the speed of a motion smoothly from rest: the motion runs on the time
/// τ(t) = ∫₀ᵗ s, with s = (1 − cos(π t/T))/2 rising from 0 to 1 over T (zero slope at both
/// ends) and 1 after. Returns (τ, τ̇, τ̈); T = 0 is no ramp.
pub fn smooth_start(t: f64, ramp: f64) -> (f64, f64, f64) {
    if t >= ramp {
        return (t - 0.5 * ramp, 1.0, 0.0);
    }
    let t = t.max(0.0);
    let w = std::f64::consts::PI / ramp;
    (0.5 * t - 0.5 * (w * t).sin() / w, 0.5 * (1.0 - (w * t).cos()), 0.5 * w * (w * t).sin())
}

/// A rigid motion: the centre moves by d(τ) from `centre`, the body turns by θ(τ) about it in
/// the (x, y) plane, on the smoothly started time τ(t) of [`smooth_start`]. `path` gives d, d′
/// and d″ (derivatives in τ), `angle` θ, θ′ and θ″. A body point r0 = x0 − c from the centre is
/// at x = c + d + R(θ) r0, with
///
/// v = ḋ + ω × r, a = d̈ + α × r − ω² r, r = R(θ) r0, ω = θ̇, α = θ̈,
///
/// ḋ = d′ τ̇, d̈ = d″ τ̇² + d′ τ̈ and the same for θ (in 1D the angle is ignored).
pub struct RigidMotion<const D: usize> {
    /// The centre at t = 0, about which the body turns.
    pub centre: Vector<D>,
    /// The centre's displacement d(τ) and its first two derivatives in τ.
    #[allow(clippy::type_complexity)]
    pub path: Box<dyn Fn(f64) -> [Vector<D>; 3] + Send + Sync>,
    /// The angle θ(τ) and its first two derivatives in τ.
    #[allow(clippy::type_complexity)]
    pub angle: Box<dyn Fn(f64) -> [f64; 3] + Send + Sync>,
    /// The ramp T of the start.
    pub ramp: f64,
}

impl<const D: usize> RigidMotion<D> {
    /// A translation along `path`, without turning.
    pub fn translation(
        centre: Vector<D>,
        ramp: f64,
        path: impl Fn(f64) -> [Vector<D>; 3] + Send + Sync + 'static,
    ) -> Self {
        RigidMotion { centre, path: Box::new(path), angle: Box::new(|_| [0.0; 3]), ramp }
    }
}

/// `r` turned by +90° in the (x, y) plane: ẑ × r.
fn perpendicular<const D: usize>(r: &Vector<D>) -> Vector<D> {
    let mut p = Vector::<D>::zeros();
    if D >= 2 {
        p[0] = -r[1];
        p[1] = r[0];
    }
    p
}

impl<const D: usize> Motion<D> for RigidMotion<D> {
    fn state(&self, x0: &Vector<D>, t: f64) -> [Vector<D>; 3] {
        let (tau, rate, acceleration) = smooth_start(t, self.ramp);
        let [d, d1, d2] = (self.path)(tau);
        let [theta, theta1, theta2] = (self.angle)(tau);
        let (omega, alpha) = (theta1 * rate, theta2 * rate * rate + theta1 * acceleration);
        let mut r = x0 - self.centre;
        if D >= 2 {
            let (c, s) = (theta.cos(), theta.sin());
            let (x, y) = (r[0], r[1]);
            r[0] = c * x - s * y;
            r[1] = s * x + c * y;
        }
        let turned = perpendicular(&r);
        let x = self.centre + d + r;
        let v = d1 * rate + turned * omega;
        let a = d2 * (rate * rate) + d1 * acceleration + turned * alpha - r * (omega * omega);
        [x, v, a]
    }
}

/// The stage that moves the particles of a body set as prescribed: x, v and `acc` of every
/// particle from its motion and its [`REFERENCE_POSITION`] (the position when the stage is
/// first checked, at t = 0 of a new run; a restart reads it from the snapshot).
pub struct PrescribedMotion<const D: usize> {
    name: String,
    set: String,
    motion: Box<dyn Motion<D>>,
}

impl<const D: usize> PrescribedMotion<D> {
    /// The motion `motion` of set `set`.
    pub fn new(set: &str, motion: Box<dyn Motion<D>>) -> Self {
        PrescribedMotion { name: format!("{set} motion"), set: set.into(), motion }
    }
}

impl<const D: usize> Stage<D> for PrescribedMotion<D> {
    fn name(&self) -> &str {
        &self.name
    }

    fn destination(&self) -> &str {
        &self.set
    }

    fn sources(&self) -> &[String] {
        &[]
    }

    fn describe(&self) -> Vec<EquationInfo> {
        Vec::new()
    }

    fn check(&self, system: &mut System<D>) -> Result<()> {
        let set = system.particles_mut().get_mut(&self.set)?;
        if !set.has(REFERENCE_POSITION) {
            let x = set.vector(names::POSITION)?.to_vec();
            set.add_property(REFERENCE_POSITION, PropertyKind::Vector)?;
            set.vector_mut(REFERENCE_POSITION)?.copy_from_slice(&x);
        }
        for (property, kind) in [(names::VELOCITY, PropertyKind::Vector), ("acc", PropertyKind::Vector)] {
            set.add_property(property, kind)?;
        }
        Ok(())
    }

    fn run(&mut self, system: &mut System<D>, t: f64, _: f64) -> Result<()> {
        let set = system.particles_mut().get_mut(&self.set)?;
        let reference = set.vector(REFERENCE_POSITION)?.to_vec();
        let states: Vec<[Vector<D>; 3]> = reference.iter().map(|x0| self.motion.state(x0, t)).collect();
        for (column, k) in [(names::POSITION, 0), (names::VELOCITY, 1), ("acc", 2)] {
            for (value, state) in set.vector_mut(column)?.iter_mut().zip(&states) {
                *value = state[k];
            }
        }
        // The body moved: the next neighbour list rebins (with a skin, only once it has moved
        // far enough).
        system.update_neighbours()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smooth_start_reaches_full_speed_at_the_ramp() {
        let (tau, rate, acc) = smooth_start(0.0, 2.0);
        assert_eq!((tau, rate, acc), (0.0, 0.0, 0.0));
        let (tau, rate, _) = smooth_start(2.0, 2.0);
        assert!((tau - 1.0).abs() < 1e-15 && rate == 1.0);
        // τ is the integral of τ̇, τ̇ that of τ̈ (central differences).
        let e = 1e-6;
        for t in [0.3, 1.0, 1.7] {
            let (a, b) = (smooth_start(t - e, 2.0), smooth_start(t + e, 2.0));
            let here = smooth_start(t, 2.0);
            assert!(((b.0 - a.0) / (2.0 * e) - here.1).abs() < 1e-8);
            assert!(((b.1 - a.1) / (2.0 * e) - here.2).abs() < 1e-8);
        }
        assert_eq!(smooth_start(5.0, 0.0), (5.0, 1.0, 0.0));
    }

    #[test]
    fn a_rigid_motion_differentiates_to_its_velocity_and_acceleration() {
        // A disc centre on a circle, turning as it goes: v and a must be the time derivatives
        // of x, for a point off the centre.
        let motion = RigidMotion::<2> {
            centre: Vector::<2>::new(0.5, 0.5),
            path: Box::new(|tau| {
                let (s, c) = tau.sin_cos();
                [
                    Vector::<2>::new(0.2 * c - 0.2, 0.2 * s),
                    Vector::<2>::new(-0.2 * s, 0.2 * c),
                    Vector::<2>::new(-0.2 * c, -0.2 * s),
                ]
            }),
            angle: Box::new(|tau| [0.5 * tau * tau, tau, 1.0]),
            ramp: 1.0,
        };
        let x0 = Vector::<2>::new(0.6, 0.45);
        let e = 1e-5;
        for t in [0.4, 1.3, 2.9] {
            let [x, v, a] = motion.state(&x0, t);
            let (before, after) = (motion.state(&x0, t - e), motion.state(&x0, t + e));
            assert!(((after[0] - before[0]) / (2.0 * e) - v).norm() < 1e-7, "v at {t}");
            assert!(((after[1] - before[1]) / (2.0 * e) - a).norm() < 1e-6, "a at {t}");
            // The distance to the centre is kept.
            let centre = motion.state(&motion.centre, t)[0];
            assert!(((x - centre).norm() - (x0 - motion.centre).norm()).abs() < 1e-12);
        }
    }
}
