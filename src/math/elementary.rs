//! sin/cos, exp and ln written once over [`Lane`], so a lane of a SIMD block computes exactly
//! what the scalar model computes (a platform's libm, or another polynomial in a vector
//! path, would differ in the last bit and make the batch drift from the single aircraft).
//!
//! The algorithms are fdlibm's (Sun Microsystems, 1993; as in musl): Cody–Waite argument
//! reduction, then the minimax polynomials of `__kernel_sin`, `__kernel_cos`, `__ieee754_exp`
//! and `__ieee754_log`, made branch-free (every reduction round always taken; quadrants and
//! special cases chosen by lane-wise selects). Accuracy: below 1 ulp in the model's ranges
//! (tested against the platform's libm below).

// The constants are written as fdlibm publishes them (more digits than a double holds, each
// rounding to the intended double), so they can be checked against the source.
#![allow(clippy::excessive_precision, clippy::approx_constant)]

use super::lane::{Bits, Lane, Mask};

/// `1.5 · 2^52`: adding and subtracting it rounds a double below 2^51 to an integer
/// (ties to even), leaving the integer in the low bits of the sum.
const TO_INT: f64 = 6_755_399_441_055_744.0;

// Cody–Waite pieces of π/2 (fdlibm __rem_pio2): pio2_1, pio2_2, pio2_3 have 33 bits each,
// so `n · pio2_k` is exact for |n| < 2^20; pio2_3t is the tail.
const INV_PIO2: f64 = 6.366_197_723_675_813_824_33e-1;
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;

// __kernel_sin: sin(x) ≈ x + S1 x³ + … + S6 x¹³ on [−π/4, π/4].
const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

// __kernel_cos: cos(x) ≈ 1 − x²/2 + C1 x⁴ + … + C6 x¹⁴ on [−π/4, π/4].
const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// sin and cos of `x` (rad), with one shared argument reduction.
///
/// Below 1 ulp for |x| < 2^19·π/2 ≈ 8·10⁵ rad (the exact three-round reduction); beyond
/// that the reduction loses bits gradually (the model's angles never get there). NaN and
/// ±∞ give NaN.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn sin_cos<L: Lane>(x: L) -> (L, L) {
    // n = rint(x · 2/π); the quadrant is n mod 4, in the low bits of the rounded sum.
    let t = x * INV_PIO2 + TO_INT;
    let quadrant = t.to_bits();
    let n = t - TO_INT;
    // x − n π/2 in three rounds, (y0, y1) = head and tail of the reduced argument.
    let r = x - n * PIO2_1;
    // (The third round replaces the second's tail: pio2_2t ≈ pio2_3 + pio2_3t.)
    let (r, _) = reduce_round(r, n, PIO2_2, PIO2_2T);
    let (r, w) = reduce_round(r, n, PIO2_3, PIO2_3T);
    let y0 = r - w;
    let y1 = (r - y0) - w;
    let s = kernel_sin(y0, y1);
    let c = kernel_cos(y0, y1);
    let odd = L::any_bits(quadrant, 1);
    let sin_neg = L::any_bits(quadrant, 2);
    let cos_neg = L::any_bits(quadrant.add(1), 2);
    let (sin, cos) = (L::select(odd, c, s), L::select(odd, s, c));
    (L::select(sin_neg, -sin, sin), L::select(cos_neg, -cos, cos))
}

/// sin of `x` (rad); see [`sin_cos`].
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn sin<L: Lane>(x: L) -> L {
    sin_cos(x).0
}

/// cos of `x` (rad); see [`sin_cos`].
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn cos<L: Lane>(x: L) -> L {
    sin_cos(x).1
}

/// One round of fdlibm's reduction: `r − n·p` with `p` exact, the rounding error folded
/// into the tail `w` with the next piece `pt`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn reduce_round<L: Lane>(r: L, n: L, p: f64, pt: f64) -> (L, L) {
    let t = r;
    let w = n * p;
    let r = t - w;
    let w = n * pt - ((t - r) - w);
    (r, w)
}

/// fdlibm `__kernel_sin(x, y, 1)`: sin(x + y) for |x| ≤ π/4, y the tail of x.
#[cfg_attr(not(debug_assertions), inline(always))]
fn kernel_sin<L: Lane>(x: L, y: L) -> L {
    let z = x * x;
    let w = z * z;
    let r = (z * (z * S4 + S3) + S2) + z * w * (z * S6 + S5);
    let v = z * x;
    x - ((z * (y * 0.5 - v * r) - y) - v * S1)
}

