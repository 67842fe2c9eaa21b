//! Dryden turbulence (src/earth/turbulence/) against MIL-F-8785C: determinism and exact state
//! save/restore, the published intensities and scale lengths, and the statistics of long runs
//! (variance and Welch spectrum) against the analytic Dryden spectra.

use acsim::turbulence::{
    dryden_psd_u, dryden_psd_v, dryden_psd_w, dryden_scales, Dryden, DrydenState, Gust, Severity,
    TurbulenceError, STATE_WORDS,
};
use std::f64::consts::PI;

const SPAN_FT: f64 = 30.0; // F-16 wingspan
const FPS_PER_KT: f64 = 1.687_809_857_1; // 6076.11549 ft / 3600 s

fn bits(g: &Gust) -> [u64; 6] {
    let v = g.velocity_body_fps;
    let r = g.rate_body_rps;
    [v[0], v[1], v[2], r[0], r[1], r[2]].map(f64::to_bits)
}

fn sequence(seed: u64, n: usize) -> Vec<[u64; 6]> {
    let mut d = Dryden::new(Severity::Severe, SPAN_FT, seed).unwrap();
    (0..n)
        .map(|k| {
            // Time-varying airspeed and altitude, through all three altitude bands.
            let alt = 300.0 + 3.0 * k as f64;
            bits(&d.step(0.01, 500.0 + 0.1 * k as f64, alt).unwrap())
        })
        .collect()
}

#[test]
fn same_seed_gives_bit_identical_gusts_and_different_seeds_differ() {
    let a = sequence(42, 1000);
    assert_eq!(a, sequence(42, 1000));
    let b = sequence(43, 1000);
    assert!(a.iter().zip(&b).all(|(x, y)| x != y));
}

#[test]
fn saving_and_restoring_the_state_continues_the_run_exactly() {
    let n = 700;
    let mut whole = Dryden::new(Severity::Moderate, SPAN_FT, 9).unwrap();
    let mut first = Dryden::new(Severity::Moderate, SPAN_FT, 9).unwrap();
    let inputs = |k: usize| (0.01, 600.0 - 0.2 * k as f64, 1500.0 + 2.0 * k as f64);
    let mut expected = Vec::new();
    for k in 0..2 * n {
        let (dt, v, h) = inputs(k);
        expected.push(bits(&whole.step(dt, v, h).unwrap()));
        if k < n {
            first.step(dt, v, h).unwrap();
        }
    }
    let words = first.to_words();
    assert_eq!(words.len(), STATE_WORDS);
    let state = DrydenState::from_words(&words).unwrap();
    assert_eq!(state, first.state());
    assert_eq!(state.to_words(), words);

    // A fresh generator (different seed, never stepped) takes over mid-run.
    let mut second = Dryden::new(Severity::Moderate, SPAN_FT, 12345).unwrap();
    second.restore_words(&words).unwrap();
    assert_eq!(bits(&second.gust()), expected[n - 1]);
    for (k, want) in expected.iter().enumerate().skip(n) {
        let (dt, v, h) = inputs(k);
        assert_eq!(&bits(&second.step(dt, v, h).unwrap()), want, "step {k}");
    }
}

#[test]
fn bad_saved_states_are_rejected_and_leave_the_generator_alone() {
    let mut d = Dryden::new(Severity::Light, SPAN_FT, 1).unwrap();
    for _ in 0..10 {
        d.step(0.01, 600.0, 5000.0).unwrap();
    }
    let before = d;
    let words = d.to_words();

    let short = &words[..STATE_WORDS - 1];
    assert_eq!(
        d.restore_words(short),
        Err(TurbulenceError::StateLength {
            expected: STATE_WORDS,
            found: STATE_WORDS - 1
        })
    );
    let mut nan = words.clone();
    nan[8] = f64::NAN.to_bits();
    assert!(matches!(
        d.restore_words(&nan),
        Err(TurbulenceError::NonFiniteState { index: 8, .. })
    ));
    let mut inf = words.clone();
    inf[20] = f64::INFINITY.to_bits();
    assert!(matches!(
        d.restore_words(&inf),
        Err(TurbulenceError::NonFiniteState { index: 20, .. })
    ));
    let mut tag = words.clone();
    tag[0] ^= 1;
    assert!(matches!(
        d.restore_words(&tag),
        Err(TurbulenceError::StateTag { .. })
    ));
    let mut zero_rng = words.clone();
    zero_rng[1..5].fill(0);
    assert!(matches!(
        d.restore_words(&zero_rng),
        Err(TurbulenceError::InvalidState { .. })
    ));
    let mut flag = words;
    flag[5] = 2;
    assert!(matches!(
        d.restore_words(&flag),
        Err(TurbulenceError::InvalidState { .. })
    ));
    assert_eq!(d, before);
}

