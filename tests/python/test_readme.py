"""The README's Python examples run (the Rust and CLI examples are cargo tests)."""
import os
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))


def python_blocks():
    text = (REPO / "README.md").read_text()
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_readme_python_examples_run(monkeypatch):
    blocks = python_blocks()
    assert len(blocks) >= 2, "expected the FMU and Gymnasium examples"
    monkeypatch.chdir(REPO)
    for code in blocks:
        # The FMU is written under the cargo target directory, wherever that is.
        code = code.replace('"target/fmu/', f'"{TARGET}/fmu/')
        scope: dict = {}
        exec(compile(code, "README.md", "exec"), scope)
    # The last block made a single env and a vector env; they step.
    env, envs = scope["env"], scope["envs"]
    obs, *_ = env.step(env.action_space.sample())
    assert env.observation_space.contains(obs)
    envs.reset(seed=0)
    obs, *_ = envs.step(envs.action_space.sample())
    assert obs.shape[0] == 256
    envs.close()
    env.close()
