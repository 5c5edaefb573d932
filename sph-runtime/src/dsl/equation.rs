//! The trait that `#[equation]` implements, and the tuple trait that fuses equations.

use super::access::{Access, EquationInfo, PairNeeds, Phases};
use super::accumulators::{Accumulators, LaneAccumulators};
use super::pair::{LanePair, Pair};
use crate::error::Result;
use crate::lanes::LANES;
use crate::particles::ParticleSet;

/// One SPH equation, as `#[equation]` generates it from an impl block of phase methods.
///
/// The associated types hold the columns each phase binds (raw handles, bound once per
/// launch); the `run_*` entry points call the phase methods for one destination (and one
/// source). Phases an equation does not define do nothing.
pub trait Equation<const D: usize>: Send + Sync {
    /// The equation's type name, for messages.
    const NAME: &'static str;
    /// Every property the equation reads or writes, by phase.
    const ACCESS: &'static [Access];
    /// The pair quantities its pair phase uses.
    const PAIR: PairNeeds;
    /// The pair quantities it rewrites for the equations after it (`&mut wij`, `&mut dwij`).
    const REWRITES: PairNeeds;
    /// The phases it defines.
    const PHASES: Phases;
    /// Why the pair phase has no lane twin ([`run_pair_lanes`](Self::run_pair_lanes)), or
    /// `None` when it has one (or there is no pair phase): `#[equation]` says which construct
    /// of the body kept it scalar.
    const SCALAR_BECAUSE: Option<&'static str> = Some("the equation is implemented by hand, without a lane twin");
    /// Columns of `initialize`.
    type Initialize: Send + Sync;
    /// Destination columns of the pair phase.
    type PairDst: Send + Sync;
    /// Source columns of the pair phase.
    type PairSrc: Send + Sync;
    /// The destination's read-only values of the pair phase, loaded once per destination.
    type PairValues;
    /// Columns of `post_loop`.
    type PostLoop: Send + Sync;

    /// Binds the columns of `initialize` on the destination set.
    fn bind_initialize(set: &mut ParticleSet<D>) -> Result<Self::Initialize>;
    /// Binds the destination columns of the pair phase.
    fn bind_pair_dst(set: &mut ParticleSet<D>) -> Result<Self::PairDst>;
    /// Binds the source columns of the pair phase on one source set.
    fn bind_pair_src(set: &mut ParticleSet<D>) -> Result<Self::PairSrc>;
    /// Binds the columns of `post_loop`.
    fn bind_post_loop(set: &mut ParticleSet<D>) -> Result<Self::PostLoop>;

    /// `initialize` for destination `d_idx`.
    ///
    /// # Safety
    /// The columns are bound on the live destination set, `d_idx` is in range, and no other
    /// thread touches entry `d_idx` of a column written here.
    #[inline(always)]
    unsafe fn run_initialize(&self, dst: &Self::Initialize, d_idx: usize, t: f64, dt: f64) {
        let _ = (dst, d_idx, t, dt);
    }

    /// The destination's read-only values of the pair phase.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    unsafe fn load_pair_values(dst: &Self::PairDst, d_idx: usize) -> Self::PairValues;

    /// Copies the destination's values of what the pair phase writes into their `slots` of
    /// `acc` (see [`slots`](super::accumulators::slots)).
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    #[inline(always)]
    unsafe fn load_accumulators(dst: &Self::PairDst, d_idx: usize, slots: &[usize], acc: &mut Accumulators<D>) {
        let _ = (dst, d_idx, slots, acc);
    }

    /// Copies what the pair phase wrote back from `acc` into the destination's entries.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    #[inline(always)]
    unsafe fn store_accumulators(dst: &Self::PairDst, d_idx: usize, slots: &[usize], acc: &Accumulators<D>) {
        let _ = (dst, d_idx, slots, acc);
    }

