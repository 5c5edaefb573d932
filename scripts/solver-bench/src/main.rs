//! Benchmark: the project's Jacobi CG against AMG / incomplete-factorisation preconditioned CG
//! from crates.io, on the ISPH pressure matrix (Cummins & Rudman Laplacian) of a jittered lattice
//! with a two-row Dirichlet (free-surface) layer on top.
//!
//! Usage: amg-bench CASE [CASE...] [--solvers a,b,c] [--reps 3]
//!   CASE = 2d:NX (NX*NX unknowns; NX+2 rows of particles) or 3d:NX (NX^3 unknowns)
//! Output: one `RESULT` line per solver and case (medians of the repetitions) on stderr,
//! plus a `HASH` of the solution's bits (to compare runs with RAYON_NUM_THREADS=1 and 2).

use std::time::Instant;

use sph_runtime::linear::{NullSpace, SolverSettings, SparseRows, conjugate_gradient, dot};

const TOL: f64 = 1e-8;

// ---------------------------------------------------------------- matrix

struct Problem {
    dim: usize,
    nx: usize,
    a: SparseRows,
    b: Vec<f64>,
    x_true: Vec<f64>,
}

/// splitmix64: a fixed-seed generator, so every run has the same particles.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// dW/dr of the quintic spline (support 3h).
fn quintic_dwdr(r: f64, h: f64, dim: usize) -> f64 {
    let q = r / h;
    let sigma = if dim == 2 {
        7.0 / (478.0 * std::f64::consts::PI * h * h)
    } else {
        // as given in the brief (the textbook 3-D constant is 3/(359 pi h^3): a uniform scale,
        // irrelevant to iterations and relative residuals)
        1.0 / (120.0 * std::f64::consts::PI * h * h * h)
    };
    let mut d = 0.0;
    if q < 3.0 {
        d += -5.0 * (3.0 - q).powi(4);
    }
    if q < 2.0 {
        d += 30.0 * (2.0 - q).powi(4);
    }
    if q < 1.0 {
        d += -75.0 * (1.0 - q).powi(4);
    }
    sigma * d / h
}

