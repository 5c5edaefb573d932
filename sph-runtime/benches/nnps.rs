//! Benchmark of the neighbour search, on the setting of PySPH's Taylor–Green case: a jittered
//! lattice in the periodic unit box, h = Δx and the quintic spline (support 3h), for 10^4,
//! 10^5 and 10^6 particles in 2D and 3D, each on 1 and 2 threads, one right after the other:
//!
//! - `rebuild`: binning and reordering of a fluid set with 8 properties, repeated on one warm
//!   set as in a simulation: before each rebuild (untimed) every particle moves by its
//!   velocity `v` (random, up to 0.05 Δx per axis), forward before even rebuilds and back
//!   before odd ones, so each rebuild genuinely reorders (a few per cent of the particles
//!   change cell) while the distribution stays that of the jittered lattice, and the set and
//!   the search reuse their memory from one rebuild to the next, as they do in a run;
//! - `list`: building the neighbour list of the fluid with itself into a reused list, as a
//!   solver does once per stage (`list_fresh`: into a new list, the allocation included);
//! - `traverse`: a summation density, Σ_j W(r_ij, h_i), over the neighbour list of every
//!   particle, parallel over destinations (throughput in pairs).
//!
//! After the criterion groups of each size, a paired check alternates 1 and 2 threads on each
//! task and prints the best and the median time of each and their ratios, the 2-thread
//! speed-up: on a machine shared with other jobs, interleaved runs give the fairest ratio, and
//! the list's and the traversal's, measured right after, show what the machine gave two
//! threads at that moment. Rebuilds run five in a row per round; the first, after the pool
//! sat idle, is reported apart, since it also pays for waking the pool's sleeping worker.
//! Beside the rebuild, a `copy` control does what bounds a memory-bound pass: after the same
//! move, a plain parallel copy of every property of the set (the bytes a reordering gathers,
//! without the gather's indexing), in tasks of a reordering's size. Its speed-up is what the
//! memory system gave a second thread at that moment.
//! First of all, the bench prints how long a sleeping worker thread takes to start on new
//! work (`wake latency`).
//!
//! `cargo bench -p sph-runtime --bench nnps` (`-- nnps_3d` for the 3D sizes only). Under
//! `cargo test` (no `--bench` argument) only the 10^4 cases run, once each, and each paired
//! check for one round.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;
use sph_runtime::kernel::{Kernel, QuinticSpline};
use sph_runtime::nnps::{Domain, NeighbourList, NeighbourSearch};
use sph_runtime::particles::{PropertyData, reorder_chunk_len};
use sph_runtime::{ParticleSet, Particles, PropertyKind, Vector};

/// Thread counts compared.
const THREADS: [usize; 2] = [1, 2];

/// True under `cargo bench`, false under `cargo test`.
fn full_run() -> bool {
    std::env::args().any(|a| a == "--bench")
}

/// True when the criterion filter (the first argument that is not an option), if any, selects
/// something in group `name`: `-- nnps_3d` runs only the 3D sizes, also for the paired check.
fn selected(name: &str) -> bool {
    match std::env::args().skip(1).find(|a| !a.starts_with('-')) {
        Some(filter) => name.contains(&filter) || filter.starts_with(name),
        None => true,
    }
}

/// Particles per side for about 10^4, 10^5 and 10^6 particles in dimension `d`.
fn sides(d: usize) -> Vec<usize> {
    let all = if d == 2 { vec![100, 316, 1000] } else { vec![22, 46, 100] };
    if full_run() { all } else { all[..1].to_vec() }
}

/// How a paired check repeats its task: `rounds` rounds (one under `cargo test`), in each of
/// which every pool in turn runs the task `runs` times in a row.
#[derive(Clone, Copy)]
struct Repeats {
    rounds: usize,
    runs: usize,
}

/// Lists and traversals: seven rounds of one run each.
const ONCE: Repeats = Repeats { rounds: 7, runs: 1 };

/// Rebuilds: short, so more rounds, and five in a row in each. The first of a round comes
/// after the pool was idle while the other pool ran (its workers asleep); the four after it
/// come right after a rebuild, with the workers awake, as in a run, where a rebuild follows
/// the parallel sweeps of a step. Both are reported.
const REBUILDS: Repeats = Repeats { rounds: 15, runs: 5 };

