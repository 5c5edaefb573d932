//! The closed vocabulary of the DSL, in one place: argument prefixes, phase names, pair
//! quantities and their types. Everything else in the crate refers to these tables.

/// Prefix of a destination-particle property argument (`d_rho`).
pub const DST_PREFIX: &str = "d_";
/// Prefix of a source-particle (neighbour) property argument (`s_m`).
pub const SRC_PREFIX: &str = "s_";
/// Prefix of a destination-set constant argument (`c_dt_cfl`), for `reduce` and `converged`.
pub const CONST_PREFIX: &str = "c_";

/// The index of the destination particle.
pub const DST_INDEX: &str = "d_idx";
/// The index of the source particle.
pub const SRC_INDEX: &str = "s_idx";
/// The time.
pub const TIME: &str = "t";
/// The time step.
pub const TIME_STEP: &str = "dt";

/// What one phase method of an equation is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseKind {
    /// Per destination, before the pair loop.
    Initialize,
    /// Per (destination, source) pair.
    Interact,
    /// Per destination, after all pairs.
    PostLoop,
    /// Once, serial, over whole arrays.
    Reduce,
    /// Once per iteration of an iterated group: has this equation converged?
    Converged,
}

impl PhaseKind {
    /// The name of the phase in the runtime's `Phase` enum.
    pub fn runtime_variant(self) -> &'static str {
        match self {
            PhaseKind::Initialize => "Initialize",
            PhaseKind::Interact => "Interact",
            PhaseKind::PostLoop => "PostLoop",
            PhaseKind::Reduce => "Reduce",
            PhaseKind::Converged => "Converged",
        }
    }

    /// True for the phases that see whole arrays.
    pub fn is_whole_array(self) -> bool {
        matches!(self, PhaseKind::Reduce | PhaseKind::Converged)
    }
}

/// Method names that are phases. `loop` is a Rust keyword, so PySPH's `loop` is `interact`
/// or `loop_`.
pub const PHASES: &[(&str, PhaseKind)] = &[
    ("initialize", PhaseKind::Initialize),
    ("interact", PhaseKind::Interact),
    ("loop_", PhaseKind::Interact),
    ("post_loop", PhaseKind::PostLoop),
    ("reduce", PhaseKind::Reduce),
    ("converged", PhaseKind::Converged),
];

/// The shape of a value: what the runtime calls a property kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueKind {
    /// `f64`.
    Scalar,
    /// `Vector<D>`.
    Vector,
    /// `Tensor<D>`.
    Tensor,
}

impl ValueKind {
    /// How the type is written in a signature.
    pub fn spelling(self) -> &'static str {
        match self {
            ValueKind::Scalar => "f64",
            ValueKind::Vector => "Vector<D>",
            ValueKind::Tensor => "Tensor<D>",
        }
    }

    /// The runtime's `PropertyKind` variant and kind marker type.
    pub fn runtime_names(self) -> (&'static str, &'static str) {
        match self {
            ValueKind::Scalar => ("Scalar", "ScalarKind"),
            ValueKind::Vector => ("Vector", "VectorKind"),
            ValueKind::Tensor => ("Tensor", "TensorKind"),
        }
    }
}

/// A quantity of a particle pair that the runtime computes for the pair phase.
#[derive(Debug)]
pub struct PairQuantity {
    /// The argument name, also the field of the runtime's `Pair`.
    pub name: &'static str,
    /// Its type.
    pub kind: ValueKind,
    /// The constant of the runtime's `PairNeeds` that asks for it.
    pub flag: &'static str,
    /// Whether an equation may rewrite it for the equations after it (`&mut dwij`), the
    /// declared hook for kernel-gradient and kernel corrections.
    pub rewritable: bool,
    /// What it is, for error messages.
    pub meaning: &'static str,
    /// What it is and how it relates to the same quantity with i and j swapped, for the hint
    /// on a reversed name (`xji`, `dwji`): the runtime computes the `ij` forms only.
    pub swapped: &'static str,
}

