//! The packaged FMU loaded by a real importer, the `fmi` crate (0.8): it unpacks the
//! archive, reads the model description, loads `binaries/linux64/F16.so` and steps it; the
//! results equal the core's `Simulation` bit for bit.
//!
//! The FMU is `$ACSIM_FMU` if set (e.g. `target/fmu/F16.fmu` from `make fmu`), else this
//! test packages one from the library built with it.

mod common;

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

/// The FMU to load, and the temporary folder to remove afterwards (if one was made).
fn fmu_path() -> (PathBuf, Option<PathBuf>) {
    if let Some(p) = std::env::var_os("ACSIM_FMU") {
        return (PathBuf::from(p), None);
    }
    let exe = std::env::current_exe().unwrap();
    // Cargo builds the cdylib next to the test executable (`<target>/<profile>/deps/`).
    let lib = exe.parent().unwrap().join("libacsim_fmu.so");
    let out = std::env::temp_dir().join(format!("acsim-fmu-importer-{}", std::process::id()));
    let fmu = acsim_fmu::package::write_fmu(acsim_fmu::f16(), &lib, &out).expect("package the FMU");
    (fmu, Some(out))
}

#[test]
fn the_fmi_crate_loads_and_steps_the_packaged_fmu_like_the_core() {
    let (path, tmp) = fmu_path();
    let import: Fmi2Import =
        fmi::import::from_path(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, acsim_fmu::f16().guid);
    let vr = |name: &str| {
        acsim_fmu::f16()
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap()
            .vr
    };
    let mut inst = import
        .instantiate_cs("inst", false, true)
        .expect("instantiate");
    assert_eq!(Common::get_version(&inst), "2.0");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();

    let (_, t) = common::trimmed_f16();
    let mut sim = common::native_f16();
    let states: Vec<u32> = acsim::f16_model::STATE_INFO
        .iter()
        .map(|s| vr(&format!("state.{}", s.name)))
        .collect();
    let elevator = vr("input.elevator_deg");
    let dt = 0.01;
    for k in 0..200u32 {
        let time = k as f64 * dt;
        let de = t.controls[1]
            + if (0.5..1.0).contains(&time) {
                -1.5
            } else {
                0.0
            };
        inst.set_real(&[elevator], &[de]).unwrap();
        let mut u = t.controls;
        u[1] = de;
        sim.set_controls(u).unwrap();
        inst.do_step(time, dt, true).unwrap();
        sim.step(dt).unwrap();
    }
    let mut x = vec![0.0; states.len()];
    inst.get_real(&states, &mut x).unwrap();
    assert_eq!(x, sim.state().to_vec());
    // A wrong value reference is an error, not a crash.
    let mut v = [0.0];
    assert!(inst.get_real(&[100_000], &mut v).is_err());
    // End of flight as the importer sees it.
    assert!(!inst.terminated().unwrap());
    assert_eq!(inst.last_successful_time().unwrap(), sim.time_s());
    inst.terminate().unwrap();
    drop(inst);
    if let Some(d) = tmp {
        let _ = std::fs::remove_dir_all(d);
    }
}