#[test]
fn bad_inputs_give_typed_errors_without_changing_the_state() {
    for span in [f64::NAN, -30.0, 0.0, f64::INFINITY] {
        assert!(matches!(
            Dryden::new(Severity::Moderate, span, 0),
            Err(TurbulenceError::InvalidInput {
                name: "span_ft",
                ..
            })
        ));
    }
    let mut d = Dryden::new(Severity::Moderate, SPAN_FT, 5).unwrap();
    for _ in 0..50 {
        d.step(0.01, 600.0, 800.0).unwrap();
    }
    let before = d;
    let bad = [
        (f64::NAN, 600.0, 800.0, "dt_s"),
        (0.0, 600.0, 800.0, "dt_s"),
        (-0.01, 600.0, 800.0, "dt_s"),
        (0.01, 0.0, 800.0, "vt_fps"),
        (0.01, -600.0, 800.0, "vt_fps"),
        (0.01, f64::NAN, 800.0, "vt_fps"),
        (0.01, 600.0, f64::NAN, "alt_ft"),
        (0.01, 600.0, f64::INFINITY, "alt_ft"),
    ];
    for (dt, v, h, which) in bad {
        match d.step(dt, v, h) {
            Err(TurbulenceError::InvalidInput { name, .. }) => assert_eq!(name, which),
            other => panic!("step({dt}, {v}, {h}) gave {other:?}"),
        }
        assert_eq!(d, before);
    }
    let mut reference = before;
    assert_eq!(
        bits(&d.step(0.01, 600.0, 800.0).unwrap()),
        bits(&reference.step(0.01, 600.0, 800.0).unwrap())
    );
}

#[test]
fn severity_names_and_no_turbulence() {
    assert_eq!(Severity::from_name("light"), Ok(Severity::Light));
    assert_eq!(Severity::from_name("moderate"), Ok(Severity::Moderate));
    assert_eq!(Severity::from_name("Severe"), Ok(Severity::Severe));
    assert_eq!(Severity::from_name("none"), Ok(Severity::None));
    assert!(matches!(
        Severity::from_name("extreme"),
        Err(TurbulenceError::UnknownSeverity { .. })
    ));
    let mut d = Dryden::new(Severity::None, SPAN_FT, 3).unwrap();
    let before = d;
    for k in 0..500 {
        assert_eq!(d.step(0.01, 600.0, 20.0 * k as f64).unwrap(), Gust::ZERO);
    }
    assert_eq!(d, before);
    assert_eq!(d.gust(), Gust::ZERO);
}

#[test]
fn published_intensities_and_scale_lengths() {
    // Low altitude (MIL-F-8785C §3.7.2, Fig. 11): σ_w = 0.1 W20, W20 = 30 kt for moderate.
    let s = dryden_scales(Severity::Moderate, 20.0).unwrap();
    let sigma_w = 0.1 * 30.0 * FPS_PER_KT;
    assert!((s.sigma_w_fps - sigma_w).abs() < 1e-6, "{s:?}");
    assert!((s.length_w_ft - 20.0).abs() < 1e-12);
    let k: f64 = 0.177 + 0.000823 * 20.0;
    assert!((s.sigma_u_fps - sigma_w / k.powf(0.4)).abs() < 1e-6);
    assert!((s.length_u_ft - 20.0 / k.powf(1.2)).abs() < 1e-9);
    assert_eq!(s.sigma_u_fps, s.sigma_v_fps);
    assert_eq!(s.length_u_ft, s.length_v_ft);
    for (sev, kt) in [(Severity::Light, 15.0), (Severity::Severe, 45.0)] {
        let s = dryden_scales(sev, 300.0).unwrap();
        assert!((s.sigma_w_fps - 0.1 * kt * FPS_PER_KT).abs() < 1e-6);
    }
    // Below 10 ft the formulas are held at 10 ft.
    assert_eq!(
        dryden_scales(Severity::Severe, -50.0).unwrap(),
        dryden_scales(Severity::Severe, 10.0).unwrap()
    );

    // High altitude: L = 1750 ft, σ from MIL-F-8785C Fig. 7 (curve values at 7500 ft as
    // tabulated by JSBSim: 6.7, 10.1, 23.6 ft/s for 1e-2, 1e-3, 1e-5).
    for (sev, sigma) in [
        (Severity::Light, 6.7),
        (Severity::Moderate, 10.1),
        (Severity::Severe, 23.6),
    ] {
        let s = dryden_scales(sev, 7500.0).unwrap();
        for v in [s.sigma_u_fps, s.sigma_v_fps, s.sigma_w_fps] {
            assert!((v - sigma).abs() < 1e-12);
        }
        for l in [s.length_u_ft, s.length_v_ft, s.length_w_ft] {
            assert_eq!(l, 1750.0);
        }
    }
}

