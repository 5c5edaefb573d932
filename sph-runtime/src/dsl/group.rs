//! A group: equations fused into one kernel on a destination set and its source sets, with
//! PySPH's group options.

use std::sync::Arc;

use rayon::prelude::*;

use super::access::{EquationInfo, PairNeeds, Phases};
use super::accumulators::{Accumulators, LaneAccumulators};
use super::column::{Col, bind};
use super::conflicts;
use super::equation::EquationList;
use super::pair::{LanePair, Pair};
use super::sources::{Block, SourceBlock};
use super::stage::{Iterations, Stage};
use super::system::System;
use crate::error::{Result, SphError};
use crate::kernel::Kernel;
use crate::lanes::{LANES, LaneVector, Lanes};
use crate::particles::{ParticleSet, ScalarKind, Tag, VectorKind, names};
use crate::types::Vector;

/// Destinations handed to one rayon task at least: enough work to amortise the split.
const MIN_DESTINATIONS_PER_TASK: usize = 64;

/// A condition on (t, dt) under which a group runs.
pub type Condition = Arc<dyn Fn(f64, f64) -> bool + Send + Sync>;

/// Group options, with PySPH's meaning.
#[derive(Clone)]
pub struct GroupOptions {
    /// Destinations are real particles only (PySPH's default, true).
    pub real: bool,
    /// Rebuild the neighbour search after the group (the group moved particles).
    pub update_nnps: bool,
    /// Iterate the group until every equation's `converged` agrees: (min, max) iterations.
    pub iterate: Option<(usize, usize)>,
    /// Run the group only when this holds.
    pub condition: Option<Condition>,
    /// Evaluate several neighbours at once when every pair body has a lane twin (default
    /// true); false runs the scalar bodies, for comparison.
    pub lanes: bool,
}

impl Default for GroupOptions {
    fn default() -> Self {
        GroupOptions { real: true, update_nnps: false, iterate: None, condition: None, lanes: true }
    }
}

/// Equations `E` (a tuple) with kernel `K` on destination set `dst` and source sets
/// `sources`, run as one fused kernel per sweep.
pub struct Group<const D: usize, K, E> {
    name: String,
    dst: String,
    sources: Vec<String>,
    kernel: K,
    equations: E,
    /// Equations that see only some sources, run after the group's own pairs.
    blocks: Vec<Box<dyn SourceBlock<D>>>,
    /// The group's sources and every block's, each once.
    all_sources: Vec<String>,
    options: GroupOptions,
    checked: bool,
    /// `initialize` and `post_loop` run inside the pair sweep (see
    /// [`conflicts::per_destination_phases_fuse`]); known after the check.
    fused: bool,
    /// The sweeps of an iterated group so far.
    iterations: Iterations,
}

