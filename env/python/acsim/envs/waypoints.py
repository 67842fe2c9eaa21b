"""``acsim/F16Waypoints-v0``: fly through a sequence of waypoints."""

from __future__ import annotations

from acsim.envs import _doc
from acsim.envs._base import F16Env, F16VectorEnv

__all__ = ["F16WaypointsEnv", "F16WaypointsVectorEnv"]

ID = "acsim/F16Waypoints-v0"
MAX_EPISODE_STEPS = 1200

DOC = f"""``acsim/F16Waypoints-v0``: fly through a sequence of waypoints.

    ## Description

    The nonlinear F-16 starts near a trimmed wings-level condition and must fly through 4
    waypoints in order. Each lies 6000–10 000 ft beyond the previous one, on a bearing
    turned by up to ±60°, and up to ±1000 ft higher or lower. A waypoint is reached within
    1500 ft horizontally; its altitude is rewarded, not required.
{_doc.ACTION_SPACE}
    ## Observation Space

    ``Box(-10, 10, (20,), float32)``: normalized, clipped to ±10. The reference airspeed of
    entry 0 is the trim airspeed.
{_doc.COMMON_OBS}
    | 15  | alt_error         | altitude − waypoint altitude (ft)      | ÷ 1000                  |
    | 16  | sin_bearing_error | sin(ψ − bearing to the waypoint)       | —                       |
    | 17  | cos_bearing_error | cos(ψ − bearing to the waypoint)       | —                       |
    | 18  | distance          | horizontal distance to the waypoint (ft) | ÷ 10 000              |
    | 19  | waypoints_left    | waypoints not yet reached              | ÷ 4                     |

    ## Rewards

    ``reward = alive + progress + altitude + smoothness + waypoint``:

    | Term       | Value                                                     |
    |------------|-----------------------------------------------------------|
    | alive      | +0.5                                                      |
    | progress   | +0.5 · clip(distance closed this step / (V_trim · dt), −1, 1) |
    | altitude   | −0.3 · min(\\|h − h_waypoint\\| / 1000 ft, 1)               |
    | smoothness | −0.2 · min(mean \\|a − a_prev\\| / 0.25, 1)                 |
    | waypoint   | +10 when a waypoint is reached                            |

    ## Starting State

    As ``acsim/F16AltitudeHold-v0`` (trim perturbed by ``np_random``), plus the waypoints
    (from the start position and heading). ``reset(options={{"waypoints": [(north_ft,
    east_ft, alt_ft), ...]}})`` sets 1–4 waypoints.

    Targets (``info["target"]``): the current waypoint ``north_ft``, ``east_ft``, ``alt_ft``
    and its ``index``.
{_doc.INFO}{_doc.EPISODE_END.format(success=chr(10) + "    4. reaches the last waypoint: success (4).", steps=MAX_EPISODE_STEPS, seconds=MAX_EPISODE_STEPS / 10)}{_doc.ARGUMENTS.format(id=ID, extra="; and ``waypoints``.")}{_doc.VECTOR.format(id=ID, vec="F16WaypointsVectorEnv")}{_doc.VERSION}"""


class F16WaypointsEnv(F16Env):
    __doc__ = DOC
    _task_name = "waypoints"


class F16WaypointsVectorEnv(F16VectorEnv):
    __doc__ = "Native vector env of :class:`F16WaypointsEnv`.\n" + _doc.VECTOR.format(
        id=ID, vec="F16WaypointsVectorEnv"
    )
    _task_name = "waypoints"
    _default_max_episode_steps = MAX_EPISODE_STEPS
