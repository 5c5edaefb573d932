//! The fused group kernels: `EquationList<D>` for tuples of equations. A group's equations
//! are a tuple; its phases call each equation's phase in order, so that after
//! monomorphisation one neighbour traversal runs every pair body inlined, and the pair
//! quantities any of them needs are computed once.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::dsl;

/// Parses the largest arity: `equation_lists!(12)`.
pub fn arity(input: TokenStream) -> syn::Result<usize> {
    let lit: syn::LitInt = syn::parse2(input)?;
    let n: usize = lit.base10_parse()?;
    if n == 0 {
        return Err(syn::Error::new(lit.span(), "the largest tuple must hold at least one equation"));
    }
    Ok(n)
}

/// `EquationList<D>` for every tuple of 1 to `max` equations.
pub fn expand(max: usize) -> TokenStream {
    (1..=max).map(tuple).collect()
}

/// `EquationList<D>` for one arity.
pub fn tuple(n: usize) -> TokenStream {
    let dsl = dsl();
    let types: Vec<_> = (0..n).map(|i| format_ident!("E{}", i)).collect();
    let index: Vec<_> = (0..n).map(syn::Index::from).collect();
    let tuple_of = |assoc: &str| {
        let assoc = format_ident!("{}", assoc);
        quote!((#(<#types as #dsl::Equation<D>>::#assoc,)*))
    };
    let init_ty = tuple_of("Initialize");
    let pair_dst_ty = tuple_of("PairDst");
    let pair_src_ty = tuple_of("PairSrc");
    let post_ty = tuple_of("PostLoop");
    let values_ty = tuple_of("PairValues");
    // The accumulator slots of each equation's written properties, evaluated at compile time.
    let slots: Vec<_> = index
        .iter()
        .map(|k| {
            let k = k.index as usize;
            quote!(const { #dsl::accumulator_slots(&[#(<#types as #dsl::Equation<D>>::ACCESS),*], #k) })
        })
        .collect();
    quote! {
        impl<const D: usize, #(#types: #dsl::Equation<D>),*> #dsl::EquationList<D> for (#(#types,)*) {
            const LEN: usize = #n;
            const PAIR: #dsl::PairNeeds = #dsl::PairNeeds::NONE #(.with(<#types as #dsl::Equation<D>>::PAIR))*;
            const PHASES: #dsl::Phases = #dsl::Phases::NONE #(.with(<#types as #dsl::Equation<D>>::PHASES))*;
            const VECTORISED: bool = true #(&& <#types as #dsl::Equation<D>>::SCALAR_BECAUSE.is_none())*;
            type Initialize = #init_ty;
            type PairDst = #pair_dst_ty;
            type PairSrc = #pair_src_ty;
            type PairValues = #values_ty;
            type PostLoop = #post_ty;

            fn describe() -> ::std::vec::Vec<#dsl::EquationInfo> {
                ::std::vec![#(#dsl::EquationInfo::of::<D, #types>()),*]
            }
            fn bind_initialize(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::Initialize> {
                ::core::result::Result::Ok((#(<#types as #dsl::Equation<D>>::bind_initialize(set)?,)*))
            }
            fn bind_pair_dst(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::PairDst> {
                ::core::result::Result::Ok((#(<#types as #dsl::Equation<D>>::bind_pair_dst(set)?,)*))
            }
            fn bind_pair_src(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::PairSrc> {
                ::core::result::Result::Ok((#(<#types as #dsl::Equation<D>>::bind_pair_src(set)?,)*))
            }
            fn bind_post_loop(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::PostLoop> {
                ::core::result::Result::Ok((#(<#types as #dsl::Equation<D>>::bind_post_loop(set)?,)*))
            }
            #[inline(always)]
            unsafe fn initialize(&self, dst: &Self::Initialize, d_idx: usize, t: f64, dt: f64) {
                unsafe { #(self.#index.run_initialize(&dst.#index, d_idx, t, dt);)* }
            }
            #[inline(always)]
            unsafe fn load_pair_values(dst: &Self::PairDst, d_idx: usize) -> Self::PairValues {
                unsafe { (#(<#types as #dsl::Equation<D>>::load_pair_values(&dst.#index, d_idx),)*) }
            }
            #[inline(always)]
            unsafe fn load_accumulators(dst: &Self::PairDst, d_idx: usize, acc: &mut #dsl::Accumulators<D>) {
                unsafe { #(<#types as #dsl::Equation<D>>::load_accumulators(&dst.#index, d_idx, &#slots, acc);)* }
            }
            #[inline(always)]
            unsafe fn store_accumulators(dst: &Self::PairDst, d_idx: usize, acc: &#dsl::Accumulators<D>) {
                unsafe { #(<#types as #dsl::Equation<D>>::store_accumulators(&dst.#index, d_idx, &#slots, acc);)* }
            }
            #[inline(always)]
            unsafe fn interact(
                &self,
                acc: &mut #dsl::Accumulators<D>,
                values: &Self::PairValues,
                src: &Self::PairSrc,
                d_idx: usize,
                s_idx: usize,
                pair: &mut #dsl::Pair<D>,
                t: f64,
                dt: f64,
            ) {
                unsafe { #(self.#index.run_pair(&#slots, acc, &values.#index, &src.#index, d_idx, s_idx, pair, t, dt);)* }
            }
            #[inline(always)]
            unsafe fn interact_lanes(
                &self,
                acc: &mut #dsl::LaneAccumulators<D>,
                values: &Self::PairValues,
                src: &Self::PairSrc,
                d_idx: usize,
                s_idx: &[usize; ::sph_runtime::lanes::LANES],
                pair: &#dsl::LanePair<D>,
                t: f64,
                dt: f64,
            ) {
                unsafe { #(self.#index.run_pair_lanes(&#slots, acc, &values.#index, &src.#index, d_idx, s_idx, pair, t, dt);)* }
            }
            #[inline(always)]
            unsafe fn store_lane_accumulators(
                dst: &Self::PairDst,
                d_idx: usize,
                acc: &#dsl::Accumulators<D>,
                lanes: &#dsl::LaneAccumulators<D>,
            ) {
                unsafe { #(<#types as #dsl::Equation<D>>::store_lane_accumulators(&dst.#index, d_idx, &#slots, acc, lanes);)* }
            }
            #[inline(always)]
            unsafe fn post_loop(&self, dst: &Self::PostLoop, d_idx: usize, t: f64, dt: f64) {
                unsafe { #(self.#index.run_post_loop(&dst.#index, d_idx, t, dt);)* }
            }
            fn reduce(&mut self, set: &mut ::sph_runtime::ParticleSet<D>, t: f64, dt: f64) -> ::sph_runtime::Result<()> {
                #(self.#index.run_reduce(set, t, dt)?;)*
                ::core::result::Result::Ok(())
            }
            fn converged(&self, set: &mut ::sph_runtime::ParticleSet<D>, t: f64, dt: f64) -> ::sph_runtime::Result<bool> {
                let mut all = true;
                #(all &= self.#index.run_converged(set, t, dt)?;)*
                ::core::result::Result::Ok(all)
            }
        }
    }
}
