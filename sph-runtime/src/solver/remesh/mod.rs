//! Remeshing (remeshed SPH: Chaniotis, Poulikakos & Koumoutsakos 2002,
//! doi:10.1006/jcph.2002.7152; Obeidat & Bordas 2018; survey §2.6): every N steps the
//! particles of a set are replaced by the nodes of a lattice of the particle spacing that
//! carry mass, with M4′ ([`crate::analysis::mesh`]):
//!
//! - the mass of node g is m_g = Σ_p m_p W_gp, W_gp = Π_a M4′((x_g − x_p)_a/Δ), so the total
//!   is kept to round-off;
//! - every other property q (velocity, density, pressure, a model's states) is carried by the
//!   mass: q_g = Σ_p m_p q_p W_gp / m_g, so the momentum Σ m v is kept to round-off, and a
//!   property with the same value at every particle (a constant h, a uniform flow) keeps it
//!   exactly. The density too: ρ = m_g / V_cell, the density whose volumes m/ρ tile the box,
//!   was tried and is worse (tgv2d, wcsph, nx 32, Re 10⁴, remeshed every step, t = 1: the l1
//!   velocity error 0.058 against 0.0033), because the mass the M4′ transfer moves about at
//!   every remeshing then shows in the pressure at c0²;
//! - the new particles sit at the nodes, in the lattice's order (x fastest).
//!
//! The number of particles is that of the nodes that carry mass, so a set can grow or shrink
//! (in a periodic box filled with fluid every node does, and the count is the lattice's).
//! The new particles are real ones ([`Tag::Real`](crate::Tag::Real)). M4′ has negative
//! lobes: beyond a free edge of the fluid the first row of nodes gets a negative mass, and is
//! dropped with the nodes no particle reaches, so that only there the mass is not kept.
//!
//! The domain is periodic along every axis, or the fluid fills a box whose faces across the
//! bounded axes are plane walls ([`WalledBox`], [`Remesh::within`]): the lattice then stops at
//! the walls, Δ/2 from them, and what M4′ spreads beyond a wall is folded back onto the node it
//! mirrors ([`Lattice`]): the mass and the momentum are kept there too.
//!
//! The new particles' lasting `id`s are their order, and the set constant [`REMESHINGS`]
//! counts the remeshings (what follows particles between snapshots, FTLE, refuses a span
//! with one). The steps since the last remeshing are a constant of the set,
//! [`STEPS_SINCE_REMESH`], so that a snapshot holds them and a restart remeshes at the steps
//! the first run did; the
//! positions the neighbour lists were built at ([`LISTED_POSITION`]) are voided, so the
//! next list is built afresh for the new particles.

mod lattice;
mod smagorinsky;

pub use lattice::{Lattice, WalledBox};
pub use smagorinsky::MeshSmagorinsky;

use crate::analysis::mesh::{Amount, Deposit, periodic_lattice};
use crate::dsl::{EquationInfo, LISTED_POSITION, Stage, System};
use crate::error::{Result, SphError};
use crate::particles::{ParticleSet, PropertyData, names};
use crate::types::{Tensor, Vector};

/// The set constant that counts the steps since the last remeshing.
pub const STEPS_SINCE_REMESH: &str = "steps_since_remesh";

/// The set constant that sums the time steps since the last remeshing (the time the mesh
/// Smagorinsky diffusion acts for).
pub const TIME_SINCE_REMESH: &str = "time_since_remesh";

/// The set constant that counts the remeshings, so that what follows particles from snapshot
/// to snapshot (FTLE) can tell when they were replaced.
pub const REMESHINGS: &str = "remeshings";

/// The lasting identity of a particle, which a remeshing gives afresh (the nodes' order).
const ID: &str = "id";

/// Nodes whose mass is below this fraction of the mean particle mass are dropped: they lie
/// beyond the fluid's reach (M4′ reaches 2Δ).
const EMPTY_NODE: f64 = 1e-9;