impl<const D: usize, K: Kernel<D>, E: EquationList<D> + 'static> Group<D, K, E> {
    /// A group named `name` of `equations` on `dst` with `sources` (set names).
    pub fn new(name: &str, dst: &str, sources: &[&str], kernel: K, equations: E) -> Self {
        Group {
            name: name.into(),
            dst: dst.into(),
            sources: sources.iter().map(|s| s.to_string()).collect(),
            kernel,
            equations,
            blocks: Vec::new(),
            all_sources: sources.iter().map(|s| s.to_string()).collect(),
            options: GroupOptions::default(),
            checked: false,
            fused: false,
            iterations: Iterations::default(),
        }
    }

    /// Adds the pair phases of `equations` over `sources` (PySPH's per-equation sources), in
    /// the same traversal: for each destination, after the pairs with the group's own sources
    /// and before its `post_loop`. Only their pair phase runs: an equation with an
    /// `initialize` or `post_loop` must be among the group's own equations too (the check
    /// says so otherwise). The fluid's wall terms go here: the pressure gradient again with
    /// the walls' pressure, the viscosity with their ghost velocity, while the fluid–fluid
    /// terms stay the group's own.
    pub fn with_sources<F: EquationList<D> + 'static>(mut self, sources: &[&str], equations: F) -> Self {
        for s in sources {
            if !self.all_sources.iter().any(|a| a == s) {
                self.all_sources.push(s.to_string());
            }
        }
        let sources = sources.iter().map(|s| s.to_string()).collect();
        self.blocks.push(Box::new(Block { sources, kernel: self.kernel, equations }));
        self
    }

    /// Destinations are real particles only (default true).
    pub fn real(mut self, real: bool) -> Self {
        self.options.real = real;
        self
    }

    /// Rebuild the neighbour search after this group.
    pub fn update_nnps(mut self, update: bool) -> Self {
        self.options.update_nnps = update;
        self
    }

    /// Iterate between `min` and `max` times, stopping once every `converged` agrees.
    pub fn iterate(mut self, min: usize, max: usize) -> Self {
        let (min, max) = (min.max(1), max.max(min).max(1));
        self.options.iterate = Some((min, max));
        self.iterations.limit = max as u64;
        self
    }

    /// Evaluate several neighbours at once where the equations allow it (default true).
    pub fn lanes(mut self, lanes: bool) -> Self {
        self.options.lanes = lanes;
        self
    }

    /// True when the group's own pairs run [`LANES`] neighbours at once: every equation's
    /// pair body has a lane twin (see [`EquationInfo::scalar_because`]) and lanes are on.
    pub fn vectorised(&self) -> bool {
        E::VECTORISED && self.options.lanes
    }

    /// Run only when `condition(t, dt)` holds.
    pub fn condition(mut self, condition: impl Fn(f64, f64) -> bool + Send + Sync + 'static) -> Self {
        self.options.condition = Some(Arc::new(condition));
        self
    }

    /// The equations.
    pub fn equations(&self) -> &E {
        &self.equations
    }

    /// The group as a stage of a scheme.
    pub fn boxed(self) -> Box<dyn Stage<D>> {
        Box::new(self)
    }

    fn indices(&self, system: &System<D>) -> Result<(usize, Vec<usize>)> {
        let dst = system.set_index(&self.dst)?;
        Ok((dst, set_indices(system, &self.sources)?))
    }

    /// Every equation: the group's own, then each block's.
    fn describe_all(&self) -> Vec<EquationInfo> {
        let mut all = E::describe();
        for block in &self.blocks {
            all.extend(block.describe());
        }
        all
    }

    /// True when some equation of the group sees the destination set as a source.
    fn sees_itself(&self) -> bool {
        self.all_sources.contains(&self.dst)
    }

    /// One pass of every phase.
    fn sweep(&mut self, system: &mut System<D>, dst: usize, sources: &[usize], t: f64, dt: f64) -> Result<()> {
        let real = self.options.real;
        let pair_sweep = (E::PHASES.contains(Phases::INTERACT) && !sources.is_empty()) || !self.blocks.is_empty();
        // Inside the pair sweep, when fused; otherwise each phase is a pass of its own.
        let fused = pair_sweep && self.fused;
        if E::PHASES.contains(Phases::INITIALIZE) && !fused {
            let set = &mut system.particles_mut().sets_mut()[dst];
            let cols = E::bind_initialize(set)?;
            let equations = &self.equations;
            // SAFETY: each destination index is visited by one task only, and it writes only
            // its own entries.
            for_each_destination(set, real, |i| unsafe { equations.initialize(&cols, i, t, dt) });
        }
        if pair_sweep {
            self.interact(system, dst, sources, t, dt)?;
        }
        if E::PHASES.contains(Phases::POST_LOOP) && !fused {
            let set = &mut system.particles_mut().sets_mut()[dst];
            let cols = E::bind_post_loop(set)?;
            let equations = &self.equations;
            // SAFETY: as for `initialize`.
            for_each_destination(set, real, |i| unsafe { equations.post_loop(&cols, i, t, dt) });
        }
        if E::PHASES.contains(Phases::REDUCE) {
            self.equations.reduce(&mut system.particles_mut().sets_mut()[dst], t, dt)?;
        }
        Ok(())
    }

    /// The fused pair sweep: one parallel traversal of every destination's neighbours in all
    /// source sets.
    fn interact(&mut self, system: &mut System<D>, dst: usize, sources: &[usize], t: f64, dt: f64) -> Result<()> {
        let block_sources = self.blocks.iter().map(|b| set_indices(system, b.sources())).collect::<Result<Vec<_>>>()?;
        let vectorised = self.vectorised() && system.lanes();
        system.ensure_neighbours(dst, &set_indices(system, &self.all_sources)?)?;
        let (particles, lists, domain) = system.split();
        let sets = particles.sets_mut();
        let dst_cols = E::bind_pair_dst(&mut sets[dst])?;
        let dst_geometry = Geometry::bind::<E>(&mut sets[dst])?;
        let (initialize, post_loop) =
            (self.fused && E::PHASES.contains(Phases::INITIALIZE), self.fused && E::PHASES.contains(Phases::POST_LOOP));
        let initialize_cols = initialize.then(|| E::bind_initialize(&mut sets[dst])).transpose()?;
        let post_loop_cols = post_loop.then(|| E::bind_post_loop(&mut sets[dst])).transpose()?;
        let mut src = Vec::with_capacity(sources.len());
        for &s in sources {
            let cols = E::bind_pair_src(&mut sets[s])?;
            let geometry = Geometry::bind::<E>(&mut sets[s])?;
            let list = lists.get(dst, s).expect("neighbour lists were ensured");
            src.push((cols, geometry, list));
        }
        let blocks = self
            .blocks
            .iter()
            .zip(&block_sources)
            .map(|(block, sources)| block.bind(sets, dst, sources, lists, domain))
            .collect::<Result<Vec<_>>>()?;
        let equations = &self.equations;
        let kernel = self.kernel;
        for_each_destination(&sets[dst], self.options.real, |i| {
            // SAFETY: i and j come from the neighbour lists of these sets; the access check
            // keeps writes at destinations apart from reads at sources, and what is read at
            // the destination unchanged for the whole traversal.
            // What the pair bodies write at the destination is held in `acc` (registers, once
            // inlined) during the traversal and stored once after it: the same operations in
            // the same order as writing through to the columns (see `accumulators`).
            // When fused, `initialize` and `post_loop` write only destination i's entries,
            // which no neighbour reads in this sweep (see `per_destination_phases_fuse`).
            unsafe {
                if let Some(cols) = &initialize_cols {
                    equations.initialize(cols, i, t, dt);
                }
                let values = E::load_pair_values(&dst_cols, i);
                let here = dst_geometry.at::<E>(i);
                let mut acc = Accumulators::default();
                E::load_accumulators(&dst_cols, i, &mut acc);
                // With lane twins, LANES neighbours at a time into lane sums, the last
                // `len % LANES` one by one into `acc`; the lane sums are added at the store.
                let mut lanes = LaneAccumulators::default();
                for (cols, geometry, list) in &src {
                    let (chunks, rest) = if vectorised {
                        list.neighbours(i).as_chunks::<LANES>()
                    } else {
                        (&[][..], list.neighbours(i))
                    };
                    for chunk in chunks {
                        let mut j = [0; LANES];
                        for (j, &c) in j.iter_mut().zip(chunk) {
                            *j = c as usize;
                        }
                        let pair = pair_quantities_lanes::<D, K, E>(&kernel, domain, &here, geometry, &j);
                        equations.interact_lanes(&mut lanes, &values, cols, i, &j, &pair, t, dt);
                    }
                    for &j in rest {
                        let j = j as usize;
                        let mut pair = pair_quantities::<D, K, E>(&kernel, domain, &here, geometry, j);
                        equations.interact(&mut acc, &values, cols, i, j, &mut pair, t, dt);
                    }
                }
                if vectorised {
                    E::store_lane_accumulators(&dst_cols, i, &acc, &lanes);
                } else {
                    E::store_accumulators(&dst_cols, i, &acc);
                }
                for block in &blocks {
                    block.run(i, t, dt);
                }
                if let Some(cols) = &post_loop_cols {
                    equations.post_loop(cols, i, t, dt);
                }
            }
        });
        Ok(())
    }
}

