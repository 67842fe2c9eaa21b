//! The F-16's F100 engine model (Stevens & Lewis App. A: TGEAR, PDOT, RTAU, THRUST).

use super::data::F16Data;

/// Throttle gearing: commanded power (%) from throttle position (0..1), function TGEAR.
#[inline]
pub fn commanded_power_pct(throttle: f64) -> f64 {
    if throttle <= 0.77 {
        64.94 * throttle
    } else {
        217.38 * throttle - 117.38
    }
}

/// Reciprocal time constant of the power lag, 1/s, function RTAU.
#[inline]
fn rtau(dp: f64) -> f64 {
    if dp <= 25.0 {
        1.0
    } else if dp >= 50.0 {
        0.1
    } else {
        1.9 - 0.036 * dp
    }
}

/// Rate of change of engine power (%/s), function PDOT: a first-order lag whose time constant
/// depends on the power change, with the afterburner boundary at 50 %.
#[inline]
pub fn power_rate_pct_ps(power_pct: f64, commanded_pct: f64) -> f64 {
    let (target, rate) = if commanded_pct >= 50.0 {
        if power_pct >= 50.0 {
            (commanded_pct, 5.0)
        } else {
            (60.0, rtau(60.0 - power_pct))
        }
    } else if power_pct >= 50.0 {
        (40.0, 5.0)
    } else {
        (commanded_pct, rtau(commanded_pct - power_pct))
    };
    rate * (target - power_pct)
}

/// Thrust (lbf) from power, altitude and Mach, function THRUST: idle/military/maximum tables
/// interpolated in (Mach, altitude), blended by power (0–50 % idle→mil, 50–100 % mil→max).
///
/// Linear extrapolation beyond the tables (the book's rule above 50 000 ft and Mach 1; below
/// 0 ft the book's first segment is extended too; the caller rejects altitudes at or below
/// −10 000 ft, where the book's index would leave its array).
#[inline]
pub fn thrust_lbf(data: &F16Data, power_pct: f64, alt_ft: f64, mach: f64) -> f64 {
    let m = data.thrust_idle.rows().expect("validated 2-D").locate(mach);
    let h = data.thrust_idle.cols().locate(alt_ft);
    let tmil = data.thrust_mil.at_2d(m, h);
    if power_pct < 50.0 {
        let tidl = data.thrust_idle.at_2d(m, h);
        tidl + (tmil - tidl) * power_pct * 0.02
    } else {
        let tmax = data.thrust_max.at_2d(m, h);
        tmil + (tmax - tmil) * (power_pct - 50.0) * 0.02
    }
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
