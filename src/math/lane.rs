//! The number type the model kernel is written over: one `f64` (the scalar path) or a block
//! of `N` aircraft's values side by side ([`Lanes`], structure of arrays) that the compiler
//! turns into SSE2, AVX2 or AVX-512 vector instructions.
//!
//! Every operation acts lane by lane with the IEEE-754 operation of the scalar code (`+ − × ÷`
//! and `sqrt` are correctly rounded, so each lane is bit for bit what `f64` computes), and
//! nothing contracts a multiply and an add into an FMA (Rust never does so on its own). The
//! elementary functions the model needs are in [`crate::math::elementary`], written once over
//! this trait for the same reason.
//!
//! The kernel's functions are `#[inline(always)]` in optimized builds only — where they must be
//! inlined into the SIMD dispatch clones ([`crate::sim::batch`]) to be compiled with their
//! vector instructions; a debug build keeps them out of line (same results, slower), because
//! the whole kernel inlined at `opt-level = 0` needs more than a thread's stack.

// Lane-wise loops index every array by the lane number on purpose: it is the shape the
// reader (and the vectorizer) should see.
#![allow(clippy::needless_range_loop, clippy::assign_op_pattern)]

use core::ops::{Add, Div, Mul, Neg, Sub};

/// `pick!(mask, a, b)`: `a` where `mask`, else `b` — each lane gets what the scalar gets,
/// and a side no lane takes is not evaluated (the scalar evaluates only its branch; a block
/// both only when its lanes disagree). A macro, not a function taking closures: closures the
/// optimizer leaves out of line would be compiled without the dispatch clone's vector
/// instructions ([`crate::math::cpu`]).
macro_rules! pick {
    ($m:expr, $a:expr, $b:expr) => {{
        let m = $m;
        if $crate::math::lane::Mask::all(m) {
            $a
        } else if !$crate::math::lane::Mask::any(m) {
            $b
        } else {
            $crate::math::lane::Lane::select(m, $a, $b)
        }
    }};
}
pub(crate) use pick;

/// A lane-wise truth value: `bool` for `f64`, one `bool` per lane for [`Lanes`].
pub trait Mask: Copy {
    /// True in every lane.
    fn all(self) -> bool;
    /// True in some lane.
    fn any(self) -> bool;
    /// Lane-wise and.
    fn and(self, o: Self) -> Self;
    /// Lane-wise not.
    fn not(self) -> Self;
    /// Write the lanes to the first lanes of `out`.
    fn write(self, out: &mut [bool]);
}

impl Mask for bool {
    #[inline(always)]
    fn all(self) -> bool {
        self
    }
    #[inline(always)]
    fn any(self) -> bool {
        self
    }
    #[inline(always)]
    fn and(self, o: bool) -> bool {
        self && o
    }
    #[inline(always)]
    fn not(self) -> bool {
        !self
    }
    #[inline(always)]
    fn write(self, out: &mut [bool]) {
        out[0] = self;
    }
}

/// Lane-wise booleans of a [`Lanes`] block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MaskN<const N: usize>(pub [bool; N]);

impl<const N: usize> Mask for MaskN<N> {
    #[inline(always)]
    fn all(self) -> bool {
        self.0.iter().all(|&b| b)
    }
    #[inline(always)]
    fn any(self) -> bool {
        self.0.iter().any(|&b| b)
    }
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        let mut m = self.0;
        for i in 0..N {
            m[i] &= o.0[i];
        }
        MaskN(m)
    }
    #[inline(always)]
    fn not(self) -> Self {
        let mut m = self.0;
        for b in &mut m {
            *b = !*b;
        }
        MaskN(m)
    }
    #[inline(always)]
    fn write(self, out: &mut [bool]) {
        out[..N].copy_from_slice(&self.0);
    }
}

/// Lane-wise raw IEEE-754 bits (`u64` for `f64`), with the integer operations the elementary
/// functions take apart and build doubles with. Shifts are by `0 ..= 63`; additions wrap.
pub trait Bits: Copy {
    /// `self + k` in every lane (wrapping).
    fn add(self, k: u64) -> Self;
    /// `self & k` in every lane.
    fn and(self, k: u64) -> Self;
    /// `self | k` in every lane.
    fn or(self, k: u64) -> Self;
    /// `self | o`, lane by lane.
    fn or_bits(self, o: Self) -> Self;
    /// `self << s` in every lane.
    fn shl(self, s: u32) -> Self;
    /// `self >> s` (logical) in every lane.
    fn shr(self, s: u32) -> Self;
}

