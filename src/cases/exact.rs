//! What the cases with exact solutions measure against them.

use sph_runtime::{ParticleSet, Result, Vector};

use crate::case::History;

/// The L1 errors of a fluid against an exact field at the particles' positions: of |v|,
/// mean | |v| − |v_exact| | / mean |v_exact| (PySPH's definition), and of the pressure after
/// removing both means, mean |(p − p̄) − (p_e − p̄_e)| / max |p_e|.
pub fn l1_errors<const D: usize>(
    fluid: &ParticleSet<D>,
    velocity: impl Fn(&Vector<D>) -> Vector<D>,
    pressure: impl Fn(&Vector<D>) -> f64,
) -> Result<[f64; 2]> {
    let (x, v, p) = (fluid.vector("x")?, fluid.vector("v")?, fluid.scalar("p")?);
    let n = x.len() as f64;
    let exact: Vec<f64> = x.iter().map(|x| velocity(x).norm()).collect();
    let l1 = v.iter().zip(&exact).map(|(v, e)| (v.norm() - e).abs()).sum::<f64>() / exact.iter().sum::<f64>();
    let p_exact: Vec<f64> = x.iter().map(&pressure).collect();
    let (p_mean, e_mean) = (p.iter().sum::<f64>() / n, p_exact.iter().sum::<f64>() / n);
    let p_scale = p_exact.iter().map(|p| p.abs()).fold(0.0, f64::max);
    let l1_p = p.iter().zip(&p_exact).map(|(p, e)| ((p - p_mean) - (e - e_mean)).abs()).sum::<f64>() / n / p_scale;
    Ok([l1, l1_p])
}

/// The least-squares slope of ln(`column`) against t over the history: the rate of an
/// exponential decay.
pub fn log_slope(history: &History, column: &str) -> f64 {
    let points: Vec<(f64, f64)> =
        history.times().into_iter().zip(history.column(column)).map(|(t, v)| (t, v.ln())).collect();
    let n = points.len() as f64;
    let (st, sy) = points.iter().fold((0.0, 0.0), |(st, sy), (t, y)| (st + t, sy + y));
    let (mt, my) = (st / n, sy / n);
    let (cov, var) = points.iter().fold((0.0, 0.0), |(c, v), (t, y)| {
        let dt = t - mt;
        (c + dt * (y - my), v + dt * dt)
    });
    cov / var
}
