use sph_runtime::prelude::*;

struct Strain<const D: usize>;

#[equation]
impl<const D: usize> Strain<D> {
    fn reduce(&self, d_gradv: &[Tensor<{ 3 }>], c_s: &mut f64) {
        *c_s = d_gradv[0].norm();
    }
}

fn main() {}
