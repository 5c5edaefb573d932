//! The emitters: the code generated for one equation, and the fused tuples of equations.

pub mod equation;
mod lanes;
pub mod lists;

use proc_macro2::TokenStream;
use quote::quote;

use crate::vocabulary::ValueKind;

/// The path of the runtime's DSL module, as the generated code names it.
pub fn dsl() -> TokenStream {
    quote!(::sph_runtime::dsl)
}

/// The value type of a kind in generated code.
pub fn value_type(kind: ValueKind) -> TokenStream {
    match kind {
        ValueKind::Scalar => quote!(f64),
        ValueKind::Vector => quote!(::sph_runtime::Vector<D>),
        ValueKind::Tensor => quote!(::sph_runtime::Tensor<D>),
    }
}

/// The kind marker type of a kind in generated code.
pub fn kind_marker(kind: ValueKind) -> TokenStream {
    let marker = quote::format_ident!("{}", kind.runtime_names().1);
    quote!(::sph_runtime::particles::#marker)
}

/// The field of the runtime's `Accumulators` (and `LaneAccumulators`) that holds a kind.
pub fn accumulator_field(kind: Option<ValueKind>) -> proc_macro2::Ident {
    quote::format_ident!(
        "{}",
        match kind.unwrap_or(ValueKind::Scalar) {
            ValueKind::Scalar => "scalars",
            ValueKind::Vector => "vectors",
            ValueKind::Tensor => "tensors",
        }
    )
}
