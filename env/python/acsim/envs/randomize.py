"""Domain randomization for the acsim envs: reset options drawn from the env's ``np_random``.

An env built with ``randomize=spec`` draws a set of reset options at *every* reset — explicit
ones and the autoresets of a vector env — from its own ``np_random``, before the reset's own
random numbers, so ``reset(seed=...)`` stays deterministic and the native vector env equals
``SyncVectorEnv`` bit for bit. Options passed to ``reset(options=...)`` win over the drawn
ones (per name inside ``state``, ``controls`` and ``target``).

``spec`` is either a callable ``spec(np_random) -> dict`` returning reset options, or a dict
shaped like the reset options whose leaves are distributions:

* ``(lo, hi)`` (a tuple of two numbers): uniform in ``[lo, hi)``;
* a number (or a string, or None): that value, fixed;
* ``"turbulence"``: a severity name, None, or a *list* of them to choose from uniformly;
* ``"wind_ned_fps"``: three leaves (north, east, down; ft/s), each a number or ``(lo, hi)``;
* ``"state"``, ``"controls"``, ``"target"``: dicts of name → leaf (names as in
  ``acsim.STATE_NAMES``, ``acsim.CONTROL_NAMES`` and the task's targets);
* ``"commands"``, ``"waypoints"``: passed through unchanged.

Values are drawn in the order of the dict. Example::

    gym.make("acsim/F16AltitudeHold-v0", randomize={
        "wind_ned_fps": [(-30.0, 30.0), (-30.0, 30.0), 0.0],
        "turbulence": ["none", "light", "moderate"],
        "state": {"vt_fps": (450.0, 550.0)},
    })
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, Callable, Optional, Union

import numpy as np

from acsim import _core

__all__ = ["Randomizer", "RandomizeSpec", "merge_options"]

#: What the envs' ``randomize=`` argument accepts.
RandomizeSpec = Union[Mapping[str, Any], Callable[[np.random.Generator], Mapping[str, Any]]]

_SEVERITIES = ("none", "light", "moderate", "severe")
_PASS_THROUGH = ("commands", "waypoints")
_NAMED = ("state", "controls", "target")


def _is_range(v: Any) -> bool:
    return isinstance(v, tuple) and len(v) == 2 and all(isinstance(x, (int, float)) for x in v)


def _leaf(where: str, v: Any) -> Callable[[np.random.Generator], float]:
    """A sampler for a numeric leaf: ``(lo, hi)`` uniform or a fixed number."""
    if _is_range(v):
        lo, hi = float(v[0]), float(v[1])
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise ValueError(f"randomize: {where} range ({lo}, {hi}) must be finite with lo <= hi")
        return lambda rng: float(rng.uniform(lo, hi))
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        x = float(v)
        if not math.isfinite(x):
            raise ValueError(f"randomize: {where} = {x} is not finite")
        return lambda rng: x
    raise TypeError(f"randomize: {where} must be a number or a (lo, hi) tuple, got {v!r}")


class Randomizer:
    """Draws reset options from a spec (see the module docstring); validates it up front."""

    def __init__(self, spec: RandomizeSpec, target_names: Sequence[str]) -> None:
        self._fn: Optional[Callable[[np.random.Generator], Mapping[str, Any]]] = None
        self._draws: list[tuple[str, Callable[[np.random.Generator], Any]]] = []
        if callable(spec):
            self._fn = spec
            return
        if not isinstance(spec, Mapping):
            raise TypeError(
                f"randomize must be a dict of distributions or a callable(np_random) -> dict, "
                f"got {type(spec).__name__}"
            )
        names = {
            "state": list(_core.STATE_NAMES),
            "controls": list(_core.CONTROL_NAMES),
            "target": list(target_names),
        }
        for key, v in spec.items():
            if key in _NAMED:
                if not isinstance(v, Mapping):
                    raise TypeError(f"randomize: {key!r} must be a dict of name -> distribution")
                leaves = []
                for name, d in v.items():
                    if name not in names[key]:
                        raise ValueError(
                            f"randomize: unknown {key} name {name!r} (expected one of {names[key]})"
                        )
                    leaves.append((name, _leaf(f"{key}[{name!r}]", d)))
                self._draws.append((key, lambda rng, leaves=leaves: {n: f(rng) for n, f in leaves}))
            elif key == "wind_ned_fps":
                if isinstance(v, (str, bytes)) or not isinstance(v, Sequence) or len(v) != 3:
                    raise TypeError(
                        "randomize: 'wind_ned_fps' must be 3 entries (north, east, down), "
                        "each a number or a (lo, hi) tuple"
                    )
                comps = [_leaf(f"wind_ned_fps[{k}]", c) for k, c in enumerate(v)]
                self._draws.append((key, lambda rng, comps=comps: [f(rng) for f in comps]))
            elif key == "turbulence":
                choices = list(v) if isinstance(v, list) else [v]
                if not choices:
                    raise ValueError("randomize: 'turbulence' needs at least one severity")
                for c in choices:
                    if not (c is None or (isinstance(c, str) and c.lower() in _SEVERITIES)):
                        raise ValueError(
                            f"randomize: turbulence {c!r} is not None or one of {list(_SEVERITIES)}"
                        )
                if len(choices) == 1:
                    self._draws.append((key, lambda rng, c=choices[0]: c))
                else:
                    self._draws.append(
                        (key, lambda rng, cs=choices: cs[int(rng.integers(len(cs)))])
                    )
            elif key in _PASS_THROUGH:
                self._draws.append((key, lambda rng, v=v: v))
            else:
                raise ValueError(
                    f"randomize: unknown key {key!r} (expected state, controls, target, "
                    "wind_ned_fps, turbulence, commands or waypoints)"
                )

    def __call__(self, rng: np.random.Generator) -> dict[str, Any]:
        """One draw of reset options."""
        if self._fn is not None:
            out = self._fn(rng)
            if not isinstance(out, Mapping):
                raise TypeError(
                    f"randomize callable must return a dict of reset options, got {type(out).__name__}"
                )
            return dict(out)
        return {key: draw(rng) for key, draw in self._draws}


def merge_options(
    drawn: Optional[Mapping[str, Any]], given: Optional[Mapping[str, Any]]
) -> Optional[dict[str, Any]]:
    """``given`` over ``drawn``: per name inside ``state``/``controls``/``target``, else per key."""
    if not drawn:
        return dict(given) if given else None
    out = dict(drawn)
    for k, v in (given or {}).items():
        if k in _NAMED and isinstance(v, Mapping) and isinstance(out.get(k), Mapping):
            out[k] = {**out[k], **v}
        else:
            out[k] = v
    return out
