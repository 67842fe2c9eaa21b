//! A failed trim in the FMU's words. The core's [`TrimError`] names no remedy (each face words
//! its own: the CLI offers `--allow-extrapolation` where the equilibrium lies outside the data
//! envelope); an FMU has no such flag, so its message names the FMU parameters that move the
//! trim.

use acsim::trim::TrimError;

/// `what` failed with `e`; `remedy` names the parameters to change when the only trim lies
/// outside the data envelope.
pub fn trim_failed(what: &str, e: &TrimError, remedy: &str) -> String {
    match e {
        TrimError::OutsideEnvelope {
            name,
            value,
            min,
            max,
        } => format!(
            "{what} failed: no trim inside the data envelope: the equilibrium found has \
             {name} = {value:.6}, outside [{min:.6}, {max:.6}] (the FMU does not trim on \
             extrapolated tables: {remedy})"
        ),
        e => format!("{what} failed: {e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_envelope_remedy_names_fmu_parameters_not_cli_flags() {
        let e = TrimError::OutsideEnvelope {
            name: "alpha_rad",
            value: 0.9,
            min: -0.17,
            max: 0.79,
        };
        let m = trim_failed("trim", &e, "choose another initial.vt_fps");
        assert!(m.contains("alpha_rad = 0.900000"), "{m}");
        assert!(m.contains("choose another initial.vt_fps"), "{m}");
        assert!(!m.contains("--"), "{m}");
    }
}