/// The indices of the sets called `names`.
fn set_indices<const D: usize>(system: &System<D>, names: &[String]) -> Result<Vec<usize>> {
    names.iter().map(|s| system.set_index(s)).collect()
}

/// Runs `f` for every destination (real ones only when `real`), in parallel.
fn for_each_destination<const D: usize>(set: &ParticleSet<D>, real: bool, f: impl Fn(usize) + Sync) {
    let tags = set.tags();
    (0..set.len()).into_par_iter().with_min_len(MIN_DESTINATIONS_PER_TASK).for_each(|i| {
        if !real || tags[i] == Tag::Real {
            f(i)
        }
    });
}

/// The columns the pair quantities are formed from, bound only when some equation needs them.
pub(super) struct Geometry<const D: usize> {
    x: Option<Col<Vector<D>>>,
    h: Option<Col<f64>>,
    v: Option<Col<Vector<D>>>,
    rho: Option<Col<f64>>,
}

const POSITION_NEEDS: PairNeeds =
    PairNeeds::XIJ.with(PairNeeds::RIJ).with(PairNeeds::R2IJ).with(PairNeeds::WIJ).with(PairNeeds::DWIJ);
const SMOOTHING_NEEDS: PairNeeds = PairNeeds::HIJ.with(PairNeeds::WIJ).with(PairNeeds::DWIJ);
const DISTANCE_NEEDS: PairNeeds = PairNeeds::RIJ.with(PairNeeds::WIJ).with(PairNeeds::DWIJ);

