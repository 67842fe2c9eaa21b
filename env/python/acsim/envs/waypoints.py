"""``acsim/F16Waypoints-v0``: fly through a sequence of waypoints."""

from __future__ import annotations

__all__ = ["F16WaypointsEnv", "F16WaypointsVectorEnv"]

from acsim.envs._base import F16Env, F16VectorEnv
from acsim.envs._doc import TaskDoc

DOC = TaskDoc(
    __name__,
    __doc__,
    description="""
    The nonlinear F-16 starts near a trimmed wings-level condition and must fly through 4
    waypoints in order. Each lies 6000–10 000 ft beyond the previous one, on a bearing
    turned by up to ±60°, and up to ±1000 ft higher or lower. A waypoint is reached within
    1500 ft horizontally; its altitude is rewarded, not required.
""",
    obs_note=""" The reference airspeed of
    entry 0 is the trim airspeed.""",
    obs_rows="""\
    | 15  | alt_error         | altitude − waypoint altitude (ft)      | ÷ 1000                  |
    | 16  | sin_bearing_error | sin(ψ − bearing to the waypoint)       | —                       |
    | 17  | cos_bearing_error | cos(ψ − bearing to the waypoint)       | —                       |
    | 18  | distance          | horizontal distance to the waypoint (ft) | ÷ 10 000              |
    | 19  | waypoints_left    | waypoints not yet reached              | ÷ 4                     |""",
    reward_note="",
    start="""
    As ``acsim/F16AltitudeHold-v0`` (trim perturbed by ``np_random``), plus the waypoints
    (from the start position and heading). ``reset(options={"waypoints": [(north_ft,
    east_ft, alt_ft), ...]})`` sets 1–4 waypoints.
""",
    targets="the current waypoint's",
    success="\n    4. reaches the last waypoint: success (4).",
    extra_args="; and ``waypoints``.",
)


class F16WaypointsEnv(F16Env, doc=DOC):
    pass


class F16WaypointsVectorEnv(F16VectorEnv, doc=DOC):
    pass
