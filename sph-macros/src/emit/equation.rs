//! What `#[equation]` emits: the impl block as written (phase methods made generic in `D` and
//! inlinable), and the runtime's `Equation<D>` trait for the type: its data access, the pair
//! quantities it needs, the binding of property names to columns (once per launch), and
//! per-particle and per-pair entry points that call the phase methods.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::{accumulator_field, dsl, kind_marker, lanes, value_type};
use crate::model::{Arg, ArgRole, Dimension, Equation, Passing, Phase, Side};
use crate::parse;
use crate::vocabulary::{PAIR_QUANTITIES, PhaseKind, ValueKind};

/// The whole expansion of one equation.
pub fn expand(eq: &Equation) -> TokenStream {
    let item = inherent_impl(eq);
    let trait_impl = trait_impl(eq);
    quote! {
        #item
        #trait_impl
    }
}

/// The pair phase's lane twin (see [`lanes`]), or why it has none.
fn lane_twin(eq: &Equation) -> Option<Result<syn::ImplItemFn, String>> {
    let phase = find(eq, PhaseKind::Interact)?;
    let method = lanes::method(eq, phase)?;
    Some(match lanes::scalar_because(phase, method) {
        None => Ok(lanes::twin(method, phase)),
        Some(reason) => Err(reason),
    })
}