const KERNEL_NEEDS: PairNeeds = PairNeeds::WIJ.with(PairNeeds::DWIJ);

/// The destination's geometry, loaded once per destination.
pub(super) struct Here<const D: usize> {
    x: Vector<D>,
    h: f64,
    /// `1.0 / h`, for the kernel at every pair whose h_ij is the destination's h (all of
    /// them when h is uniform): one division per destination instead of one per pair.
    inv_h: f64,
    v: Vector<D>,
    rho: f64,
}

impl<const D: usize> Geometry<D> {
    /// The values at particle `i` of what the pair quantities of `E` need (zeros elsewhere).
    ///
    /// # Safety
    /// `i` is in range of the set the geometry is bound on.
    #[inline(always)]
    pub(super) unsafe fn at<E: EquationList<D>>(&self, i: usize) -> Here<D> {
        let needs = E::PAIR;
        unsafe {
            let h = if needs.intersects(SMOOTHING_NEEDS) { self.h.unwrap_unchecked().get(i) } else { 0.0 };
            Here {
                x: if needs.intersects(POSITION_NEEDS) { self.x.unwrap_unchecked().get(i) } else { Vector::zeros() },
                h,
                inv_h: if needs.intersects(KERNEL_NEEDS) { 1.0 / h } else { 0.0 },
                v: if needs.contains(PairNeeds::VIJ) { self.v.unwrap_unchecked().get(i) } else { Vector::zeros() },
                rho: if needs.contains(PairNeeds::RHOIJ) { self.rho.unwrap_unchecked().get(i) } else { 0.0 },
            }
        }
    }

    pub(super) fn bind<E: EquationList<D>>(set: &mut ParticleSet<D>) -> Result<Self> {
        const RUNTIME: &str = "pair quantities";
        let needs = E::PAIR;
        Ok(Geometry {
            x: needs
                .intersects(POSITION_NEEDS)
                .then(|| bind::<D, VectorKind>(set, RUNTIME, names::POSITION))
                .transpose()?,
            h: needs
                .intersects(SMOOTHING_NEEDS)
                .then(|| bind::<D, ScalarKind>(set, RUNTIME, names::SMOOTHING_LENGTH))
                .transpose()?,
            v: needs
                .contains(PairNeeds::VIJ)
                .then(|| bind::<D, VectorKind>(set, RUNTIME, names::VELOCITY))
                .transpose()?,
            rho: needs
                .contains(PairNeeds::RHOIJ)
                .then(|| bind::<D, ScalarKind>(set, RUNTIME, names::DENSITY))
                .transpose()?,
        })
    }
}

