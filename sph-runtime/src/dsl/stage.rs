//! A finished group, type-erased: a scheme is a runtime sequence of statically fused stages.

use super::access::EquationInfo;
use super::system::System;
use crate::error::Result;

/// One step of a scheme: a group whose equations were fused at compile time.
pub trait Stage<const D: usize>: Send {
    /// The group's name.
    fn name(&self) -> &str;
    /// The destination set's name.
    fn destination(&self) -> &str;
    /// The source sets' names.
    fn sources(&self) -> &[String];
    /// The equations, in order.
    fn describe(&self) -> Vec<EquationInfo>;
    /// Checks, without running, that every property each equation needs is on the sets with
    /// the right kind, and that the equations' accesses can run in one parallel sweep.
    fn check(&self, system: &mut System<D>) -> Result<()>;
    /// Runs the group at time `t` with step `dt`.
    fn run(&mut self, system: &mut System<D>, t: f64, dt: f64) -> Result<()>;
}