/// The after-step stage that remeshes the set `set` onto a lattice of spacing `dx` every
/// `every` steps.
pub struct Remesh<const D: usize> {
    name: String,
    set: String,
    every: u64,
    dx: f64,
    walls: Option<WalledBox<D>>,
    bodies: Vec<String>,
    smagorinsky: Option<f64>,
}

impl<const D: usize> Remesh<D> {
    /// Remeshes `set` onto the lattice of spacing `dx` every `every` (≥ 1) steps, in a domain
    /// periodic along every axis.
    pub fn new(set: &str, every: u64, dx: f64) -> Self {
        Remesh {
            name: format!("{set} remeshing"),
            set: set.into(),
            every,
            dx,
            walls: None,
            bodies: Vec::new(),
            smagorinsky: None,
        }
    }

    /// The same with the solid sets `bodies` inside the domain: no node they cover gets a
    /// particle ([`Lattice::covered`]).
    pub fn around(self, bodies: Vec<String>) -> Self {
        Remesh { bodies, ..self }
    }

    /// The same with Obeidat & Bordas's mesh Smagorinsky diffusion of constant `cs` at each
    /// remeshing ([`MeshSmagorinsky`]).
    pub fn with_mesh_smagorinsky(self, cs: f64) -> Self {
        Remesh { smagorinsky: Some(cs), ..self }
    }

    /// The same in a domain where the set fills `walls`, a box with plane walls across its
    /// bounded axes.
    pub fn within(self, walls: WalledBox<D>) -> Self {
        Remesh { walls: Some(walls), ..self }
    }

    /// The lattice: the periodic domain's, or the walled box's, in cells of about `dx`.
    fn lattice(&self, system: &System<D>) -> Result<Lattice<D>> {
        let refuse = |reason: String| SphError::BadSetting { what: "--remesh-every".into(), reason };
        if self.every == 0 {
            return Err(refuse("0 steps: remeshing needs a period of at least one step".into()));
        }
        match &self.walls {
            Some(walls) => Lattice::walled(system.domain(), *walls, self.dx)
                .map_err(|reason| refuse(format!("remeshing in the walled box: {reason}"))),
            None => periodic_lattice(system.domain(), self.dx).map(Lattice::periodic).map_err(|reason| {
                refuse(format!(
                    "remeshing needs a periodic lattice, or a box with plane walls the case names, and {reason}"
                ))
            }),
        }
    }
}

impl<const D: usize> Stage<D> for Remesh<D> {
    fn whole_field_because(&self) -> Option<String> {
        Some("it replaces the particles by a lattice of the whole box".into())
    }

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
        self.lattice(system)?;
        system.particles().get(&self.set)?.scalar(names::MASS)?;
        for body in &self.bodies {
            system.particles().get(body)?.vector(names::POSITION)?;
        }
        Ok(())
    }

    fn run(&mut self, system: &mut System<D>, _: f64, dt: f64) -> Result<()> {
        let set = system.particles_mut().get_mut(&self.set)?;
        let first = |set: &ParticleSet<D>, name: &str| set.constant(name).and_then(|c| c.first().copied());
        let steps = first(set, STEPS_SINCE_REMESH).unwrap_or(0.0) as u64 + 1;
        let elapsed = first(set, TIME_SINCE_REMESH).unwrap_or(0.0) + dt;
        if steps < self.every {
            set.set_constant(STEPS_SINCE_REMESH, vec![steps as f64]);
            set.set_constant(TIME_SINCE_REMESH, vec![elapsed]);
            return Ok(());
        }
        set.set_constant(STEPS_SINCE_REMESH, vec![0.0]);
        set.set_constant(TIME_SINCE_REMESH, vec![0.0]);
        let remeshings = first(set, REMESHINGS).unwrap_or(0.0) + 1.0;
        set.set_constant(REMESHINGS, vec![remeshings]);
        let diffusion = self.smagorinsky.map(|cs| MeshSmagorinsky { cs, tau: elapsed });
        let lattice = self.lattice(system)?;
        let mut solids = Vec::new();
        for body in &self.bodies {
            solids.extend_from_slice(system.particles().get(body)?.vector(names::POSITION)?);
        }
        let set = system.particles_mut().get_mut(&self.set)?;
        remesh_around(set, &lattice, &solids, diffusion)?;
        system.update_neighbours()
    }
}

