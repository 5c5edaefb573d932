//! The rules of the DSL, one small function each. Every rule reports at the span of the
//! offending argument, with the fix in the message.

use crate::context::Context;
use crate::model::{Arg, ArgRole, Dimension, Equation, Passing, Phase, Side};
use crate::vocabulary::{PhaseKind, ValueKind};

/// Runs every rule.
pub fn equation(cx: &mut Context, eq: &Equation) {
    phases_are_unique(cx, eq);
    for phase in &eq.phases {
        receiver(cx, phase);
        signature_shape(cx, eq, phase);
        for arg in &phase.args {
            source_is_read_only(cx, arg);
            source_only_in_pair_phase(cx, phase, arg);
            pair_quantity_only_in_pair_phase(cx, phase, arg);
            pair_quantity_type(cx, arg);
            property_type(cx, phase, arg);
            dimension_is_generic(cx, arg);
            index_and_time_types(cx, phase, arg);
        }
        arguments_are_unique(cx, phase);
    }
}

/// `s_` properties are read only: a destination writes only its own entries.
fn source_is_read_only(cx: &mut Context, arg: &Arg) {
    if let ArgRole::Property { side: Side::Src, property } = &arg.role
        && arg.passing.writes()
    {
        cx.error(
            arg.span,
            format!(
                "source properties are read only: `s_{property}` cannot be `&mut`; \
                 an equation writes the destination only (`d_{property}: &mut ...`)"
            ),
        );
    }
}

/// Source particles exist only in the pair phase.
fn source_only_in_pair_phase(cx: &mut Context, phase: &Phase, arg: &Arg) {
    let is_source = matches!(arg.role, ArgRole::Property { side: Side::Src, .. } | ArgRole::SrcIndex);
    if is_source && phase.kind != PhaseKind::Interact {
        cx.error(
            arg.span,
            format!(
                "`{}` belongs to a source particle, which only the pair phase (`interact`) sees; `{}` runs per destination",
                arg.ident, phase.ident
            ),
        );
    }
}

/// Pair quantities exist only in the pair phase; `reduce` and `converged` see whole arrays.
fn pair_quantity_only_in_pair_phase(cx: &mut Context, phase: &Phase, arg: &Arg) {
    let ArgRole::Pair(q) = arg.role else { return };
    if phase.kind == PhaseKind::Interact {
        return;
    }
    let why = if phase.kind.is_whole_array() {
        format!("`{}` runs once over whole arrays after the sweeps and takes no per-pair argument", phase.ident)
    } else {
        format!("`{}` runs once per destination, outside the pair loop", phase.ident)
    };
    cx.error(arg.span, format!("pair quantity `{}` ({}) is only available in `interact`: {why}", q.name, q.meaning));
}

/// A pair quantity has one type; only `wij` and `dwij` may be rewritten (`&mut`), the hook for
/// kernel corrections.
fn pair_quantity_type(cx: &mut Context, arg: &Arg) {
    let ArgRole::Pair(q) = arg.role else { return };
    if arg.kind != Some(q.kind) || matches!(arg.passing, Passing::Slice | Passing::SliceMut | Passing::Ref) {
        cx.error(
            arg.type_span,
            format!(
                "pair quantity `{}` ({}) has type `{}`: write `{}: {}`",
                q.name,
                q.meaning,
                q.kind.spelling(),
                q.name,
                q.kind.spelling()
            ),
        );
    } else if arg.passing == Passing::Mut && !q.rewritable {
        cx.error(
            arg.span,
            format!(
                "pair quantity `{}` cannot be rewritten: only `wij` and `dwij` take `&mut` (kernel corrections)",
                q.name
            ),
        );
    }
}

/// Property and constant arguments: a DSL value type, passed in the way the phase allows.
fn property_type(cx: &mut Context, phase: &Phase, arg: &Arg) {
    let ArgRole::Property { side, property } = &arg.role else {
        return;
    };
    let prefix = match side {
        Side::Dst => "d_",
        Side::Src => "s_",
        Side::Const => "c_",
    };
    if *side == Side::Const {
        if !phase.kind.is_whole_array() {
            cx.error(arg.span, format!("set constants (`c_{property}`) are read in `reduce` and `converged` only; per-particle phases take equation fields (`self.{property}`)"));
        } else if arg.kind != Some(ValueKind::Scalar) || !matches!(arg.passing, Passing::Value | Passing::Mut) {
            cx.error(
                arg.type_span,
                format!(
                    "a set constant is a scalar: write `c_{property}: f64` to read or `c_{property}: &mut f64` to write"
                ),
            );
        } else if arg.passing == Passing::Mut && phase.kind == PhaseKind::Converged {
            cx.error(arg.span, format!("`converged` only reads: write `c_{property}: f64`"));
        }
        return;
    }
    let Some(kind) = arg.kind else {
        cx.error(
            arg.type_span,
            format!(
                "unsupported type `{}` for `{prefix}{property}`: properties are `f64`, `Vector<D>` or `Tensor<D>`",
                arg.type_name
            ),
        );
        return;
    };
    let spelled = kind.spelling();
    if phase.kind.is_whole_array() {
        let ok = match arg.passing {
            Passing::Slice => true,
            Passing::SliceMut => phase.kind == PhaseKind::Reduce,
            _ => false,
        };
        if !ok {
            let form = if phase.kind == PhaseKind::Reduce {
                format!("`{prefix}{property}: &[{spelled}]` to read or `&mut [{spelled}]` to write")
            } else {
                format!("`{prefix}{property}: &[{spelled}]` (converged only reads)")
            };
            cx.error(arg.type_span, format!("`{}` sees whole arrays: write {form}", phase.ident));
        }
    } else {
        match arg.passing {
            Passing::Value | Passing::Mut => {}
            Passing::Ref => cx.error(
                arg.type_span,
                format!(
                    "pass `{prefix}{property}` by value to read it (`{spelled}`) or as `&mut {spelled}` to write it"
                ),
            ),
            Passing::Slice | Passing::SliceMut => cx.error(
                arg.type_span,
                format!(
                    "`{}` runs per particle: `{prefix}{property}` is one value (`{spelled}`), not a slice",
                    phase.ident
                ),
            ),
        }
    }
}