/// fdlibm `__kernel_cos(x, y)` (musl's form): cos(x + y) for |x| ≤ π/4.
#[cfg_attr(not(debug_assertions), inline(always))]
fn kernel_cos<L: Lane>(x: L, y: L) -> L {
    let z = x * x;
    let w = z * z;
    let r = z * (z * (z * C3 + C2) + C1) + w * w * (z * (z * C6 + C5) + C4);
    let hz = z * 0.5;
    let w = -hz + 1.0;
    w + (((-w + 1.0) - hz) + (z * r - x * y))
}

const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
const INV_LN2: f64 = 1.442_695_040_888_963_387_00e0;

// __ieee754_exp: the Remez polynomial of R(r²) on [0, 0.347].
const P1: f64 = 1.666_666_666_666_660_190_37e-1;
const P2: f64 = -2.777_777_777_701_559_338_42e-3;
const P3: f64 = 6.613_756_321_437_934_361_17e-5;
const P4: f64 = -1.653_390_220_546_525_153_90e-6;
const P5: f64 = 4.138_136_797_057_238_460_39e-8;

/// Arguments of [`exp`] are clamped to this range: below it the result would leave the
/// normal doubles (the model never gets near it), above it exp overflows.
pub const EXP_RANGE: [f64; 2] = [-708.0, 709.0];

/// e^x, below 1 ulp. Arguments are clamped to [`EXP_RANGE`]; NaN gives NaN.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn exp<L: Lane>(x: L) -> L {
    let nan = x.ge(x).not(); // NaN lanes (x ≠ x)
    let x = x.max(L::splat(EXP_RANGE[0])).min(L::splat(EXP_RANGE[1]));
    // x = k ln2 + r, |r| ≤ ln2/2.
    let t = x * INV_LN2 + TO_INT;
    let kbits = t.to_bits();
    let k = t - TO_INT;
    let hi = x - k * LN2_HI;
    let lo = k * LN2_LO;
    let r = hi - lo;
    let rr = r * r;
    let c = r - rr * (rr * (rr * (rr * (rr * P5 + P4) + P3) + P2) + P1);
    let y = (r * c / (-c + 2.0) - lo + hi) + 1.0;
    // 2^k from its exponent field (k + 1023 in 1 ..= 2046 after the clamp).
    let scale = L::from_bits(kbits.add(1023).shl(52));
    L::select(nan, L::splat(f64::NAN), y * scale)
}

// __ieee754_log: the Remez polynomial of R(s²) on [0, 0.1716].
const LG1: f64 = 6.666_666_666_666_735_130e-1;
const LG2: f64 = 3.999_999_999_940_941_908e-1;
const LG3: f64 = 2.857_142_874_366_239_149e-1;
const LG4: f64 = 2.222_219_843_214_978_396e-1;
const LG5: f64 = 1.818_357_216_161_805_012e-1;
const LG6: f64 = 1.531_383_769_920_937_332e-1;
const LG7: f64 = 1.479_819_860_511_658_591e-1;

/// 2^52 as a double: `from_bits(0x4330… | e) − 2^52 = e` for an integer field `e`.
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// ln x, below 1 ulp for positive normal x; 0 → −∞, x < 0 and NaN → NaN, +∞ → +∞,
/// subnormals are taken as 0 (−∞).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn ln<L: Lane>(x: L) -> L {
    // x = 2^k (1 + f) with √2/2 < 1 + f < √2: shift the mantissa so that the exponent field
    // rounds at √2, as fdlibm does on the high word.
    let bits = x.to_bits().add((0x3ff0_0000u64 - 0x3fe6_a09e) << 32);
    let e = bits.shr(52).or(0x4330_0000_0000_0000);
    let k = L::from_bits(e) - (TWO_52 + 1023.0);
    let m = L::from_bits(
        bits.shr(32)
            .and(0x000f_ffff)
            .add(0x3fe6_a09e)
            .shl(32)
            .or_bits(bits.and(0xffff_ffff)),
    );
    let f = m - 1.0;
    let hfsq = f * f * 0.5;
    let s = f / (f + 2.0);
    let z = s * s;
    let w = z * z;
    let t1 = w * (w * (w * LG6 + LG4) + LG2);
    let t2 = z * (w * (w * (w * LG7 + LG5) + LG3) + LG1);
    let r = t2 + t1;
    let y = s * (hfsq + r) + k * LN2_LO - hfsq + f + k * LN2_HI;
    let normal = x
        .ge(L::splat(f64::MIN_POSITIVE))
        .and(x.lt(L::splat(f64::INFINITY)));
    let special = L::select(
        x.ge(L::splat(0.0)).and(x.lt(L::splat(f64::MIN_POSITIVE))),
        L::splat(f64::NEG_INFINITY),
        L::select(x.ge(L::splat(0.0)), x, L::splat(f64::NAN)), // +∞ stays, NaN and x < 0 → NaN
    );
    L::select(normal, y, special)
}