/// Replaces the particles of `set` by the nodes of `lattice` that carry mass (module doc).
pub fn remesh<const D: usize>(set: &mut ParticleSet<D>, lattice: &Lattice<D>) -> Result<()> {
    remesh_around(set, lattice, &[], None)
}

/// As [`remesh`], with bodies whose particles are at `solids`: no node they cover gets a
/// particle, and what the fluid spread onto it goes to a fluid node nearby
/// ([`Lattice::covered`]); and with the velocity on the lattice diffused by `diffusion`, if
/// any.
pub fn remesh_around<const D: usize>(
    set: &mut ParticleSet<D>,
    lattice: &Lattice<D>,
    solids: &[Vector<D>],
    diffusion: Option<MeshSmagorinsky>,
) -> Result<()> {
    let m = set.scalar(names::MASS)?.to_vec();
    if m.is_empty() {
        return Ok(());
    }
    let x = lattice.inside(set.vector(names::POSITION)?);
    let grid = lattice.grid();
    // Binned once for the mass and every property.
    let deposit = Deposit::new(grid, &x)?;
    let mut nodes = deposit.of(&m, 0.0)?;
    // Each property carried: its value where it is the same at every particle (kept exactly),
    // or Σ m q on the nodes.
    let names: Vec<String> = set
        .properties()
        .map(|(name, _)| name.to_string())
        .filter(|name| ![names::POSITION, names::MASS, LISTED_POSITION, ID].contains(&name.as_str()))
        .collect();
    lattice.fold(&mut nodes, 0.0);
    let mean = m.iter().sum::<f64>() / m.len() as f64;
    let covered = if solids.is_empty() {
        Vec::new()
    } else {
        let mut count = deposit.of(&vec![1.0; m.len()], 0.0)?;
        lattice.fold(&mut count, 0.0);
        lattice.covered(solids, &count, &nodes, EMPTY_NODE * mean)?
    };
    lattice.uncover(&mut nodes, &covered, 0.0);
    let on_nodes = Transfer { deposit: &deposit, lattice, covered: &covered, m: &m };
    let mut carried = Vec::new();
    for name in &names {
        carried.push(match set.data(name)? {
            PropertyData::Scalar(q) => Carried::Scalar(on_nodes.amounts(q, 0.0)?),
            PropertyData::Vector(q) => Carried::Vector(on_nodes.amounts(q, Vector::zeros())?),
            PropertyData::Tensor(q) => Carried::Tensor(on_nodes.amounts(q, Tensor::zeros())?),
        });
    }
    // A covered node's mass is 0 now: the filter drops it.
    let kept: Vec<usize> = (0..grid.len()).filter(|&g| lattice.is_inside(g) && nodes[g] > EMPTY_NODE * mean).collect();
    let mut columns = vec![
        (names::POSITION.to_string(), PropertyData::Vector(kept.iter().map(|&g| grid.point_linear(g)).collect())),
        (names::MASS.to_string(), PropertyData::Scalar(kept.iter().map(|&g| nodes[g]).collect())),
    ];
    if set.data(ID).is_ok() {
        // New particles: an average of the old ones' ids would be no identity at all.
        columns.push((ID.to_string(), PropertyData::Scalar((0..kept.len()).map(|k| k as f64).collect())));
    }
    if set.data(LISTED_POSITION).is_ok() {
        // Void: the next neighbour list is built afresh.
        columns.push((LISTED_POSITION.to_string(), PropertyData::Vector(vec![Vector::repeat(f64::NAN); kept.len()])));
    }
    for (name, amounts) in names.into_iter().zip(carried) {
        let column = match amounts {
            Carried::Scalar(q) => PropertyData::Scalar(q.at(&kept, &nodes)),
            Carried::Vector(q) => {
                let mut values = q.at(&kept, &nodes);
                if let Some(diffusion) = diffusion
                    && name == names::VELOCITY
                {
                    diffusion.diffuse(lattice, &kept, &mut values);
                }
                PropertyData::Vector(values)
            }
            Carried::Tensor(q) => PropertyData::Tensor(q.at(&kept, &nodes)),
        };
        columns.push((name, column));
    }
    let len = set.len();
    if kept.len() > len {
        set.add_particles(kept.len() - len);
    } else if kept.len() < len {
        set.remove_particles(&(kept.len()..len).collect::<Vec<_>>())?;
    }
    set.tags_mut().fill(crate::particles::Tag::Real);
    for (name, column) in columns {
        match column {
            PropertyData::Scalar(values) => set.set_scalar(&name, values)?,
            PropertyData::Vector(values) => set.set_vector(&name, values)?,
            PropertyData::Tensor(values) => set.set_tensor(&name, values)?,
        };
    }
    Ok(())
}

