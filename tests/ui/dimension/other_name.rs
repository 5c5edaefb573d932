use sph_runtime::prelude::*;

struct Strain;

#[equation]
impl Strain {
    fn post_loop(&self, d_gradv: Tensor<N>, d_s: &mut f64) {
        *d_s = d_gradv.norm();
    }
}

fn main() {}