impl Bits for u64 {
    #[inline(always)]
    fn add(self, k: u64) -> u64 {
        self.wrapping_add(k)
    }
    #[inline(always)]
    fn and(self, k: u64) -> u64 {
        self & k
    }
    #[inline(always)]
    fn or(self, k: u64) -> u64 {
        self | k
    }
    #[inline(always)]
    fn or_bits(self, o: u64) -> u64 {
        self | o
    }
    #[inline(always)]
    fn shl(self, s: u32) -> u64 {
        self << s
    }
    #[inline(always)]
    fn shr(self, s: u32) -> u64 {
        self >> s
    }
}

/// Lane-wise bits of a [`Lanes`] block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BitsN<const N: usize>(pub [u64; N]);

impl<const N: usize> BitsN<N> {
    #[inline(always)]
    fn map(mut self, f: impl Fn(u64) -> u64) -> Self {
        for v in &mut self.0 {
            *v = f(*v);
        }
        self
    }
}

impl<const N: usize> Bits for BitsN<N> {
    #[inline(always)]
    fn add(self, k: u64) -> Self {
        self.map(|v| v.wrapping_add(k))
    }
    #[inline(always)]
    fn and(self, k: u64) -> Self {
        self.map(|v| v & k)
    }
    #[inline(always)]
    fn or(self, k: u64) -> Self {
        self.map(|v| v | k)
    }
    #[inline(always)]
    fn or_bits(mut self, o: Self) -> Self {
        for i in 0..N {
            self.0[i] |= o.0[i];
        }
        self
    }
    #[inline(always)]
    fn shl(self, s: u32) -> Self {
        self.map(|v| v << s)
    }
    #[inline(always)]
    fn shr(self, s: u32) -> Self {
        self.map(|v| v >> s)
    }
}

/// Per-lane indices into a table (`usize` for `f64`).
pub trait Index:
    Copy
    + PartialEq
    + core::fmt::Debug
    + Add<usize, Output = Self>
    + Add<Output = Self>
    + Mul<usize, Output = Self>
{
}
impl Index for usize {}

/// Per-lane indices of a [`Lanes`] block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct IndexN<const N: usize>(pub [usize; N]);

impl<const N: usize> Add<usize> for IndexN<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, k: usize) -> Self {
        let mut r = self.0;
        for i in &mut r {
            *i += k;
        }
        IndexN(r)
    }
}
impl<const N: usize> Add for IndexN<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        let mut r = self.0;
        for k in 0..N {
            r[k] += o.0[k];
        }
        IndexN(r)
    }
}
impl<const N: usize> Mul<usize> for IndexN<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, k: usize) -> Self {
        let mut r = self.0;
        for i in &mut r {
            *i *= k;
        }
        IndexN(r)
    }
}
impl<const N: usize> Index for IndexN<N> {}

/// The kernel's number: `f64` or a block of lanes. Arithmetic with an `f64` on the right
/// applies it to every lane.
pub trait Lane:
    Copy
    + Send
    + Sync
    + core::fmt::Debug
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// Number of lanes.
    const LANES: usize;
    /// Lane-wise booleans.
    type Mask: Mask;
    /// Lane-wise table indices.
    type Index: Index;
    /// Lane-wise raw IEEE-754 bits.
    type Bits: Bits;

    /// `v` in every lane.
    fn splat(v: f64) -> Self;
    /// The lanes `f(0), f(1), …`.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// Lane `i`.
    fn lane(self, i: usize) -> f64;
    /// The first [`Lane::LANES`] values of `s`, one per lane.
    fn load(s: &[f64]) -> Self;
    /// Write the lanes to the first [`Lane::LANES`] values of `out`.
    fn store(self, out: &mut [f64]);

    /// Square root (correctly rounded).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Lane-wise minimum (`self` where either is NaN, as `f64::min` takes the other).
    fn min(self, o: Self) -> Self;
    /// Lane-wise maximum.
    fn max(self, o: Self) -> Self;

    /// `self < o`.
    fn lt(self, o: Self) -> Self::Mask;
    /// `self <= o`.
    fn le(self, o: Self) -> Self::Mask;
    /// `self > o`.
    fn gt(self, o: Self) -> Self::Mask;
    /// `self >= o`.
    fn ge(self, o: Self) -> Self::Mask;
    /// The value is neither NaN nor infinite.
    fn is_finite(self) -> Self::Mask;
    /// `a` where `m`, else `b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;

    /// The raw bits.
    fn to_bits(self) -> Self::Bits;
    /// From raw bits.
    fn from_bits(b: Self::Bits) -> Self;
    /// The lanes where `b & k` is not 0 (`k` below 2^32).
    fn any_bits(b: Self::Bits, k: u64) -> Self::Mask;

    /// Segment index `i` of a located axis position: `s` (the position in segments, from the
    /// first breakpoint) truncated and clamped to `0 ..= last` (NaN → 0).
    fn segment(s: Self, last: usize) -> Self::Index;
    /// Per-lane index from a scalar function of each lane (a non-uniform axis's search).
    fn index_with(self, f: impl Fn(f64) -> usize) -> Self::Index;
    /// `values[i]` in each lane.
    fn gather(values: &[f64], i: Self::Index) -> Self;
}

