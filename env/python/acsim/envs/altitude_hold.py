"""``acsim/F16AltitudeHold-v0``: hold a target altitude in the nonlinear F-16."""

from __future__ import annotations

__all__ = ["F16AltitudeHoldEnv", "F16AltitudeHoldVectorEnv"]

from acsim.envs._base import F16Env, F16VectorEnv
from acsim.envs._doc import TaskDoc

DOC = TaskDoc(
    __name__,
    __doc__,
    description="""
    The Stevens & Lewis nonlinear F-16 (13 states, flat Earth, RK4) starts near a trimmed
    wings-level condition (500 ft/s, 10 000 ft by default) and must fly to and hold a target
    altitude up to ±1000 ft away, keeping the trim airspeed and the wings level. All four
    controls are the agent's; there is no stability augmentation.
""",
    obs_note=""" The reference airspeed is
    the target airspeed (the trim airspeed).""",
    obs_rows="""\
    | 15  | alt_error       | altitude − target altitude (ft)          | ÷ 1000                  |""",
    reward_note=" (each in ``info`` as ``reward_<term>``), between 0 and 1 per step",
    start="""
    The trim (Levenberg–Marquardt in Rust, once per env) perturbed with ``np_random``
    uniforms: altitude ±1000 ft, airspeed ±50 ft/s, α ±2°, θ ±3°, φ ±10°, ψ anywhere,
    p, q, r ±0.05 rad/s, β ±1°; controls at trim. Target: starting altitude ±1000 ft,
    trim airspeed. All ranges scale with ``reset_noise_scale``.
""",)


class F16AltitudeHoldEnv(F16Env, doc=DOC):
    pass


class F16AltitudeHoldVectorEnv(F16VectorEnv, doc=DOC):
    pass
