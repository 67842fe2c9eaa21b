//! Modes of a linear model (Stevens & Lewis Sec. 4.3/4.4): eigenvalues with natural
//! frequency, damping ratio and time constant, labelled short-period, phugoid, roll
//! subsidence, spiral and Dutch roll where the partition identifies them.

use nalgebra::{Complex, DMatrix};

use crate::analysis::linearize::LinearModel;

/// The label of a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeName {
    /// Longitudinal, the faster oscillatory pair.
    ShortPeriod,
    /// Longitudinal, the slower oscillatory pair.
    Phugoid,
    /// Lateral, the fast real root.
    Roll,
    /// Lateral, the slow real root.
    Spiral,
    /// Lateral, the oscillatory pair.
    DutchRoll,
    /// The engine's power lag (a decoupled real root).
    Engine,
    /// Not identified (zero roots of heading/position, coupled or unusual roots).
    Unlabelled,
}

impl ModeName {
    /// snake_case name.
    pub fn as_str(&self) -> &'static str {
        match self {
            ModeName::ShortPeriod => "short_period",
            ModeName::Phugoid => "phugoid",
            ModeName::Roll => "roll",
            ModeName::Spiral => "spiral",
            ModeName::DutchRoll => "dutch_roll",
            ModeName::Engine => "engine",
            ModeName::Unlabelled => "unlabelled",
        }
    }
}

/// One mode: a real root or a complex-conjugate pair.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Label.
    pub name: ModeName,
    /// The root(s): one real, or a conjugate pair (positive imaginary part first).
    pub eigenvalues: Vec<Complex<f64>>,
    /// Natural frequency |λ|, rad/s.
    pub wn_rps: f64,
    /// Damping ratio −Re λ / |λ| (±1 for real roots; negative when unstable).
    pub zeta: f64,
    /// Time constant −1/λ for real roots, s (negative when unstable; ∞ at λ = 0).
    pub time_constant_s: Option<f64>,
    /// Period 2π/Im λ for oscillatory modes, s.
    pub period_s: Option<f64>,
}

impl Mode {
    fn new(name: ModeName, ev: Vec<Complex<f64>>) -> Mode {
        let l = ev[0];
        let wn = l.norm();
        let oscillatory = l.im != 0.0;
        Mode {
            name,
            wn_rps: wn,
            zeta: if wn > 0.0 { -l.re / wn } else { 1.0 },
            time_constant_s: (!oscillatory).then(|| {
                if l.re == 0.0 {
                    f64::INFINITY
                } else {
                    -1.0 / l.re
                }
            }),
            period_s: oscillatory.then(|| 2.0 * core::f64::consts::PI / l.im.abs()),
            eigenvalues: ev,
        }
    }

    /// True for a complex pair.
    pub fn is_oscillatory(&self) -> bool {
        self.eigenvalues.len() == 2
    }
}

/// Eigenvalues of a square matrix (real Schur form), conjugate pairs snapped to exact
/// conjugates, sorted by real part then imaginary part.
pub fn eigenvalues(a: &DMatrix<f64>) -> Vec<Complex<f64>> {
    if a.nrows() == 0 {
        return Vec::new();
    }
    let mut ev: Vec<Complex<f64>> = a.clone().complex_eigenvalues().iter().copied().collect();
    let scale = a.norm().max(1.0);
    for l in &mut ev {
        if l.im.abs() <= 1e-12 * scale {
            l.im = 0.0;
        }
    }
    ev.sort_by(|x, y| x.re.total_cmp(&y.re).then(y.im.total_cmp(&x.im)));
    ev
}

/// Group eigenvalues into modes: each real root alone, each conjugate pair together.
fn group(ev: &[Complex<f64>]) -> Vec<Vec<Complex<f64>>> {
    let mut out = Vec::new();
    let mut used = vec![false; ev.len()];
    for i in 0..ev.len() {
        if used[i] {
            continue;
        }
        used[i] = true;
        if ev[i].im == 0.0 {
            out.push(vec![ev[i]]);
            continue;
        }
        let (mut best, mut dist) = (None, f64::INFINITY);
        for j in 0..ev.len() {
            if !used[j] {
                let d = (ev[j] - ev[i].conj()).norm();
                if d < dist {
                    best = Some(j);
                    dist = d;
                }
            }
        }
        match best {
            Some(j) => {
                used[j] = true;
                let p = if ev[i].im > 0.0 { ev[i] } else { ev[j] };
                out.push(vec![p, p.conj()]);
            }
            None => out.push(vec![ev[i]]),
        }
    }
    out
}