/// Runs `task` (which times its own measured part) alternately on each pool as `repeats`
/// says, and prints, per pool, the best and the median time and the speed-ups of the last
/// pool over the first. With several runs in a row, those figures are of the runs after the
/// first of each round, and the medians of the first runs are printed after them.
fn paired(
    label: &str,
    pools: &[(usize, rayon::ThreadPool)],
    repeats: Repeats,
    mut task: impl FnMut() -> Duration + Send,
) {
    let Repeats { rounds, runs } = if full_run() { repeats } else { Repeats { rounds: 1, ..repeats } };
    let (mut first, mut after): (Vec<Vec<Duration>>, Vec<Vec<Duration>>) =
        (vec![Vec::new(); pools.len()], vec![Vec::new(); pools.len()]);
    for _ in 0..rounds {
        for (((_, pool), first), after) in pools.iter().zip(&mut first).zip(&mut after) {
            pool.install(|| {
                first.push(task());
                after.extend((1..runs).map(|_| task()));
            });
        }
    }
    let best_and_median = |times: &mut Vec<Duration>| {
        times.sort();
        (times[0].as_secs_f64() * 1e3, times[times.len() / 2].as_secs_f64() * 1e3)
    };
    let last = pools.len() - 1;
    let measured = if runs > 1 { &mut after } else { &mut first };
    let (best, median): (Vec<f64>, Vec<f64>) = measured.iter_mut().map(best_and_median).unzip();
    let each: Vec<String> = pools
        .iter()
        .zip(best.iter().zip(&median))
        .map(|((t, _), (best, median))| format!("{t}t {best:.3} ms (median {median:.3})"))
        .collect();
    let mut line = format!(
        "paired {label}: {}, speed-up {:.2} (of the medians {:.2})",
        each.join(", "),
        best[0] / best[last],
        median[0] / median[last]
    );
    if runs > 1 {
        let idle: Vec<f64> = first.iter_mut().map(|times| best_and_median(times).1).collect();
        let each: Vec<String> = pools.iter().zip(&idle).map(|((t, _), m)| format!("{t}t {m:.3} ms")).collect();
        line += &format!(
            "; first of {runs} after idle, medians: {}, speed-up {:.2}",
            each.join(", "),
            idle[0] / idle[last]
        );
    }
    println!("{line}");
}

/// A lattice of `side^D` particles in the periodic unit box, jittered by up to 0.1 Δx, with
/// h = Δx and the usual fluid properties, in lattice order.
fn lattice<const D: usize>(side: usize, rng: &mut Pcg64) -> Particles<D> {
    let dx = 1.0 / side as f64;
    let n = side.pow(D as u32);
    let x: Vec<Vector<D>> = (0..n)
        .map(|k| {
            Vector::from_fn(|a, _| {
                let i = (k / side.pow(a as u32)) % side;
                ((i as f64 + 0.5) + rng.random_range(-0.1..0.1)) * dx
            })
        })
        .collect();
    let mut fluid = ParticleSet::new("fluid", n);
    fluid.set_vector("x", x).unwrap();
    fluid.set_scalar("h", vec![dx; n]).unwrap();
    fluid.set_scalar("m", vec![dx.powi(D as i32); n]).unwrap();
    for name in ["rho", "p", "arho"] {
        fluid.add_property(name, PropertyKind::Scalar).unwrap();
    }
    for name in ["v", "a"] {
        fluid.add_property(name, PropertyKind::Vector).unwrap();
    }
    let mut p = Particles::new();
    p.add(fluid).unwrap();
    p
}

/// Gives every particle a random velocity of up to `step` per axis (a displacement per step).
fn set_velocities<const D: usize>(p: &mut Particles<D>, step: f64, rng: &mut Pcg64) {
    for v in p.sets_mut()[0].vector_mut("v").unwrap() {
        *v = Vector::from_fn(|_, _| rng.random_range(-step..step));
    }
}

/// A warm set that steps back and forth between rebuilds: [`WarmSet::step`] moves every
/// particle by its velocity (a time step of length 1, forward on even steps and back on odd
/// ones) and times only the rebuild that follows.
struct WarmSet<const D: usize> {
    particles: Particles<D>,
    search: NeighbourSearch<D>,
    steps: u64,
    /// The new positions, kept so that the step allocates nothing either.
    moved: Vec<Vector<D>>,
}

impl<const D: usize> WarmSet<D> {
    fn step(&mut self) -> Duration {
        self.move_particles();
        let start = Instant::now();
        self.search.rebuild(&mut self.particles).unwrap();
        start.elapsed()
    }

