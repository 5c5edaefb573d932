//! Stopping cleanly: a non-finite value names the step, the time, the set, the property and
//! the particle.

use rayon::prelude::*;

use crate::dsl::{LISTED_POSITION, System};
use crate::error::{Result, SphError};
use crate::particles::{CHEAP_PER_TASK, PropertyData, names};

/// Checks that no particle moved more than its smoothing length in a step of `dt`: beyond
/// that, particles jump over their neighbours and the run has blown up, finite values or not.
/// The worst particle is named.
pub fn check_motion<const D: usize>(system: &System<D>, step: u64, t: f64, dt: f64) -> Result<()> {
    for set in system.particles().sets() {
        let (Ok(v), Ok(h)) = (set.vector(names::VELOCITY), set.scalar(names::SMOOTHING_LENGTH)) else {
            continue;
        };
        // |v| dt > h, without a square root or a division; the worst particle is looked for
        // only when some particle is too fast. (A NaN is `check_finite`'s, which runs first.)
        let too_fast = v
            .par_chunks(CHEAP_PER_TASK)
            .zip(h.par_chunks(CHEAP_PER_TASK))
            .any(|(v, h)| v.iter().zip(h).fold(false, |bad, (v, h)| bad | (v.norm_squared() * (dt * dt) > h * h)));
        if !too_fast {
            continue;
        }
        let worst = v.iter().zip(h).map(|(v, h)| v.norm() * dt / h).enumerate().max_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((particle, courant)) = worst
            && courant > 1.0
        {
            return Err(SphError::BlowUp { step, t, set: set.name().into(), particle, courant });
        }
    }
    Ok(())
}

/// Checks that every property of every set holds finite values only: a parallel pass over
/// the columns, cheap next to one neighbour traversal; the first bad value is looked for only
/// when there is one. The neighbour search's [`LISTED_POSITION`] is its own bookkeeping, not
/// the flow's: NaN there means "no lists built at these particles yet" (after remeshing).
pub fn check_finite<const D: usize>(system: &System<D>, step: u64, t: f64) -> Result<()> {
    for set in system.particles().sets() {
        let physical = || set.properties().filter(|(p, _)| *p != LISTED_POSITION);
        let columns = physical().map(|(p, _)| set.data(p)).collect::<Result<Vec<_>>>()?;
        // One parallel pass over chunks of particles for all columns together.
        let n = set.len();
        let finite = (0..n.div_ceil(PARTICLES_PER_TASK)).into_par_iter().all(|k| {
            let chunk = k * PARTICLES_PER_TASK..((k + 1) * PARTICLES_PER_TASK).min(n);
            columns.iter().all(|data| match data {
                PropertyData::Scalar(v) => all_finite(&v[chunk.clone()], std::slice::from_ref),
                PropertyData::Vector(v) => all_finite(&v[chunk.clone()], |x| x.as_slice()),
                PropertyData::Tensor(v) => all_finite(&v[chunk.clone()], |x| x.as_slice()),
            })
        });
        if finite {
            continue;
        }
        for (property, _) in physical() {
            if let Some((particle, value)) = first_non_finite(set.data(property)?) {
                return Err(SphError::NonFinite {
                    step,
                    t,
                    set: set.name().into(),
                    property: property.into(),
                    particle,
                    value,
                });
            }
        }
    }
    Ok(())
}

/// Particles per task of the finite check: every column of 2048 particles, some 50 kB.
const PARTICLES_PER_TASK: usize = 2048;

/// True when every component of every value is finite; without an early exit, so that the
/// test vectorises.
fn all_finite<T>(values: &[T], components: impl Fn(&T) -> &[f64]) -> bool {
    values.iter().fold(true, |ok, x| components(x).iter().fold(ok, |ok, x| ok & x.is_finite()))
}

/// The first particle of a column with a non-finite component, and that component's value.
pub fn first_non_finite<const D: usize>(data: &PropertyData<D>) -> Option<(usize, f64)> {
    fn first_bad<'a>(values: impl Iterator<Item = &'a [f64]>) -> Option<(usize, f64)> {
        values.enumerate().find_map(|(i, c)| c.iter().find(|x| !x.is_finite()).map(|x| (i, *x)))
    }
    match data {
        PropertyData::Scalar(v) => v.iter().position(|x| !x.is_finite()).map(|i| (i, v[i])),
        PropertyData::Vector(v) => first_bad(v.iter().map(|x| x.as_slice())),
        PropertyData::Tensor(v) => first_bad(v.iter().map(|x| x.as_slice())),
    }
}
