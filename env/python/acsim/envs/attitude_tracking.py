"""``acsim/F16AttitudeTracking-v0``: track roll and pitch commands."""

from __future__ import annotations

from acsim.envs import _doc
from acsim.envs._base import F16Env, F16VectorEnv

__all__ = ["F16AttitudeTrackingEnv", "F16AttitudeTrackingVectorEnv"]

ID = "acsim/F16AttitudeTracking-v0"
TASK = "attitude_tracking"
MAX_EPISODE_STEPS = 600

DOC = _doc.env_doc(
    ID,
    TASK,
    max_steps=MAX_EPISODE_STEPS,
    summary="track roll and pitch commands.",
    description="""
    The nonlinear F-16 starts near a trimmed wings-level condition and must track a sequence
    of roll and pitch-attitude commands, each held for 5 s: 8 commands (φ within ±45°,
    θ within trim ± 10°) drawn at reset and cycled.
""",
    obs_note=""" The reference airspeed of
    entry 0 is the trim airspeed.""",
    obs_rows="""\
    | 15  | roll_error      | φ − φ_cmd, wrapped (rad)                 | ÷ 1                     |
    | 16  | pitch_error     | θ − θ_cmd (rad)                          | ÷ 0.5                   |
    | 17  | roll_command    | φ_cmd (rad)                              | ÷ 1                     |
    | 18  | pitch_command   | θ_cmd (rad)                              | ÷ 0.5                   |""",
    reward_note=", between 0 and 1",
    start="""
    As ``acsim/F16AltitudeHold-v0`` (trim perturbed by ``np_random``), plus the command
    sequence. ``reset(options={"commands": [(phi_rad, theta_rad), ...]})`` sets 1–8
    commands.

    Targets (``info["target"]``): the current command ``phi_rad``, ``theta_rad``.
""",
    extra_args="; and ``commands``.",
)


class F16AttitudeTrackingEnv(F16Env):
    __doc__ = DOC
    _task_name = TASK


class F16AttitudeTrackingVectorEnv(F16VectorEnv):
    __doc__ = _doc.vector_doc(ID, TASK)
    _task_name = TASK
    _default_max_episode_steps = MAX_EPISODE_STEPS