/// The segment rule of [`Lane::segment`] for one value (the scalar code).
#[inline(always)]
fn segment_of(s: f64, last: usize) -> usize {
    // For s > 0 truncation is floor; below the first breakpoint (and for NaN) it is 0.
    if s > 0.0 {
        (s as usize).min(last)
    } else {
        0
    }
}

impl Lane for f64 {
    const LANES: usize = 1;
    type Mask = bool;
    type Index = usize;
    type Bits = u64;

    #[inline(always)]
    fn splat(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> f64 {
        f(0)
    }
    #[inline(always)]
    fn lane(self, _: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn load(s: &[f64]) -> f64 {
        s[0]
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[0] = self;
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline(always)]
    fn min(self, o: f64) -> f64 {
        f64::min(self, o)
    }
    #[inline(always)]
    fn max(self, o: f64) -> f64 {
        f64::max(self, o)
    }
    #[inline(always)]
    fn lt(self, o: f64) -> bool {
        self < o
    }
    #[inline(always)]
    fn le(self, o: f64) -> bool {
        self <= o
    }
    #[inline(always)]
    fn gt(self, o: f64) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: f64) -> bool {
        self >= o
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    #[inline(always)]
    fn select(m: bool, a: f64, b: f64) -> f64 {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn to_bits(self) -> u64 {
        f64::to_bits(self)
    }
    #[inline(always)]
    fn from_bits(b: u64) -> f64 {
        f64::from_bits(b)
    }
    #[inline(always)]
    fn any_bits(b: u64, k: u64) -> bool {
        b & k != 0
    }
    #[inline(always)]
    fn segment(s: f64, last: usize) -> usize {
        segment_of(s, last)
    }
    #[inline(always)]
    fn index_with(self, f: impl Fn(f64) -> usize) -> usize {
        f(self)
    }
    #[inline(always)]
    fn gather(values: &[f64], i: usize) -> f64 {
        values[i]
    }
}

/// `N` aircraft's values of one quantity, side by side, as a plain array: the portable lane
/// type (CPUs without the x86 vector types of [`crate::math::simd_x86`], and tests).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct Lanes<const N: usize>(pub [f64; N]);

macro_rules! lanewise {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const N: usize> $tr for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                let mut r = self.0;
                for i in 0..N {
                    r[i] = self.0[i] $op o.0[i];
                }
                Lanes(r)
            }
        }
        impl<const N: usize> $tr<f64> for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: f64) -> Self {
                let mut r = self.0;
                for v in &mut r {
                    *v = *v $op o;
                }
                Lanes(r)
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl<const N: usize> Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        let mut r = self.0;
        for v in &mut r {
            *v = -*v;
        }
        Lanes(r)
    }
}