fn build(dim: usize, nx: usize) -> Problem {
    let dx = 1.0 / nx as f64;
    let h = dx;
    let support = 3.0 * h;
    let m = dx.powi(dim as i32);
    let rho = 1.0;
    // lattice: nx per horizontal direction, nx + 2 vertically (top two Dirichlet)
    let nv = nx + 2;
    let dims: Vec<usize> = if dim == 2 { vec![nx, nv] } else { vec![nx, nx, nv] };
    let total: usize = dims.iter().product();
    let mut rng = Rng(0x5EED_1234_ABCD_0001);
    let mut pos = Vec::with_capacity(total);
    let mut dirichlet = Vec::with_capacity(total);
    for k in 0..total {
        let mut idx = [0usize; 3];
        let mut rest = k;
        for (d, &n) in dims.iter().enumerate() {
            idx[d] = rest % n;
            rest /= n;
        }
        let mut p = [0.0f64; 3];
        for d in 0..dim {
            p[d] = (idx[d] as f64 + 0.5) * dx + (2.0 * rng.next() - 1.0) * 0.1 * dx;
        }
        pos.push(p);
        dirichlet.push(idx[dim - 1] >= nx);
    }
    // unknown numbering
    let mut unknown_of = vec![u32::MAX; total];
    let mut particle_of = Vec::new();
    for k in 0..total {
        if !dirichlet[k] {
            unknown_of[k] = particle_of.len() as u32;
            particle_of.push(k);
        }
    }
    let n = particle_of.len();
    // cell list of cell size = support
    let ncell: Vec<usize> = dims.iter().map(|&d| ((d as f64 * dx) / support).ceil() as usize + 1).collect();
    let cell_of = |p: &[f64; 3]| -> [usize; 3] {
        let mut c = [0usize; 3];
        for d in 0..dim {
            c[d] = ((p[d].max(0.0)) / support) as usize;
            c[d] = c[d].min(ncell[d] - 1);
        }
        c
    };
    let flat = |c: [usize; 3]| -> usize {
        let mut f = 0;
        for d in (0..dim).rev() {
            f = f * ncell[d] + c[d];
        }
        f
    };
    let ncells: usize = ncell.iter().product();
    let mut cells: Vec<Vec<u32>> = vec![Vec::new(); ncells];
    for (k, p) in pos.iter().enumerate() {
        cells[flat(cell_of(p))].push(k as u32);
    }
    let coef = m * m * 2.0 / (rho * rho);
    let a = SparseRows::assemble(n, |i, entries| {
        let k = particle_of[i];
        let pi = pos[k];
        let ci = cell_of(&pi);
        let mut diag = 0.0;
        let lo = |c: usize| c.saturating_sub(1);
        let zr = if dim == 3 { lo(ci[2])..=(ci[2] + 1).min(ncell[2] - 1) } else { 0..=0 };
        for cz in zr {
            for cy in lo(ci[1])..=(ci[1] + 1).min(ncell[1] - 1) {
                for cx in lo(ci[0])..=(ci[0] + 1).min(ncell[0] - 1) {
                    for &j in &cells[flat([cx, cy, cz])] {
                        let j = j as usize;
                        if j == k {
                            continue;
                        }
                        let pj = pos[j];
                        let mut r2 = 0.0;
                        for d in 0..dim {
                            r2 += (pi[d] - pj[d]).powi(2);
                        }
                        let r = r2.sqrt();
                        if r >= support {
                            continue;
                        }
                        let f = -quintic_dwdr(r, h, dim) * r / (r2 + 0.01 * h * h);
                        let c = coef * f;
                        diag += c;
                        if unknown_of[j] != u32::MAX {
                            entries.push((unknown_of[j], -c));
                        }
                    }
                }
            }
        }
        entries.sort_by_key(|e| e.0);
        diag
    });
    let ytop = nx as f64 * dx;
    let x_true: Vec<f64> = particle_of
        .iter()
        .map(|&k| {
            let p = pos[k];
            let depth = ytop - p[dim - 1];
            let mut s = (2.0 * std::f64::consts::PI * p[0]).sin();
            if dim == 3 {
                s *= (2.0 * std::f64::consts::PI * p[1]).cos();
            }
            depth + 0.1 * s
        })
        .collect();
    let mut b = vec![0.0; n];
    a.multiply(&x_true, &mut b);
    Problem { dim, nx, a, b, x_true }
}

/// The matrix as CSR with the diagonal in its sorted place: (row offsets, columns, values).
fn to_csr(a: &SparseRows) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    let n = a.rows();
    let mut off = Vec::with_capacity(n + 1);
    let mut col = Vec::with_capacity(a.off_diagonal_entries() + n);
    let mut val = Vec::with_capacity(a.off_diagonal_entries() + n);
    off.push(0);
    for i in 0..n {
        let mut placed = false;
        for (j, v) in a.row(i) {
            if !placed && j > i {
                col.push(i);
                val.push(a.diagonal()[i]);
                placed = true;
            }
            col.push(j);
            val.push(v);
        }
        if !placed {
            col.push(i);
            val.push(a.diagonal()[i]);
        }
        off.push(col.len());
    }
    (off, col, val)
}

// ---------------------------------------------------------------- a PCG with any preconditioner

