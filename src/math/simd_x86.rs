//! The x86-64 lane types: one SSE2, AVX2 or AVX-512 register of f64 lanes, each operation one
//! vector instruction with the IEEE-754 result of the scalar operation in every lane
//! (`add/sub/mul/div/sqrt` are correctly rounded; comparisons are the ordered, quiet ones of
//! Rust's `<`, `<=`, `>`, `>=`; nothing is fused into an FMA).
//!
//! [`F64x2`] (SSE2) is part of every x86-64 CPU. [`F64x4`] and [`F64x8`] use AVX2 and
//! AVX-512 instructions: they are crate-private and built only inside the dispatch clones of
//! [`crate::sim::batch`], which run only after [`crate::math::cpu`] found the feature — the
//! invariant every `unsafe` block below relies on. Their operations are
//! `#[inline(always)]`, so they are inlined into those `#[target_feature]` clones and
//! compiled as the single instructions they stand for.

// Lane-wise loops index every array by the lane number on purpose: it is the shape the
// reader (and the vectorizer) should see.
#![allow(clippy::needless_range_loop, clippy::assign_op_pattern)]
// `x − x` is the finiteness test (0 for finite x, NaN for ±∞ and NaN), not a mistake.
#![allow(clippy::eq_op)]

use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Neg, Sub};

use super::lane::{Bits, Index, IndexN, Lane, Mask};

/// Table indices of a register type as 32-bit integers (tables are far smaller than 2^31),
/// from its integer intrinsics, for the hardware gathers of AVX2 and AVX-512.
macro_rules! index {
    ($(#[$doc:meta])* $i:ident($reg:ty, $n:literal): $set1:ident, $add:ident, $mul:ident,
     $storeu:ident, $loadu:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug)]
        pub struct $i($reg);

        impl $i {
            #[inline(always)]
            fn from_array(k: [usize; $n]) -> $i {
                let mut a = [0i32; $n];
                for l in 0..$n {
                    a[l] = k[l] as i32;
                }
                // SAFETY: see the module documentation; `a` holds `$n` i32.
                $i(unsafe { $loadu(a.as_ptr().cast()) })
            }
            #[inline(always)]
            fn to_array(self) -> [i32; $n] {
                let mut a = [0i32; $n];
                // SAFETY: see the module documentation; `a` holds `$n` i32.
                unsafe { $storeu(a.as_mut_ptr().cast(), self.0) };
                a
            }
        }
        impl PartialEq for $i {
            fn eq(&self, o: &$i) -> bool {
                self.to_array() == o.to_array()
            }
        }
        impl Add<usize> for $i {
            type Output = $i;
            #[inline(always)]
            fn add(self, k: usize) -> $i {
                // SAFETY: see the module documentation.
                $i(unsafe { $add(self.0, $set1(k as i32)) })
            }
        }
        impl Add for $i {
            type Output = $i;
            #[inline(always)]
            fn add(self, o: $i) -> $i {
                // SAFETY: see the module documentation.
                $i(unsafe { $add(self.0, o.0) })
            }
        }
        impl Mul<usize> for $i {
            type Output = $i;
            #[inline(always)]
            fn mul(self, k: usize) -> $i {
                // SAFETY: see the module documentation.
                $i(unsafe { $mul(self.0, $set1(k as i32)) })
            }
        }
        impl Index for $i {}
    };
}

index!(
    /// The table indices of an [`F64x4`]'s lanes.
    I4(__m128i, 4): _mm_set1_epi32, _mm_add_epi32, _mm_mullo_epi32, _mm_storeu_si128,
    _mm_loadu_si128
);
index!(
    /// The table indices of an [`F64x8`]'s lanes.
    I8(__m256i, 8): _mm256_set1_epi32, _mm256_add_epi32, _mm256_mullo_epi32,
    _mm256_storeu_si256, _mm256_loadu_si256
);

