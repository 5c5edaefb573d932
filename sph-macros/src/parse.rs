//! From the impl block's syntax to the [`model`](crate::model): names classified by the
//! vocabulary, types by their shape. Rules about what is allowed where live in `check.rs`.

use syn::spanned::Spanned;

use crate::context::Context;
use crate::model::{Arg, ArgRole, Dimension, Equation, Passing, Phase, Side};
use crate::vocabulary::{self, PAIR_QUANTITIES, PHASES, ValueKind};

/// Parses the impl block; errors go to `cx`, and what could be understood is returned.
pub fn equation(cx: &mut Context, item: syn::ItemImpl) -> Equation {
    let name = type_name(&item.self_ty);
    let has_dimension = item.generics.params.iter().any(|p| matches!(p, syn::GenericParam::Const(c) if c.ident == "D"));
    if let Some((path, _)) = &item.trait_ {
        cx.error(
            path.span(),
            "#[equation] goes on an inherent impl block (`impl MyEquation { ... }`), not on a trait impl",
        );
    }
    let mut phases = Vec::new();
    for impl_item in &item.items {
        if let syn::ImplItem::Fn(method) = impl_item
            && let Some(phase) = phase(cx, method)
        {
            phases.push(phase);
        }
    }
    if phases.is_empty() && cx.is_ok() {
        cx.error(item.self_ty.span(), format!("an equation needs at least one phase method: {}", phase_list()));
    }
    Equation { item, name, has_dimension, phases }
}

fn phase(cx: &mut Context, method: &syn::ImplItemFn) -> Option<Phase> {
    let ident = method.sig.ident.clone();
    let Some(kind) = vocabulary::phase(&ident.to_string()) else {
        let hint = vocabulary::closest(&ident.to_string(), PHASES.iter().map(|(n, _)| *n))
            .map(|c| format!("did you mean `{c}`? "))
            .unwrap_or_default();
        cx.error(
            ident.span(),
            format!(
                "unknown phase `{ident}`: {hint}the phases are {}; put helper methods in a separate impl block",
                phase_list()
            ),
        );
        return None;
    };
    let mut mutable_self = false;
    let mut args = Vec::new();
    let mut has_receiver = false;
    for input in &method.sig.inputs {
        match input {
            syn::FnArg::Receiver(r) => {
                has_receiver = true;
                match &r.kind {
                    syn::ReceiverKind::Reference(_, _, mutability) => mutable_self = mutability.is_some(),
                    _ => cx.error(r.span(), "a phase takes `&self` (or `&mut self` in `reduce`), not `self`"),
                }
            }
            syn::FnArg::Typed(pat_type) => {
                if let Some(arg) = argument(cx, pat_type) {
                    args.push(arg);
                }
            }
        }
    }
    if !has_receiver {
        cx.error(method.sig.ident.span(), format!("phase `{ident}` must take `&self` as its first argument"));
    }
    Some(Phase { kind, ident, mutable_self, args })
}

