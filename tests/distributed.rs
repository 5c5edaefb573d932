//! Issue 21's promise for a run over several ranks, with ranks as threads (the machinery MPI
//! drives, without MPI): EDAC on tgv2d and tgv3d through the solver on 2 and 3 ranks is the
//! one-rank run to round-off, keeps every particle and the momentum, and is bit-identical from
//! run to run on the same number of ranks.

use std::thread;

use schemes::SchemeName;
use sph::case::Case;
use sph::cases::tgv2d::TaylorGreen2d;
use sph::cases::tgv3d::TaylorGreen3d;
use sph::driver::{Settings, fluid_parameters};
use sph_runtime::distributed::{Communicator, GLOBAL_INDEX, InProcess, Partition};
use sph_runtime::dsl::System;
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::solver::{HALO, Solver};
use sph_runtime::{ParticleSet, Tag, Vector};

/// A rank's solver for `case` with EDAC, from the whole set every rank makes alike; numbered
/// by [`GLOBAL_INDEX`] so that a run without ranks can be compared particle by particle.
fn solver<const D: usize>(case: &dyn Case<D>, communicator: Option<Box<dyn Communicator>>) -> Solver<D>
where
    QuinticSpline: sph_runtime::Kernel<D>,
{
    let settings = Settings::new(1.0);
    let fluid = case.fluid();
    let parameters = fluid_parameters(&fluid, case.time_step(), &settings);
    let scheme = schemes::build(SchemeName::Edac, &parameters, QuinticSpline, None);
    let mut particles = case.particles().unwrap();
    scheme.add_properties(&mut particles).unwrap();
    let set = particles.get_mut(&fluid.set).unwrap();
    set.set_scalar(GLOBAL_INDEX, (0..set.len()).map(|i| i as f64).collect()).unwrap();
    let mut system = System::new(particles, case.domain().unwrap(), settings.kernel.radius_scale()).unwrap();
    let skin = settings.skin * fluid.h;
    system.set_neighbour_skin(skin).unwrap();
    let partition = communicator.map(|c| Partition::new(c, &mut system, skin).unwrap());
    let mut solver = Solver::new(system, scheme).unwrap();
    if let Some(partition) = partition {
        solver.distribute(Box::new(partition));
    }
    solver
}

/// The fluid after `steps` steps, by global index: gathered on rank 0 over `ranks` ranks, or
/// from one solver without ranks (`ranks` 0).
fn fluid_after<const D: usize>(case: &(dyn Case<D> + Sync), ranks: usize, steps: u64) -> ParticleSet<D>
where
    QuinticSpline: sph_runtime::Kernel<D>,
{
    let run = |communicator: Option<Box<dyn Communicator>>| {
        let mut solver = solver(case, communicator);
        for _ in 0..steps {
            solver.step(f64::INFINITY).unwrap();
        }
        match solver.exchange() {
            Some(exchange) => exchange.gather(&solver.system).unwrap().get("fluid").unwrap().clone(),
            None => {
                let mut fluid = solver.system.particles().get("fluid").unwrap().clone();
                let gid = fluid.scalar(GLOBAL_INDEX).unwrap().to_vec();
                let mut order: Vec<usize> = (0..gid.len()).collect();
                order.sort_by(|&a, &b| gid[a].total_cmp(&gid[b]));
                fluid.permute(&order).unwrap();
                fluid.remove_property(GLOBAL_INDEX).unwrap();
                fluid
            }
        }
    };
    if ranks == 0 {
        return run(None);
    }
    thread::scope(|scope| {
        let handles: Vec<_> = InProcess::ranks(ranks)
            .into_iter()
            .map(|c| scope.spawn(move || run(Some(Box::new(c) as Box<dyn Communicator>))))
            .collect();
        let fluids: Vec<ParticleSet<D>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
        assert!(fluids.iter().all(|f| f == &fluids[0]), "the ranks gathered different particles");
        fluids.into_iter().next().unwrap()
    })
}

