//! Fixed-size state vectors: the arithmetic the integrators need, with no allocation.

/// A fixed-length vector of `f64` stored inline (a `[f64; N]`), so integrator stages live on
/// the stack and a step allocates nothing.
pub trait StateVector: Copy + PartialEq + core::fmt::Debug + Send + Sync + 'static {
    /// Number of elements.
    const LEN: usize;
    /// The zero vector.
    fn zeros() -> Self;
    /// The elements as a slice.
    fn as_slice(&self) -> &[f64];
    /// The elements as a mutable slice.
    fn as_mut_slice(&mut self) -> &mut [f64];
    /// `self + k * d`, element-wise.
    #[inline]
    fn add_scaled(&self, k: f64, d: &Self) -> Self {
        let mut out = *self;
        for (o, di) in out.as_mut_slice().iter_mut().zip(d.as_slice()) {
            *o += k * di;
        }
        out
    }
    /// Index of the first element that is NaN or infinite, if any.
    #[inline]
    fn first_non_finite(&self) -> Option<usize> {
        self.as_slice().iter().position(|v| !v.is_finite())
    }
    /// Build from a slice of exactly `LEN` elements.
    fn from_slice(s: &[f64]) -> Option<Self> {
        if s.len() != Self::LEN {
            return None;
        }
        let mut out = Self::zeros();
        out.as_mut_slice().copy_from_slice(s);
        Some(out)
    }
}

impl<const N: usize> StateVector for [f64; N] {
    const LEN: usize = N;
    #[inline]
    fn zeros() -> Self {
        [0.0; N]
    }
    #[inline]
    fn as_slice(&self) -> &[f64] {
        self
    }
    #[inline]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
}