#[test]
fn intensity_grows_with_severity_and_is_continuous_across_the_bands() {
    for alt in [20.0, 500.0, 1500.0, 5000.0, 10_000.0, 30_000.0] {
        let l = dryden_scales(Severity::Light, alt).unwrap();
        let m = dryden_scales(Severity::Moderate, alt).unwrap();
        let s = dryden_scales(Severity::Severe, alt).unwrap();
        for (a, b, c) in [
            (l.sigma_u_fps, m.sigma_u_fps, s.sigma_u_fps),
            (l.sigma_v_fps, m.sigma_v_fps, s.sigma_v_fps),
            (l.sigma_w_fps, m.sigma_w_fps, s.sigma_w_fps),
        ] {
            assert!(0.0 < a && a < b && b < c, "at {alt} ft: {a} {b} {c}");
        }
    }
    for sev in [Severity::Light, Severity::Moderate, Severity::Severe] {
        for edge in [1000.0, 2000.0] {
            let below = dryden_scales(sev, edge - 1e-6).unwrap();
            let above = dryden_scales(sev, edge + 1e-6).unwrap();
            let pairs = [
                (below.sigma_u_fps, above.sigma_u_fps),
                (below.sigma_v_fps, above.sigma_v_fps),
                (below.sigma_w_fps, above.sigma_w_fps),
                (below.length_u_ft, above.length_u_ft),
                (below.length_v_ft, above.length_v_ft),
                (below.length_w_ft, above.length_w_ft),
            ];
            for (a, b) in pairs {
                assert!((a - b).abs() < 1e-5, "{sev:?} at {edge} ft: {a} vs {b}");
            }
        }
        // Halfway: the mean of the low model at 1000 ft and the high model at 2000 ft.
        let mid = dryden_scales(sev, 1500.0).unwrap();
        let lo = dryden_scales(sev, 1000.0).unwrap();
        let hi = dryden_scales(sev, 2000.0).unwrap();
        assert!((mid.sigma_w_fps - 0.5 * (lo.sigma_w_fps + hi.sigma_w_fps)).abs() < 1e-12);
        assert!((mid.length_u_ft - 1375.0).abs() < 1e-9);
    }
}

// ---------------------------------------------------------------------------------------
// Statistics of long runs.

const DT_S: f64 = 0.01;
const VT_FPS: f64 = 600.0;
const SEG: usize = 4096; // Welch segment: 40.96 s, bins 0.153 rad/s apart

/// Gust series at a fixed flight condition after a warm-up of 30 s (> 10 L/V).
fn run(alt_ft: f64, n: usize, seed: u64) -> Vec<Gust> {
    let mut d = Dryden::new(Severity::Moderate, SPAN_FT, seed).unwrap();
    for _ in 0..3000 {
        d.step(DT_S, VT_FPS, alt_ft).unwrap();
    }
    (0..n)
        .map(|_| d.step(DT_S, VT_FPS, alt_ft).unwrap())
        .collect()
}

fn std_dev(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
}

/// In-place radix-2 FFT of (re, im).
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (s, c) = (ang * k as f64).sin_cos();
                let (a, b) = (start + k, start + k + len / 2);
                let tr = re[b] * c - im[b] * s;
                let ti = re[b] * s + im[b] * c;
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
            }
        }
        len <<= 1;
    }
}

