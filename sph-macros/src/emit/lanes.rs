//! The lane twin of a pair body: the same body over the runtime's lane types, which the group
//! runs on several neighbours at once (`sph_runtime::lanes`).
//!
//! A body has a twin when every construct in it means the same lane by lane: arithmetic,
//! `let` bindings, closures over the DSL's types, the methods and helper functions the lane
//! types provide (a closed list, [`METHODS`] and [`HELPERS`]), sums into what it writes at
//! the destination (`*d_acc += ...`), and `if`s without `else` on comparisons whose bodies
//! only bind and sum (the sums masked to the lanes where the condition holds). Another
//! branch, a loop, a cast, a macro, a read of what it writes, or a call of anything else
//! keeps it scalar; [`scalar_because`] says
//! which, and the runtime reports it. The twin is the body with its types replaced (`f64` by
//! `Lanes`, `Vector<D>` by `LaneVector<D>`, `Tensor<D>` by `LaneTensor<D>`) and the
//! equation's constants (`self.c0`) broadcast; literals stay `f64`, which the lane types take
//! in arithmetic.

use std::collections::HashSet;

use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use syn::visit_mut::VisitMut;

use crate::model::{ArgRole, Equation, Passing, Phase, Side};

/// Methods a lane body may call: those the lane types have, with the scalar meaning.
pub const METHODS: &[&str] =
    &["dot", "norm", "norm_squared", "transpose", "trace", "sqrt", "abs", "recip", "max", "min", "powi", "exp"];

/// Functions a lane body may call: the runtime's pair terms (`sph_runtime::terms`), generic
/// over one lane or several. A term added there is added here.
pub const HELPERS: &[&str] = &["volume_factor", "harmonic_mean", "density_weighted_mean", "morris_factor"];

/// Constructors a lane body may call, as `Vector::zeros()`: type and function.
const CONSTRUCTORS: &[(&str, &str)] = &[("Vector", "zeros"), ("Tensor", "zeros"), ("Tensor", "identity")];

/// The method of the pair phase as written.
pub fn method<'a>(eq: &'a Equation, phase: &Phase) -> Option<&'a syn::ImplItemFn> {
    eq.item.items.iter().find_map(|item| match item {
        syn::ImplItem::Fn(f) if f.sig.ident == phase.ident => Some(f),
        _ => None,
    })
}

/// Why the pair phase cannot run lane by lane, or `None` when it can.
pub fn scalar_because(phase: &Phase, method: &syn::ImplItemFn) -> Option<String> {
    for arg in &phase.args {
        match &arg.role {
            ArgRole::SrcIndex => return Some("it reads `s_idx`, which is not one index in a lane body".into()),
            ArgRole::Property { side: Side::Const, .. } => return Some("it reads a constant of the set".into()),
            ArgRole::Pair(q) if arg.passing == Passing::Mut => {
                return Some(format!("it rewrites `{}` for the equations after it", q.name));
            }
            _ => {}
        }
    }
    let written = phase
        .args
        .iter()
        .filter(|a| matches!(a.role, ArgRole::Property { side: Side::Dst, .. }) && a.passing == Passing::Mut)
        .map(|a| a.ident.to_string())
        .collect();
    let mut body = Body { written, closures: HashSet::new() };
    method.block.stmts.iter().find_map(|stmt| body.statement(stmt))
}

/// The check of a body's statements, with what it writes and the closures it has bound.
struct Body {
    written: HashSet<String>,
    closures: HashSet<String>,
}

