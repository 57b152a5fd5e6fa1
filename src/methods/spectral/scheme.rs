//! The public tuning types of the spectral method's temporal sequences: how a
//! bin is cut into strata, which stratum each frame samples and how a frame's
//! matrices are made to sum to I.

use crate::choice::choice;

/// How the frames of a temporal sequence are built. `--frames` uses
/// [`FrameScheme::DEFAULT`]; the others are kept so that it can be measured
/// against them (`cargo run -p specgen-research --release -- frames`).
///
/// Every scheme keeps the default bins. Over the M frames each bin is cut into
/// M strata ([`Strata`]) and frame f samples stratum slot(f, n) of bin n
/// ([`Order`]), so the M frames together visit every stratum of every bin once.
/// Sampled at its stratum's sensitivity-weighted mean offset, with the matrix
/// M·∫_stratum CMF·D65·bᵀ / ∫ȳ·D65 (the stratum's share of the bin, scaled to
/// stand for the whole bin), a frame's matrices no longer sum to I; the
/// [`Correction`] restores Σ_n K_{f,n} = I in every frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrameScheme {
    /// How a bin is cut into strata.
    pub strata: Strata,
    /// Which stratum each frame samples in each bin.
    pub order: Order,
    /// How each frame's matrices are made to sum to I.
    pub correction: Correction,
}

/// How a bin is cut into M strata.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Strata {
    /// Equal shares of the observer sensitivity (x̄ + ȳ + z̄)·D65: every stratum
    /// matrix has about the bin's weight, only its colour changes.
    Sensitivity,
    /// Equal widths in nm.
    Width,
    /// Equal shares of the placement density w^α·|du/dλ|^β with the exponents
    /// of N·M bins (the fitted exponents): the strata of all frames together are
    /// laid out as the bins of one N·M table would be.
    Density,
}

impl Strata {
    /// Every way of cutting a bin.
    pub const ALL: [Strata; 3] = [Strata::Sensitivity, Strata::Width, Strata::Density];
}

/// Which stratum frame f samples in bin n: the rank of a low-discrepancy value
/// x_n(f) among x_n(0), …, x_n(M − 1), so that every bin visits every stratum
/// once per cycle and any run of consecutive frames is spread over the bin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Order {
    /// The van der Corput sequence, the same stratum in every bin.
    Shared,
    /// Van der Corput, rotated in bin n by n times the golden ratio.
    Rotated,
    /// Kronecker sequences x_n(f) = ½ + f·α_n mod 1, α_n the powers of the
    /// generalised golden ratio of dimension N (Roberts' R_N sequence).
    Golden,
    /// Van der Corput with an independent nested (Owen) scramble per bin.
    Scrambled,
    /// A table of every bin's stratum in every frame, fitted through the TAA
    /// model on the training scene for M = 16 at N = 4 and 8 (`fitted.rs`): which
    /// strata of different bins share a frame, and the order a bin visits
    /// its strata in, change what an engine's exponential history and its
    /// 3×3 clip see. The same as `Golden` for every other N and M.
    Fitted,
}

impl Order {
    /// Every order.
    pub const ALL: [Order; 5] = [
        Order::Shared,
        Order::Rotated,
        Order::Golden,
        Order::Scrambled,
        Order::Fitted,
    ];
}

choice! {
    /// How a frame's matrices are made to sum to I.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
    pub enum Correction {
        /// The bins' own matrices in every frame (only the sample moves, to the
        /// stratum's centre quantile): no correction is needed, the frame average
        /// cannot follow the colour's change across a bin.
        Fixed = "fixed",
        /// K_{f,n} · (Σ_m K_{f,m})⁻¹.
        Right = "right",
        /// (Σ_m K_{f,m})⁻¹ · K_{f,n}.
        Left = "left",
        /// Each bin takes its sensitivity share s_n of the frame's residual.
        Shared = "shared",
        /// The residual of bin m (its stratum matrix less its bin matrix) is spread
        /// over the other bins in proportion to their shares, never over bin m
        /// itself: bin m's matrix then follows its stratum exactly.
        Others = "others",
        /// As [`Correction::Others`], but only over bin m's neighbours.
        Neighbours = "neighbours",
        /// The mean of [`Correction::Others`] and [`Correction::Right`]: half of
        /// the residual spread over the other bins, half taken out by the inverse
        /// of the frame's sum. Through an engine's TAA it lowers the fitted tables'
        /// error at 8 and 32 px and their flicker below either correction alone
        /// (at 2 px it lies between the two); with the plain sequence it is no
        /// gain at every size (N = 4 and 6 × 16 lose box average at 32 and 2 px).
        Mean = "mean",
        /// [`Correction::Mean`] at the N and M that [`Order::Fitted`] has tables
        /// for (M = 16, N = 4 and 8), [`Correction::Others`] at every other. The
        /// weight ½ was the best of seven mixes of Others and Right through the TAA
        /// model on the training scene, errors and flicker together, for N = 8
        /// and the second best for N = 4 (`strata mix --n N`).
        Fitted = "fitted",
    }
}

impl FrameScheme {
    /// What `--frames M > 1` uses (chosen on the training scene).
    pub const DEFAULT: FrameScheme = FrameScheme {
        strata: Strata::Sensitivity,
        order: Order::Fitted,
        correction: Correction::Fitted,
    };

    /// The scheme of earlier versions: fixed matrices, moving samples.
    pub const FIXED: FrameScheme = FrameScheme {
        strata: Strata::Sensitivity,
        order: Order::Shared,
        correction: Correction::Fixed,
    };
}