/// Welch estimate (Hann window, 50 % overlap) of the one-sided PSD in (ft/s)² per rad/s,
/// `Φ(ω_k) = dt/π · |Σ wₙ xₙ e^{−iω_k n dt}|² / Σ wₙ²` (so that σ² = ∫₀^∞ Φ dω), and the
/// number of segments averaged.
fn welch(x: &[f64]) -> (Vec<f64>, usize) {
    let w: Vec<f64> = (0..SEG)
        .map(|n| 0.5 - 0.5 * (2.0 * PI * n as f64 / SEG as f64).cos())
        .collect();
    let w2: f64 = w.iter().map(|v| v * v).sum();
    let mut psd = vec![0.0; SEG / 2];
    let mut count = 0;
    let mut start = 0;
    while start + SEG <= x.len() {
        let seg = &x[start..start + SEG];
        let mean = seg.iter().sum::<f64>() / SEG as f64;
        let mut re: Vec<f64> = seg.iter().zip(&w).map(|(v, w)| (v - mean) * w).collect();
        let mut im = vec![0.0; SEG];
        fft(&mut re, &mut im);
        for k in 0..SEG / 2 {
            psd[k] += (re[k] * re[k] + im[k] * im[k]) * DT_S / (PI * w2);
        }
        count += 1;
        start += SEG / 2;
    }
    psd.iter_mut().for_each(|p| *p /= count as f64);
    (psd, count)
}

/// The sampled process's one-sided PSD: the continuous one folded at Nyquist,
/// `Σ_k Φ(|ω + k ω_s|)` (exact for an exactly discretized filter).
fn folded(psd: impl Fn(f64) -> f64, omega: f64) -> f64 {
    let ws = 2.0 * PI / DT_S;
    (-200..=200)
        .map(|k| psd((omega + k as f64 * ws).abs()))
        .sum()
}

/// A one-sided PSD `Φ(ω_rps, vt_fps, length_ft, sigma_fps)`.
type Psd = fn(f64, f64, f64, f64) -> f64;

