//! The README's examples run: every `$ acsim ...` line of its `console` blocks is executed
//! with the built binary and must succeed (the Rust example is a doctest in `src/lib.rs`).
//! They run in a scratch directory holding a copy of `demo/`, as from a checkout's root.

use std::path::Path;
use std::process::Command;

#[test]
fn readme_console_examples_succeed() {
    // Cargo sets CARGO_MANIFEST_DIR when it runs a test; the compile-time value can name an old
    // checkout (cargo does not rebuild a test when its workspace moves).
    let dir =
        std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| env!("CARGO_MANIFEST_DIR").into());
    let root = Path::new(&dir);
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let scratch = std::env::temp_dir().join(format!("acsim-readme-{}", std::process::id()));
    std::fs::create_dir_all(scratch.join("demo")).unwrap();
    for f in ["demo/scenario.csv", "demo/autopilot_commands.csv"] {
        std::fs::copy(root.join(f), scratch.join(f)).unwrap();
    }
    let mut in_console = false;
    let mut ran = 0;
    for line in readme.lines() {
        if line.starts_with("```") {
            in_console = line.trim() == "```console";
            continue;
        }
        let Some(cmd) = line.strip_prefix("$ acsim ").filter(|_| in_console) else {
            continue;
        };
        let out = Command::new(env!("CARGO_BIN_EXE_acsim"))
            .args(cmd.split_whitespace())
            .current_dir(&scratch)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "README example failed: acsim {cmd}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(!out.stdout.is_empty(), "acsim {cmd} printed nothing");
        ran += 1;
    }
    assert!(
        ran >= 6,
        "expected the README's console examples, found {ran}"
    );
}