/// Preconditioned CG, reductions through the project's fixed-order `dot`, stopping on the
/// recursive relative residual like the project's solver. `flexible`: Polak–Ribière beta
/// (r_{k+1}·(z_{k+1} − z_k))/(r_k·z_k), robust to a non-symmetric preconditioner such as a V-cycle
/// with forward Gauss–Seidel on both legs.
fn pcg(
    a: &SparseRows,
    b: &[f64],
    x: &mut [f64],
    mut precond: impl FnMut(&[f64], &mut [f64]),
    max_iterations: usize,
    flexible: bool,
) -> usize {
    let n = a.rows();
    let norm_b = dot(b, b).sqrt();
    let mut r = vec![0.0; n];
    a.multiply(x, &mut r);
    for i in 0..n {
        r[i] = b[i] - r[i];
    }
    let mut z = vec![0.0; n];
    precond(&r, &mut z);
    let mut z_old = z.clone();
    let mut p = z.clone();
    let mut q = vec![0.0; n];
    let mut rz = dot(&r, &z);
    let mut residual = dot(&r, &r).sqrt() / norm_b;
    let mut it = 0;
    while residual > TOL && it < max_iterations {
        a.multiply(&p, &mut q);
        let pq = dot(&p, &q);
        if !(pq > 0.0) {
            break;
        }
        let alpha = rz / pq;
        for i in 0..n {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
        }
        it += 1;
        residual = dot(&r, &r).sqrt() / norm_b;
        if residual <= TOL {
            break;
        }
        if flexible {
            std::mem::swap(&mut z, &mut z_old);
        }
        precond(&r, &mut z);
        let rz_next = dot(&r, &z);
        let beta = if flexible {
            let mut num = 0.0;
            // r·(z − z_old) in the fixed order of dot
            let diff: Vec<f64> = z.iter().zip(&z_old).map(|(a, b)| a - b).collect();
            num += dot(&r, &diff);
            num / rz
        } else {
            rz_next / rz
        };
        rz = rz_next;
        for i in 0..n {
            p[i] = z[i] + beta * p[i];
        }
    }
    it
}

// ---------------------------------------------------------------- solvers

struct Outcome {
    setup: f64,
    solve: f64,
    iterations: usize,
    x: Vec<f64>,
    note: String,
}