impl Body {
    fn statement(&mut self, stmt: &syn::Stmt) -> Option<String> {
        match stmt {
            syn::Stmt::Local(local) => {
                let name = match &local.pat {
                    syn::Pat::Ident(p) if p.subpat.is_none() && p.by_ref.is_none() => p.ident.to_string(),
                    syn::Pat::Type(t) if !is_value_type(&t.ty) => {
                        let ty = &t.ty;
                        return Some(format!("a `let` of type `{}`", quote!(#ty)));
                    }
                    syn::Pat::Type(t) => match &*t.pat {
                        syn::Pat::Ident(p) if p.subpat.is_none() && p.by_ref.is_none() => p.ident.to_string(),
                        _ => return Some("a `let` with a pattern".into()),
                    },
                    _ => return Some("a `let` with a pattern".into()),
                };
                let Some(init) = &local.init else {
                    return Some("a `let` without a value".into());
                };
                if init.diverge.is_some() {
                    return Some("a `let ... else`".into());
                }
                if matches!(&*init.expr, syn::Expr::Closure(_)) {
                    self.closures.insert(name.clone());
                }
                self.expression(&init.expr)
            }
            syn::Stmt::Expr(syn::Expr::If(branch), _) => {
                if branch.else_branch.is_some() {
                    return Some("an `if` with an `else`".into());
                }
                if let Some(reason) = self.condition(&branch.cond) {
                    return Some(reason);
                }
                let mut inner = self.clone_scope();
                branch.then_branch.stmts.iter().find_map(|stmt| match stmt {
                    syn::Stmt::Expr(e, _) if !inner.is_sum_at_destination(e) && !matches!(e, syn::Expr::If(_)) => {
                        Some("an `if` whose body does more than `let`s and sums at the destination".to_string())
                    }
                    syn::Stmt::Expr(_, _) | syn::Stmt::Local(_) => inner.statement(stmt),
                    _ => Some("an item or macro inside an `if`".to_string()),
                })
            }
            syn::Stmt::Expr(expr, _) => self.effect(expr),
            syn::Stmt::Item(_) => Some("an item inside the body".into()),
            syn::Stmt::Macro(_) => Some("a macro".into()),
        }
    }

    /// The same check with the closures bound so far, for a nested block.
    fn clone_scope(&self) -> Body {
        Body { written: self.written.clone(), closures: self.closures.clone() }
    }

    /// `*d_x += e` or `*d_x -= e` for a property `d_x` the body writes.
    fn is_sum_at_destination(&self, expr: &syn::Expr) -> bool {
        matches!(expr, syn::Expr::Binary(b)
            if matches!(b.op, syn::BinOp::AddAssign(_) | syn::BinOp::SubAssign(_))
                && matches!(&*b.left, syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Deref(_))
                    && path_ident(&u.expr).is_some_and(|name| self.written.contains(&name))))
    }

    /// The condition of an `if`: comparisons of lane expressions, joined by `&&`.
    fn condition(&self, expr: &syn::Expr) -> Option<String> {
        match expr {
            syn::Expr::Paren(p) => self.condition(&p.expr),
            syn::Expr::Binary(b) => match b.op {
                syn::BinOp::And(_) => self.condition(&b.left).or_else(|| self.condition(&b.right)),
                syn::BinOp::Lt(_) | syn::BinOp::Gt(_) | syn::BinOp::Le(_) | syn::BinOp::Ge(_) => {
                    self.expression(&b.left).or_else(|| self.expression(&b.right))
                }
                _ => Some(format!("the condition `{}`", short(expr))),
            },
            _ => Some(format!("the condition `{}`", short(expr))),
        }
    }

    /// A statement's expression: a sum into a written property, or an assignment to a local.
    fn effect(&self, expr: &syn::Expr) -> Option<String> {
        match expr {
            syn::Expr::Binary(b) if is_assigning(&b.op) => {
                match &*b.left {
                    syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Deref(_)) => {
                        let written = path_ident(&u.expr).is_some_and(|name| self.written.contains(&name));
                        if !written || !matches!(b.op, syn::BinOp::AddAssign(_) | syn::BinOp::SubAssign(_)) {
                            return Some("a write at the destination other than `+=` or `-=`".into());
                        }
                    }
                    left => {
                        if path_ident(left).is_none_or(|name| self.written.contains(&name)) {
                            return Some("an assignment to something other than a local".into());
                        }
                    }
                }
                self.expression(&b.right)
            }
            syn::Expr::Assign(a) => match &*a.left {
                syn::Expr::Unary(_) => Some("a write at the destination other than `+=` or `-=`".into()),
                left if path_ident(left).is_some_and(|name| !self.written.contains(&name)) => self.expression(&a.right),
                _ => Some("an assignment to something other than a local".into()),
            },
            other => Some(format!("the statement `{}`", short(other))),
        }
    }

    fn expression(&self, expr: &syn::Expr) -> Option<String> {
        match expr {
            syn::Expr::Lit(l) => match &l.lit {
                syn::Lit::Float(_) | syn::Lit::Int(_) => None,
                _ => Some("a literal that is not a number".into()),
            },
            syn::Expr::Path(p) => {
                if let Some(name) = path_ident(expr)
                    && self.written.contains(&name)
                {
                    return Some(format!("it reads `{name}`, which it writes"));
                }
                let last = p.path.segments.last().map(|s| s.ident.to_string()).unwrap_or_default();
                let constant = last.chars().all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_');
                if p.path.segments.len() == 1 || constant { None } else { Some(format!("the path `{}`", short(expr))) }
            }
            syn::Expr::Binary(b) => match b.op {
                syn::BinOp::Add(_) | syn::BinOp::Sub(_) | syn::BinOp::Mul(_) | syn::BinOp::Div(_) => {
                    self.expression(&b.left).or_else(|| self.expression(&b.right))
                }
                _ => Some(format!("the operator in `{}`", short(expr))),
            },
            syn::Expr::Unary(u) => match u.op {
                syn::UnOp::Neg(_) => self.expression(&u.expr),
                _ => Some(format!("`{}`", short(expr))),
            },
            syn::Expr::Paren(p) => self.expression(&p.expr),
            syn::Expr::Group(g) => self.expression(&g.expr),
            syn::Expr::Reference(r) if r.mutability.is_none() => self.expression(&r.expr),
            syn::Expr::MethodCall(m) => {
                let name = m.method.to_string();
                if !METHODS.contains(&name.as_str()) || m.turbofish.is_some() {
                    return Some(format!("the method `{name}`"));
                }
                // nalgebra's `max()` and `min()` of a vector's components have no lane form.
                if (name == "max" || name == "min") && m.args.len() != 1 {
                    return Some(format!("`{name}()` without an argument"));
                }
                self.expression(&m.receiver).or_else(|| m.args.iter().find_map(|a| self.expression(a)))
            }
            syn::Expr::Call(c) => {
                let syn::Expr::Path(f) = &*c.func else {
                    return Some(format!("the call `{}`", short(expr)));
                };
                let segments: Vec<String> = f.path.segments.iter().map(|s| s.ident.to_string()).collect();
                let allowed = match segments.as_slice() {
                    [name] => HELPERS.contains(&name.as_str()) || self.closures.contains(name),
                    [ty, function] => CONSTRUCTORS.contains(&(ty.as_str(), function.as_str())),
                    _ => false,
                };
                if !allowed {
                    return Some(format!("the call of `{}`", segments.join("::")));
                }
                c.args.iter().find_map(|a| self.expression(a))
            }
            syn::Expr::Field(f) => match (&*f.base, &f.member) {
                (syn::Expr::Path(p), syn::Member::Named(_)) if p.path.is_ident("self") => None,
                _ => Some(format!("the field `{}`", short(expr))),
            },
            syn::Expr::Index(i) => match &*i.index {
                syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Int(_), .. }) => self.expression(&i.expr),
                _ => Some(format!("the index in `{}`", short(expr))),
            },
            syn::Expr::Closure(c) => {
                let typed = c.inputs.iter().all(
                    |p| matches!(p, syn::Pat::Type(t) if matches!(&*t.pat, syn::Pat::Ident(_)) && is_value_type(&t.ty)),
                );
                if !typed || !matches!(c.output, syn::ReturnType::Default) {
                    return Some(
                        "a closure whose arguments are not all `f64`, `Vector` or `Tensor`, or with a return type"
                            .into(),
                    );
                }
                self.expression(&c.body)
            }
            syn::Expr::If(_) => Some("an `if`".into()),
            syn::Expr::Match(_) => Some("a `match`".into()),
            syn::Expr::ForLoop(_) | syn::Expr::While(_) | syn::Expr::Loop(_) => Some("a loop".into()),
            syn::Expr::Cast(_) => Some("a cast (`as`)".into()),
            syn::Expr::Macro(_) => Some("a macro".into()),
            syn::Expr::Return(_) => Some("a `return`".into()),
            other => Some(format!("`{}`", short(other))),
        }
    }
}