/// The largest difference of `property` between the sets, over its largest magnitude.
fn relative_difference<const D: usize>(a: &ParticleSet<D>, b: &ParticleSet<D>, property: &str) -> f64 {
    let (a, b) = (a.data(property).unwrap().to_flat(), b.data(property).unwrap().to_flat());
    let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter().zip(&b).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs())) / scale
}

fn momentum<const D: usize>(fluid: &ParticleSet<D>) -> Vector<D> {
    let (v, m) = (fluid.vector("v").unwrap(), fluid.scalar("m").unwrap());
    v.iter().zip(m).fold(Vector::zeros(), |p, (v, m)| p + v * *m)
}

fn same_as_one_rank<const D: usize>(case: &(dyn Case<D> + Sync), steps: u64, bound: f64)
where
    QuinticSpline: sph_runtime::Kernel<D>,
{
    let alone = fluid_after(case, 0, steps);
    for ranks in [1, 2, 3] {
        let spread = fluid_after(case, ranks, steps);
        assert_eq!(spread.len(), alone.len(), "{ranks} ranks");
        assert_eq!(spread.properties().collect::<Vec<_>>(), alone.properties().collect::<Vec<_>>());
        for property in ["x", "v", "p", "rho"] {
            let difference = relative_difference(&spread, &alone, property);
            assert!(difference < bound, "{ranks} ranks, {property}: {difference:e}");
        }
        let drift = (momentum(&spread) - momentum(&alone)).norm();
        assert!(drift < 1e-12, "{ranks} ranks: momentum {drift:e} from the one-rank run's");
    }
    let (a, b) = (fluid_after(case, 2, steps), fluid_after(case, 2, steps));
    assert!(a == b, "two runs on 2 ranks differ");
}

#[test]
fn tgv2d_on_ranks_is_the_one_rank_run_to_round_off() {
    same_as_one_rank::<2>(&TaylorGreen2d::new(24, 100.0), 40, 1e-11);
}

#[test]
fn tgv3d_on_ranks_is_the_one_rank_run_to_round_off() {
    same_as_one_rank::<3>(&TaylorGreen3d { nx: 10, re: 1600.0, hdx: 1.0, c0: 10.0 }, 10, 1e-11);
}

#[test]
fn particles_migrate_and_the_halo_is_a_share_of_the_owned() {
    let case = TaylorGreen2d::new(24, 100.0);
    let traffic = thread::scope(|scope| {
        let handles: Vec<_> = InProcess::ranks(2)
            .into_iter()
            .map(|c| {
                let case = &case;
                scope.spawn(move || {
                    let mut solver = solver::<2>(case, Some(Box::new(c)));
                    let first = solver.exchange().unwrap().traffic();
                    for _ in 0..40 {
                        solver.step(f64::INFINITY).unwrap();
                    }
                    let fluid = solver.system.particles().get("fluid").unwrap();
                    let remote = fluid.tags().iter().filter(|&&t| t == Tag::Remote).count();
                    let last = solver.exchange().unwrap().traffic();
                    (first, last, fluid.len() - remote, remote, solver.timings().clone())
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect::<Vec<_>>()
    });
    let owned: usize = traffic.iter().map(|t| t.2).sum();
    assert_eq!(owned, 24 * 24);
    assert!(traffic.iter().map(|t| t.1.migrated).sum::<u64>() > 0, "no particle changed rank in 40 steps");
    for (first, last, own, remote, timings) in &traffic {
        assert_eq!(first.replans, 1);
        assert!(last.replans > 1 && last.exchanges > 40, "{last:?}");
        // Two slabs of 12 columns in a periodic box: a halo of about 2 × 3.25 columns each.
        let share = *remote as f64 / *own as f64;
        assert!((0.4..0.7).contains(&share), "halo {remote} for {own} owned");
        assert!(timings.parts().iter().any(|(part, _)| part == HALO));
    }
}