    /// Moves every particle by its velocity, forward on even steps and back on odd ones, on
    /// the calling thread (as the integrator does at 10^4 particles, below its parallel size).
    fn move_particles(&mut self) {
        let sign = if self.steps.is_multiple_of(2) { 1.0 } else { -1.0 };
        self.steps += 1;
        let set = &mut self.particles.sets_mut()[0];
        let (x, v) = (set.vector("x").unwrap(), set.vector("v").unwrap());
        self.moved.clear();
        self.moved.extend(x.iter().zip(v).map(|(x, v)| x + sign * v));
        set.vector_mut("x").unwrap().copy_from_slice(&self.moved);
    }

    /// [`WarmSet::step`]'s move, then a timed copy of every property of the set into `to`
    /// (copies of the set's columns, kept from one call to the next), in parallel over tasks
    /// of a reordering's size ([`reorder_chunk_len`]) that copy their particles of every column, as a
    /// reordering's tasks gather them.
    fn copy_step(&mut self, to: &mut [PropertyData<D>]) -> Duration {
        self.move_particles();
        let set = &self.particles.sets()[0];
        let chunk = reorder_chunk_len(set.len());
        let start = Instant::now();
        let mut tasks: Vec<Vec<CopyPair<'_, D>>> = (0..set.len().div_ceil(chunk)).map(|_| Vec::new()).collect();
        for (to, (name, _)) in to.iter_mut().zip(set.properties()) {
            match (to, set.data(name).unwrap()) {
                (PropertyData::Scalar(to), PropertyData::Scalar(from)) => {
                    for (task, (to, from)) in tasks.iter_mut().zip(to.chunks_mut(chunk).zip(from.chunks(chunk))) {
                        task.push(CopyPair::Scalar(to, from));
                    }
                }
                (PropertyData::Vector(to), PropertyData::Vector(from)) => {
                    for (task, (to, from)) in tasks.iter_mut().zip(to.chunks_mut(chunk).zip(from.chunks(chunk))) {
                        task.push(CopyPair::Vector(to, from));
                    }
                }
                _ => unreachable!("the bench's set has scalar and vector properties, copied by kind"),
            }
        }
        tasks.into_par_iter().for_each(|pairs| {
            for pair in pairs {
                match pair {
                    CopyPair::Scalar(to, from) => to.copy_from_slice(from),
                    CopyPair::Vector(to, from) => to.copy_from_slice(from),
                }
            }
        });
        start.elapsed()
    }
}

/// One task's chunk of one column in the copy control: where to, and from where.
enum CopyPair<'a, const D: usize> {
    Scalar(&'a mut [f64], &'a [f64]),
    Vector(&'a mut [Vector<D>], &'a [Vector<D>]),
}

/// The summation density of every particle over its neighbour list.
fn summation_density<const D: usize>(p: &Particles<D>, domain: &Domain<D>, list: &NeighbourList, rho: &mut [f64]) {
    let set = &p.sets()[0];
    let (x, h) = (set.vector("x").unwrap(), set.scalar("h").unwrap());
    let kernel = QuinticSpline;
    rho.par_iter_mut().enumerate().with_min_len(1024).for_each(|(i, rho)| {
        let (xi, hi) = (x[i], h[i]);
        let mut sum = 0.0;
        for &j in list.neighbours(i) {
            let r = domain.min_image(xi - x[j as usize]).norm();
            sum += Kernel::<D>::value(&kernel, r, hi);
        }
        *rho = sum;
    });
}

fn pools() -> Vec<(usize, rayon::ThreadPool)> {
    THREADS
        .iter()
        .map(|&t| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(t).build().unwrap();
            (t, pool)
        })
        .collect()
}