/// The pair quantities the group's equations need, and only those: `E::PAIR` is a constant
/// of the monomorphised kernel, so the tests below fold away.
///
/// # Safety
/// `j` is in range of the source set `src` is bound on.
#[inline(always)]
pub(super) unsafe fn pair_quantities<const D: usize, K: Kernel<D>, E: EquationList<D>>(
    kernel: &K,
    domain: &crate::nnps::Domain<D>,
    here: &Here<D>,
    src: &Geometry<D>,
    j: usize,
) -> Pair<D> {
    let needs = E::PAIR;
    let mut pair = Pair::default();
    unsafe {
        if needs.intersects(POSITION_NEEDS) {
            pair.xij = domain.min_image(here.x - src.x.unwrap_unchecked().get(j));
            pair.r2ij = pair.xij.norm_squared();
        }
        if needs.intersects(DISTANCE_NEEDS) {
            pair.rij = pair.r2ij.sqrt();
        }
        if needs.intersects(SMOOTHING_NEEDS) {
            pair.hij = 0.5 * (here.h + src.h.unwrap_unchecked().get(j));
        }
        // 1/h_ij, from the destination's when h_ij is its h: then 1.0 / h_ij is that same
        // division, so the kernel values are bit for bit those of `value` and `gradient`.
        let inv_h = if !needs.intersects(KERNEL_NEEDS) {
            0.0
        } else if pair.hij == here.h {
            here.inv_h
        } else {
            reciprocal(pair.hij)
        };
        if needs.contains(PairNeeds::WIJ) {
            pair.wij = kernel.value_inv_h(pair.rij, pair.hij, inv_h);
        }
        if needs.contains(PairNeeds::DWIJ) {
            pair.dwij = kernel.gradient_inv_h(&pair.xij, pair.rij, pair.hij, inv_h);
        }
        if needs.contains(PairNeeds::VIJ) {
            pair.vij = here.v - src.v.unwrap_unchecked().get(j);
        }
        if needs.contains(PairNeeds::RHOIJ) {
            pair.rhoij = 0.5 * (here.rho + src.rho.unwrap_unchecked().get(j));
        }
    }
    pair
}

/// [`pair_quantities`] for [`LANES`] sources `j` at once: lane by lane the same quantities.
///
/// # Safety
/// Every index of `j` is in range of the source set `src` is bound on.
#[inline(always)]
pub(super) unsafe fn pair_quantities_lanes<const D: usize, K: Kernel<D>, E: EquationList<D>>(
    kernel: &K,
    domain: &crate::nnps::Domain<D>,
    here: &Here<D>,
    src: &Geometry<D>,
    j: &[usize; LANES],
) -> LanePair<D> {
    let needs = E::PAIR;
    let mut pair = LanePair::default();
    unsafe {
        if needs.intersects(POSITION_NEEDS) {
            pair.xij = domain.min_image_lanes(LaneVector::splat(here.x) - src.x.unwrap_unchecked().gather(j));
            pair.r2ij = pair.xij.norm_squared();
        }
        if needs.intersects(DISTANCE_NEEDS) {
            pair.rij = pair.r2ij.sqrt();
        }
        if needs.intersects(SMOOTHING_NEEDS) {
            pair.hij = (Lanes::splat(here.h) + src.h.unwrap_unchecked().gather(j)) * 0.5;
        }
        let inv_h = if !needs.intersects(KERNEL_NEEDS) {
            Lanes::splat(0.0)
        } else {
            let same = pair.hij.eq_lanes(Lanes::splat(here.h));
            if same.all() {
                Lanes::splat(here.inv_h)
            } else {
                Lanes::select(same, Lanes::splat(here.inv_h), pair.hij.recip())
            }
        };
        if needs.contains(PairNeeds::WIJ) {
            pair.wij = kernel.value_lanes(pair.rij, pair.hij, inv_h);
        }
        if needs.contains(PairNeeds::DWIJ) {
            pair.dwij = kernel.gradient_lanes(&pair.xij, pair.rij, pair.hij, inv_h);
        }
        if needs.contains(PairNeeds::VIJ) {
            pair.vij = LaneVector::splat(here.v) - src.v.unwrap_unchecked().gather(j);
        }
        if needs.contains(PairNeeds::RHOIJ) {
            pair.rhoij = (Lanes::splat(here.rho) + src.rho.unwrap_unchecked().gather(j)) * 0.5;
        }
    }
    pair
}

