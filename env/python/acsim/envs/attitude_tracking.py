"""``acsim/F16AttitudeTracking-v0``: track roll and pitch commands."""

from __future__ import annotations

from acsim.envs import _doc
from acsim.envs._base import F16Env, F16VectorEnv

__all__ = ["F16AttitudeTrackingEnv", "F16AttitudeTrackingVectorEnv"]

ID = "acsim/F16AttitudeTracking-v0"
MAX_EPISODE_STEPS = 600

DOC = f"""``acsim/F16AttitudeTracking-v0``: track roll and pitch commands.

    ## Description

    The nonlinear F-16 starts near a trimmed wings-level condition and must track a sequence
    of roll and pitch-attitude commands, each held for 5 s: 8 commands (φ within ±45°,
    θ within trim ± 10°) drawn at reset and cycled.
{_doc.ACTION_SPACE}
    ## Observation Space

    ``Box(-10, 10, (19,), float32)``: normalized, clipped to ±10. The reference airspeed of
    entry 0 is the trim airspeed.
{_doc.COMMON_OBS}
    | 15  | roll_error      | φ − φ_cmd, wrapped (rad)                 | ÷ 1                     |
    | 16  | pitch_error     | θ − θ_cmd (rad)                          | ÷ 0.5                   |
    | 17  | roll_command    | φ_cmd (rad)                              | ÷ 1                     |
    | 18  | pitch_command   | θ_cmd (rad)                              | ÷ 0.5                   |

    ## Rewards

    ``reward = alive + roll + pitch + sideslip + smoothness``, between 0 and 1:

    | Term       | Value                                                     |
    |------------|-----------------------------------------------------------|
    | alive      | +1                                                        |
    | roll       | −0.4 · min(\\|φ − φ_cmd\\| / 45°, 1)                        |
    | pitch      | −0.4 · min(\\|θ − θ_cmd\\| / 0.25 rad, 1)                   |
    | sideslip   | −0.1 · min(\\|β\\| / 0.1 rad, 1)                            |
    | smoothness | −0.1 · min(mean \\|a − a_prev\\| / 0.25, 1)                 |

    ## Starting State

    As ``acsim/F16AltitudeHold-v0`` (trim perturbed by ``np_random``), plus the command
    sequence. ``reset(options={{"commands": [(phi_rad, theta_rad), ...]}})`` sets 1–8
    commands.

    Targets (``info["target"]``): the current command ``phi_rad``, ``theta_rad``.
{_doc.INFO}{_doc.EPISODE_END.format(success="", steps=MAX_EPISODE_STEPS, seconds=MAX_EPISODE_STEPS / 10)}{_doc.ARGUMENTS.format(id=ID, extra="; and ``commands``.")}{_doc.VECTOR.format(id=ID, vec="F16AttitudeTrackingVectorEnv")}{_doc.VERSION}"""


class F16AttitudeTrackingEnv(F16Env):
    __doc__ = DOC
    _task_name = "attitude_tracking"


class F16AttitudeTrackingVectorEnv(F16VectorEnv):
    __doc__ = "Native vector env of :class:`F16AttitudeTrackingEnv`.\n" + _doc.VECTOR.format(
        id=ID, vec="F16AttitudeTrackingVectorEnv"
    )
    _task_name = "attitude_tracking"
    _default_max_episode_steps = MAX_EPISODE_STEPS