fn bench_dimension<const D: usize>(c: &mut Criterion) {
    let pools = pools();
    let kernel = QuinticSpline;
    let radius = Kernel::<D>::radius_scale(&kernel);
    for side in sides(D) {
        let n = side.pow(D as u32);
        if !selected(&format!("nnps_{D}d/{n}")) {
            continue;
        }
        let mut rng = Pcg64::seed_from_u64(side as u64);
        let domain = Domain::<D>::periodic(Vector::zeros(), Vector::repeat(1.0)).unwrap();
        let mut p = lattice::<D>(side, &mut rng);
        let mut search = NeighbourSearch::new(domain.clone(), radius).unwrap();
        search.rebuild(&mut p).unwrap();
        set_velocities(&mut p, 0.05 / side as f64, &mut rng);
        let mut warm = WarmSet { particles: p.clone(), search: search.clone(), steps: 0, moved: Vec::new() };
        warm.step();

        let mut group: BenchmarkGroup<'_, WallTime> = c.benchmark_group(format!("nnps_{D}d/{n}"));
        group.throughput(Throughput::Elements(n as u64));
        for (t, pool) in &pools {
            group.bench_function(format!("rebuild/{t}t"), |b| {
                pool.install(|| b.iter_custom(|iters| (0..iters).map(|_| warm.step()).sum()))
            });
        }
        search.rebuild(&mut p).unwrap();
        let mut list = search.neighbour_list(&p, 0, 0);
        for (t, pool) in &pools {
            group.bench_function(format!("list/{t}t"), |b| {
                pool.install(|| b.iter(|| search.neighbour_list_into(&p, 0, 0, &mut list).unwrap()))
            });
        }
        for (t, pool) in &pools {
            group.bench_function(format!("list_fresh/{t}t"), |b| {
                pool.install(|| b.iter(|| black_box(search.neighbour_list(&p, 0, 0))))
            });
        }
        group.throughput(Throughput::Elements(list.pairs() as u64));
        let mut rho = vec![0.0; n];
        for (t, pool) in &pools {
            group.bench_function(format!("traverse/{t}t"), |b| {
                pool.install(|| b.iter(|| summation_density(&p, &domain, &list, &mut rho)))
            });
        }
        let name = format!("nnps_{D}d/{n}");
        paired(&format!("{name}/rebuild"), &pools, REBUILDS, || warm.step());
        let fluid = &warm.particles.sets()[0];
        let mut copies: Vec<PropertyData<D>> =
            fluid.properties().map(|(name, _)| fluid.data(name).unwrap().clone()).collect();
        paired(&format!("{name}/copy"), &pools, REBUILDS, || warm.copy_step(&mut copies));
        search.rebuild(&mut p).unwrap();
        paired(&format!("{name}/list"), &pools, ONCE, || {
            let start = Instant::now();
            search.neighbour_list_into(&p, 0, 0, &mut list).unwrap();
            start.elapsed()
        });
        paired(&format!("{name}/traverse"), &pools, ONCE, || {
            let start = Instant::now();
            summation_density(&p, &domain, &list, &mut rho);
            start.elapsed()
        });
        // The lattice sums to about 1: a guard that the traversal computed something sensible.
        let mean = rho.iter().sum::<f64>() / n as f64 * p.sets()[0].scalar("m").unwrap()[0];
        assert!((mean - 1.0).abs() < 0.05, "mean summation density {mean}");
        println!(
            "nnps_{D}d/{n}: {} pairs ({:.1} per particle), {:?} cells",
            list.pairs(),
            list.pairs() as f64 / n as f64,
            search.cell_counts().unwrap()
        );
        group.finish();
    }
}

/// Spins for `d` (serial work that does not sleep).
fn spin(d: Duration) {
    let start = Instant::now();
    while start.elapsed() < d {
        std::hint::spin_loop();
    }
}

/// How long the second worker of a 2-thread pool takes to start on new work, after `gap` of
/// serial work on the first (after 1 ms it is asleep): the time from a `join` whose first half
/// spins 50 µs to the start of the second half on the other thread, and how often the first
/// thread ran both halves because the other had not started within the 50 µs. A rebuild that
/// follows idle time pays it once; at 10^4 particles that is a sizeable part of its 0.1-0.3 ms.
fn wake_latency() {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let trials = if full_run() { 400 } else { 10 };
    for gap in [Duration::ZERO, Duration::from_micros(30), Duration::from_millis(1)] {
        let (mut latencies, mut missed) = (Vec::with_capacity(trials), 0);
        pool.install(|| {
            for _ in 0..trials {
                spin(gap);
                let (me, start) = (rayon::current_thread_index(), Instant::now());
                let (_, (other, latency)) = rayon::join(
                    || spin(Duration::from_micros(50)),
                    || (rayon::current_thread_index(), start.elapsed()),
                );
                if other == me {
                    missed += 1;
                } else {
                    latencies.push(latency);
                }
            }
        });
        latencies.sort();
        let quantile = |q: f64| {
            latencies
                .get(((latencies.len().max(1) - 1) as f64 * q) as usize)
                .map_or(f64::NAN, |d| d.as_secs_f64() * 1e6)
        };
        println!(
            "wake latency after {:.0} µs of serial work: median {:.1} µs, 90th percentile {:.1} µs, missed {missed}/{trials}",
            gap.as_secs_f64() * 1e6,
            quantile(0.5),
            quantile(0.9)
        );
    }
}

fn benches(c: &mut Criterion) {
    if selected("wake") {
        wake_latency();
    }
    bench_dimension::<2>(c);
    bench_dimension::<3>(c);
}

criterion_group! {
    name = nnps;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = benches
}
criterion_main!(nnps);
