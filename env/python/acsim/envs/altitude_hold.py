"""``acsim/F16AltitudeHold-v0``: hold a target altitude in the nonlinear F-16."""

from __future__ import annotations

from acsim.envs import _doc
from acsim.envs._base import F16Env, F16VectorEnv

__all__ = ["F16AltitudeHoldEnv", "F16AltitudeHoldVectorEnv"]

ID = "acsim/F16AltitudeHold-v0"
MAX_EPISODE_STEPS = 600

DOC = f"""``acsim/F16AltitudeHold-v0``: hold a target altitude in the nonlinear F-16.

    ## Description

    The Stevens & Lewis nonlinear F-16 (13 states, flat Earth, RK4) starts near a trimmed
    wings-level condition (500 ft/s, 10 000 ft by default) and must fly to and hold a target
    altitude up to ±1000 ft away, keeping the trim airspeed and the wings level. All four
    controls are the agent's; there is no stability augmentation.
{_doc.ACTION_SPACE}
    ## Observation Space

    ``Box(-10, 10, (16,), float32)``: normalized, clipped to ±10. The reference airspeed is
    the target airspeed (the trim airspeed).
{_doc.COMMON_OBS}
    | 15  | alt_error       | altitude − target altitude (ft)          | ÷ 1000                  |

    ## Rewards

    ``reward = alive + altitude + airspeed + roll + smoothness`` (each in ``info`` as
    ``reward_<term>``), between 0 and 1 per step:

    | Term       | Value                                                     |
    |------------|-----------------------------------------------------------|
    | alive      | +1                                                        |
    | altitude   | −0.5 · min(\\|h − h_target\\| / 1000 ft, 1)                 |
    | airspeed   | −0.2 · min(\\|V − V_target\\| / 100 ft/s, 1)                |
    | roll       | −0.2 · min(\\|φ\\| / 45°, 1)                                |
    | smoothness | −0.1 · min(mean \\|a − a_prev\\| / 0.25, 1)                 |

    ## Starting State

    The trim (Levenberg–Marquardt in Rust, once per env) perturbed with ``np_random``
    uniforms: altitude ±1000 ft, airspeed ±50 ft/s, α ±2°, θ ±3°, φ ±10°, ψ anywhere,
    p, q, r ±0.05 rad/s, β ±1°; controls at trim. Target: starting altitude ±1000 ft,
    trim airspeed. All ranges scale with ``reset_noise_scale``.

    Targets (``info["target"]``): ``alt_ft``, ``vt_fps``.
{_doc.INFO}{_doc.EPISODE_END.format(success="", steps=MAX_EPISODE_STEPS, seconds=MAX_EPISODE_STEPS / 10)}{_doc.ARGUMENTS.format(id=ID, extra=".")}{_doc.VECTOR.format(id=ID, vec="F16AltitudeHoldVectorEnv")}{_doc.VERSION}"""


class F16AltitudeHoldEnv(F16Env):
    __doc__ = DOC
    _task_name = "altitude_hold"


class F16AltitudeHoldVectorEnv(F16VectorEnv):
    __doc__ = "Native vector env of :class:`F16AltitudeHoldEnv`.\n" + _doc.VECTOR.format(
        id=ID, vec="F16AltitudeHoldVectorEnv"
    )
    _task_name = "altitude_hold"
    _default_max_episode_steps = MAX_EPISODE_STEPS
