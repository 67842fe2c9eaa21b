"""``acsim/F16HeadingHold-v0``: hold heading, altitude and airspeed targets."""

from __future__ import annotations

__all__ = ["F16HeadingHoldEnv", "F16HeadingHoldVectorEnv"]

from acsim.envs._base import F16Env, F16VectorEnv
from acsim.envs._doc import TaskDoc

DOC = TaskDoc(
    __name__,
    __doc__,
    description="""
    The nonlinear F-16 starts near a trimmed wings-level condition and must turn to a
    target heading up to ±90° away, then hold it together with a target altitude (starting
    altitude ±1000 ft) and a target airspeed (trim airspeed ±50 ft/s).
""",
    obs_note=""" The reference airspeed of
    entry 0 is the target airspeed.""",
    obs_rows="""\
    | 15  | alt_error         | altitude − target altitude (ft)        | ÷ 1000                  |
    | 16  | sin_heading_error | sin(ψ − ψ_target)                      | —                       |
    | 17  | cos_heading_error | cos(ψ − ψ_target)                      | —                       |""",
    reward_note=", between 0 and 1",
    start="""
    As ``acsim/F16AltitudeHold-v0`` (trim perturbed by ``np_random``); targets: heading
    ψ₀ ± 90°, altitude: starting altitude ± 1000 ft, airspeed: trim ± 50 ft/s.
""",)


class F16HeadingHoldEnv(F16Env, doc=DOC):
    pass


class F16HeadingHoldVectorEnv(F16VectorEnv, doc=DOC):
    pass