fn argument(cx: &mut Context, pat_type: &syn::PatType) -> Option<Arg> {
    let syn::Pat::Ident(pat) = &*pat_type.pat else {
        cx.error(pat_type.pat.span(), "phase arguments are plain names (`d_rho`, `s_m`, `dwij`, ...), not patterns");
        return None;
    };
    let ident = pat.ident.clone();
    let name = ident.to_string();
    let role = if name == vocabulary::DST_INDEX {
        ArgRole::DstIndex
    } else if name == vocabulary::SRC_INDEX {
        ArgRole::SrcIndex
    } else if name == vocabulary::TIME {
        ArgRole::Time
    } else if name == vocabulary::TIME_STEP {
        ArgRole::TimeStep
    } else if let Some(q) = vocabulary::pair_quantity(&name) {
        ArgRole::Pair(q)
    } else if let Some(property) = prefixed(&name, vocabulary::DST_PREFIX) {
        ArgRole::Property { side: Side::Dst, property }
    } else if let Some(property) = prefixed(&name, vocabulary::SRC_PREFIX) {
        ArgRole::Property { side: Side::Src, property }
    } else if let Some(property) = prefixed(&name, vocabulary::CONST_PREFIX) {
        ArgRole::Property { side: Side::Const, property }
    } else {
        unknown_argument(cx, &ident);
        return None;
    };
    let (passing, value_ty) = passing(&pat_type.ty);
    let type_name = last_segment(value_ty).unwrap_or_else(|| quote::quote!(#value_ty).to_string());
    let kind = match type_name.as_str() {
        "f64" => Some(ValueKind::Scalar),
        "Vector" => Some(ValueKind::Vector),
        "Tensor" => Some(ValueKind::Tensor),
        _ => None,
    };
    let dimension = matches!(kind, Some(ValueKind::Vector | ValueKind::Tensor)).then(|| dimension(value_ty));
    Some(Arg {
        ident,
        role,
        passing,
        kind,
        type_name,
        dimension,
        span: pat_type.span(),
        type_span: pat_type.ty.span(),
        value_ty: value_ty.clone(),
    })
}

fn unknown_argument(cx: &mut Context, ident: &syn::Ident) {
    let name = ident.to_string();
    // A reversed pair name is not a typo: say what the `ij` form is relative to it.
    if let Some(q) = vocabulary::reversed_pair_quantity(&name) {
        cx.error(
            ident.span(),
            format!("unknown argument `{name}`: did you mean `{0}`? note that `{0}` is {1}", q.name, q.swapped),
        );
        return;
    }
    let known = PAIR_QUANTITIES.iter().map(|q| q.name).chain([
        vocabulary::DST_INDEX,
        vocabulary::SRC_INDEX,
        vocabulary::TIME,
        vocabulary::TIME_STEP,
    ]);
    let hint = match vocabulary::closest(&name, known) {
        Some(c) => format!("did you mean `{c}`? "),
        None => String::new(),
    };
    let pairs: Vec<&str> = PAIR_QUANTITIES.iter().map(|q| q.name).collect();
    cx.error(
        ident.span(),
        format!(
            "unknown argument `{name}`: {hint}arguments are `d_<property>`, `s_<property>`, `c_<constant>`, \
             the pair quantities {}, and `d_idx`, `s_idx`, `t`, `dt`",
            pairs.join(" ")
        ),
    );
}

fn prefixed(name: &str, prefix: &str) -> Option<String> {
    name.strip_prefix(prefix).filter(|rest| !rest.is_empty()).map(str::to_owned)
}

/// How the type passes the value, and the value type underneath.
fn passing(ty: &syn::Type) -> (Passing, &syn::Type) {
    match ty {
        syn::Type::Reference(r) => {
            let mutable = r.mutability.is_some();
            match &*r.elem {
                syn::Type::Slice(s) => (if mutable { Passing::SliceMut } else { Passing::Slice }, &s.elem),
                elem => (if mutable { Passing::Mut } else { Passing::Ref }, elem),
            }
        }
        syn::Type::Paren(p) => passing(&p.elem),
        other => (Passing::Value, other),
    }
}

/// The dimension argument of a `Vector<..>` or `Tensor<..>` path type.
pub fn dimension(ty: &syn::Type) -> Dimension {
    let syn::Type::Path(p) = ty else { return Dimension::Other(String::new()) };
    let Some(syn::PathArguments::AngleBracketed(generics)) = p.path.segments.last().map(|s| &s.arguments) else {
        return Dimension::Other(String::new());
    };
    let args = &generics.args;
    let written = quote::quote!(#args).to_string();
    match args.first() {
        _ if args.len() != 1 => Dimension::Other(written),
        Some(syn::GenericArgument::Type(syn::Type::Path(d))) if d.qself.is_none() && d.path.is_ident("D") => {
            Dimension::Generic
        }
        // A bare name parses as a type; only expressions (literals, blocks) are constants.
        Some(syn::GenericArgument::Const(_)) => Dimension::Fixed(written),
        _ => Dimension::Other(written),
    }
}

fn last_segment(ty: &syn::Type) -> Option<String> {
    match ty {
        syn::Type::Path(p) => p.path.segments.last().map(|s| s.ident.to_string()),
        _ => None,
    }
}

fn type_name(ty: &syn::Type) -> String {
    last_segment(ty).unwrap_or_else(|| quote::quote!(#ty).to_string())
}

fn phase_list() -> String {
    "`initialize`, `interact` (or `loop_`), `post_loop`, `reduce` and `converged`".into()
}
