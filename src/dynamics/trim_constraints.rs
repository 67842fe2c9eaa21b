//! The book's trim constraints (Stevens & Lewis Sec. 3.6): the rate-of-climb constraint
//! that fixes θ, and the turn-coordination constraint that fixes φ in a steady turn.

/// Rate-of-climb constraint (eq. 3.6-3): the pitch angle θ that gives flight-path angle γ
/// at angle of attack α, sideslip β and bank φ. `None` when no θ exists (|γ| too steep for
/// this α, β, φ).
pub fn pitch_for_climb(alpha: f64, beta: f64, phi: f64, gamma: f64) -> Option<f64> {
    let a = alpha.cos() * beta.cos();
    let b = phi.sin() * beta.sin() + phi.cos() * alpha.sin() * beta.cos();
    let sg = gamma.sin();
    let disc = a * a - sg * sg + b * b;
    if disc < 0.0 || a * a - sg * sg == 0.0 {
        return None;
    }
    Some(((a * b + sg * disc.sqrt()) / (a * a - sg * sg)).atan())
}

/// Turn-coordination constraint (eq. 3.6-5): the bank angle φ of a steady coordinated turn
/// at turn rate ψ̇ (rad/s), airspeed VT, angle of attack α, sideslip β, flight-path angle γ
/// and gravity g. `None` when the constraint has no real solution.
pub fn bank_for_turn(
    turn_rate_rps: f64,
    vt_fps: f64,
    alpha: f64,
    beta: f64,
    gamma: f64,
    g_fps2: f64,
) -> Option<f64> {
    let gg = turn_rate_rps * vt_fps / g_fps2;
    let (ta, sb, cb) = (alpha.tan(), beta.sin(), beta.cos());
    let a = 1.0 - gg * ta * sb;
    let b = gamma.sin() / cb;
    let c = 1.0 + gg * gg * cb * cb;
    let disc = c * (1.0 - b * b) + gg * gg * sb * sb;
    if disc < 0.0 {
        return None;
    }
    let num = (a - b * b) + b * ta * disc.sqrt();
    let den = a * a - b * b * (1.0 + c * ta * ta);
    if den == 0.0 {
        return None;
    }
    Some((gg * cb / alpha.cos() * num / den).atan())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn level_flight_limits() {
        // Wings level, no sideslip: theta = alpha + gamma.
        let t = pitch_for_climb(0.1, 0.0, 0.0, 0.05).unwrap();
        assert!((t - 0.15).abs() < 1e-15);
        // Zero-sideslip level turn: tan(phi) = psidot*VT/g / cos(alpha)... with alpha = 0 it is
        // the classical tan(phi) = V*psidot/g.
        let phi = bank_for_turn(0.1, 500.0, 0.0, 0.0, 0.0, 32.17).unwrap();
        assert!((phi.tan() - 0.1 * 500.0 / 32.17).abs() < 1e-12);
    }
}
