//! Stopping cleanly: a non-finite value names the step, the time, the set, the property and
//! the particle.

use rayon::prelude::*;

use crate::dsl::System;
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
/// when there is one.
pub fn check_finite<const D: usize>(system: &System<D>, step: u64, t: f64) -> Result<()> {
    for set in system.particles().sets() {
        for (property, _) in set.properties() {
            let data = set.data(property)?;
            let finite = match data {
                PropertyData::Scalar(v) => all_finite(v, |x| std::slice::from_ref(x)),
                PropertyData::Vector(v) => all_finite(v, |x| x.as_slice()),
                PropertyData::Tensor(v) => all_finite(v, |x| x.as_slice()),
            };
            if finite {
                continue;
            }
            let bad = match data {
                PropertyData::Scalar(v) => v.iter().position(|x| !x.is_finite()).map(|i| (i, v[i])),
                PropertyData::Vector(v) => first_bad(v.iter().map(|x| x.as_slice())),
                PropertyData::Tensor(v) => first_bad(v.iter().map(|x| x.as_slice())),
            };
            if let Some((particle, value)) = bad {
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

/// True when every component of every value is finite; in parallel, and without an early
/// exit inside a task so that the test vectorises.
fn all_finite<T: Sync>(values: &[T], components: impl Fn(&T) -> &[f64] + Sync) -> bool {
    values
        .par_chunks(CHEAP_PER_TASK)
        .all(|c| c.iter().fold(true, |ok, x| components(x).iter().fold(ok, |ok, x| ok & x.is_finite())))
}

fn first_bad<'a>(values: impl Iterator<Item = &'a [f64]>) -> Option<(usize, f64)> {
    values.enumerate().find_map(|(i, c)| c.iter().find(|x| !x.is_finite()).map(|x| (i, *x)))
}
