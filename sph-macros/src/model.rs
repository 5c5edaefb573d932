//! The parsed equation: what the emitters read. Every node keeps the span of the syntax it
//! came from, so later errors point at the offending argument.

use proc_macro2::Span;

use crate::vocabulary::{PairQuantity, PhaseKind, ValueKind};

/// One `#[equation]` impl block.
pub struct Equation {
    /// The impl block as written (its non-phase items are kept as they are).
    pub item: syn::ItemImpl,
    /// The type name, for messages and the runtime's `NAME`.
    pub name: String,
    /// True when the impl already declares `const D: usize` (the equation struct is generic
    /// in the dimension); otherwise each phase method gets its own `const D`.
    pub has_dimension: bool,
    /// The phases, in the order written.
    pub phases: Vec<Phase>,
}

/// One phase method.
pub struct Phase {
    /// Which phase.
    pub kind: PhaseKind,
    /// The method's identifier.
    pub ident: syn::Ident,
    /// `&mut self` (allowed in `reduce` only) rather than `&self`.
    pub mutable_self: bool,
    /// The arguments, in order.
    pub args: Vec<Arg>,
}

/// Which particle an argument belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The destination particle (`d_`).
    Dst,
    /// The source particle (`s_`).
    Src,
    /// A constant of the destination set (`c_`).
    Const,
}

/// How an argument is passed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Passing {
    /// By value: read.
    Value,
    /// `&mut T`: read and write.
    Mut,
    /// `&[T]`: a whole array, read.
    Slice,
    /// `&mut [T]`: a whole array, written.
    SliceMut,
    /// `&T`: not part of the vocabulary, reported by the checks.
    Ref,
}

impl Passing {
    /// True when the argument writes.
    pub fn writes(self) -> bool {
        matches!(self, Passing::Mut | Passing::SliceMut)
    }
}

/// What an argument is.
pub enum ArgRole {
    /// A property or constant.
    Property {
        /// Destination, source or constant.
        side: Side,
        /// The property name without its prefix.
        property: String,
    },
    /// A pair quantity.
    Pair(&'static PairQuantity),
    /// `d_idx`.
    DstIndex,
    /// `s_idx`.
    SrcIndex,
    /// `t`.
    Time,
    /// `dt`.
    TimeStep,
}

/// One argument of a phase method.
pub struct Arg {
    /// The identifier as written.
    pub ident: syn::Ident,
    /// What it is.
    pub role: ArgRole,
    /// How it is passed.
    pub passing: Passing,
    /// The value type after stripping references and slices, when it is one of the DSL's.
    pub kind: Option<ValueKind>,
    /// The last path segment of the value type as written, for messages.
    pub type_name: String,
    /// The dimension written in the value type, for `Vector<..>` and `Tensor<..>`.
    pub dimension: Option<Dimension>,
    /// The span of the whole argument.
    pub span: Span,
    /// The span of the type.
    pub type_span: Span,
    /// The value type as written (`Tensor<3>` in `&mut Tensor<3>`), for errors that cover
    /// all of it.
    pub value_ty: syn::Type,
}

/// The dimension argument of a `Vector<..>` or `Tensor<..>` type, as written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Dimension {
    /// `D`, the dimension the macro makes the equation generic in.
    Generic,
    /// A literal or a constant expression (`3`, `{ 2 }`): one dimension only.
    Fixed(String),
    /// Another name (`N`), several arguments, or none (empty).
    Other(String),
}