    /// The pair phase for destination `d_idx` and source `s_idx`; what it writes at the
    /// destination is updated in its `slots` of `acc`.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`], `s_idx` is in range of the source set, and `slots`
    /// are distinct valid slots of `acc` for the properties this equation writes.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    unsafe fn run_pair(
        &self,
        slots: &[usize],
        acc: &mut Accumulators<D>,
        values: &Self::PairValues,
        src: &Self::PairSrc,
        d_idx: usize,
        s_idx: usize,
        pair: &mut Pair<D>,
        t: f64,
        dt: f64,
    ) {
        let _ = (slots, acc, values, src, d_idx, s_idx, pair, t, dt);
    }

    /// The pair phase for [`LANES`] sources `s_idx` of destination `d_idx` at once, adding
    /// into the lane accumulators (only when [`SCALAR_BECAUSE`](Self::SCALAR_BECAUSE) is
    /// `None`).
    ///
    /// # Safety
    /// As [`Equation::run_pair`], for every index of `s_idx`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    unsafe fn run_pair_lanes(
        &self,
        slots: &[usize],
        acc: &mut LaneAccumulators<D>,
        values: &Self::PairValues,
        src: &Self::PairSrc,
        d_idx: usize,
        s_idx: &[usize; LANES],
        pair: &LanePair<D>,
        t: f64,
        dt: f64,
    ) {
        let _ = (slots, acc, values, src, d_idx, s_idx, pair, t, dt);
    }

    /// [`store_accumulators`](Self::store_accumulators) of `acc` plus the sums over the lanes
    /// of `lanes`.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    #[inline(always)]
    unsafe fn store_lane_accumulators(
        dst: &Self::PairDst,
        d_idx: usize,
        slots: &[usize],
        acc: &Accumulators<D>,
        lanes: &LaneAccumulators<D>,
    ) {
        let _ = (dst, d_idx, slots, acc, lanes);
    }

    /// `post_loop` for destination `d_idx`.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    #[inline(always)]
    unsafe fn run_post_loop(&self, dst: &Self::PostLoop, d_idx: usize, t: f64, dt: f64) {
        let _ = (dst, d_idx, t, dt);
    }

    /// `reduce`, once over the whole destination set.
    fn run_reduce(&mut self, set: &mut ParticleSet<D>, t: f64, dt: f64) -> Result<()> {
        let _ = (set, t, dt);
        Ok(())
    }

    /// `converged`: true when this equation has converged (always true when not defined).
    fn run_converged(&self, set: &mut ParticleSet<D>, t: f64, dt: f64) -> Result<bool> {
        let _ = (set, t, dt);
        Ok(true)
    }
}

/// The equations of one group, as a tuple: each phase calls every equation's phase in order,
/// so one traversal runs them all. Implemented for tuples of 1 to 12 equations by
/// `sph_macros::equation_lists!`.
pub trait EquationList<const D: usize>: Send + Sync {
    /// Number of equations.
    const LEN: usize;
    /// Union of the pair quantities the equations use.
    const PAIR: PairNeeds;
    /// Union of the phases the equations define.
    const PHASES: Phases;
    /// True when every equation's pair phase has a lane twin: the group then evaluates
    /// [`LANES`] neighbours at once.
    const VECTORISED: bool;
    /// Columns of the `initialize` phases.
    type Initialize: Send + Sync;
    /// Destination columns of the pair phases.
    type PairDst: Send + Sync;
    /// Source columns of the pair phases, for one source set.
    type PairSrc: Send + Sync;
    /// The destination's read-only values of the pair phases.
    type PairValues;
    /// Columns of the `post_loop` phases.
    type PostLoop: Send + Sync;

    /// The description of each equation, in order.
    fn describe() -> Vec<EquationInfo>;
    /// Binds every equation's `initialize` columns.
    fn bind_initialize(set: &mut ParticleSet<D>) -> Result<Self::Initialize>;
    /// Binds every equation's destination pair columns.
    fn bind_pair_dst(set: &mut ParticleSet<D>) -> Result<Self::PairDst>;
    /// Binds every equation's source pair columns on one source set.
    fn bind_pair_src(set: &mut ParticleSet<D>) -> Result<Self::PairSrc>;
    /// Binds every equation's `post_loop` columns.
    fn bind_post_loop(set: &mut ParticleSet<D>) -> Result<Self::PostLoop>;