fn run(name: &str, pb: &Problem) -> Result<Outcome, String> {
    let a = &pb.a;
    let b = &pb.b;
    let n = a.rows();
    // MAXIT=k caps the iterations of every solver (default 20000)
    let maxit: usize = std::env::var("MAXIT").ok().and_then(|v| v.parse().ok()).unwrap_or(20_000);
    match name {
        "jacobi-cg" => {
            let mut x = vec![0.0; n];
            let t = Instant::now();
            let s = conjugate_gradient(a, b, &mut x, NullSpace::None, SolverSettings { tolerance: TOL, max_iterations: maxit });
            let solve = t.elapsed().as_secs_f64();
            Ok(Outcome { setup: 0.0, solve, iterations: s.iterations, x, note: format!("converged={}", s.converged) })
        }
        // nalgebra-sparse-linalg: its AMG hierarchy (level::setup) and V-cycle as a preconditioner of PCG
        "nsl-amg-pcg" | "nsl-amg-pcg-std" => {
            use nalgebra_sparse::na::DVector;
            use nalgebra_sparse_linalg::iteratives::amg::level;
            let t = Instant::now();
            let (off, col, val) = to_csr(a);
            let csr = nalgebra_sparse::CsrMatrix::try_from_csr_data(n, n, off, col, val).map_err(|e| e.to_string())?;
            let hierarchy = level::setup(csr, 0.25, 100);
            let setup = t.elapsed().as_secs_f64();
            let sizes: Vec<usize> = hierarchy.levels.iter().map(|l| l.a.nrows()).collect();
            let mut rv = DVector::<f64>::zeros(n);
            let mut zv = DVector::<f64>::zeros(n);
            let mut buf = DVector::<f64>::zeros(n);
            let mut x = vec![0.0; n];
            let t = Instant::now();
            let it = pcg(
                a,
                b,
                &mut x,
                |r, z| {
                    rv.as_mut_slice().copy_from_slice(r);
                    zv.fill(0.0);
                    hierarchy.vcycle(0, &rv, &mut zv, &mut buf, 0.0, 1, 1);
                    z.copy_from_slice(zv.as_slice());
                },
                maxit,
                name == "nsl-amg-pcg",
            );
            let solve = t.elapsed().as_secs_f64();
            Ok(Outcome { setup, solve, iterations: it, x, note: format!("levels={sizes:?}") })
        }
        // nalgebra-sparse-linalg: its stationary AMG solver as shipped (tolerance = max-norm of the
        // residual, so given TOL*max|b|; it prints a line per iteration on stdout)
        "nsl-amg-solver" => {
            use nalgebra_sparse::na::DVector;
            use nalgebra_sparse_linalg::iteratives::IterativeSolver;
            use nalgebra_sparse_linalg::iteratives::amg::Amg;
            let (off, col, val) = to_csr(a);
            let csr = nalgebra_sparse::CsrMatrix::try_from_csr_data(n, n, off, col, val).map_err(|e| e.to_string())?;
            let bv = DVector::from_column_slice(b);
            let bmax = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let mut solver = Amg::new(TOL * bmax, 0.25, 300);
            let t = Instant::now();
            solver.init(&csr, &bv, None);
            let setup = t.elapsed().as_secs_f64();
            let t = Instant::now();
            let conv = solver.solve_iterations(&csr, &bv, 300);
            let solve = t.elapsed().as_secs_f64();
            Ok(Outcome {
                setup,
                solve,
                iterations: solver.iterations(),
                x: solver.solution().as_slice().to_vec(),
                note: format!("converged={conv} (cap 300)"),
            })
        }
        // scirs2-sparse: AMGPreconditioner (classical RS, GS smoother) in PCG
        "scirs2-amg-pcg" => {
            use scirs2_core::ndarray::Array1;
            use scirs2_sparse::csr_array::CsrArray;
            use scirs2_sparse::linalg::{AMGOptions, AMGPreconditioner};
            let t = Instant::now();
            let (off, col, val) = to_csr(a);
            let m = CsrArray::new(Array1::from_vec(val), Array1::from_vec(col), Array1::from_vec(off), (n, n))
                .map_err(|e| format!("CsrArray::new: {e}"))?;
            let amg = AMGPreconditioner::new(&m, AMGOptions::default()).map_err(|e| format!("AMGPreconditioner::new: {e}"))?;
            let setup = t.elapsed().as_secs_f64();
            let sizes: Vec<usize> = (0..amg.num_levels()).filter_map(|l| amg.level_size(l).map(|s| s.0)).collect();
            let mut x = vec![0.0; n];
            let mut err = None;
            let t = Instant::now();
            let it = pcg(
                a,
                b,
                &mut x,
                |r, z| {
                    let rv = Array1::from_vec(r.to_vec());
                    match amg.apply(&rv.view()) {
                        Ok(v) => z.copy_from_slice(v.as_slice().unwrap()),
                        Err(e) => {
                            err = Some(e.to_string());
                            z.copy_from_slice(r)
                        }
                    }
                },
                maxit,
                true,
            );
            let solve = t.elapsed().as_secs_f64();
            if let Some(e) = err {
                return Err(format!("apply: {e}"));
            }
            Ok(Outcome { setup, solve, iterations: it, x, note: format!("levels={sizes:?}") })
        }
        // scirs2-sparse: IC0Preconditioner in (standard) PCG
        "scirs2-ic0-pcg" => {
            use scirs2_sparse::csr::CsrMatrix;
            use scirs2_sparse::linalg::{IC0Preconditioner, LinearOperator};
            let t = Instant::now();
            let (off, col, val) = to_csr(a);
            let m = CsrMatrix::from_raw_csr(val, off, col, (n, n)).map_err(|e| format!("from_raw_csr: {e}"))?;
            let ic = IC0Preconditioner::new(&m).map_err(|e| format!("IC0Preconditioner::new: {e}"))?;
            let setup = t.elapsed().as_secs_f64();
            let mut x = vec![0.0; n];
            let t = Instant::now();
            let it = pcg(a, b, &mut x, |r, z| z.copy_from_slice(&ic.matvec(r).unwrap()), maxit, false);
            let solve = t.elapsed().as_secs_f64();
            Ok(Outcome { setup, solve, iterations: it, x, note: String::new() })
        }
        // del-ls: ILU(0) (= IC(0) in L D U form on this symmetric matrix) and its own PCG
        "del-ls-ilu0-pcg" => {
            let t = Instant::now();
            let mut row2idx = vec![0usize];
            let mut idx2col = Vec::new();
            let mut idx2val = Vec::new();
            for i in 0..n {
                for (j, v) in a.row(i) {
                    idx2col.push(j);
                    idx2val.push(v);
                }
                row2idx.push(idx2col.len());
            }
            let mut mat = del_ls::sparse_square::Matrix::<f64>::new();
            mat.symbolic_initialization(&row2idx, &idx2col);
            mat.idx2val.copy_from_slice(&idx2val);
            mat.row2val.copy_from_slice(a.diagonal());
            let mut ilu = del_ls::sparse_ilu::Preconditioner::<f64>::new();
            ilu.initialize_ilu0(&mat);
            del_ls::sparse_ilu::copy_value(&mut ilu, &mat);
            del_ls::sparse_ilu::decompose(&mut ilu);
            let setup = t.elapsed().as_secs_f64();
            let mut r = b.to_vec();
            let mut x = Vec::new();
            let mut pr = Vec::new();
            let mut p = Vec::new();
            let t = Instant::now();
            let hist = del_ls::solver_sparse::preconditioned_conjugate_gradient(&mut r, &mut x, &mut pr, &mut p, TOL, maxit, &mat, &ilu);
            let solve = t.elapsed().as_secs_f64();
            Ok(Outcome { setup, solve, iterations: hist.len() - 1, x, note: String::new() })
        }
        // numr: amg_setup (Ruge–Stüben, PMIS, classical interpolation, weighted-Jacobi V-cycle)
        // with numr's own amg_preconditioned_cg ("numr-amg-pcg"), or its amg_vcycle inside the
        // PCG above with the project's fixed-order dot ("numr-amg-mypcg")
        "numr-amg-pcg" | "numr-amg-mypcg" => {
            use numr::algorithm::iterative::{AmgOptions, amg_preconditioned_cg, amg_setup, amg_vcycle};
            use numr::prelude::*;
            use numr::sparse::CsrData;
            let device = CpuDevice::new();
            let client = CpuRuntime::default_client(&device);
            let t = Instant::now();
            let (off, col, val) = to_csr(a);
            let rp: Vec<i64> = off.iter().map(|&v| v as i64).collect();
            let ci: Vec<i64> = col.iter().map(|&v| v as i64).collect();
            let csr = CsrData::<CpuRuntime>::from_slices(&rp, &ci, &val, [n, n], &device).map_err(|e| format!("CsrData: {e}"))?;
            let h = amg_setup(&client, &csr, AmgOptions::default()).map_err(|e| format!("amg_setup: {e}"))?;
            let setup = t.elapsed().as_secs_f64();
            let sizes: Vec<usize> = h.operators.iter().map(|o| o.row_ptrs().numel() - 1).collect();
            if name == "numr-amg-pcg" {
                let bt = Tensor::<CpuRuntime>::from_slice(b, &[n], &device).map_err(|e| e.to_string())?;
                let t = Instant::now();
                let (x, it, _res, conv) =
                    amg_preconditioned_cg(&client, &csr, &bt, None, &h, maxit, TOL, 0.0).map_err(|e| format!("amg_preconditioned_cg: {e}"))?;
                let solve = t.elapsed().as_secs_f64();
                let x: Vec<f64> = x.to_vec();
                Ok(Outcome { setup, solve, iterations: it, x, note: format!("converged={conv} levels={sizes:?}") })
            } else {
                let mut x = vec![0.0; n];
                let t = Instant::now();
                let it = pcg(
                    a,
                    b,
                    &mut x,
                    |r, z| {
                        let rt = Tensor::<CpuRuntime>::from_slice(r, &[n], &device).unwrap();
                        let zt = amg_vcycle(&client, &h, &rt, 0).unwrap();
                        z.copy_from_slice(&zt.to_vec::<f64>());
                    },
                    maxit,
                    false,
                );
                let solve = t.elapsed().as_secs_f64();
                Ok(Outcome { setup, solve, iterations: it, x, note: format!("levels={sizes:?}") })
            }
        }
        _ => Err(format!("unknown solver {name}")),
    }
}