/// Check variance and spectrum of u, v, w (and the variance of p) at one altitude.
fn check_statistics(alt_ft: f64, n: usize, seed: u64) {
    let g = run(alt_ft, n, seed);
    let s = dryden_scales(Severity::Moderate, alt_ft).unwrap();
    let t_s = n as f64 * DT_S;
    let comp = |i: usize| g.iter().map(|x| x.velocity_body_fps[i]).collect::<Vec<_>>();
    // name, component index, σ, L, ∫ρ²dτ / (L/V) for the Dryden autocorrelation ρ, PSD
    let channels: [(&str, usize, f64, f64, f64, Psd); 3] = [
        ("u", 0, s.sigma_u_fps, s.length_u_ft, 1.0, dryden_psd_u),
        ("v", 1, s.sigma_v_fps, s.length_v_ft, 0.625, dryden_psd_v),
        ("w", 2, s.sigma_w_fps, s.length_w_ft, 0.625, dryden_psd_w),
    ];
    for (name, i, sigma, length, rho2, psd) in &channels {
        let x = &comp(*i);
        // Sample std: Var(s²)/σ⁴ ≈ 2∫ρ²dτ / T, so the relative standard error of s is
        // √(∫ρ²dτ / (2T)), with ∫ρ²dτ = L/V for u (ρ = e^{−τV/L}) and 5L/(8V) for v, w
        // (ρ = (1 − τV/2L) e^{−τV/L}). Tolerance: 4 standard errors.
        let se = (rho2 * length / VT_FPS / (2.0 * t_s)).sqrt();
        let ratio = std_dev(x) / sigma;
        println!(
            "h = {alt_ft} ft: std({name})/σ = {ratio:.4} (4 s.e. = {:.4})",
            4.0 * se
        );
        assert!((ratio - 1.0).abs() < 4.0 * se, "{name}: {ratio}");

        // Welch spectrum over bands of ±20 % in ω. The band mean of M adjacent bins over K
        // segments has relative variance (1.056 / (K M²)) Σᵢⱼ c(|i − j|): 1.056 is the
        // variance factor of 50 %-overlapped Hann segments (overlap correlation 0.167,
        // 1 + 2·0.167²), and c = 1, 4/9, 1/36, 0… the correlation of periodogram values one
        // and two bins apart under a Hann window (|Σw²e^{−2πin/N}|² / (Σw²)²). Tolerance:
        // 4 standard errors plus 3 % for the window's smoothing of the spectrum (≈ 2 % at
        // 1 rad/s for the 10 000 ft corner V/L = 0.34 rad/s, less above).
        let (est, k_seg) = welch(x);
        let dw = 2.0 * PI / (SEG as f64 * DT_S);
        for omega in [1.0, 2.0, 5.0, 10.0, 20.0, 50.0] {
            let bins: Vec<usize> = (1..SEG / 2)
                .filter(|&k| (k as f64 * dw / omega).ln().abs() < 0.2f64.ln_1p())
                .collect();
            let m = bins.len() as f64;
            let measured = bins.iter().map(|&k| est[k]).sum::<f64>() / m;
            let expected = bins
                .iter()
                .map(|&k| folded(|w| psd(w, VT_FPS, *length, *sigma), k as f64 * dw))
                .sum::<f64>()
                / m;
            let corr_sum = m + 2.0 * (m - 1.0) * 4.0 / 9.0 + 2.0 * (m - 2.0).max(0.0) / 36.0;
            let se = (1.056 * corr_sum / (k_seg as f64 * m * m)).sqrt();
            let tol = 4.0 * se + 0.03;
            let err = measured / expected - 1.0;
            println!(
                "h = {alt_ft} ft: Φ_{name}({omega} rad/s): {} bins, error {err:+.4} (tol {tol:.4})",
                bins.len()
            );
            assert!(tol < 0.25, "the bound must mean something: {tol}");
            assert!(err.abs() < tol, "{name} at {omega} rad/s: {err}");
        }
    }

    // Roll gust: σ_p² = ∫₀^∞ Φ_p dω for the MIL-HDBK-1797 spectrum
    // Φ_p = σ_w² (0.8/V) (π/4b)^{1/3} L_w^{−2/3} / (1 + (4bω/(πV))²).
    let b = SPAN_FT;
    let sigma_p = s.sigma_w_fps
        * ((0.8 / VT_FPS) * (PI / (4.0 * b)).cbrt() / s.length_w_ft.powf(2.0 / 3.0)
            * (PI / 2.0)
            * (PI * VT_FPS / (4.0 * b)))
            .sqrt();
    let p: Vec<f64> = g.iter().map(|x| x.rate_body_rps[0]).collect();
    let se = (4.0 * b / (PI * VT_FPS) / (2.0 * t_s)).sqrt();
    let ratio = std_dev(&p) / sigma_p;
    println!(
        "h = {alt_ft} ft: std(p)/σ_p = {ratio:.4} (4 s.e. = {:.4})",
        4.0 * se
    );
    assert!((ratio - 1.0).abs() < 4.0 * se);

    // Pitch and yaw gusts: σ² = ∫₀^∞ |ω/V|² / (1 + (k b ω/(πV))²) Φ_{w,v}(ω) dω (k = 4 for q,
    // 3 for r), integrated on a log grid with the ∝ 1/ω² tail added in closed form. Their
    // correlation times are below L/V, so √(L/(2VT)) bounds the standard error. The signs:
    // q_g = +∂w_g/∂x and r_g = −∂v_g/∂x, i.e. q follows +ẇ and r follows −v̇.
    let rate_sigma = |k: f64, psd: Psd, length: f64, sigma: f64| {
        let f = |w: f64| {
            (w / VT_FPS).powi(2) / (1.0 + (k * b * w / (PI * VT_FPS)).powi(2))
                * psd(w, VT_FPS, length, sigma)
        };
        let (lo, hi, n) = (1e-6f64, 1e6f64, 20_000);
        let r = (hi / lo).powf(1.0 / n as f64);
        let mut sum = 0.0;
        let mut w = lo;
        for _ in 0..n {
            sum += 0.5 * (f(w) + f(w * r)) * (w * r - w);
            w *= r;
        }
        (sum + f(hi) * hi).sqrt()
    };
    let rates = [
        (
            1,
            2,
            4.0,
            1.0,
            dryden_psd_w as Psd,
            s.length_w_ft,
            s.sigma_w_fps,
        ),
        (
            2,
            1,
            3.0,
            -1.0,
            dryden_psd_v as Psd,
            s.length_v_ft,
            s.sigma_v_fps,
        ),
    ];
    for (i, j, k, sign, psd, length, sigma) in rates {
        let x: Vec<f64> = g.iter().map(|x| x.rate_body_rps[i]).collect();
        let expected = rate_sigma(k, psd, length, sigma);
        let se = (length / VT_FPS / (2.0 * t_s)).sqrt();
        let ratio = std_dev(&x) / expected;
        println!(
            "h = {alt_ft} ft: std(rate {i})/σ = {ratio:.4} (4 s.e. = {:.4})",
            4.0 * se
        );
        assert!((ratio - 1.0).abs() < 4.0 * se);
        let corr: f64 = (1..g.len() - 1)
            .map(|n| x[n] * (g[n + 1].velocity_body_fps[j] - g[n - 1].velocity_body_fps[j]))
            .sum();
        assert!(sign * corr > 0.0, "sign of rate {i}");
    }
}

#[test]
fn high_altitude_statistics_match_the_dryden_spectra() {
    check_statistics(10_000.0, 600_000, 2024);
}

#[test]
fn low_altitude_statistics_match_the_dryden_spectra() {
    check_statistics(500.0, 600_000, 77);
}