/// A property on the way to the nodes.
enum Carried<const D: usize> {
    Scalar(Amounts<f64>),
    Vector(Amounts<Vector<D>>),
    Tensor(Amounts<Tensor<D>>),
}

/// A property's value at every node: one value, or Σ_p m_p q_p W_gp per node.
enum Amounts<T> {
    Uniform(T),
    OnNodes(Vec<T>),
}

impl<T: Amount> Amounts<T> {
    /// The values at the nodes `kept` of mass `nodes`: q_g = Σ m q W / m_g.
    fn at(self, kept: &[usize], nodes: &[f64]) -> Vec<T> {
        match self {
            Amounts::Uniform(q) => vec![q; kept.len()],
            Amounts::OnNodes(sums) => kept.iter().map(|&g| sums[g] * (1.0 / nodes[g])).collect(),
        }
    }
}

/// What takes a property of the particles to the nodes: their binning, the lattice's walls and
/// the nodes bodies cover, and the particles' masses.
struct Transfer<'a, const D: usize> {
    deposit: &'a Deposit<'a, D>,
    lattice: &'a Lattice<D>,
    covered: &'a [(usize, Option<usize>)],
    m: &'a [f64],
}

impl<const D: usize> Transfer<'_, D> {
    /// The property `values` as [`Amounts`]: uniform where every particle has the same value,
    /// otherwise Σ m q deposited, folded at the walls and moved off the covered nodes, as the
    /// mass was.
    fn amounts<T: Amount + PartialEq>(&self, values: &[T], zero: T) -> Result<Amounts<T>> {
        if let Some(first) = values.first()
            && values.iter().all(|v| v == first)
        {
            return Ok(Amounts::Uniform(*first));
        }
        let weighted: Vec<T> = values.iter().zip(self.m).map(|(q, m)| *q * *m).collect();
        let mut sums = self.deposit.of(&weighted, zero)?;
        self.lattice.fold(&mut sums, zero);
        self.lattice.uncover(&mut sums, self.covered, zero);
        Ok(Amounts::OnNodes(sums))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::Grid;
    use crate::analysis::mesh::deposit;
    use crate::analysis::synthetic::jittered_lattice;
    use crate::nnps::Domain;
    use crate::particles::{Particles, PropertyKind};
    use std::f64::consts::PI;

    /// A set of equal masses at `x`, with velocity `v` of x, ρ = 1 and h = dx.
    fn fluid(x: Vec<Vector<2>>, dx: f64, v: impl Fn(&Vector<2>) -> Vector<2>) -> ParticleSet<2> {
        let n = x.len();
        let mut set = ParticleSet::new("fluid", n);
        let velocity: Vec<Vector<2>> = x.iter().map(v).collect();
        set.set_vector("x", x).unwrap();
        set.set_vector("v", velocity).unwrap();
        set.set_scalar("m", vec![dx * dx; n]).unwrap();
        set.set_scalar("rho", vec![1.0; n]).unwrap();
        set.set_scalar("h", vec![dx; n]).unwrap();
        set
    }

    fn totals(set: &ParticleSet<2>) -> (f64, Vector<2>) {
        let (m, v) = (set.scalar("m").unwrap(), set.vector("v").unwrap());
        (m.iter().sum(), m.iter().zip(v).map(|(m, v)| v * *m).sum())
    }

    #[test]
    fn mass_and_momentum_are_kept_to_round_off() {
        let n = 16;
        let dx = 1.0 / n as f64;
        let x = jittered_lattice::<2>(n, Vector::zeros(), 1.0, 0.5, 5).unwrap();
        let mut set = fluid(x, dx, |p| Vector::<2>::new((7.0 * p.y).sin() + 0.3, p.x * p.x - 0.2));
        // Unequal masses.
        for (k, m) in set.scalar_mut("m").unwrap().iter_mut().enumerate() {
            *m *= 1.0 + 0.3 * ((k * 37 % 11) as f64 / 11.0);
        }
        let (mass, momentum) = totals(&set);
        remesh(&mut set, &Lattice::periodic(Grid::<2>::cube(n, 0.0, 1.0, true).unwrap())).unwrap();
        let (after_mass, after_momentum) = totals(&set);
        assert_eq!(set.len(), n * n);
        assert!((after_mass / mass - 1.0).abs() < 1e-14, "{mass} → {after_mass}");
        assert!((after_momentum - momentum).norm() < 1e-14 * mass, "{momentum} → {after_momentum}");
    }

    #[test]
    fn a_uniform_flow_is_unchanged_exactly() {
        let n = 12;
        let dx = 1.0 / n as f64;
        let x = jittered_lattice::<2>(n, Vector::zeros(), 1.0, 0.5, 2).unwrap();
        let uniform = Vector::<2>::new(0.4, -1.1);
        let mut set = fluid(x, dx, |_| uniform);
        remesh(&mut set, &Lattice::periodic(Grid::<2>::cube(n, 0.0, 1.0, true).unwrap())).unwrap();
        assert!(set.vector("v").unwrap().iter().all(|v| *v == uniform));
        assert!(set.scalar("h").unwrap().iter().all(|h| *h == dx));
        assert!(set.scalar("rho").unwrap().iter().all(|rho| *rho == 1.0));
    }

    #[test]
    fn a_smooth_field_is_carried_with_third_order_error() {
        // Particles on a lattice shifted off the nodes carry q; the nodes' values against q
        // there: the error falls by 2³ when Δ halves (M4′ reproduces quadratics).
        let q = |p: &Vector<2>| (2.0 * PI * p.x).sin() * (2.0 * PI * p.y).cos();
        let error = |n: usize| {
            let dx = 1.0 / n as f64;
            let shift = Vector::<2>::new(0.3 * dx, 0.6 * dx);
            let x: Vec<Vector<2>> =
                (0..n * n).map(|k| Vector::<2>::new((k % n) as f64, (k / n) as f64) * dx + shift).collect();
            let mut set = fluid(x, dx, |_| Vector::zeros());
            let values: Vec<f64> = set.vector("x").unwrap().iter().map(q).collect();
            set.set_scalar("q", values).unwrap();
            remesh(&mut set, &Lattice::periodic(Grid::<2>::cube(n, 0.0, 1.0, true).unwrap())).unwrap();
            let (x, values) = (set.vector("x").unwrap(), set.scalar("q").unwrap());
            x.iter().zip(values).map(|(x, v)| (v - q(x)).abs()).fold(0.0, f64::max)
        };
        let (coarse, fine) = (error(16), error(32));
        assert!(coarse / fine > 7.0, "errors {coarse:e} and {fine:e}: order {:.2}", (coarse / fine).log2());
    }

    #[test]
    fn a_strip_of_fluid_remeshes_to_the_nodes_it_reaches() {
        // Fluid in 0.25 ≤ y < 0.5 of a periodic box: the nodes within 2Δ of it carry mass,
        // the others are dropped, and the set shrinks to them. The row of nodes just beyond
        // each edge gets M4′'s negative lobe, a negative mass, and is dropped too: the mass
        // kept is the total less that (why bounded and free-surface flows are not remeshed
        // yet).
        let n = 16;
        let dx = 1.0 / n as f64;
        let x: Vec<Vector<2>> = jittered_lattice::<2>(n, Vector::zeros(), 1.0, 0.0, 1)
            .unwrap()
            .into_iter()
            .filter(|p| (0.25..0.5).contains(&p.y))
            .collect();
        let count = x.len();
        let mut set = fluid(x, dx, |_| Vector::<2>::new(1.0, 0.0));
        set.add_property("extra", PropertyKind::Tensor).unwrap();
        let (mass, _) = totals(&set);
        let grid = Grid::<2>::cube(n, 0.0, 1.0, true).unwrap();
        let nodes = deposit(&grid, set.vector("x").unwrap(), set.scalar("m").unwrap(), 0.0).unwrap();
        let negative: f64 = nodes.iter().filter(|&&m| m <= EMPTY_NODE * dx * dx).sum();
        assert!(negative < 0.0);
        remesh(&mut set, &Lattice::periodic(grid)).unwrap();
        let y: Vec<f64> = set.vector("x").unwrap().iter().map(|p| p.y).collect();
        assert!(set.len() > count && set.len() < n * n, "{count} particles → {}", set.len());
        assert!(y.iter().all(|y| (0.25 - 2.0 * dx..0.5 + 2.0 * dx).contains(y)));
        assert!((totals(&set).0 - (mass - negative)).abs() < 1e-14 * mass);
        assert_eq!(set.tensor("extra").unwrap().len(), set.len());
    }

    fn system(set: ParticleSet<2>, periodic: bool) -> System<2> {
        let mut particles = Particles::new();
        particles.add(set).unwrap();
        let domain = Domain::new(Vector::zeros(), Vector::repeat(1.0), [periodic; 2]).unwrap();
        System::new(particles, domain, 3.0).unwrap()
    }

    #[test]
    fn the_stage_remeshes_every_n_steps_and_counts_in_the_set() {
        let n = 8;
        let dx = 1.0 / n as f64;
        let x = jittered_lattice::<2>(n, Vector::zeros(), 1.0, 0.5, 9).unwrap();
        let mut sys = system(fluid(x.clone(), dx, |_| Vector::zeros()), true);
        let mut stage = Remesh::<2>::new("fluid", 3, dx);
        stage.check(&mut sys).unwrap();
        let on_nodes = |sys: &System<2>| {
            sys.particles()
                .get("fluid")
                .unwrap()
                .vector("x")
                .unwrap()
                .iter()
                .all(|p| p.iter().all(|c| ((c / dx) - (c / dx).round()).abs() < 1e-12))
        };
        for step in 1..=3 {
            stage.run(&mut sys, 0.0, 0.0).unwrap();
            let count = sys.particles().get("fluid").unwrap().constant(STEPS_SINCE_REMESH).unwrap()[0];
            assert_eq!((count, on_nodes(&sys)), if step < 3 { (step as f64, false) } else { (0.0, true) });
        }
    }

    /// The unit square with walls on every side, in a domain of two wall layers around it.
    fn walled_square(n: usize) -> (Domain<2>, WalledBox<2>) {
        let t = 2.0 / n as f64;
        let domain = Domain::new(Vector::repeat(-t), Vector::repeat(1.0 + t), [false; 2]).unwrap();
        (domain, WalledBox { lo: Vector::zeros(), hi: Vector::repeat(1.0) })
    }

    #[test]
    fn in_a_walled_box_mass_and_momentum_are_kept_and_the_nodes_are_the_cells_centres() {
        // Jittered particles fill the walled square; some sit beyond a wall. What M4′ spreads
        // beyond the walls is folded back: every cell gets a particle, none lies outside,
        // and the totals are kept to round-off (the fold is even: remeshing exerts no force).
        let n = 16;
        let dx = 1.0 / n as f64;
        let mut x = jittered_lattice::<2>(n, Vector::zeros(), 1.0, 0.5, 3).unwrap();
        x[0] = Vector::<2>::new(-0.2 * dx, 0.3 * dx);
        let mut set = fluid(x, dx, |p| Vector::<2>::new(p.y * (1.0 - p.y), 0.3 * p.x));
        let (mass, momentum) = totals(&set);
        let (domain, walls) = walled_square(n);
        remesh(&mut set, &Lattice::walled(&domain, walls, dx).unwrap()).unwrap();
        let (after_mass, after_momentum) = totals(&set);
        assert_eq!(set.len(), n * n);
        assert!((after_mass / mass - 1.0).abs() < 1e-14, "{mass} → {after_mass}");
        assert!((after_momentum - momentum).norm() < 1e-14 * mass, "{momentum} → {after_momentum}");
        let centred = |c: f64| ((c / dx - 0.5) - (c / dx - 0.5).round()).abs() < 1e-12 && (0.0..1.0).contains(&c);
        assert!(set.vector("x").unwrap().iter().all(|p| p.iter().all(|&c| centred(c))));
        // The first row next to the floor has its whole share of mass, not M4′'s lobe short.
        let floor: Vec<f64> = set
            .vector("x")
            .unwrap()
            .iter()
            .zip(set.scalar("m").unwrap())
            .filter(|(p, _)| p.y < dx)
            .map(|(_, m)| m / (dx * dx))
            .collect();
        assert!(floor.iter().all(|m| (0.6..1.4).contains(m)), "{floor:?}");
    }

    #[test]
    fn the_cells_centres_of_a_walled_box_are_a_fixed_point() {
        // The lattice the cases start from: remeshing changes nothing (M4′ interpolates: its
        // weight is 1 at its node and 0 at the others, images included).
        let n = 12;
        let dx = 1.0 / n as f64;
        let x: Vec<Vector<2>> =
            (0..n * n).map(|k| Vector::<2>::new((k % n) as f64 + 0.5, (k / n) as f64 + 0.5) * dx).collect();
        let mut set = fluid(x.clone(), dx, |p| Vector::<2>::new((3.0 * p.y).sin(), p.x * p.y));
        let v = set.vector("v").unwrap().to_vec();
        let (domain, walls) = walled_square(n);
        remesh(&mut set, &Lattice::walled(&domain, walls, dx).unwrap()).unwrap();
        for ((p, q), (p0, q0)) in set.vector("x").unwrap().iter().zip(set.vector("v").unwrap()).zip(x.iter().zip(&v)) {
            assert!((p - p0).norm() < 1e-14 && (q - q0).norm() < 1e-13, "{p} {q} against {p0} {q0}");
        }
        assert!(set.scalar("m").unwrap().iter().all(|m| (m / (dx * dx) - 1.0).abs() < 1e-13));
    }

    #[test]
    fn a_channel_is_periodic_along_x_and_walled_across() {
        // Periodic x, walls at y = 0 and 0.5: the lattice's nodes along x at the period's,
        // across at the cells' centres; mass kept.
        let (nx, ny) = (16, 8);
        let dx = 1.0 / nx as f64;
        let x: Vec<Vector<2>> = jittered_lattice::<2>(nx, Vector::zeros(), 1.0, 0.4, 7)
            .unwrap()
            .into_iter()
            .filter(|p| p.y < 0.5)
            .collect();
        let mut set = fluid(x, dx, |p| Vector::<2>::new(p.y * (0.5 - p.y), 0.0));
        let (mass, _) = totals(&set);
        let domain = Domain::new(Vector::<2>::new(0.0, -0.2), Vector::<2>::new(1.0, 0.7), [true, false]).unwrap();
        let walls = WalledBox { lo: Vector::zeros(), hi: Vector::<2>::new(1.0, 0.5) };
        remesh(&mut set, &Lattice::walled(&domain, walls, dx).unwrap()).unwrap();
        assert_eq!(set.len(), nx * ny);
        assert!((totals(&set).0 / mass - 1.0).abs() < 1e-14);
        assert!(set.vector("x").unwrap().iter().all(|p| (0.0..0.5).contains(&p.y)));
        let bad = Lattice::walled(&domain, WalledBox { lo: Vector::zeros(), hi: Vector::<2>::new(1.0, 0.47) }, dx);
        assert!(bad.err().unwrap().contains("not a whole number of cells"));
    }

    #[test]
    fn a_body_inside_the_box_gets_no_particle_and_what_it_covers_goes_to_the_fluid() {
        // A disc of solid particles (rings, as the cases build them) in the walled square,
        // jittered fluid around it: no node inside the disc is given a particle, the mass and
        // momentum are kept, and without the disc the same fluid reaches into the hole.
        let n = 20;
        let dx = 1.0 / n as f64;
        let (centre, radius) = (Vector::<2>::new(0.52, 0.47), 0.2);
        let mut solids = Vec::new();
        for ring in 0..4 {
            let r = radius - (ring as f64 + 0.5) * dx;
            let count = (2.0 * PI * r / dx).round().max(1.0) as usize;
            for k in 0..count {
                let angle = 2.0 * PI * k as f64 / count as f64;
                solids.push(centre + Vector::<2>::new(angle.cos(), angle.sin()) * r);
            }
        }
        let x: Vec<Vector<2>> = jittered_lattice::<2>(n, Vector::zeros(), 1.0, 0.3, 4)
            .unwrap()
            .into_iter()
            .filter(|p| (p - centre).norm() > radius)
            .collect();
        let mut set = fluid(x, dx, |p| Vector::<2>::new(p.y - 0.5, 0.5 - p.x));
        let (mass, momentum) = totals(&set);
        let (domain, walls) = walled_square(n);
        let lattice = Lattice::walled(&domain, walls, dx).unwrap();
        let mut filled = set.clone();
        remesh_around(&mut set, &lattice, &solids, None).unwrap();
        let (after_mass, after_momentum) = totals(&set);
        assert!((after_mass / mass - 1.0).abs() < 1e-14, "{mass} → {after_mass}");
        assert!((after_momentum - momentum).norm() < 1e-14 * mass, "{momentum} → {after_momentum}");
        let nearest = set.vector("x").unwrap().iter().map(|p| (p - centre).norm()).fold(f64::MAX, f64::min);
        assert!(nearest > radius - 0.5 * dx, "a particle {nearest} from the centre");
        remesh(&mut filled, &lattice).unwrap();
        assert!(filled.len() > set.len(), "{} without the disc, {} with it", filled.len(), set.len());
    }

    #[test]
    fn bad_settings_are_errors_that_say_why() {
        let x = jittered_lattice::<2>(8, Vector::zeros(), 1.0, 0.0, 1).unwrap();
        let mut bounded = system(fluid(x.clone(), 0.125, |_| Vector::zeros()), false);
        let e = Remesh::<2>::new("fluid", 5, 0.125).check(&mut bounded).unwrap_err().to_string();
        assert!(e.contains("not periodic along every axis"), "{e}");
        let mut periodic = system(fluid(x, 0.125, |_| Vector::zeros()), true);
        let e = Remesh::<2>::new("fluid", 0, 0.125).check(&mut periodic).unwrap_err().to_string();
        assert!(e.contains("at least one step"), "{e}");
        let e = Remesh::<2>::new("fluid", 1, 0.5).check(&mut periodic).unwrap_err().to_string();
        assert!(e.contains("at least 4"), "{e}");
    }
}
