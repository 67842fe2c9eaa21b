//! The F-16's F100 engine model (Stevens & Lewis App. A: TGEAR, PDOT, RTAU, THRUST).

use super::data::F16Data;
use crate::math::lane::{pick, Lane};

/// Throttle gearing: commanded power (%) from throttle position (0..1), function TGEAR.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn commanded_power_pct<L: Lane>(throttle: L) -> L {
    pick!(
        throttle.le(L::splat(0.77)),
        throttle * 64.94,
        throttle * 217.38 - 117.38
    )
}

/// Reciprocal time constant of the power lag, 1/s, function RTAU.
#[cfg_attr(not(debug_assertions), inline(always))]
fn rtau<L: Lane>(dp: L) -> L {
    L::select(
        dp.le(L::splat(25.0)),
        L::splat(1.0),
        L::select(
            dp.ge(L::splat(50.0)),
            L::splat(0.1),
            L::splat(1.9) - dp * 0.036,
        ),
    )
}

/// Rate of change of engine power (%/s), function PDOT: a first-order lag whose time constant
/// depends on the power change, with the afterburner boundary at 50 %.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn power_rate_pct_ps<L: Lane>(power_pct: L, commanded_pct: L) -> L {
    let (fifty, five) = (L::splat(50.0), L::splat(5.0));
    let cmd_ab = commanded_pct.ge(fifty);
    let pow_ab = power_pct.ge(fifty);
    // Commanded into / out of afterburner: the lag aims at 60 % / 40 % first.
    let target = L::select(
        cmd_ab,
        L::select(pow_ab, commanded_pct, L::splat(60.0)),
        L::select(pow_ab, L::splat(40.0), commanded_pct),
    );
    // In afterburner the lag is 5 /s either way; below it RTAU of the error.
    let rate = pick!(pow_ab, five, rtau(target - power_pct));
    rate * (target - power_pct)
}

/// Thrust (lbf) from power, altitude and Mach, function THRUST: idle/military/maximum tables
/// interpolated in (Mach, altitude), blended by power (0–50 % idle→mil, 50–100 % mil→max).
///
/// Linear extrapolation beyond the tables (the book's rule above 50 000 ft and Mach 1; below
/// 0 ft the book's first segment is extended too; the caller rejects altitudes at or below
/// −10 000 ft, where the book's index would leave its array).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn thrust_lbf<L: Lane>(data: &F16Data, power_pct: L, alt_ft: L, mach: L) -> L {
    let m = data.thrust_idle.rows().expect("validated 2-D").locate(mach);
    let h = data.thrust_idle.cols().locate(alt_ft);
    let tmil = data.thrust_mil.at_2d(m, h);
    pick!(
        power_pct.lt(L::splat(50.0)),
        {
            let tidl = data.thrust_idle.at_2d(m, h);
            tidl + (tmil - tidl) * power_pct * 0.02
        },
        {
            let tmax = data.thrust_max.at_2d(m, h);
            tmil + (tmax - tmil) * (power_pct - 50.0) * 0.02
        }
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gearing_and_lag() {
        assert!((commanded_power_pct(0.77) - 50.0038).abs() < 1e-12);
        assert!((commanded_power_pct(1.0) - 100.0).abs() < 1e-12);
        // Equilibrium: power equals commanded power below and above the afterburner boundary.
        assert_eq!(power_rate_pct_ps(30.0, 30.0), 0.0);
        assert_eq!(power_rate_pct_ps(80.0, 80.0), 0.0);
        // Crossing into afterburner: the lag aims at 60 % with RTAU(60 - P) = RTAU(40)
        // = 1.9 - 0.036*40 = 0.46 /s.
        assert!((power_rate_pct_ps(20.0, 90.0) - 0.46 * 40.0).abs() < 1e-12);
    }
}