/// The modes of a linear model, labelled by the partition kind: `longitudinal` (engine lag,
/// short period, phugoid), `lateral` (roll, spiral, Dutch roll); any other name leaves modes
/// unlabelled except decoupled engine lag.
pub fn modes(model: &LinearModel, partition: &str) -> Vec<Mode> {
    let a = &model.a;
    let ev = eigenvalues(a);
    let groups = group(&ev);
    // A decoupled state (its row of A is zero but for the diagonal) contributes exactly its
    // diagonal element as an eigenvalue: the F-16's engine power lag.
    let engine = model
        .states
        .iter()
        .position(|v| v.name == "power_pct")
        .filter(|&i| (0..a.ncols()).all(|j| j == i || a[(i, j)] == 0.0))
        .map(|i| a[(i, i)]);
    let mut labels = vec![ModeName::Unlabelled; groups.len()];
    if let Some(e) = engine {
        if let Some(k) = groups
            .iter()
            .position(|g| g.len() == 1 && (g[0].re - e).abs() <= 1e-9 * e.abs().max(1.0))
        {
            labels[k] = ModeName::Engine;
        }
    }
    let free: Vec<usize> = (0..groups.len())
        .filter(|&k| labels[k] == ModeName::Unlabelled)
        .collect();
    let osc: Vec<usize> = free
        .iter()
        .copied()
        .filter(|&k| groups[k].len() == 2)
        .collect();
    let real: Vec<usize> = free
        .iter()
        .copied()
        .filter(|&k| groups[k].len() == 1 && groups[k][0].norm() > 1e-9)
        .collect();
    let by_wn = |v: &[usize]| {
        let mut v = v.to_vec();
        v.sort_by(|x, y| groups[*x][0].norm().total_cmp(&groups[*y][0].norm()));
        v
    };
    match partition {
        "longitudinal" => {
            let (o, r) = (by_wn(&osc), by_wn(&real));
            if o.len() == 2 && r.is_empty() {
                labels[o[0]] = ModeName::Phugoid;
                labels[o[1]] = ModeName::ShortPeriod;
            } else if o.len() == 1
                && r.len() == 2
                && groups[o[0]][0].norm() < groups[r[1]][0].norm()
            {
                // Relaxed static stability (e.g. the F-16 at xcg = 0.35): the short period
                // has split into two real roots, one of them a pitch divergence.
                labels[o[0]] = ModeName::Phugoid;
                labels[r[0]] = ModeName::ShortPeriod;
                labels[r[1]] = ModeName::ShortPeriod;
            }
        }
        "lateral" => {
            let (o, r) = (by_wn(&osc), by_wn(&real));
            if o.len() == 1 && r.len() == 2 {
                labels[o[0]] = ModeName::DutchRoll;
                labels[r[0]] = ModeName::Spiral;
                labels[r[1]] = ModeName::Roll;
            }
        }
        _ => {}
    }
    groups
        .into_iter()
        .zip(labels)
        .map(|(g, name)| Mode::new(name, g))
        .collect()
}

/// Label the modes of a full model by matching its eigenvalues to labelled partition modes
/// (nearest root within `rel_tol` of its magnitude); the rest stay unlabelled.
pub fn label_from_partitions(
    full: &LinearModel,
    partition_modes: &[Mode],
    rel_tol: f64,
) -> Vec<Mode> {
    let mut out = modes(full, "");
    for m in &mut out {
        if m.name != ModeName::Unlabelled {
            continue;
        }
        let l = m.eigenvalues[0];
        if let Some(pm) = partition_modes
            .iter()
            .filter(|p| p.name != ModeName::Unlabelled)
            .min_by(|a, b| {
                (a.eigenvalues[0] - l)
                    .norm()
                    .total_cmp(&(b.eigenvalues[0] - l).norm())
            })
        {
            if (pm.eigenvalues[0] - l).norm() <= rel_tol * l.norm().max(1e-3)
                && pm.eigenvalues.len() == m.eigenvalues.len()
            {
                m.name = pm.name;
            }
        }
    }
    out
}