fn hash(x: &[f64]) -> u64 {
    // FNV-1a over the bits
    let mut h: u64 = 0xcbf29ce484222325;
    for v in x {
        for byte in v.to_bits().to_le_bytes() {
            h ^= byte as u64;
            h = h.wrapping_mul(0x100000001b3);
        }
    }
    h
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut cases = Vec::new();
    let mut solvers: Vec<String> = ["jacobi-cg", "nsl-amg-pcg", "scirs2-amg-pcg", "scirs2-ic0-pcg", "del-ls-ilu0-pcg"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut reps = 3;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--solvers" => {
                solvers = args[i + 1].split(',').map(|s| s.to_string()).collect();
                i += 1;
            }
            "--reps" => {
                reps = args[i + 1].parse().unwrap();
                i += 1;
            }
            c => {
                let (d, nx) = c.split_once(':').expect("CASE = 2d:NX or 3d:NX");
                cases.push((if d == "3d" { 3 } else { 2 }, nx.parse::<usize>().unwrap()));
            }
        }
        i += 1;
    }
    eprintln!("threads={}", rayon::current_num_threads());
    for (dim, nx) in cases {
        let t = Instant::now();
        let pb = build(dim, nx);
        let n = pb.a.rows();
        eprintln!(
            "case {dim}d nx={nx}: n={n} nnz_off={} ({:.1}/row) asym={:.1e} build {:.2}s",
            pb.a.off_diagonal_entries(),
            pb.a.off_diagonal_entries() as f64 / n as f64,
            if n <= 40_000 { pb.a.asymmetry() } else { f64::NAN },
            t.elapsed().as_secs_f64()
        );
        let norm_b = dot(&pb.b, &pb.b).sqrt();
        // repetitions interleaved: rep 1 of every solver, then rep 2, ...
        let mut rows: Vec<(Vec<f64>, Vec<f64>, Option<Outcome>, Option<String>, bool)> =
            solvers.iter().map(|_| (Vec::new(), Vec::new(), None, None, true)).collect();
        for _rep in 0..reps {
            for (s, name) in solvers.iter().enumerate() {
                if rows[s].3.is_some() {
                    continue;
                }
                match run(name, &pb) {
                    Ok(o) => {
                        rows[s].0.push(o.setup);
                        rows[s].1.push(o.solve);
                        if let Some(prev) = &rows[s].2 {
                            if hash(&prev.x) != hash(&o.x) {
                                rows[s].4 = false;
                            }
                        }
                        // a run that took more than 120 s is not repeated
                        let slow = o.setup + o.solve > 120.0;
                        rows[s].2 = Some(o);
                        if slow {
                            rows[s].3 = Some(String::from("(single run: slow)"));
                        }
                    }
                    Err(e) => rows[s].3 = Some(format!("ERROR {e}")),
                }
            }
        }
        for (s, name) in solvers.iter().enumerate() {
            let (setups, solves, o, err, same) = &rows[s];
            match o {
                Some(o) => {
                    let mut ax = vec![0.0; n];
                    pb.a.multiply(&o.x, &mut ax);
                    let res: Vec<f64> = pb.b.iter().zip(&ax).map(|(b, ax)| b - ax).collect();
                    let rel = dot(&res, &res).sqrt() / norm_b;
                    let err_x: Vec<f64> = o.x.iter().zip(&pb.x_true).map(|(a, b)| a - b).collect();
                    let rel_x = dot(&err_x, &err_x).sqrt() / dot(&pb.x_true, &pb.x_true).sqrt();
                    eprintln!(
                        "RESULT {name:16} {}d nx={:4} n={n:8} setup={:9.4} solve={:9.4} total={:9.4} iters={:6} relres={:.2e} relerr={:.2e} runs={} same_across_runs={} HASH={:016x} {} {}",
                        pb.dim,
                        pb.nx,
                        median(setups.clone()),
                        median(solves.clone()),
                        median(setups.iter().zip(solves).map(|(a, b)| a + b).collect()),
                        o.iterations,
                        rel,
                        rel_x,
                        setups.len(),
                        same,
                        hash(&o.x),
                        o.note,
                        err.clone().unwrap_or_default()
                    );
                }
                None => eprintln!("RESULT {name:16} {}d nx={:4} n={n:8} {}", pb.dim, pb.nx, err.clone().unwrap_or_default()),
            }
        }
    }
}