    /// Every `initialize`, in order, for one destination.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    unsafe fn initialize(&self, dst: &Self::Initialize, d_idx: usize, t: f64, dt: f64);

    /// Every equation's read-only destination values, for one destination.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    unsafe fn load_pair_values(dst: &Self::PairDst, d_idx: usize) -> Self::PairValues;

    /// Copies every destination value the pair phases write into `acc`, once per
    /// destination before its neighbours.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    unsafe fn load_accumulators(dst: &Self::PairDst, d_idx: usize, acc: &mut Accumulators<D>);

    /// Copies them back from `acc`, once per destination after its neighbours.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    unsafe fn store_accumulators(dst: &Self::PairDst, d_idx: usize, acc: &Accumulators<D>);

    /// Every pair body, in order, for one pair, updating the destination's written values in
    /// `acc` (filled by [`load_accumulators`](Self::load_accumulators)).
    ///
    /// # Safety
    /// As [`Equation::run_pair`].
    #[allow(clippy::too_many_arguments)]
    unsafe fn interact(
        &self,
        acc: &mut Accumulators<D>,
        values: &Self::PairValues,
        src: &Self::PairSrc,
        d_idx: usize,
        s_idx: usize,
        pair: &mut Pair<D>,
        t: f64,
        dt: f64,
    );

    /// Every equation's [`Equation::run_pair_lanes`] in order, for [`LANES`] sources.
    ///
    /// # Safety
    /// As [`Equation::run_pair`], for every index of `s_idx`.
    #[allow(clippy::too_many_arguments)]
    unsafe fn interact_lanes(
        &self,
        acc: &mut LaneAccumulators<D>,
        values: &Self::PairValues,
        src: &Self::PairSrc,
        d_idx: usize,
        s_idx: &[usize; LANES],
        pair: &LanePair<D>,
        t: f64,
        dt: f64,
    );

    /// Every equation's [`Equation::store_lane_accumulators`].
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    unsafe fn store_lane_accumulators(
        dst: &Self::PairDst,
        d_idx: usize,
        acc: &Accumulators<D>,
        lanes: &LaneAccumulators<D>,
    );

    /// Every `post_loop`, in order, for one destination.
    ///
    /// # Safety
    /// As [`Equation::run_initialize`].
    unsafe fn post_loop(&self, dst: &Self::PostLoop, d_idx: usize, t: f64, dt: f64);

    /// Every `reduce`, in order.
    fn reduce(&mut self, set: &mut ParticleSet<D>, t: f64, dt: f64) -> Result<()>;

    /// True when every equation's `converged` agrees.
    fn converged(&self, set: &mut ParticleSet<D>, t: f64, dt: f64) -> Result<bool>;
}

sph_macros::equation_lists!(12);

/// The equation that does nothing: the empty slot of a scheme's optional term (a scheme
/// generic in its turbulence force takes `Nothing` when there is no model). It reads and
/// writes nothing and defines no phase, so a fused group compiles it away.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Nothing;

impl<const D: usize> Equation<D> for Nothing {
    const NAME: &'static str = "Nothing";
    const ACCESS: &'static [Access] = &[];
    const PAIR: PairNeeds = PairNeeds::NONE;
    const REWRITES: PairNeeds = PairNeeds::NONE;
    const PHASES: Phases = Phases::NONE;
    const SCALAR_BECAUSE: Option<&'static str> = None;
    type Initialize = ();
    type PairDst = ();
    type PairSrc = ();
    type PairValues = ();
    type PostLoop = ();

    fn bind_initialize(_: &mut ParticleSet<D>) -> Result<()> {
        Ok(())
    }
    fn bind_pair_dst(_: &mut ParticleSet<D>) -> Result<()> {
        Ok(())
    }
    fn bind_pair_src(_: &mut ParticleSet<D>) -> Result<()> {
        Ok(())
    }
    fn bind_post_loop(_: &mut ParticleSet<D>) -> Result<()> {
        Ok(())
    }
    unsafe fn load_pair_values(_: &(), _: usize) {}
}
