"""The core autopilot as a baseline policy for the acsim Gymnasium tasks.

:class:`AutopilotPolicy` runs :class:`acsim.Autopilot` — the Rust controller of
``acsim::autopilot`` (pitch-rate CAS, altitude hold, heading hold, auto-throttle around the
task's trim; ``docs/autopilot.md``) — on the physical state in ``info`` and maps its surface
and throttle commands to the env's normalized actions (the inverse of the action scaling,
``env.action_for``). It works with a single env and with the native vector env (one
controller per sub-env); a controller resets itself when its episode starts (``t_s == 0``).

With ``action_mode="autopilot"`` the env runs the same autopilot itself: the policy then
returns the commands below as that mode's action (offsets from the current altitude,
heading and airspeed over ``acsim._core.AUTOPILOT_COMMAND_RANGE``, clipped to ±1).

Commands per task (from ``info["target"]``):

* altitude hold: the target altitude and airspeed; the heading at the episode's start;
* heading hold: the target heading, altitude and airspeed;
* waypoints: the bearing to the current waypoint, its altitude, the trim airspeed;
* attitude tracking (the autopilot has no attitude mode): the heading offset whose
  coordinated turn banks to the roll command, and the altitude offset whose climb-rate
  command flies the pitch command (``γ = θ_cmd − α``), at the trim airspeed.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from acsim import _core

__all__ = ["AutopilotPolicy"]

_G_FPS2 = 32.17  # the guidance laws' g (acsim::autopilot::G_FPS2)


class AutopilotPolicy:
    """``policy(obs, info) -> action``: the core autopilot flying an acsim env.

    ``env`` is an acsim env (``gymnasium.make``, possibly wrapped) or a native vector env
    (``gymnasium.make_vec``); actions come back with the env's action shape, float32.
    """

    def __init__(self, env: Any) -> None:
        base = getattr(env, "unwrapped", env)
        engine = getattr(base, "_task", None) or getattr(base, "_batch", None)
        if engine is None or not hasattr(base, "_task_name"):
            raise TypeError(f"AutopilotPolicy needs an acsim env or vector env, got {type(env).__name__}")
        self.task = base._task_name
        self._engine = engine
        self.num_envs = int(getattr(base, "num_envs", 1))
        self._vector = hasattr(base, "_batch")
        self._command_mode = getattr(base, "action_mode", "surfaces") == "autopilot"
        self._n_actions = len(getattr(base, "action_names", range(_core.N_ACTIONS)))
        self._range = np.asarray(_core.AUTOPILOT_COMMAND_RANGE)
        self._trim_vt = float(engine.trim_state[0])
        self._autopilots = [
            _core.Autopilot(engine.trim_state, engine.trim_controls, engine.dt_s)
            for _ in range(self.num_envs)
        ]
        g = self._autopilots[0].gains
        self._k_heading = g["k_heading_ps"]
        self._kp_alt = g["kp_alt_ps"]
        self._heading0 = np.zeros(self.num_envs)

    def __call__(self, obs: np.ndarray, info: dict[str, Any]) -> np.ndarray:
        if not self._vector:
            return self._act(0, float(info["t_s"]), info["state"], info["outputs"], info["target"])
        out = np.empty((self.num_envs, self._n_actions), dtype=np.float32)
        for i in range(self.num_envs):
            out[i] = self._act(
                i, float(info["t_s"][i]), info["state"][i], info["outputs"][i], info["target"][i]
            )
        return out

    def _act(self, i: int, t_s: float, x: np.ndarray, y: np.ndarray, target: np.ndarray) -> np.ndarray:
        ap = self._autopilots[i]
        x = np.ascontiguousarray(x, dtype=np.float64)
        if t_s == 0.0:
            ap.reset()
            self._heading0[i] = math.degrees(x[5])
        alt, heading, vt = self._commands(i, x, target)
        if self._command_mode:
            dpsi = (heading - math.degrees(x[5]) + 180.0) % 360.0 - 180.0
            offsets = np.array([alt - x[11], dpsi, vt - x[0]]) / self._range
            return np.clip(offsets, -1.0, 1.0).astype(np.float32)
        u = ap.step(x, float(y[0]), alt, heading, vt)
        return self._engine.action_for(u)

    def _commands(self, i: int, x: np.ndarray, target: np.ndarray) -> tuple[float, float, float]:
        """(altitude ft, heading deg, airspeed ft/s) commands for this task."""
        vt, alpha, psi, north, east, alt = x[0], x[1], x[5], x[9], x[10], x[11]
        if self.task == "altitude_hold":
            return float(target[0]), float(self._heading0[i]), float(target[1])
        if self.task == "heading_hold":
            return float(target[1]), math.degrees(target[0]), float(target[2])
        if self.task == "waypoints":
            bearing = math.atan2(target[1] - east, target[0] - north)
            return float(target[2]), math.degrees(bearing), self._trim_vt
        # attitude_tracking: invert the outer loops (module docstring).
        phi_cmd, theta_cmd = float(target[0]), float(target[1])
        dpsi = math.tan(phi_cmd) * _G_FPS2 / (self._k_heading * vt)
        hdot = vt * math.sin(theta_cmd - alpha)
        return alt + hdot / self._kp_alt, math.degrees(psi + dpsi), self._trim_vt
