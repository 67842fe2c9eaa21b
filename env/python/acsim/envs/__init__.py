"""Gymnasium environments of the nonlinear F-16, one module per task (registered on
``import acsim``)."""

from acsim.envs.altitude_hold import F16AltitudeHoldEnv, F16AltitudeHoldVectorEnv
from acsim.envs.attitude_tracking import F16AttitudeTrackingEnv, F16AttitudeTrackingVectorEnv
from acsim.envs.heading_hold import F16HeadingHoldEnv, F16HeadingHoldVectorEnv
from acsim.envs.waypoints import F16WaypointsEnv, F16WaypointsVectorEnv

__all__ = [
    "F16AltitudeHoldEnv",
    "F16AltitudeHoldVectorEnv",
    "F16HeadingHoldEnv",
    "F16HeadingHoldVectorEnv",
    "F16AttitudeTrackingEnv",
    "F16AttitudeTrackingVectorEnv",
    "F16WaypointsEnv",
    "F16WaypointsVectorEnv",
]