/// Every pair quantity.
pub const PAIR_QUANTITIES: &[PairQuantity] = &[
    PairQuantity {
        name: "xij",
        kind: ValueKind::Vector,
        flag: "XIJ",
        rewritable: false,
        meaning: "x_i - x_j (periodic minimum image)",
        swapped: "x_i − x_j, the negative of x_j − x_i: write `-xij`",
    },
    PairQuantity {
        name: "vij",
        kind: ValueKind::Vector,
        flag: "VIJ",
        rewritable: false,
        meaning: "v_i - v_j",
        swapped: "v_i − v_j, the negative of v_j − v_i: write `-vij`",
    },
    PairQuantity {
        name: "rij",
        kind: ValueKind::Scalar,
        flag: "RIJ",
        rewritable: false,
        meaning: "|x_ij|",
        swapped: "|x_i − x_j|, which equals r_ji: use `rij` as it is",
    },
    PairQuantity {
        name: "r2ij",
        kind: ValueKind::Scalar,
        flag: "R2IJ",
        rewritable: false,
        meaning: "|x_ij|²",
        swapped: "|x_i − x_j|², which equals r_ji²: use `r2ij` as it is",
    },
    PairQuantity {
        name: "hij",
        kind: ValueKind::Scalar,
        flag: "HIJ",
        rewritable: false,
        meaning: "(h_i + h_j)/2",
        swapped: "(h_i + h_j)/2, which equals h_ji: use `hij` as it is",
    },
    PairQuantity {
        name: "rhoij",
        kind: ValueKind::Scalar,
        flag: "RHOIJ",
        rewritable: false,
        meaning: "(ρ_i + ρ_j)/2",
        swapped: "(ρ_i + ρ_j)/2, which equals ρ_ji: use `rhoij` as it is",
    },
    PairQuantity {
        name: "wij",
        kind: ValueKind::Scalar,
        flag: "WIJ",
        rewritable: true,
        meaning: "W(r_ij, h_ij)",
        swapped: "W(r_ij, h_ij), which equals W_ji (the kernel is symmetric): use `wij` as it is",
    },
    PairQuantity {
        name: "dwij",
        kind: ValueKind::Vector,
        flag: "DWIJ",
        rewritable: true,
        meaning: "∇_i W(r_ij, h_ij)",
        swapped: "∇_i W(r_ij, h_ij), and ∇_i W_ij = −∇_j W_ji: write `-dwij` for ∇_j W_ji",
    },
];

/// The pair quantity of that name.
pub fn pair_quantity(name: &str) -> Option<&'static PairQuantity> {
    PAIR_QUANTITIES.iter().find(|q| q.name == name)
}

/// The pair quantity that `name` writes with i and j swapped (`xji`, `r2ji`, `dwji`).
pub fn reversed_pair_quantity(name: &str) -> Option<&'static PairQuantity> {
    let stem = name.strip_suffix("ji")?;
    PAIR_QUANTITIES.iter().find(|q| q.name.strip_suffix("ij") == Some(stem))
}

/// The phase of that method name.
pub fn phase(name: &str) -> Option<PhaseKind> {
    PHASES.iter().find(|(n, _)| *n == name).map(|(_, k)| *k)
}

/// The closest known name within two edits, for "did you mean" hints.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (edit_distance(name, c), c))
        .filter(|(d, _)| *d <= 2)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous + usize::from(ca != *cb);
            previous = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(previous + 1);
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_pair_quantity_is_found_from_its_reversed_name() {
        for q in PAIR_QUANTITIES {
            let reversed = format!("{}ji", q.name.strip_suffix("ij").expect("pair quantities end in `ij`"));
            assert_eq!(reversed_pair_quantity(&reversed).map(|r| r.name), Some(q.name));
            assert!(q.swapped.contains(&format!("`{}`", q.name)) || q.swapped.contains(&format!("`-{}`", q.name)));
        }
        for name in ["xij", "ji", "pji", "dw_ji", "xj"] {
            assert!(reversed_pair_quantity(name).is_none(), "{name}");
        }
    }
}