impl<const N: usize> Lanes<N> {
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let mut r = self.0;
        for v in &mut r {
            *v = f(*v);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        let mut r = self.0;
        for i in 0..N {
            r[i] = f(self.0[i], o.0[i]);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn cmp(self, o: Self, f: impl Fn(f64, f64) -> bool) -> MaskN<N> {
        let mut m = [false; N];
        for i in 0..N {
            m[i] = f(self.0[i], o.0[i]);
        }
        MaskN(m)
    }
}

impl<const N: usize> Lane for Lanes<N> {
    const LANES: usize = N;
    type Mask = MaskN<N>;
    type Index = IndexN<N>;
    type Bits = BitsN<N>;

    #[inline(always)]
    fn splat(v: f64) -> Self {
        Lanes([v; N])
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let mut r = [0.0; N];
        for (i, v) in r.iter_mut().enumerate() {
            *v = f(i);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn load(s: &[f64]) -> Self {
        let mut r = [0.0; N];
        r.copy_from_slice(&s[..N]);
        Lanes(r)
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[..N].copy_from_slice(&self.0);
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        self.zip(o, f64::min)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.zip(o, f64::max)
    }
    #[inline(always)]
    fn lt(self, o: Self) -> MaskN<N> {
        self.cmp(o, |a, b| a < b)
    }
    #[inline(always)]
    fn le(self, o: Self) -> MaskN<N> {
        self.cmp(o, |a, b| a <= b)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> MaskN<N> {
        self.cmp(o, |a, b| a > b)
    }
    #[inline(always)]
    fn ge(self, o: Self) -> MaskN<N> {
        self.cmp(o, |a, b| a >= b)
    }
    #[inline(always)]
    fn is_finite(self) -> MaskN<N> {
        let mut m = [false; N];
        for i in 0..N {
            m[i] = self.0[i].is_finite();
        }
        MaskN(m)
    }
    #[inline(always)]
    fn select(m: MaskN<N>, a: Self, b: Self) -> Self {
        let mut r = b.0;
        for i in 0..N {
            if m.0[i] {
                r[i] = a.0[i];
            }
        }
        Lanes(r)
    }
    #[inline(always)]
    fn to_bits(self) -> BitsN<N> {
        let mut b = [0u64; N];
        for i in 0..N {
            b[i] = self.0[i].to_bits();
        }
        BitsN(b)
    }
    #[inline(always)]
    fn from_bits(b: BitsN<N>) -> Self {
        let mut r = [0.0; N];
        for i in 0..N {
            r[i] = f64::from_bits(b.0[i]);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn any_bits(b: BitsN<N>, k: u64) -> MaskN<N> {
        let mut m = [false; N];
        for i in 0..N {
            m[i] = b.0[i] & k != 0;
        }
        MaskN(m)
    }
    #[inline(always)]
    fn segment(s: Self, last: usize) -> IndexN<N> {
        let mut k = [0usize; N];
        for i in 0..N {
            k[i] = segment_of(s.0[i], last);
        }
        IndexN(k)
    }
    #[inline(always)]
    fn index_with(self, f: impl Fn(f64) -> usize) -> IndexN<N> {
        let mut k = [0usize; N];
        for i in 0..N {
            k[i] = f(self.0[i]);
        }
        IndexN(k)
    }
    #[inline(always)]
    fn gather(values: &[f64], i: IndexN<N>) -> Self {
        let mut r = [0.0; N];
        for l in 0..N {
            r[l] = values[i.0[l]];
        }
        Lanes(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_compute_what_the_scalar_computes() {
        let a = Lanes([1.5, -2.0, 0.1, 3.0]);
        let b = Lanes([0.3, 7.0, -0.7, 3.0]);
        let s = (a * b + a / b - b * 0.25).sqrt();
        for i in 0..4 {
            let x = (a.0[i] * b.0[i] + a.0[i] / b.0[i] - b.0[i] * 0.25).sqrt();
            assert_eq!(s.0[i].to_bits(), x.to_bits());
        }
        let m = a.lt(b);
        assert_eq!(m, MaskN([false, true, false, false]));
        assert_eq!(Lanes::select(m, a, b), Lanes([0.3, -2.0, -0.7, 3.0]));
        assert!(a.ge(b).not().any() && !a.le(b).all());
        assert_eq!(
            <Lanes<4>>::segment(Lanes([-1.0, 2.7, f64::NAN, 99.0]), 5).0,
            [0, 2, 0, 5]
        );
        let t = [10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0];
        assert_eq!(
            <Lanes<4>>::gather(&t, IndexN([0, 2, 0, 5]) + 1).0,
            [11.0, 13.0, 11.0, 16.0]
        );
    }
}
