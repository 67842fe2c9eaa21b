"""``acsim/F16AttitudeTracking-v0``: track roll and pitch commands."""

from __future__ import annotations

__all__ = ["F16AttitudeTrackingEnv", "F16AttitudeTrackingVectorEnv"]

from acsim.envs._base import F16Env, F16VectorEnv
from acsim.envs._doc import TaskDoc

DOC = TaskDoc(
    __name__,
    __doc__,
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
""",
    targets="the current command",
    extra_args="; and ``commands``.",
)


class F16AttitudeTrackingEnv(F16Env, doc=DOC):
    pass


class F16AttitudeTrackingVectorEnv(F16VectorEnv, doc=DOC):
    pass