/// `Vector<D>` and `Tensor<D>`, never a dimension of their own: the columns are bound in the
/// macro's `D`, so `Tensor<3>` would not match them (rustc's error then points at the macro).
fn dimension_is_generic(cx: &mut Context, arg: &Arg) {
    let Some(dimension) = &arg.dimension else { return };
    // A pair quantity of the wrong kind has its own message, with the whole fix.
    if let ArgRole::Pair(q) = arg.role
        && arg.kind != Some(q.kind)
    {
        return;
    }
    let ty = &arg.type_name;
    let what = match dimension {
        Dimension::Generic => return,
        Dimension::Fixed(d) => format!("`{ty}<{d}>` fixes the dimension"),
        Dimension::Other(d) if d.is_empty() => format!("`{ty}` needs the dimension"),
        Dimension::Other(d) => format!("`{ty}<{d}>` uses a dimension other than `D`"),
    };
    cx.error_spanned(
        &arg.value_ty,
        format!(
            "{what}: write `{ty}<D>`; the macro makes the equation generic in the dimension D, \
             so one definition serves 2D and 3D"
        ),
    );
}

/// `d_idx` and `s_idx` are `usize`; `t` and `dt` are `f64`; all by value.
fn index_and_time_types(cx: &mut Context, phase: &Phase, arg: &Arg) {
    let expected = match arg.role {
        ArgRole::DstIndex | ArgRole::SrcIndex => "usize",
        ArgRole::Time | ArgRole::TimeStep => "f64",
        _ => return,
    };
    if arg.passing != Passing::Value || arg.type_name != expected {
        cx.error(arg.type_span, format!("`{}` has type `{expected}`: write `{}: {expected}`", arg.ident, arg.ident));
    }
    if matches!(arg.role, ArgRole::DstIndex) && phase.kind.is_whole_array() {
        cx.error(arg.span, format!("`{}` runs once over whole arrays: there is no `d_idx`", phase.ident));
    }
}

/// One argument per property and side within a phase.
fn arguments_are_unique(cx: &mut Context, phase: &Phase) {
    for (i, arg) in phase.args.iter().enumerate() {
        if phase.args[..i].iter().any(|a| a.ident == arg.ident) {
            cx.error(arg.span, format!("argument `{}` appears twice", arg.ident));
        }
    }
}

/// Each phase at most once (`interact` and `loop_` are the same phase).
fn phases_are_unique(cx: &mut Context, eq: &Equation) {
    for (i, phase) in eq.phases.iter().enumerate() {
        if let Some(first) = eq.phases[..i].iter().find(|p| p.kind == phase.kind) {
            cx.error(
                phase.ident.span(),
                format!("phase `{}` is defined twice (as `{}` already)", phase.ident, first.ident),
            );
        }
    }
}

/// `&mut self` only where the phase runs serially.
fn receiver(cx: &mut Context, phase: &Phase) {
    if phase.mutable_self && phase.kind != PhaseKind::Reduce {
        cx.error(
            phase.ident.span(),
            format!("`{}` runs in parallel and takes `&self`; only `reduce` may take `&mut self`", phase.ident),
        );
    }
}

/// No generics of the user's own on a phase, and the right return type.
fn signature_shape(cx: &mut Context, eq: &Equation, phase: &Phase) {
    let Some(sig) = eq.item.items.iter().find_map(|item| match item {
        syn::ImplItem::Fn(f) if f.sig.ident == phase.ident => Some(&f.sig),
        _ => None,
    }) else {
        return;
    };
    if !sig.generics.params.is_empty() {
        cx.error(
            phase.ident.span(),
            "phase methods take no generic parameters: the dimension `D` is added by #[equation] (or declared on the impl)",
        );
    }
    let returns_something = !matches!(sig.output, syn::ReturnType::Default);
    let returns_bool = matches!(&sig.output, syn::ReturnType::Type(_, ty) if matches!(&**ty, syn::Type::Path(p) if p.path.is_ident("bool")));
    match phase.kind {
        PhaseKind::Converged if !returns_bool => {
            cx.error(phase.ident.span(), "`converged` returns `bool`: true when this equation has converged");
        }
        PhaseKind::Converged => {}
        _ if returns_something => {
            cx.error(
                phase.ident.span(),
                format!("`{}` returns nothing: it writes through `&mut` arguments", phase.ident),
            );
        }
        _ => {}
    }
}
