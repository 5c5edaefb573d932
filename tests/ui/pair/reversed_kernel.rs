use sph_runtime::prelude::*;

struct Density;

#[equation]
impl Density {
    fn interact(&self, d_rho: &mut f64, s_m: f64, wji: f64) {
        *d_rho += s_m * wji;
    }
}

fn main() {}