/// `f64`, `Vector<..>` or `Tensor<..>`: a type the twin has a lane form of.
fn is_value_type(ty: &syn::Type) -> bool {
    matches!(ty, syn::Type::Path(p) if p.qself.is_none()
        && p.path.segments.last().is_some_and(|s| lane_type(&s.ident.to_string()).is_some()))
}

fn is_assigning(op: &syn::BinOp) -> bool {
    matches!(
        op,
        syn::BinOp::AddAssign(_) | syn::BinOp::SubAssign(_) | syn::BinOp::MulAssign(_) | syn::BinOp::DivAssign(_)
    )
}

/// The identifier of a one-segment path expression.
fn path_ident(expr: &syn::Expr) -> Option<String> {
    match expr {
        syn::Expr::Path(p) => p.path.get_ident().map(|i| i.to_string()),
        _ => None,
    }
}

/// An expression as text, cut to a length that fits a message.
fn short(expr: &syn::Expr) -> String {
    let text = quote!(#expr).to_string().split_whitespace().collect::<Vec<_>>().join(" ");
    if text.chars().count() > 40 { format!("{}…", text.chars().take(40).collect::<String>()) } else { text }
}

/// The name of the lane twin of method `ident`.
pub fn twin_ident(ident: &syn::Ident) -> syn::Ident {
    format_ident!("{}_lanes", ident)
}

/// The lane twin: the method renamed, its property and pair arguments and its body over the
/// lane types, the equation's constants broadcast.
pub fn twin(method: &syn::ImplItemFn, phase: &Phase) -> syn::ImplItemFn {
    let mut twin = method.clone();
    twin.sig.ident = twin_ident(&method.sig.ident);
    twin.attrs.retain(|a| !a.path().is_ident("doc"));
    twin.attrs.push(syn::parse_quote!(#[doc(hidden)]));
    masked_branches(&mut twin.block.stmts, false);
    let mut lanes = ToLanes;
    for (input, arg) in twin.sig.inputs.iter_mut().filter(|i| matches!(i, syn::FnArg::Typed(_))).zip(&phase.args) {
        if let (syn::FnArg::Typed(typed), ArgRole::Property { .. } | ArgRole::Pair(_)) = (input, &arg.role) {
            lanes.visit_type_mut(&mut typed.ty);
        }
    }
    lanes.visit_block_mut(&mut twin.block);
    twin
}

/// `if cond { ... }` as a block whose sums at the destination add only in the lanes where
/// `cond` holds (`masked`), the lets computed in every lane (they have no effect): nested
/// `if`s and their enclosing conditions together.
fn masked_branches(stmts: &mut [syn::Stmt], inside: bool) {
    for stmt in stmts {
        match stmt {
            syn::Stmt::Expr(syn::Expr::If(branch), _) => {
                let condition = lane_condition(&branch.cond);
                let mask = if inside { quote!(__sph_mask & #condition) } else { condition };
                let mut body = branch.then_branch.stmts.clone();
                masked_branches(&mut body, true);
                *stmt = syn::Stmt::Expr(syn::parse_quote!({ let __sph_mask = #mask; #(#body)* }), None);
            }
            syn::Stmt::Expr(syn::Expr::Binary(sum), _) if inside && is_assigning(&sum.op) => {
                let right = &sum.right;
                sum.right = syn::parse_quote!(::sph_runtime::lanes::masked(__sph_mask, #right));
            }
            _ => {}
        }
    }
}

/// A condition of comparisons as a lane mask: `a < b` is `lanes::lt(a, b)`, `&&` is `&`.
fn lane_condition(expr: &syn::Expr) -> TokenStream {
    match expr {
        syn::Expr::Paren(p) => lane_condition(&p.expr),
        syn::Expr::Binary(b) => {
            let (left, right) = (&b.left, &b.right);
            let compare = |name: &str| {
                let name = format_ident!("{}", name);
                quote!(::sph_runtime::lanes::#name(#left, #right))
            };
            match b.op {
                syn::BinOp::And(_) => {
                    let (l, r) = (lane_condition(left), lane_condition(right));
                    quote!((#l & #r))
                }
                syn::BinOp::Lt(_) => compare("lt"),
                syn::BinOp::Gt(_) => compare("gt"),
                syn::BinOp::Le(_) => compare("le"),
                _ => compare("ge"),
            }
        }
        // The check admits nothing else.
        other => quote!(#other),
    }
}

/// Replaces the DSL's value types by the lane types, `Vector::zeros()` by
/// `LaneVector::zeros()`, and `self.c0` by `splat(self.c0)`.
struct ToLanes;

fn lane_type(name: &str) -> Option<syn::Ident> {
    match name {
        "f64" => Some(format_ident!("Lanes")),
        "Vector" => Some(format_ident!("LaneVector")),
        "Tensor" => Some(format_ident!("LaneTensor")),
        _ => None,
    }
}

impl VisitMut for ToLanes {
    fn visit_type_path_mut(&mut self, ty: &mut syn::TypePath) {
        syn::visit_mut::visit_type_path_mut(self, ty);
        if ty.qself.is_some() {
            return;
        }
        if let Some(last) = ty.path.segments.last()
            && let Some(lanes) = lane_type(&last.ident.to_string())
        {
            let arguments = last.arguments.clone();
            ty.path = syn::parse_quote!(::sph_runtime::lanes::#lanes #arguments);
        }
    }

    fn visit_expr_mut(&mut self, expr: &mut syn::Expr) {
        if let syn::Expr::Field(field) = expr
            && matches!(&*field.base, syn::Expr::Path(p) if p.path.is_ident("self"))
        {
            *expr = syn::parse_quote!(::sph_runtime::lanes::splat(#field));
            return;
        }
        // `powi`'s exponent is an integer: the equation's own, not broadcast.
        if let syn::Expr::MethodCall(call) = expr
            && call.method == "powi"
        {
            self.visit_expr_mut(&mut call.receiver);
            return;
        }
        if let syn::Expr::Path(path) = expr
            && path.qself.is_none()
            && path.path.segments.len() == 2
            && let Some(lanes) = lane_type(&path.path.segments[0].ident.to_string()).filter(|l| l != "Lanes")
        {
            let function = &path.path.segments[1];
            *expr = syn::parse_quote!(::sph_runtime::lanes::#lanes::#function);
            return;
        }
        syn::visit_mut::visit_expr_mut(self, expr);
    }
}

/// `run_pair_lanes` and `store_lane_accumulators` of the trait impl, for a pair phase with a
/// twin: the same arguments as `run_pair`'s, in lanes.
pub fn entry_points(phase: &Phase, call: impl Fn(Vec<TokenStream>) -> TokenStream) -> TokenStream {
    let dsl = super::dsl();
    let field = super::accumulator_field;
    let (mut value, mut source, mut write) = (0usize, 0usize, 0usize);
    let mut stores = Vec::new();
    let mut dst_column = 0usize;
    let args = phase
        .args
        .iter()
        .map(|a| match &a.role {
            ArgRole::Property { side: Side::Dst, .. } if a.passing == Passing::Mut => {
                let (f, w, k) = (field(a.kind), write, syn::Index::from(dst_column));
                write += 1;
                dst_column += 1;
                stores.push(quote!(*dst.#k.at(d_idx) = acc.#f[slots[#w]] + lanes.#f[slots[#w]].sum();));
                quote!(&mut (*acc).#f[slots[#w]])
            }
            ArgRole::Property { side: Side::Dst, .. } => {
                let k = syn::Index::from(value);
                value += 1;
                dst_column += 1;
                quote!(::sph_runtime::lanes::splat(values.#k))
            }
            ArgRole::Property { .. } => {
                let k = syn::Index::from(source);
                source += 1;
                quote!(src.#k.gather(s_idx))
            }
            ArgRole::Pair(q) => {
                let f = format_ident!("{}", q.name);
                quote!(pair.#f)
            }
            ArgRole::DstIndex => quote!(d_idx),
            ArgRole::SrcIndex => quote!(::core::unreachable!()),
            ArgRole::Time => quote!(t),
            ArgRole::TimeStep => quote!(dt),
        })
        .collect();
    let body = call(args);
    let acc_ptr = if write > 0 { quote!(let acc: *mut #dsl::LaneAccumulators<D> = acc;) } else { quote!() };
    quote! {
        #[inline(always)]
        #[allow(unused_variables)]
        unsafe fn run_pair_lanes(
            &self,
            slots: &[usize],
            acc: &mut #dsl::LaneAccumulators<D>,
            values: &Self::PairValues,
            src: &Self::PairSrc,
            d_idx: usize,
            s_idx: &[usize; ::sph_runtime::lanes::LANES],
            pair: &#dsl::LanePair<D>,
            t: f64,
            dt: f64,
        ) {
            #acc_ptr
            unsafe { #body }
        }
        #[inline(always)]
        #[allow(unused_variables)]
        unsafe fn store_lane_accumulators(
            dst: &Self::PairDst,
            d_idx: usize,
            slots: &[usize],
            acc: &#dsl::Accumulators<D>,
            lanes: &#dsl::LaneAccumulators<D>,
        ) {
            unsafe { #(#stores)* }
        }
    }
}
