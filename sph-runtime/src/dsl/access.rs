//! What an equation reads and writes, as the macro declares it: the data the runtime checks
//! against the particle sets when a group is built.

use crate::particles::PropertyKind;

/// The phase of an equation in which an access happens.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Per destination, before the pair loop.
    Initialize,
    /// Per (destination, source) pair.
    Interact,
    /// Per destination, after the pair loop.
    PostLoop,
    /// Once, serial, over whole arrays.
    Reduce,
    /// Once per iteration of an iterated group.
    Converged,
}

/// Whose property an access is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// The destination particle (`d_`).
    Dst,
    /// The source particle (`s_`).
    Src,
    /// A constant of the destination set (`c_`).
    Const,
}

/// One property an equation touches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Access {
    /// In which phase.
    pub phase: Phase,
    /// Destination, source or set constant.
    pub side: Side,
    /// The property name (without its `d_`/`s_`/`c_` prefix).
    pub property: &'static str,
    /// The kind expected.
    pub kind: PropertyKind,
    /// True when the phase writes it.
    pub write: bool,
}

macro_rules! flags {
    ($(#[$doc:meta])* $name:ident { $($(#[$fdoc:meta])* $flag:ident = $bit:expr),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
        pub struct $name(u16);

        impl $name {
            /// None.
            pub const NONE: Self = Self(0);
            $($(#[$fdoc])* pub const $flag: Self = Self(1 << $bit);)*

            /// Both sets of flags.
            pub const fn with(self, other: Self) -> Self {
                Self(self.0 | other.0)
            }

            /// True when every flag of `other` is set.
            #[inline(always)]
            pub const fn contains(self, other: Self) -> bool {
                self.0 & other.0 == other.0
            }

            /// True when any flag of `other` is set.
            #[inline(always)]
            pub const fn intersects(self, other: Self) -> bool {
                self.0 & other.0 != 0
            }

            /// The names of the flags set.
            pub fn names(self) -> Vec<&'static str> {
                let mut names = Vec::new();
                $(if self.contains(Self::$flag) { names.push(stringify!($flag)); })*
                names
            }
        }
    };
}

flags! {
    /// The pair quantities an equation (or a group) needs; only these are computed.
    PairNeeds {
        /// x_i - x_j, periodic minimum image.
        XIJ = 0,
        /// v_i - v_j.
        VIJ = 1,
        /// |x_ij|.
        RIJ = 2,
        /// |x_ij|².
        R2IJ = 3,
        /// (h_i + h_j)/2.
        HIJ = 4,
        /// (ρ_i + ρ_j)/2.
        RHOIJ = 5,
        /// W(r_ij, h_ij).
        WIJ = 6,
        /// ∇_i W(r_ij, h_ij).
        DWIJ = 7,
    }
}

flags! {
    /// The phases an equation (or a group) defines.
    Phases {
        /// `initialize`.
        INITIALIZE = 0,
        /// `interact`.
        INTERACT = 1,
        /// `post_loop`.
        POST_LOOP = 2,
        /// `reduce`.
        REDUCE = 3,
        /// `converged`.
        CONVERGED = 4,
    }
}

/// The static description of one equation: its name, access and pair needs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EquationInfo {
    /// The equation's type name.
    pub name: &'static str,
    /// Every property access.
    pub access: &'static [Access],
    /// Pair quantities used.
    pub pair: PairNeeds,
    /// Pair quantities rewritten for the equations after it.
    pub rewrites: PairNeeds,
    /// Phases defined.
    pub phases: Phases,
    /// Why its pair phase has no lane twin, or `None` (see [`Equation::SCALAR_BECAUSE`]).
    ///
    /// [`Equation::SCALAR_BECAUSE`]: super::Equation::SCALAR_BECAUSE
    pub scalar_because: Option<&'static str>,
}

impl EquationInfo {
    /// The description of an equation type.
    pub fn of<const D: usize, E: super::Equation<D>>() -> Self {
        EquationInfo {
            name: E::NAME,
            access: E::ACCESS,
            pair: E::PAIR,
            rewrites: E::REWRITES,
            phases: E::PHASES,
            scalar_because: E::SCALAR_BECAUSE,
        }
    }
}