/// `1.0 / h`, out of line: as a call, the division is done only on the branch that needs it.
/// Inlined, the compiler computes it for every pair and selects (divisions do not trap), which
/// puts a division on every pair's critical path even when h is uniform and the branch is
/// never taken.
#[cold]
#[inline(never)]
fn reciprocal(h: f64) -> f64 {
    1.0 / h
}

impl<const D: usize, K: Kernel<D>, E: EquationList<D> + 'static> Stage<D> for Group<D, K, E> {
    fn name(&self) -> &str {
        &self.name
    }

    fn destination(&self) -> &str {
        &self.dst
    }

    /// Every set some equation sees as a source: the group's own and its blocks'.
    #[allow(clippy::misnamed_getters)]
    fn sources(&self) -> &[String] {
        &self.all_sources
    }

    fn describe(&self) -> Vec<EquationInfo> {
        self.describe_all()
    }

    fn check(&self, system: &mut System<D>) -> Result<()> {
        let (dst, sources) = self.indices(system)?;
        let support = self.kernel.radius_scale();
        if support > system.radius_scale() * (1.0 + 1e-12) {
            return Err(SphError::BadSetting {
                what: format!("group `{}`", self.name),
                reason: format!(
                    "its kernel {} reaches {support} h but the neighbour search covers {} h",
                    self.kernel.name(),
                    system.radius_scale()
                ),
            });
        }
        conflicts::check(&self.name, &self.dst, &self.describe_all(), self.sees_itself())?;
        let block_sources = self.blocks.iter().map(|b| set_indices(system, b.sources())).collect::<Result<Vec<_>>>()?;
        let sets = system.particles_mut().sets_mut();
        E::bind_initialize(&mut sets[dst])?;
        E::bind_post_loop(&mut sets[dst])?;
        if E::PHASES.contains(Phases::INTERACT) {
            E::bind_pair_dst(&mut sets[dst])?;
            Geometry::bind::<E>(&mut sets[dst])?;
            for &s in &sources {
                E::bind_pair_src(&mut sets[s])?;
                Geometry::bind::<E>(&mut sets[s])?;
            }
        }
        let own = E::describe();
        for (block, sources) in self.blocks.iter().zip(block_sources) {
            block.check(&self.name, &own, sets, dst, &sources)?;
        }
        Ok(())
    }

    fn run(&mut self, system: &mut System<D>, t: f64, dt: f64) -> Result<()> {
        if let Some(condition) = &self.options.condition
            && !condition(t, dt)
        {
            return Ok(());
        }
        if !self.checked {
            // The access rules make the unsafe sweeps sound: check them before the first run.
            self.check(system)?;
            self.fused = conflicts::per_destination_phases_fuse(&self.describe_all(), self.sees_itself());
            self.checked = true;
        }
        let (dst, sources) = self.indices(system)?;
        match self.options.iterate {
            None => self.sweep(system, dst, &sources, t, dt)?,
            Some((min, max)) => {
                let (mut sweeps, mut done) = (0, false);
                while sweeps < max && !done {
                    self.sweep(system, dst, &sources, t, dt)?;
                    sweeps += 1;
                    let converged = self.equations.converged(&mut system.particles_mut().sets_mut()[dst], t, dt)?;
                    done = sweeps >= min && converged;
                }
                self.iterations.record(sweeps as u64, done);
            }
        }
        if self.options.update_nnps {
            system.update_neighbours()?;
        }
        Ok(())
    }

    fn iterations(&self) -> Option<Iterations> {
        self.options.iterate.map(|_| self.iterations)
    }

    fn whole_field_because(&self) -> Option<String> {
        (self.options.iterate.is_some() && E::PHASES.contains(Phases::INTERACT))
            .then(|| "it sweeps its pairs several times in one stage, with no halo exchange between sweeps".into())
    }

    fn scalar_because(&self) -> Option<String> {
        if !E::PHASES.contains(Phases::INTERACT) || self.vectorised() {
            return None;
        }
        if !self.options.lanes {
            return Some("lanes are off for this group".into());
        }
        let reasons: Vec<String> =
            E::describe().iter().filter_map(|e| e.scalar_because.map(|why| format!("{}: {why}", e.name))).collect();
        Some(reasons.join("; "))
    }
}