/// The impl block as written, with the pair phase's lane twin, `const D` and
/// `#[inline(always)]` on each phase method.
fn inherent_impl(eq: &Equation) -> syn::ItemImpl {
    let mut item = eq.item.clone();
    if let Some(Ok(twin)) = lane_twin(eq) {
        item.items.push(syn::ImplItem::Fn(twin));
    }
    let twin_of_interact = find(eq, PhaseKind::Interact).map(|p| lanes::twin_ident(&p.ident));
    for impl_item in &mut item.items {
        let syn::ImplItem::Fn(method) = impl_item else {
            continue;
        };
        let twin = twin_of_interact.as_ref() == Some(&method.sig.ident);
        if !twin && !eq.phases.iter().any(|p| p.ident == method.sig.ident) {
            continue;
        }
        if !eq.has_dimension {
            method.sig.generics.params.push(syn::parse_quote!(const D: usize));
        }
        method.attrs.push(syn::parse_quote!(#[inline(always)]));
        method.attrs.push(syn::parse_quote!(#[allow(clippy::too_many_arguments)]));
        // Property names are the user's (PySPH's `V`, say), not necessarily snake case.
        method.attrs.push(syn::parse_quote!(#[allow(non_snake_case)]));
    }
    item
}

/// The impl block with `const D` on every method, for when the checks failed: the user then
/// sees the DSL's messages and not follow-on errors about an unknown `D` or, in the bodies,
/// about a dimension written as a number (`Tensor<3>`), which the signatures then take as `D`.
pub fn fallback_impl(eq: &Equation) -> syn::ItemImpl {
    let mut item = eq.item.clone();
    for impl_item in &mut item.items {
        if let syn::ImplItem::Fn(method) = impl_item {
            if !eq.has_dimension {
                method.sig.generics.params.push(syn::parse_quote!(const D: usize));
            }
            for input in &mut method.sig.inputs {
                if let syn::FnArg::Typed(arg) = input {
                    generic_dimension(&mut arg.ty);
                }
            }
        }
    }
    item
}

/// `Vector<D>` for `Vector<3>`, `Vector<N>` or `Vector`, through references and slices; other
/// types as they are.
fn generic_dimension(ty: &mut syn::Type) {
    match ty {
        syn::Type::Reference(r) => generic_dimension(&mut r.elem),
        syn::Type::Slice(s) => generic_dimension(&mut s.elem),
        syn::Type::Paren(p) => generic_dimension(&mut p.elem),
        syn::Type::Path(_) if parse::dimension(ty) != Dimension::Generic => {
            let syn::Type::Path(p) = ty else { return };
            if let Some(segment) = p.path.segments.last_mut()
                && (segment.ident == "Vector" || segment.ident == "Tensor")
            {
                segment.arguments = syn::PathArguments::AngleBracketed(syn::parse_quote!(<D>));
            }
        }
        _ => {}
    }
}

fn trait_impl(eq: &Equation) -> TokenStream {
    let dsl = dsl();
    let self_ty = &eq.item.self_ty;
    let mut generics = eq.item.generics.clone();
    if !eq.has_dimension {
        generics.params.insert(0, syn::parse_quote!(const D: usize));
    }
    let (impl_generics, _, where_clause) = generics.split_for_impl();
    let name = &eq.name;
    let access = eq.phases.iter().flat_map(|p| p.args.iter().filter_map(move |a| access_entry(p, a)));
    let pair = pair_flags(eq, false);
    let rewrites = pair_flags(eq, true);
    let phases = eq.phases.iter().map(|p| format_ident!("{}", phase_flag(p.kind)));

    let init = per_particle(eq, PhaseKind::Initialize);
    let post = per_particle(eq, PhaseKind::PostLoop);
    let (init_ty, init_bind, init_run) = (&init.ty, &init.bind, &init.run);
    let (post_ty, post_bind, post_run) = (&post.ty, &post.bind, &post.run);
    let pair_phase = pair_phase(eq);
    let (pair_dst_ty, pair_src_ty, pair_values_ty) = (&pair_phase.dst_ty, &pair_phase.src_ty, &pair_phase.values_ty);
    let (pair_dst_bind, pair_src_bind, pair_run) = (&pair_phase.dst_bind, &pair_phase.src_bind, &pair_phase.run);
    let (scalar_because, lane_run) = match (lane_twin(eq), find(eq, PhaseKind::Interact)) {
        (Some(Ok(twin)), Some(phase)) => {
            let ident = &twin.sig.ident;
            let run = lanes::entry_points(phase, |args| {
                if eq.has_dimension { quote!(self.#ident(#(#args),*)) } else { quote!(self.#ident::<D>(#(#args),*)) }
            });
            (quote!(::core::option::Option::None), run)
        }
        (Some(Err(reason)), _) => (quote!(::core::option::Option::Some(#reason)), quote!()),
        _ => (quote!(::core::option::Option::None), quote!()),
    };
    let reduce = whole_array(eq, PhaseKind::Reduce);
    let converged = whole_array(eq, PhaseKind::Converged);

    quote! {
        impl #impl_generics #dsl::Equation<D> for #self_ty #where_clause {
            const NAME: &'static str = #name;
            const ACCESS: &'static [#dsl::Access] = &[#(#access),*];
            const PAIR: #dsl::PairNeeds = #dsl::PairNeeds::NONE #(.with(#dsl::PairNeeds::#pair))*;
            const REWRITES: #dsl::PairNeeds = #dsl::PairNeeds::NONE #(.with(#dsl::PairNeeds::#rewrites))*;
            const PHASES: #dsl::Phases = #dsl::Phases::NONE #(.with(#dsl::Phases::#phases))*;
            const SCALAR_BECAUSE: ::core::option::Option<&'static str> = #scalar_because;
            type Initialize = #init_ty;
            type PairDst = #pair_dst_ty;
            type PairSrc = #pair_src_ty;
            type PairValues = #pair_values_ty;
            type PostLoop = #post_ty;

            #[allow(unused_variables)]
            fn bind_initialize(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::Initialize> {
                #init_bind
            }
            #[allow(unused_variables)]
            fn bind_pair_dst(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::PairDst> {
                #pair_dst_bind
            }
            #[allow(unused_variables)]
            fn bind_pair_src(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::PairSrc> {
                #pair_src_bind
            }
            #[allow(unused_variables)]
            fn bind_post_loop(set: &mut ::sph_runtime::ParticleSet<D>) -> ::sph_runtime::Result<Self::PostLoop> {
                #post_bind
            }
            #init_run
            #pair_run
            #lane_run
            #post_run
            #reduce
            #converged
        }
    }
}

/// Types, binding and entry point of one phase.
struct Emitted {
    ty: TokenStream,
    bind: TokenStream,
    run: TokenStream,
}

fn find(eq: &Equation, kind: PhaseKind) -> Option<&Phase> {
    eq.phases.iter().find(|p| p.kind == kind)
}

/// Calls the phase method, with the turbofish for `D` when the macro added it.
fn call(eq: &Equation, phase: &Phase, args: Vec<TokenStream>) -> TokenStream {
    let ident = &phase.ident;
    if eq.has_dimension { quote!(self.#ident(#(#args),*)) } else { quote!(self.#ident::<D>(#(#args),*)) }
}

/// The columns a phase binds on one side, in argument order, with the tuple index of each.
fn columns(phase: &Phase, side: Side) -> Vec<(&Arg, &str, ValueKind)> {
    phase
        .args
        .iter()
        .filter_map(|a| match &a.role {
            ArgRole::Property { side: s, property } if *s == side => Some((a, property.as_str(), a.kind?)),
            _ => None,
        })
        .collect()
}

fn column_tuple_type(cols: &[(&Arg, &str, ValueKind)]) -> TokenStream {
    let dsl = dsl();
    let types = cols.iter().map(|(_, _, k)| value_type(*k));
    quote!((#(#dsl::Col<#types>,)*))
}

fn column_binding(cols: &[(&Arg, &str, ValueKind)]) -> TokenStream {
    let dsl = dsl();
    let binds = cols.iter().map(|(_, property, kind)| {
        let marker = kind_marker(*kind);
        quote!(#dsl::bind::<D, #marker>(set, <Self as #dsl::Equation<D>>::NAME, #property)?)
    });
    quote!(::core::result::Result::Ok((#(#binds,)*)))
}

/// The expression that passes one argument in a per-particle or pair phase.
fn pass(arg: &Arg, dst_index: &mut usize, src_index: &mut usize) -> TokenStream {
    match &arg.role {
        ArgRole::Property { side, .. } => {
            let (holder, counter, at) = match side {
                Side::Dst | Side::Const => (quote!(dst), dst_index, quote!(d_idx)),
                Side::Src => (quote!(src), src_index, quote!(s_idx)),
            };
            let index = syn::Index::from(*counter);
            *counter += 1;
            if arg.passing == Passing::Mut { quote!(#holder.#index.at(#at)) } else { quote!(#holder.#index.get(#at)) }
        }
        ArgRole::Pair(q) => {
            let field = format_ident!("{}", q.name);
            if arg.passing == Passing::Mut { quote!(&mut pair.#field) } else { quote!(pair.#field) }
        }
        ArgRole::DstIndex => quote!(d_idx),
        ArgRole::SrcIndex => quote!(s_idx),
        ArgRole::Time => quote!(t),
        ArgRole::TimeStep => quote!(dt),
    }
}

fn per_particle(eq: &Equation, kind: PhaseKind) -> Emitted {
    let Some(phase) = find(eq, kind) else {
        return Emitted { ty: quote!(()), bind: quote!(::core::result::Result::Ok(())), run: quote!() };
    };
    let cols = columns(phase, Side::Dst);
    let (mut d, mut s) = (0, 0);
    let args = phase.args.iter().map(|a| pass(a, &mut d, &mut s)).collect();
    let body = call(eq, phase, args);
    let entry = format_ident!("run_{}", if kind == PhaseKind::Initialize { "initialize" } else { "post_loop" });
    let cols_ty = if kind == PhaseKind::Initialize { quote!(Self::Initialize) } else { quote!(Self::PostLoop) };
    Emitted {
        ty: column_tuple_type(&cols),
        bind: column_binding(&cols),
        run: quote! {
            #[inline(always)]
            #[allow(unused_variables)]
            unsafe fn #entry(&self, dst: &#cols_ty, d_idx: usize, t: f64, dt: f64) {
                unsafe { #body }
            }
        },
    }
}

struct EmittedPair {
    dst_ty: TokenStream,
    src_ty: TokenStream,
    values_ty: TokenStream,
    dst_bind: TokenStream,
    src_bind: TokenStream,
    run: TokenStream,
}

fn pair_phase(eq: &Equation) -> EmittedPair {
    let Some(phase) = find(eq, PhaseKind::Interact) else {
        let ok = quote!(::core::result::Result::Ok(()));
        return EmittedPair {
            dst_ty: quote!(()),
            src_ty: quote!(()),
            values_ty: quote!(()),
            dst_bind: ok.clone(),
            src_bind: ok,
            run: quote! {
                #[inline(always)]
                unsafe fn load_pair_values(dst: &Self::PairDst, d_idx: usize) -> Self::PairValues {}
            },
        };
    };
    let dsl = dsl();
    let dst_cols = columns(phase, Side::Dst);
    let src_cols = columns(phase, Side::Src);
    // The destination's read-only values are loaded once per destination, before its
    // neighbours: nothing writes them during the traversal (the access rules see to that).
    let read_only: Vec<usize> =
        dst_cols.iter().enumerate().filter(|(_, (a, _, _))| a.passing != Passing::Mut).map(|(k, _)| k).collect();
    let values_types = read_only.iter().map(|&k| value_type(dst_cols[k].2));
    let values_loads = read_only.iter().map(|&k| {
        let k = syn::Index::from(k);
        quote!(dst.#k.get(d_idx))
    });
    // What the pair phase writes at the destination lives in the group's accumulators
    // during the traversal: the k-th written property in slot `slots[k]` of its kind.
    let written: Vec<(usize, ValueKind)> = dst_cols
        .iter()
        .enumerate()
        .filter(|(_, (a, _, _))| a.passing == Passing::Mut)
        .map(|(k, (_, _, kind))| (k, *kind))
        .collect();
    let field = |kind: ValueKind| accumulator_field(Some(kind));
    let accumulator_loads = written.iter().enumerate().map(|(w, &(k, kind))| {
        let (k, field) = (syn::Index::from(k), field(kind));
        quote!(acc.#field[slots[#w]] = dst.#k.get(d_idx);)
    });
    let accumulator_stores = written.iter().enumerate().map(|(w, &(k, kind))| {
        let (k, field) = (syn::Index::from(k), field(kind));
        quote!(*dst.#k.at(d_idx) = acc.#field[slots[#w]];)
    });
    let (mut value, mut source, mut write) = (0, 0, 0usize);
    let args = phase
        .args
        .iter()
        .map(|a| match &a.role {
            ArgRole::Property { side: Side::Dst, .. } if a.passing == Passing::Mut => {
                let field = field(a.kind.unwrap_or(ValueKind::Scalar));
                let w = write;
                write += 1;
                // Raw places: an equation's slots are distinct, so the borrows do not overlap.
                quote!(&mut (*acc).#field[slots[#w]])
            }
            ArgRole::Property { side: Side::Dst, .. } => {
                let k = syn::Index::from(value);
                value += 1;
                quote!(values.#k)
            }
            _ => pass(a, &mut 0, &mut source),
        })
        .collect();
    let body = call(eq, phase, args);
    let any_written = !written.is_empty();
    let acc_ptr = if any_written { quote!(let acc: *mut #dsl::Accumulators<D> = acc;) } else { quote!() };
    EmittedPair {
        dst_ty: column_tuple_type(&dst_cols),
        src_ty: column_tuple_type(&src_cols),
        values_ty: quote!((#(#values_types,)*)),
        dst_bind: column_binding(&dst_cols),
        src_bind: column_binding(&src_cols),
        run: quote! {
            #[inline(always)]
            #[allow(unused_variables, clippy::unused_unit)]
            unsafe fn load_pair_values(dst: &Self::PairDst, d_idx: usize) -> Self::PairValues {
                unsafe { (#(#values_loads,)*) }
            }
            #[inline(always)]
            #[allow(unused_variables)]
            unsafe fn load_accumulators(dst: &Self::PairDst, d_idx: usize, slots: &[usize], acc: &mut #dsl::Accumulators<D>) {
                unsafe { #(#accumulator_loads)* }
            }
            #[inline(always)]
            #[allow(unused_variables)]
            unsafe fn store_accumulators(dst: &Self::PairDst, d_idx: usize, slots: &[usize], acc: &#dsl::Accumulators<D>) {
                unsafe { #(#accumulator_stores)* }
            }
            #[inline(always)]
            #[allow(unused_variables)]
            unsafe fn run_pair(
                &self,
                slots: &[usize],
                acc: &mut #dsl::Accumulators<D>,
                values: &Self::PairValues,
                src: &Self::PairSrc,
                d_idx: usize,
                s_idx: usize,
                pair: &mut #dsl::Pair<D>,
                t: f64,
                dt: f64,
            ) {
                #acc_ptr
                unsafe { #body }
            }
        },
    }
}

/// `reduce` and `converged`: bind whole arrays and constants, then call once.
fn whole_array(eq: &Equation, kind: PhaseKind) -> TokenStream {
    let Some(phase) = find(eq, kind) else {
        return quote!();
    };
    let dsl = dsl();
    let mut binds = Vec::new();
    let mut args = Vec::new();
    for (i, arg) in phase.args.iter().enumerate() {
        let local = format_ident!("__arg{}", i);
        match &arg.role {
            ArgRole::Property { side: Side::Dst, property } => {
                let marker = kind_marker(arg.kind.unwrap_or(ValueKind::Scalar));
                binds.push(
                    quote!(let #local = #dsl::bind::<D, #marker>(set, <Self as #dsl::Equation<D>>::NAME, #property)?;),
                );
                args.push(if arg.passing == Passing::SliceMut {
                    quote!(#local.slice_mut(len))
                } else {
                    quote!(#local.slice(len))
                });
            }
            ArgRole::Property { side: Side::Const, property } => {
                let write = arg.passing == Passing::Mut;
                binds.push(quote!(let #local = #dsl::bind_constant(set, <Self as #dsl::Equation<D>>::NAME, #property, #write)?;));
                args.push(if write { quote!(&mut *#local) } else { quote!(*#local) });
            }
            ArgRole::Time => args.push(quote!(t)),
            ArgRole::TimeStep => args.push(quote!(dt)),
            // The checks have reported anything else.
            _ => args.push(quote!(::core::unreachable!())),
        }
    }
    let body = call(eq, phase, args);
    if kind == PhaseKind::Reduce {
        quote! {
            #[allow(unused_variables)]
            fn run_reduce(&mut self, set: &mut ::sph_runtime::ParticleSet<D>, t: f64, dt: f64) -> ::sph_runtime::Result<()> {
                let len = set.len();
                #(#binds)*
                unsafe { #body };
                ::core::result::Result::Ok(())
            }
        }
    } else {
        quote! {
            #[allow(unused_variables)]
            fn run_converged(&self, set: &mut ::sph_runtime::ParticleSet<D>, t: f64, dt: f64) -> ::sph_runtime::Result<bool> {
                let len = set.len();
                #(#binds)*
                ::core::result::Result::Ok(unsafe { #body })
            }
        }
    }
}

fn access_entry(phase: &Phase, arg: &Arg) -> Option<TokenStream> {
    let ArgRole::Property { side, property } = &arg.role else {
        return None;
    };
    let dsl = dsl();
    let phase_variant = format_ident!("{}", phase.kind.runtime_variant());
    let side_variant = format_ident!(
        "{}",
        match side {
            Side::Dst => "Dst",
            Side::Src => "Src",
            Side::Const => "Const",
        }
    );
    let kind_variant = format_ident!("{}", arg.kind.unwrap_or(ValueKind::Scalar).runtime_names().0);
    let write = arg.passing.writes();
    Some(quote! {
        #dsl::Access {
            phase: #dsl::Phase::#phase_variant,
            side: #dsl::Side::#side_variant,
            property: #property,
            kind: ::sph_runtime::PropertyKind::#kind_variant,
            write: #write,
        }
    })
}

/// The `PairNeeds` flags of the pair quantities the equation uses (or rewrites), in the
/// vocabulary's order.
fn pair_flags(eq: &Equation, rewritten_only: bool) -> Vec<syn::Ident> {
    PAIR_QUANTITIES
        .iter()
        .filter(|q| {
            eq.phases.iter().flat_map(|p| &p.args).any(|a| {
                matches!(a.role, ArgRole::Pair(p) if p.name == q.name) && (!rewritten_only || a.passing == Passing::Mut)
            })
        })
        .map(|q| format_ident!("{}", q.flag))
        .collect()
}

fn phase_flag(kind: PhaseKind) -> &'static str {
    match kind {
        PhaseKind::Initialize => "INITIALIZE",
        PhaseKind::Interact => "INTERACT",
        PhaseKind::PostLoop => "POST_LOOP",
        PhaseKind::Reduce => "REDUCE",
        PhaseKind::Converged => "CONVERGED",
    }
}
