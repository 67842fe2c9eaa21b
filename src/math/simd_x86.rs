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

use super::lane::{IndexN, Lane, Mask};

/// Per-lane scalar map of the raw bits (the elementary functions' exponent manipulation).
#[inline(always)]
fn map_u64<const N: usize>(mut b: [u64; N], f: impl Fn(u64) -> u64) -> [u64; N] {
    for v in &mut b {
        *v = f(*v);
    }
    b
}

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
    ($t:ident, $n:literal, $reg:ty, $splat:ident, $loadu:ident, $storeu:ident, $sqrt:ident,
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
            fn to_bits_array(self) -> [u64; $n] {
                let a = self.to_array();
                let mut b = [0u64; $n];
                for i in 0..$n {
                    b[i] = a[i].to_bits();
                }
                b
            }
            #[inline(always)]
            fn from_bits_array(b: [u64; $n]) -> $t {
                let mut a = [0.0; $n];
                for i in 0..$n {
                    a[i] = f64::from_bits(b[i]);
                }
                $t::from_array(a)
            }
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
        type Index = IndexN<$n>;
        type Bits = [u64; $n];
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
        #[inline(always)]
        fn to_bits(self) -> [u64; $n] {
            self.to_bits_array()
        }
        #[inline(always)]
        fn from_bits(b: [u64; $n]) -> $t {
            $t::from_bits_array(b)
        }
        #[inline(always)]
        fn map_bits(b: [u64; $n], f: impl Fn(u64) -> u64) -> [u64; $n] {
            map_u64(b, f)
        }
        #[inline(always)]
        fn segment(s: $t, last: usize) -> IndexN<$n> {
            segments(s.to_array(), last)
        }
        #[inline(always)]
        fn index_with(self, f: impl Fn(f64) -> usize) -> IndexN<$n> {
            let a = self.to_array();
            let mut k = [0usize; $n];
            for i in 0..$n {
                k[i] = f(a[i]);
            }
            IndexN(k)
        }
        #[inline(always)]
        fn gather(values: &[f64], i: IndexN<$n>) -> $t {
            let mut a = [0.0; $n];
            for l in 0..$n {
                a[l] = values[i.0[l]];
            }
            $t::from_array(a)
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
    __m128d,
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
    lane_common!(F64x2, 2);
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
    #[inline(always)]
    fn test_bits(b: [u64; 2], f: impl Fn(u64) -> bool) -> M2 {
        let m = [b[0], b[1]].map(|v| if f(v) { u64::MAX } else { 0 });
        M2(F64x2::from_bits_array(m).0)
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
    __m256d,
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
    lane_common!(F64x4, 4);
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
    #[inline(always)]
    fn test_bits(b: [u64; 4], f: impl Fn(u64) -> bool) -> M4 {
        let m = b.map(|v| if f(v) { u64::MAX } else { 0 });
        M4(F64x4::from_bits_array(m).0)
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
    __m512d,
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
    lane_common!(F64x8, 8);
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
    #[inline(always)]
    fn test_bits(b: [u64; 8], f: impl Fn(u64) -> bool) -> M8 {
        let mut m = 0u8;
        for (i, v) in b.iter().enumerate() {
            m |= u8::from(f(*v)) << i;
        }
        M8(m)
    }
}
