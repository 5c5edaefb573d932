//! Snapshots of the generated code, pretty-printed: any change to what the macros emit shows
//! in review as a snapshot diff.

use quote::quote;

fn pretty(tokens: proc_macro2::TokenStream) -> String {
    let file: syn::File = syn::parse2(tokens).expect("the expansion parses as a file");
    prettyplease::unparse(&file)
}

fn expand(input: proc_macro2::TokenStream) -> String {
    pretty(crate::expand_equation(quote!(), input))
}

#[test]
fn equation_of_state_per_particle() {
    insta::assert_snapshot!(expand(quote! {
        impl TaitEquationOfState {
            fn post_loop(&self, d_rho: f64, d_p: &mut f64, d_cs: &mut f64) {
                let ratio = d_rho / self.rho0;
                *d_p = self.b * (ratio.powi(7) - 1.0);
                *d_cs = self.c0 * ratio.powi(3);
            }
        }
    }));
}

#[test]
fn continuity_scalar_pair() {
    insta::assert_snapshot!(expand(quote! {
        impl ContinuityEquation {
            fn initialize(&self, d_arho: &mut f64) {
                *d_arho = 0.0;
            }
            fn interact(&self, d_arho: &mut f64, s_m: f64, vij: Vector<D>, dwij: Vector<D>) {
                *d_arho += s_m * vij.dot(&dwij);
            }
        }
    }));
}

#[test]
fn pressure_gradient_vector_pair() {
    insta::assert_snapshot!(expand(quote! {
        impl PressureGradient {
            fn initialize(&self, d_au: &mut Vector<D>) {
                *d_au = Vector::zeros();
            }
            fn interact(&self, d_au: &mut Vector<D>, d_p: f64, d_rho: f64, s_p: f64, s_rho: f64, s_m: f64, dwij: Vector<D>) {
                *d_au -= dwij * (s_m * (d_p / (d_rho * d_rho) + s_p / (s_rho * s_rho)));
            }
        }
    }));
}

#[test]
fn velocity_gradient_tensor_pair() {
    insta::assert_snapshot!(expand(quote! {
        impl VelocityGradient {
            fn initialize(&self, d_gradv: &mut Tensor<D>) {
                *d_gradv = Tensor::zeros();
            }
            fn interact(&self, d_gradv: &mut Tensor<D>, s_m: f64, s_rho: f64, vij: Vector<D>, dwij: Vector<D>) {
                *d_gradv -= vij * dwij.transpose() * (s_m / s_rho);
            }
        }
    }));
}

#[test]
fn time_step_limit_with_reduce() {
    insta::assert_snapshot!(expand(quote! {
        impl CflTimeStep {
            fn reduce(&self, d_h: &[f64], d_cs: &[f64], c_dt_cfl: &mut f64) {
                let limit = d_h.iter().zip(d_cs).map(|(h, c)| h / c).fold(f64::INFINITY, f64::min);
                *c_dt_cfl = self.cfl * limit;
            }
        }
    }));
}

#[test]
fn fused_group_of_three() {
    insta::assert_snapshot!(pretty(crate::emit::lists::tuple(3)));
}

#[test]
fn conditional_sum_pair() {
    insta::assert_snapshot!(expand(quote! {
        impl AveragePressure {
            fn interact(&self, d_pavg: &mut f64, d_nnbr: &mut f64, s_p: f64, wij: f64) {
                if wij > 0.0 {
                    *d_pavg += s_p;
                    *d_nnbr += 1.0;
                }
            }
        }
    }));
}

#[test]
fn each_construct_that_keeps_a_body_scalar_is_named() {
    let probe = |body: proc_macro2::TokenStream| {
        let expanded = expand(quote! {
            impl Probe {
                fn interact(&self, d_acc: &mut Vector<D>, d_p: f64, s_p: f64, dwij: Vector<D>, rij: f64) {
                    #body
                }
            }
        });
        let start = expanded.find("const SCALAR_BECAUSE").expect("emitted");
        let item = &expanded[start..start + expanded[start..].find("type Initialize").expect("the next item")];
        item.split('"').nth(1).map_or("lanes".to_string(), str::to_string)
    };
    let cases = [
        (quote!(*d_acc += dwij * (s_p - d_p);), "lanes"),
        (quote!(let f = |a: f64| a * self.k; *d_acc -= dwij * f(s_p);), "lanes"),
        (
            quote!(if rij > 0.0 && s_p < 1.0 {
                let q = s_p / rij;
                *d_acc += dwij * q;
            }),
            "lanes",
        ),
        (quote!(*d_acc += dwij * volume_factor(d_p, s_p, d_p).max(0.0);), "lanes"),
        (
            quote!(if rij > 0.0 {
                *d_acc += dwij;
            } else {
                *d_acc -= dwij;
            }),
            "an `if` with an `else`",
        ),
        (quote!(*d_acc += dwij * (s_p as f64);), "a cast (`as`)"),
        (quote!(*d_acc += dwij * my_helper(s_p);), "the call of `my_helper`"),
        (quote!(*d_acc = dwij;), "a write at the destination other than `+=` or `-=`"),
        (quote!(*d_acc += dwij * d_acc.norm();), "it reads `d_acc`, which it writes"),
        (
            quote!(for _ in 0..2 {
                *d_acc += dwij;
            }),
            "the statement `for _ in 0 .. 2 { * d_acc += dwij ; }`",
        ),
        (quote!(*d_acc += dwij * s_p.sin();), "the method `sin`"),
        (quote!(println!("{}", s_p);), "a macro"),
        (
            quote!(if s_p == 1.0 {
                *d_acc += dwij;
            }),
            "the condition `s_p == 1.0`",
        ),
        (
            quote!(if rij > 0.0 {
                d_p.max(1.0);
            }),
            "an `if` whose body does more than `let`s and sums at the destination",
        ),
        (
            quote!(if rij > 0.0 {
                let f = |a: f64| a * 2.0;
                *d_acc += dwij * f(s_p);
            }),
            "lanes",
        ),
        (quote!(let n: usize = 2; *d_acc += dwij * s_p.powi(2);), "a `let` of type `usize`"),
        (
            quote!(let f = |a| a * 2.0; *d_acc += dwij * f(s_p);),
            "a closure whose arguments are not all `f64`, `Vector` or `Tensor`, or with a return type",
        ),
    ];
    for (body, reason) in cases {
        assert_eq!(probe(body.clone()), reason, "{body}");
    }
}