/// [`Bits`] of a register type from its 64-bit integer intrinsics.
macro_rules! bits {
    ($(#[$doc:meta])* $b:ident($reg:ty): $set1:ident, $add:ident, $and:ident, $or:ident, $sll:ident,
     $srl:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug)]
        pub struct $b($reg);

        impl Bits for $b {
            #[inline(always)]
            fn add(self, k: u64) -> $b {
                // SAFETY: see the module documentation.
                $b(unsafe { $add(self.0, $set1(k as i64)) })
            }
            #[inline(always)]
            fn and(self, k: u64) -> $b {
                // SAFETY: see the module documentation.
                $b(unsafe { $and(self.0, $set1(k as i64)) })
            }
            #[inline(always)]
            fn or(self, k: u64) -> $b {
                // SAFETY: see the module documentation.
                $b(unsafe { $or(self.0, $set1(k as i64)) })
            }
            #[inline(always)]
            fn or_bits(self, o: $b) -> $b {
                // SAFETY: see the module documentation.
                $b(unsafe { $or(self.0, o.0) })
            }
            #[inline(always)]
            fn shl(self, s: u32) -> $b {
                // SAFETY: see the module documentation.
                $b(unsafe { $sll(self.0, _mm_cvtsi32_si128(s as i32)) })
            }
            #[inline(always)]
            fn shr(self, s: u32) -> $b {
                // SAFETY: see the module documentation.
                $b(unsafe { $srl(self.0, _mm_cvtsi32_si128(s as i32)) })
            }
        }
    };
}

bits!(
    /// The bits of an [`F64x2`].
    B2(__m128i): _mm_set1_epi64x, _mm_add_epi64, _mm_and_si128, _mm_or_si128, _mm_sll_epi64,
    _mm_srl_epi64
);
bits!(
    /// The bits of an [`F64x4`].
    B4(__m256i): _mm256_set1_epi64x, _mm256_add_epi64, _mm256_and_si256, _mm256_or_si256,
    _mm256_sll_epi64, _mm256_srl_epi64
);
bits!(
    /// The bits of an [`F64x8`].
    B8(__m512i): _mm512_set1_epi64, _mm512_add_epi64, _mm512_and_si512, _mm512_or_si512,
    _mm512_sll_epi64, _mm512_srl_epi64
);

/// The segment index of every lane (scalar per lane: no packed f64 → u64 conversion below
/// AVX-512).
#[inline(always)]
fn segments<const N: usize>(s: [f64; N], last: usize) -> IndexN<N> {
    let mut k = [0usize; N];
    for i in 0..N {
        k[i] = <f64 as Lane>::segment(s[i], last);
    }
    IndexN(k)
}

/// Arithmetic with `Self` and with an `f64` (broadcast) on the right, from the type's
/// add/sub/mul/div intrinsics.
macro_rules! arith {
    ($t:ident, $splat:ident: $($tr:ident $f:ident $intr:ident),*) => {$(
        impl $tr for $t {
            type Output = $t;
            #[inline(always)]
            fn $f(self, o: $t) -> $t {
                // SAFETY: see the module documentation.
                $t(unsafe { $intr(self.0, o.0) })
            }
        }
        impl $tr<f64> for $t {
            type Output = $t;
            #[inline(always)]
            fn $f(self, o: f64) -> $t {
                // SAFETY: see the module documentation.
                $t(unsafe { $intr(self.0, $splat(o)) })
            }
        }
    )*};
}

/// The operations whose intrinsics differ only in their prefix between SSE2 and AVX.
macro_rules! common {
    ($t:ident, $n:literal, $splat:ident, $loadu:ident, $storeu:ident, $sqrt:ident,
     $min:ident, $max:ident, $xor:ident, $andnot:ident) => {
        impl $t {
            #[inline(always)]
            fn to_array(self) -> [f64; $n] {
                let mut a = [0.0; $n];
                // SAFETY: see the module documentation; `a` holds `$n` f64.
                unsafe { $storeu(a.as_mut_ptr(), self.0) };
                a
            }
            #[inline(always)]
            fn from_array(a: [f64; $n]) -> $t {
                // SAFETY: see the module documentation; `a` holds `$n` f64.
                $t(unsafe { $loadu(a.as_ptr()) })
            }
        }
        impl Neg for $t {
            type Output = $t;
            #[inline(always)]
            fn neg(self) -> $t {
                // −x flips the sign bit, as the scalar negation does (also of 0 and NaN).
                // SAFETY: see the module documentation.
                $t(unsafe { $xor(self.0, $splat(-0.0)) })
            }
        }
        impl $t {
            #[inline(always)]
            fn splat_(v: f64) -> $t {
                // SAFETY: see the module documentation.
                $t(unsafe { $splat(v) })
            }
            #[inline(always)]
            fn sqrt_(self) -> $t {
                // SAFETY: see the module documentation.
                $t(unsafe { $sqrt(self.0) })
            }
            #[inline(always)]
            fn min_(self, o: $t) -> $t {
                // SAFETY: see the module documentation.
                $t(unsafe { $min(self.0, o.0) })
            }
            #[inline(always)]
            fn max_(self, o: $t) -> $t {
                // SAFETY: see the module documentation.
                $t(unsafe { $max(self.0, o.0) })
            }
            #[inline(always)]
            fn abs_(self) -> $t {
                // |x| clears the sign bit, as the scalar `abs` does.
                // SAFETY: see the module documentation.
                $t(unsafe { $andnot($splat(-0.0), self.0) })
            }
        }
    };
}