/// `base^exponent` for `base > 0` as `exp(exponent · ln base)` (the air-data density law).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn powf<L: Lane>(base: L, exponent: f64) -> L {
    exp(ln(base) * exponent)
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::math::lane::Lanes;

    /// Distance in units of the last place between two finite doubles.
    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let scale = b.abs().max(f64::MIN_POSITIVE);
        let ulp = f64::EPSILON * 2f64.powi(scale.log2().floor() as i32);
        (a - b).abs() / ulp
    }

    /// A deterministic spread of arguments (xorshift).
    fn args(n: usize, lo: f64, hi: f64, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                lo + (hi - lo) * ((s >> 11) as f64 / (1u64 << 53) as f64)
            })
            .collect()
    }

    #[test]
    fn sin_cos_within_one_ulp_of_libm() {
        let mut worst: f64 = 0.0;
        for (lo, hi) in [
            (-1.0, 1.0),
            (-7.0, 7.0),
            (-1e3, 1e3),
            (-5e5, 5e5),
            (-1e-8, 1e-8),
        ] {
            for x in args(200_000, lo, hi, 0x9e37_79b9) {
                let (s, c) = sin_cos(x);
                worst = worst.max(ulps(s, libm::sin(x))).max(ulps(c, libm::cos(x)));
            }
        }
        assert!(worst <= 1.0, "worst {worst} ulp");
        // Exact where the reduction is trivial, and the symmetries.
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert_eq!(sin(1e-300), 1e-300);
        assert!(sin(f64::NAN).is_nan() && cos(f64::INFINITY).is_nan());
        let x = 0.731;
        assert_eq!(sin(-x), -sin(x));
        assert_eq!(cos(-x), cos(x));
    }

    #[test]
    fn exp_and_ln_within_one_ulp_of_libm() {
        let mut worst: f64 = 0.0;
        for x in args(300_000, -700.0, 700.0, 7)
            .into_iter()
            .chain(args(300_000, -1.0, 0.5, 8))
        {
            worst = worst.max(ulps(exp(x), libm::exp(x)));
        }
        for x in args(300_000, 1e-300, 1e300, 9)
            .into_iter()
            .chain(args(300_000, 0.0, 1.1, 10).into_iter().filter(|v| *v > 0.0))
            .chain(args(300_000, 0.9, 1.1, 11))
        {
            worst = worst.max(ulps(ln(x), libm::log(x)));
        }
        assert!(worst <= 1.0, "worst {worst} ulp");
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(ln(0.0), f64::NEG_INFINITY);
        assert!(ln(-1.0).is_nan() && ln(f64::NAN).is_nan() && exp(f64::NAN).is_nan());
        assert_eq!(ln(f64::INFINITY), f64::INFINITY);
        // The density law over the model's altitudes: TFAC^4.14. exp(y) carries the rounding
        // of y = 4.14 ln x (≈ 1.5 ulp of y, so up to ≈ 3|y| ulps of the result) on top of
        // its own.
        for tfac in args(10_000, 0.01, 1.0703, 12) {
            let (p, y) = (powf(tfac, 4.14), 4.14 * libm::log(tfac));
            assert!(
                ulps(p, libm::pow(tfac, 4.14)) <= 2.0 + 3.0 * y.abs(),
                "{tfac}: {p}"
            );
        }
    }

    #[test]
    fn every_lane_is_the_scalar_bit_for_bit() {
        let xs = args(8 * 4096, -2e3, 2e3, 13);
        for c in xs.chunks_exact(8) {
            let l = Lanes::<8>(c.try_into().unwrap());
            let (s, co) = sin_cos(l);
            let p = l.abs() * 1e-3 + 1e-6;
            let (e, g) = (exp(l * 0.3), ln(p));
            for i in 0..8 {
                let (ss, cc) = sin_cos(c[i]);
                assert_eq!(s.0[i].to_bits(), ss.to_bits());
                assert_eq!(co.0[i].to_bits(), cc.to_bits());
                assert_eq!(e.0[i].to_bits(), exp(c[i] * 0.3).to_bits());
                assert_eq!(g.0[i].to_bits(), ln(c[i].abs() * 1e-3 + 1e-6).to_bits());
            }
        }
    }
}
