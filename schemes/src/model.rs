//! How a model plugs into a scheme: the stages it runs before the scheme's rates, and the
//! term it adds to the rates group, fused there with the pressure gradient and the
//! viscosity. The built-in eddy-viscosity models implement it ([`crate::turbulence`]); so
//! can a user's crate, whose model then goes into every built-in scheme.

use sph_runtime::Kernel;
use sph_runtime::dsl::{Equation, Nothing, Stage};

use crate::FluidParameters;

/// A model a scheme takes: its stages and its rates term. The properties its equations
/// write are added to the sets when the scheme is built
/// ([`Scheme::add_properties`](sph_runtime::solver::Scheme::add_properties)); a property
/// they read and nothing writes is an error that names the equation when the scheme is
/// checked.
///
/// ```
/// use schemes::{FluidParameters, Model};
/// use sph_runtime::dsl::{Nothing, Stage};
/// use sph_runtime::Kernel;
///
/// /// A model that runs nothing: the scheme as it is.
/// struct Laminar;
///
/// impl<const D: usize> Model<D> for Laminar {
///     type Rates = Nothing;
///     fn name(&self) -> String {
///         "laminar".into()
///     }
///     fn stages<K: Kernel<D>>(&self, _: &FluidParameters, _: K) -> Vec<Box<dyn Stage<D>>> {
///         Vec::new()
///     }
///     fn rates(&self, _: &FluidParameters) -> Nothing {
///         Nothing
///     }
/// }
/// ```
pub trait Model<const D: usize> {
    /// The term the model adds to the scheme's rates group (fluid–fluid pairs), after the
    /// scheme's own equations; [`Nothing`] when it adds none.
    type Rates: Equation<D> + 'static;

    /// The model's name, for the summary.
    fn name(&self) -> String;

    /// The stages the model runs after the scheme's density stages and before its rates
    /// group (the eddy viscosity from the velocity gradient, say), with the scheme's kernel.
    fn stages<K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>>;

    /// The term of the rates group.
    fn rates(&self, p: &FluidParameters) -> Self::Rates;
}

/// No model: the scheme alone, the same monomorphised code as a scheme without the slot.
#[derive(Debug, Clone, Copy, Default)]
pub struct Laminar;

impl<const D: usize> Model<D> for Laminar {
    type Rates = Nothing;

    fn name(&self) -> String {
        "none".into()
    }

    fn stages<K: Kernel<D>>(&self, _: &FluidParameters, _: K) -> Vec<Box<dyn Stage<D>>> {
        Vec::new()
    }

    fn rates(&self, _: &FluidParameters) -> Nothing {
        Nothing
    }
}