/// The [`Lane`] methods that are the same for every register type.
macro_rules! lane_common {
    ($t:ident, $n:literal) => {
        const LANES: usize = $n;

        #[inline(always)]
        fn splat(v: f64) -> $t {
            $t::splat_(v)
        }
        #[inline(always)]
        fn from_fn(mut f: impl FnMut(usize) -> f64) -> $t {
            let mut a = [0.0; $n];
            for (i, v) in a.iter_mut().enumerate() {
                *v = f(i);
            }
            $t::from_array(a)
        }
        #[inline(always)]
        fn lane(self, i: usize) -> f64 {
            self.to_array()[i]
        }
        #[inline(always)]
        fn load(s: &[f64]) -> $t {
            let mut a = [0.0; $n];
            a.copy_from_slice(&s[..$n]);
            $t::from_array(a)
        }
        #[inline(always)]
        fn store(self, out: &mut [f64]) {
            out[..$n].copy_from_slice(&self.to_array());
        }
        #[inline(always)]
        fn sqrt(self) -> $t {
            self.sqrt_()
        }
        #[inline(always)]
        fn abs(self) -> $t {
            self.abs_()
        }
        #[inline(always)]
        fn min(self, o: $t) -> $t {
            self.min_(o)
        }
        #[inline(always)]
        fn max(self, o: $t) -> $t {
            self.max_(o)
        }
    };
}

// ---------------------------------------------------------------------------------------
// SSE2: 2 lanes, masks as all-ones/all-zeros lanes.

/// Two f64 lanes in an SSE2 register (every x86-64 CPU).
#[derive(Clone, Copy, Debug)]
pub struct F64x2(__m128d);

/// The lanes of an [`F64x2`] comparison (all-ones or all-zeros per lane).
#[derive(Clone, Copy, Debug)]
pub struct M2(__m128d);

