"""``acsim/F16HeadingHold-v0``: hold heading, altitude and airspeed targets."""

from __future__ import annotations

from acsim.envs import _doc
from acsim.envs._base import F16Env, F16VectorEnv

__all__ = ["F16HeadingHoldEnv", "F16HeadingHoldVectorEnv"]

ID = "acsim/F16HeadingHold-v0"
MAX_EPISODE_STEPS = 900

DOC = f"""``acsim/F16HeadingHold-v0``: hold heading, altitude and airspeed targets.

    ## Description

    The nonlinear F-16 starts near a trimmed wings-level condition and must turn to a
    target heading up to ±90° away, then hold it together with a target altitude (starting
    altitude ±1000 ft) and a target airspeed (trim airspeed ±50 ft/s).
{_doc.ACTION_SPACE}
    ## Observation Space

    ``Box(-10, 10, (18,), float32)``: normalized, clipped to ±10. The reference airspeed of
    entry 0 is the target airspeed.
{_doc.COMMON_OBS}
    | 15  | alt_error         | altitude − target altitude (ft)        | ÷ 1000                  |
    | 16  | sin_heading_error | sin(ψ − ψ_target)                      | —                       |
    | 17  | cos_heading_error | cos(ψ − ψ_target)                      | —                       |

    ## Rewards

    ``reward = alive + heading + altitude + airspeed + smoothness``, between 0 and 1:

    | Term       | Value                                                     |
    |------------|-----------------------------------------------------------|
    | alive      | +1                                                        |
    | heading    | −0.4 · min(\\|ψ − ψ_target\\| (wrapped) / 90°, 1)           |
    | altitude   | −0.3 · min(\\|h − h_target\\| / 1000 ft, 1)                 |
    | airspeed   | −0.2 · min(\\|V − V_target\\| / 100 ft/s, 1)                |
    | smoothness | −0.1 · min(mean \\|a − a_prev\\| / 0.25, 1)                 |

    ## Starting State

    As ``acsim/F16AltitudeHold-v0`` (trim perturbed by ``np_random``); targets: heading
    ψ₀ ± 90°, altitude: starting altitude ± 1000 ft, airspeed: trim ± 50 ft/s.

    Targets (``info["target"]``): ``psi_rad``, ``alt_ft``, ``vt_fps``.
{_doc.INFO}{_doc.EPISODE_END.format(success="", steps=MAX_EPISODE_STEPS, seconds=MAX_EPISODE_STEPS / 10)}{_doc.ARGUMENTS.format(id=ID, extra=".")}{_doc.VECTOR.format(id=ID, vec="F16HeadingHoldVectorEnv")}{_doc.VERSION}"""


class F16HeadingHoldEnv(F16Env):
    __doc__ = DOC
    _task_name = "heading_hold"


class F16HeadingHoldVectorEnv(F16VectorEnv):
    __doc__ = "Native vector env of :class:`F16HeadingHoldEnv`.\n" + _doc.VECTOR.format(
        id=ID, vec="F16HeadingHoldVectorEnv"
    )
    _task_name = "heading_hold"
    _default_max_episode_steps = MAX_EPISODE_STEPS