impl Mask for M2 {
    #[inline(always)]
    fn all(self) -> bool {
        // SAFETY: SSE2 is part of x86-64.
        unsafe { _mm_movemask_pd(self.0) == 0b11 }
    }
    #[inline(always)]
    fn any(self) -> bool {
        // SAFETY: as above.
        unsafe { _mm_movemask_pd(self.0) != 0 }
    }
    #[inline(always)]
    fn and(self, o: M2) -> M2 {
        // SAFETY: as above.
        M2(unsafe { _mm_and_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn not(self) -> M2 {
        // SAFETY: as above.
        M2(unsafe { _mm_xor_pd(self.0, _mm_castsi128_pd(_mm_set1_epi64x(-1))) })
    }
    #[inline(always)]
    fn write(self, out: &mut [bool]) {
        // SAFETY: as above.
        let m = unsafe { _mm_movemask_pd(self.0) };
        for (i, o) in out[..2].iter_mut().enumerate() {
            *o = m >> i & 1 == 1;
        }
    }
}

arith!(F64x2, _mm_set1_pd: Add add _mm_add_pd, Sub sub _mm_sub_pd, Mul mul _mm_mul_pd,
    Div div _mm_div_pd);
common!(
    F64x2,
    2,
    _mm_set1_pd,
    _mm_loadu_pd,
    _mm_storeu_pd,
    _mm_sqrt_pd,
    _mm_min_pd,
    _mm_max_pd,
    _mm_xor_pd,
    _mm_andnot_pd
);

impl Lane for F64x2 {
    type Mask = M2;
    type Index = IndexN<2>;
    lane_common!(F64x2, 2);
    #[inline(always)]
    fn segment(s: F64x2, last: usize) -> IndexN<2> {
        segments(s.to_array(), last)
    }
    #[inline(always)]
    fn index_with(self, f: impl Fn(f64) -> usize) -> IndexN<2> {
        let a = self.to_array();
        let mut k = [0usize; 2];
        for i in 0..2 {
            k[i] = f(a[i]);
        }
        IndexN(k)
    }
    #[inline(always)]
    fn gather(values: &[f64], i: IndexN<2>) -> F64x2 {
        let mut a = [0.0; 2];
        for l in 0..2 {
            a[l] = values[i.0[l]];
        }
        F64x2::from_array(a)
    }

    #[inline(always)]
    fn lt(self, o: F64x2) -> M2 {
        // SAFETY: SSE2 is part of x86-64.
        M2(unsafe { _mm_cmplt_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn le(self, o: F64x2) -> M2 {
        // SAFETY: as above.
        M2(unsafe { _mm_cmple_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn gt(self, o: F64x2) -> M2 {
        // SAFETY: as above.
        M2(unsafe { _mm_cmpgt_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn ge(self, o: F64x2) -> M2 {
        // SAFETY: as above.
        M2(unsafe { _mm_cmpge_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn is_finite(self) -> M2 {
        // x − x is 0 exactly for finite x, NaN for ±∞ and NaN.
        let z = self - self;
        // SAFETY: as above.
        M2(unsafe { _mm_cmpeq_pd(z.0, _mm_setzero_pd()) })
    }
    #[inline(always)]
    fn select(m: M2, a: F64x2, b: F64x2) -> F64x2 {
        // SAFETY: as above.
        F64x2(unsafe { _mm_or_pd(_mm_and_pd(m.0, a.0), _mm_andnot_pd(m.0, b.0)) })
    }
    type Bits = B2;
    #[inline(always)]
    fn to_bits(self) -> B2 {
        // SAFETY: SSE2 is part of x86-64.
        B2(unsafe { _mm_castpd_si128(self.0) })
    }
    #[inline(always)]
    fn from_bits(b: B2) -> F64x2 {
        // SAFETY: as above.
        F64x2(unsafe { _mm_castsi128_pd(b.0) })
    }
    #[inline(always)]
    fn any_bits(b: B2, k: u64) -> M2 {
        // k < 2^32: the low 32-bit half of each lane decides; spread its "is zero" over the
        // lane, then negate.
        // SAFETY: as above.
        unsafe {
            let z = _mm_cmpeq_epi32(
                _mm_and_si128(b.0, _mm_set1_epi64x(k as i64)),
                _mm_setzero_si128(),
            );
            let z = _mm_shuffle_epi32::<0b10_10_00_00>(z);
            M2(_mm_castsi128_pd(z)).not()
        }
    }
}

// ---------------------------------------------------------------------------------------
// AVX2: 4 lanes.

/// Four f64 lanes in an AVX register (built only in the AVX2 dispatch clone).
#[derive(Clone, Copy, Debug)]
pub struct F64x4(__m256d);

/// The lanes of an [`F64x4`] comparison (all-ones or all-zeros per lane).
#[derive(Clone, Copy, Debug)]
pub struct M4(__m256d);

impl Mask for M4 {
    #[inline(always)]
    fn all(self) -> bool {
        // SAFETY: see the module documentation.
        unsafe { _mm256_movemask_pd(self.0) == 0b1111 }
    }
    #[inline(always)]
    fn any(self) -> bool {
        // SAFETY: see the module documentation.
        unsafe { _mm256_movemask_pd(self.0) != 0 }
    }
    #[inline(always)]
    fn and(self, o: M4) -> M4 {
        // SAFETY: see the module documentation.
        M4(unsafe { _mm256_and_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn not(self) -> M4 {
        // SAFETY: see the module documentation.
        M4(unsafe { _mm256_xor_pd(self.0, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))) })
    }
    #[inline(always)]
    fn write(self, out: &mut [bool]) {
        // SAFETY: see the module documentation.
        let m = unsafe { _mm256_movemask_pd(self.0) };
        for (i, o) in out[..4].iter_mut().enumerate() {
            *o = m >> i & 1 == 1;
        }
    }
}

arith!(F64x4, _mm256_set1_pd: Add add _mm256_add_pd, Sub sub _mm256_sub_pd,
    Mul mul _mm256_mul_pd, Div div _mm256_div_pd);
common!(
    F64x4,
    4,
    _mm256_set1_pd,
    _mm256_loadu_pd,
    _mm256_storeu_pd,
    _mm256_sqrt_pd,
    _mm256_min_pd,
    _mm256_max_pd,
    _mm256_xor_pd,
    _mm256_andnot_pd
);

/// An AVX comparison with predicate `P`.
#[inline(always)]
fn cmp4<const P: i32>(a: F64x4, b: F64x4) -> M4 {
    // SAFETY: see the module documentation.
    M4(unsafe { _mm256_cmp_pd::<P>(a.0, b.0) })
}

impl Lane for F64x4 {
    type Mask = M4;
    type Index = I4;
    lane_common!(F64x4, 4);
    #[inline(always)]
    fn segment(s: F64x4, last: usize) -> I4 {
        // Truncate, clamp to the last segment, 0 below the first breakpoint and for NaN —
        // the scalar rule ([`Lane::segment`]) — then convert the small integers exactly.
        // SAFETY: see the module documentation.
        unsafe {
            let t = _mm256_round_pd::<{ _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC }>(s.0);
            let c = _mm256_min_pd(t, _mm256_set1_pd(last as f64));
            let c = F64x4::select(s.gt(F64x4::splat_(0.0)), F64x4(c), F64x4::splat_(0.0));
            I4(_mm256_cvttpd_epi32(c.0))
        }
    }
    #[inline(always)]
    fn index_with(self, f: impl Fn(f64) -> usize) -> I4 {
        let a = self.to_array();
        I4::from_array([f(a[0]), f(a[1]), f(a[2]), f(a[3])])
    }
    #[inline(always)]
    fn gather(values: &[f64], i: I4) -> F64x4 {
        // Four scalar loads, not `vgatherdpd`: on the development VM (Xeon, 2 cores) the
        // hardware gather made the AVX2 kernel slower than the SSE2 one; the loads make a
        // 10-sub-step batch of 1024 aircraft 1.24× faster (median ratio of 7 alternated runs).
        // (AVX-512's gather measured no worse within the noise: kept.)
        // SAFETY: see the module documentation; the indices are clamped into `values`.
        unsafe {
            let top = _mm_set1_epi32(values.len() as i32 - 1);
            let k = _mm_max_epi32(_mm_min_epi32(i.0, top), _mm_setzero_si128());
            let mut ix = [0i32; 4];
            _mm_storeu_si128(ix.as_mut_ptr() as *mut __m128i, k);
            F64x4::from_array(ix.map(|j| *values.get_unchecked(j as usize)))
        }
    }
    #[inline(always)]
    fn lt(self, o: F64x4) -> M4 {
        cmp4::<_CMP_LT_OQ>(self, o)
    }
    #[inline(always)]
    fn le(self, o: F64x4) -> M4 {
        cmp4::<_CMP_LE_OQ>(self, o)
    }
    #[inline(always)]
    fn gt(self, o: F64x4) -> M4 {
        cmp4::<_CMP_GT_OQ>(self, o)
    }
    #[inline(always)]
    fn ge(self, o: F64x4) -> M4 {
        cmp4::<_CMP_GE_OQ>(self, o)
    }
    #[inline(always)]
    fn is_finite(self) -> M4 {
        cmp4::<_CMP_EQ_OQ>(self - self, F64x4::splat_(0.0))
    }
    #[inline(always)]
    fn select(m: M4, a: F64x4, b: F64x4) -> F64x4 {
        // SAFETY: see the module documentation.
        F64x4(unsafe { _mm256_blendv_pd(b.0, a.0, m.0) })
    }
    type Bits = B4;
    #[inline(always)]
    fn to_bits(self) -> B4 {
        // SAFETY: see the module documentation.
        B4(unsafe { _mm256_castpd_si256(self.0) })
    }
    #[inline(always)]
    fn from_bits(b: B4) -> F64x4 {
        // SAFETY: see the module documentation.
        F64x4(unsafe { _mm256_castsi256_pd(b.0) })
    }
    #[inline(always)]
    fn any_bits(b: B4, k: u64) -> M4 {
        // SAFETY: see the module documentation.
        unsafe {
            let masked = _mm256_and_si256(b.0, _mm256_set1_epi64x(k as i64));
            M4(_mm256_castsi256_pd(_mm256_cmpeq_epi64(
                masked,
                _mm256_setzero_si256(),
            )))
            .not()
        }
    }
}

// ---------------------------------------------------------------------------------------
// AVX-512: 8 lanes, masks in a mask register.

/// Eight f64 lanes in an AVX-512 register (built only in the AVX-512 dispatch clone).
#[derive(Clone, Copy, Debug)]
pub struct F64x8(__m512d);

/// The lanes of an [`F64x8`] comparison, one bit each.
#[derive(Clone, Copy, Debug)]
pub struct M8(__mmask8);

impl Mask for M8 {
    #[inline(always)]
    fn all(self) -> bool {
        self.0 == 0xff
    }
    #[inline(always)]
    fn any(self) -> bool {
        self.0 != 0
    }
    #[inline(always)]
    fn and(self, o: M8) -> M8 {
        M8(self.0 & o.0)
    }
    #[inline(always)]
    fn not(self) -> M8 {
        M8(!self.0)
    }
    #[inline(always)]
    fn write(self, out: &mut [bool]) {
        for (i, o) in out[..8].iter_mut().enumerate() {
            *o = self.0 >> i & 1 == 1;
        }
    }
}

arith!(F64x8, _mm512_set1_pd: Add add _mm512_add_pd, Sub sub _mm512_sub_pd,
    Mul mul _mm512_mul_pd, Div div _mm512_div_pd);
common!(
    F64x8,
    8,
    _mm512_set1_pd,
    _mm512_loadu_pd,
    _mm512_storeu_pd,
    _mm512_sqrt_pd,
    _mm512_min_pd,
    _mm512_max_pd,
    _mm512_xor_pd,
    _mm512_andnot_pd
);

/// An AVX-512 comparison with predicate `P`.
#[inline(always)]
fn cmp8<const P: i32>(a: F64x8, b: F64x8) -> M8 {
    // SAFETY: see the module documentation.
    M8(unsafe { _mm512_cmp_pd_mask::<P>(a.0, b.0) })
}

impl Lane for F64x8 {
    type Mask = M8;
    type Index = I8;
    lane_common!(F64x8, 8);
    #[inline(always)]
    fn segment(s: F64x8, last: usize) -> I8 {
        // As for F64x4: truncate, clamp, 0 below and for NaN, convert exactly.
        // SAFETY: see the module documentation.
        unsafe {
            let t = _mm512_roundscale_pd::<{ _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC }>(s.0);
            let c = _mm512_min_pd(t, _mm512_set1_pd(last as f64));
            let c = F64x8::select(s.gt(F64x8::splat_(0.0)), F64x8(c), F64x8::splat_(0.0));
            I8(_mm512_cvttpd_epi32(c.0))
        }
    }
    #[inline(always)]
    fn index_with(self, f: impl Fn(f64) -> usize) -> I8 {
        let a = self.to_array();
        let mut k = [0usize; 8];
        for i in 0..8 {
            k[i] = f(a[i]);
        }
        I8::from_array(k)
    }
    #[inline(always)]
    fn gather(values: &[f64], i: I8) -> F64x8 {
        // SAFETY: see the module documentation; the indices are clamped into `values`.
        unsafe {
            let top = _mm256_set1_epi32(values.len() as i32 - 1);
            let k = _mm256_max_epi32(_mm256_min_epi32(i.0, top), _mm256_setzero_si256());
            F64x8(_mm512_i32gather_pd::<8>(k, values.as_ptr()))
        }
    }
    #[inline(always)]
    fn lt(self, o: F64x8) -> M8 {
        cmp8::<_CMP_LT_OQ>(self, o)
    }
    #[inline(always)]
    fn le(self, o: F64x8) -> M8 {
        cmp8::<_CMP_LE_OQ>(self, o)
    }
    #[inline(always)]
    fn gt(self, o: F64x8) -> M8 {
        cmp8::<_CMP_GT_OQ>(self, o)
    }
    #[inline(always)]
    fn ge(self, o: F64x8) -> M8 {
        cmp8::<_CMP_GE_OQ>(self, o)
    }
    #[inline(always)]
    fn is_finite(self) -> M8 {
        cmp8::<_CMP_EQ_OQ>(self - self, F64x8::splat_(0.0))
    }
    #[inline(always)]
    fn select(m: M8, a: F64x8, b: F64x8) -> F64x8 {
        // SAFETY: see the module documentation.
        F64x8(unsafe { _mm512_mask_blend_pd(m.0, b.0, a.0) })
    }
    type Bits = B8;
    #[inline(always)]
    fn to_bits(self) -> B8 {
        // SAFETY: see the module documentation.
        B8(unsafe { _mm512_castpd_si512(self.0) })
    }
    #[inline(always)]
    fn from_bits(b: B8) -> F64x8 {
        // SAFETY: see the module documentation.
        F64x8(unsafe { _mm512_castsi512_pd(b.0) })
    }
    #[inline(always)]
    fn any_bits(b: B8, k: u64) -> M8 {
        // SAFETY: see the module documentation.
        M8(unsafe { _mm512_test_epi64_mask(b.0, _mm512_set1_epi64(k as i64)) })
    }
}
