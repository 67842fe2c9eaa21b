"""stable-baselines3 adapter: an SB3 ``VecEnv`` over one native acsim vector env.

    from stable_baselines3 import PPO
    from acsim.sb3 import make_vec_env

    env = make_vec_env("acsim/F16AltitudeHold-v0", 64, seed=0)   # a VecMonitor over AcsimVecEnv
    model = PPO("MlpPolicy", env, seed=0, device="cpu").learn(100_000)

:func:`make_vec_env` builds ``gymnasium.make_vec(env_id, num_envs=n_envs,
vectorization_mode="vector_entry_point", autoreset_mode=SAME_STEP, **env_kwargs)`` — all
aircraft stepped in Rust with the GIL released, no Python loop over the sub-envs — and gives it
SB3's ``VecEnv`` semantics, those of ``DummyVecEnv`` over the single env:

* same-step autoreset: a finished sub-env is reset in the step that ends it; its last
  observation is ``infos[i]["terminal_observation"]``, its last info the rest of ``infos[i]``
  and the new episode's reset info ``reset_infos[i]``;
* ``infos[i]["TimeLimit.truncated"]`` (every step) is ``truncated and not terminated``;
* ``seed(s)`` seeds sub-env ``i`` with ``s + i`` and ``set_options(opts)`` (a dict for all, or
  a list of one dict per sub-env) set the *next* ``reset()``, once; ``reset_infos`` are filled;
* rewards are float32, dones bool, observations the native float32 batch.

Needs ``pip install acsim[sb3]`` (stable-baselines3, torch); ``import acsim`` alone does not
import it.

What "an env" is in ``get_attr`` / ``set_attr`` / ``env_method`` / ``env_is_wrapped``: the
sub-envs live in one Rust batch, so each index ``i`` is represented by a :class:`SubEnv`, a
view of row ``i`` of the batch (``AcsimVecEnv.envs[i]``). It has per-env data —
``np_random`` (the sub-env's own generator, the one its resets draw from; assignable),
``state`` (its 13 states now), ``last_info`` (its info of the last step or reset),
``reset(seed=, options=)`` (resets that sub-env alone), ``render()`` (its frame) — the
single env's ``observation_space``, ``action_space``, ``spec``, ``trim_action``, ``dt_s``,
``action_for`` and ``render_mode``, and every other public attribute of the native vector
env that all sub-envs share (``obs_names``, ``reward_terms``, ``target_names``,
``max_episode_steps``, ``simd`` ...). ``set_attr`` assigns on the views (``np_random``
reaches the batch; other names are stored on the view and shadow the shared value, as
``setattr`` on a wrapper does in ``DummyVecEnv``). ``indices`` are ``None`` (all), an int or
an iterable of ints in ``[-n_envs, n_envs)``; anything else raises ``IndexError`` /
``TypeError``. The sub-envs are not Gymnasium-wrapped: ``env_is_wrapped`` is ``False``.

Infos: building ``n_envs`` dicts of a dozen numpy rows every step would cost more than the
step itself, so each ``infos[i]`` is an :class:`EnvInfo` — a real ``dict`` holding
``TimeLimit.truncated`` (and ``terminal_observation``) whose env entries (``state``,
``target``, ``reward_<term>`` ...) are read from the batch's arrays on first access (``[]``,
``get``, ``in``; iteration, ``len``, ``copy``, ``==``, pickling and ``deepcopy`` see them all,
as plain values equal to the single env's).
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Iterable, Iterator, Sequence
from copy import deepcopy
from typing import Any, Optional, Union

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from stable_baselines3.common.vec_env import VecEnv, VecMonitor
from stable_baselines3.common.vec_env.base_vec_env import VecEnvIndices, VecEnvStepReturn

import acsim
from acsim.envs._base import F16VectorEnv

__all__ = ["make_vec_env", "AcsimVecEnv", "AcsimVecMonitor", "SubEnv", "EnvInfo"]

# Keyword arguments the adapter sets itself.
_RESERVED = ("num_envs", "vectorization_mode", "autoreset_mode", "vector_kwargs", "wrappers")


def make_vec_env(env_id: str, n_envs: int, seed: Optional[int] = None, **env_kwargs: Any) -> VecEnv:
    """``n_envs`` aircraft of the acsim env ``env_id`` as an SB3 ``VecEnv``, in one native batch.

    Returns ``AcsimVecMonitor(AcsimVecEnv(env_id, n_envs, seed, **env_kwargs))`` (a
    ``VecMonitor``), so SB3 logs the episode returns and lengths (``model.ep_info_buffer``,
    ``rollout/ep_rew_mean``); use :class:`AcsimVecEnv` directly for the bare adapter. ``seed`` seeds sub-env ``i`` with
    ``seed + i`` at the first ``reset()`` (and the action space with ``seed``), as SB3's own
    ``make_vec_env`` does. ``env_kwargs`` go to the env constructor untouched (``randomize``,
    ``max_episode_steps``, ``num_threads``, ``render_mode="rgb_array"`` ...).
    """
    return AcsimVecMonitor(AcsimVecEnv(env_id, n_envs, seed, **env_kwargs))


class AcsimVecMonitor(VecMonitor):
    """SB3's ``VecMonitor`` (same ``infos[i]["episode"]`` = ``{"r", "l", "t"}``, float32 sums,
    ``filename`` / ``info_keywords``) with the per-step bookkeeping vectorized: only the
    finished sub-envs are visited, and their (fresh, adapter-owned) info dicts get the
    ``episode`` entry in place instead of being copied."""

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, dones, infos = self.venv.step_wait()
        self.episode_returns += rewards
        self.episode_lengths += 1
        done = np.flatnonzero(dones)
        if len(done):
            infos = list(infos)
            t = round(time.time() - self.t_start, 6)
            for i in done.tolist():
                info = infos[i]
                if not isinstance(info, EnvInfo):
                    info = infos[i] = dict(info)
                episode = {"r": self.episode_returns[i], "l": self.episode_lengths[i], "t": t}
                for key in self.info_keywords:
                    episode[key] = info[key]
                info["episode"] = episode
                self.episode_count += 1
                self.episode_returns[i] = 0
                self.episode_lengths[i] = 0
                if self.results_writer:
                    self.results_writer.write_row(episode)
        return obs, rewards, dones, infos


def _check_env_id(env_id: Any) -> str:
    if not isinstance(env_id, str):
        raise TypeError(f"env_id must be a str (one of {list(acsim.ENV_IDS)}), got {type(env_id).__name__}")
    if env_id not in acsim.ENV_IDS:
        raise gym.error.NameNotFound(
            f"{env_id!r} is not an acsim env id; the adapter needs one of {list(acsim.ENV_IDS)}"
        )
    return env_id


def _check_n_envs(n_envs: Any) -> int:
    if isinstance(n_envs, bool) or not isinstance(n_envs, (int, np.integer)):
        raise TypeError(f"n_envs must be an int, got {type(n_envs).__name__}")
    if n_envs < 1:
        raise ValueError(f"n_envs must be at least 1, got {n_envs}")
    return int(n_envs)


# ---------------------------------------------------------------------------------------------
# Per-env infos read lazily from the vector infos
# ---------------------------------------------------------------------------------------------


def _info_keys(vec_info: dict[str, Any]) -> tuple[str, ...]:
    """The single-env info keys of Gymnasium vector infos (no ``_mask`` or ``final_*`` keys)."""
    return tuple(k for k in vec_info if k[0] != "_" and k != "final_obs" and k != "final_info")


def _row_value(arr: Any, row: int) -> Any:
    v = arr[row]
    # The single env's scalars are Python floats / ints; its vectors are numpy arrays.
    return v.item() if isinstance(v, np.generic) else v


class EnvInfo(dict):  # type: ignore[type-arg]
    """One sub-env's info: a ``dict`` whose env entries are read from the vector infos (row
    ``i`` of the batch's arrays) when first needed. Copies (``copy``, ``dict(info)``,
    ``deepcopy``, pickling) are plain dicts holding every entry."""

    __slots__ = ("_src", "_row", "_keys")

    def _bind(self, src: dict[str, Any], row: int, keys: tuple[str, ...]) -> "EnvInfo":
        self._src: Optional[dict[str, Any]] = src
        self._row = row
        self._keys = keys
        return self

    def _lazy(self, key: Any) -> bool:
        """Whether ``key`` is an env entry not read yet."""
        src = getattr(self, "_src", None)  # None: all read, or a plain EnvInfo(...)
        if src is None or key not in self._keys or dict.__contains__(self, key):
            return False
        mask = src.get("_" + key)
        return mask is None or bool(mask[self._row])

    def _fetch(self, key: str) -> Any:
        v = _row_value(self._src[key], self._row)  # type: ignore[index]
        dict.__setitem__(self, key, v)
        return v

    def _fill(self) -> None:
        """Read every env entry (entries set or deleted explicitly are kept as they are)."""
        if getattr(self, "_src", None) is None:
            return
        for k in self._keys:
            if self._lazy(k):
                self._fetch(k)
        self._src = None

    # Reading.
    def __missing__(self, key: Any) -> Any:
        if self._lazy(key):
            return self._fetch(key)
        raise KeyError(key)

    def get(self, key: Any, default: Any = None) -> Any:
        if dict.__contains__(self, key):
            return dict.__getitem__(self, key)
        return self._fetch(key) if self._lazy(key) else default

    def __contains__(self, key: Any) -> bool:
        return dict.__contains__(self, key) or self._lazy(key)

    # Whole-dict views: everything read first.
    def __iter__(self) -> Iterator[Any]:
        self._fill()
        return dict.__iter__(self)

    def __reversed__(self) -> Iterator[Any]:
        self._fill()
        return dict.__reversed__(self)  # type: ignore[attr-defined,no-any-return]

    def __len__(self) -> int:
        self._fill()
        return dict.__len__(self)

    def keys(self):  # type: ignore[no-untyped-def]
        self._fill()
        return dict.keys(self)

    def values(self):  # type: ignore[no-untyped-def]
        self._fill()
        return dict.values(self)

    def items(self):  # type: ignore[no-untyped-def]
        self._fill()
        return dict.items(self)

    def copy(self) -> dict[str, Any]:  # type: ignore[override]
        self._fill()
        return dict(dict.items(self))

    __copy__ = copy

    def __deepcopy__(self, memo: dict[int, Any]) -> dict[str, Any]:
        return deepcopy(self.copy(), memo)

    def __reduce__(self) -> Any:
        return (dict, (self.copy(),))

    def __eq__(self, other: Any) -> bool:
        self._fill()
        if isinstance(other, EnvInfo):
            other._fill()
        return dict.__eq__(self, other)

    def __ne__(self, other: Any) -> bool:
        return not self == other

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        self._fill()
        return dict.__repr__(self)

    def __or__(self, other: Any) -> Any:
        return self.copy() | other

    def __ror__(self, other: Any) -> Any:
        return other | self.copy()

    # Writing: explicit entries win; removing reads everything first.
    def __delitem__(self, key: Any) -> None:
        self._fill()
        dict.__delitem__(self, key)

    def pop(self, key: Any, *default: Any) -> Any:
        self._fill()
        return dict.pop(self, key, *default)

    def popitem(self) -> Any:
        self._fill()
        return dict.popitem(self)

    def setdefault(self, key: Any, default: Any = None) -> Any:
        if self._lazy(key):
            return self._fetch(key)
        return dict.setdefault(self, key, default)

    def clear(self) -> None:
        self._src = None
        dict.clear(self)


def _same_options(a: Optional[dict[str, Any]], b: Optional[dict[str, Any]]) -> bool:
    """Whether two reset options are the same (options may hold numpy arrays)."""
    a, b = a or {}, b or {}
    if a is b:
        return True
    try:
        return bool(a == b)
    except (ValueError, TypeError):  # arrays inside: compare entry by entry
        if a.keys() != b.keys():
            return False
        try:
            return all(np.array_equal(np.asarray(a[k], dtype=object), np.asarray(b[k], dtype=object))
                       if not isinstance(a[k], dict) else _same_options(a[k], b[k]) for k in a)
        except (ValueError, TypeError):
            return False


def _info(src: dict[str, Any], row: int, keys: tuple[str, ...]) -> EnvInfo:
    return EnvInfo()._bind(src, row, keys)


# ---------------------------------------------------------------------------------------------
# Sub-env views
# ---------------------------------------------------------------------------------------------

# Attributes of the native vector env that describe the whole batch, not one sub-env.
_BATCH_ONLY = frozenset(
    {"num_envs", "observation_space", "action_space", "single_observation_space",
     "single_action_space", "step", "close", "states", "autoreset_mode", "unwrapped"}
)


class SubEnv:
    """Sub-env ``index`` of an :class:`AcsimVecEnv`: a view of one row of the native batch.

    Per-env data: ``np_random`` (the generator its resets draw from; assignable),
    ``state`` (float64, 13, ``acsim.STATE_NAMES``), ``last_info``, ``reset()``,
    ``render()``. Shared data: the single env's spaces, ``spec``, ``trim_action``, ``dt_s``,
    ``action_for`` and the native env's public attributes (``obs_names`` ...).
    """

    def __init__(self, owner: "AcsimVecEnv", index: int) -> None:
        object.__setattr__(self, "_owner", owner)
        object.__setattr__(self, "index", index)

    @property
    def _venv(self) -> F16VectorEnv:
        return self._owner.venv  # type: ignore[no-any-return]

    # Per-env data.
    @property
    def np_random(self) -> np.random.Generator:
        """The sub-env's generator (its resets and autoresets draw from it)."""
        return self._venv._rngs[self.index]

    @np_random.setter
    def np_random(self, value: np.random.Generator) -> None:
        if not isinstance(value, np.random.Generator):
            raise TypeError(f"np_random must be a numpy Generator, got {type(value).__name__}")
        self._venv._rngs[self.index] = value

    @property
    def state(self) -> np.ndarray:
        """The aircraft's 13 states now (a copy; ``acsim.STATE_NAMES``, core units)."""
        return self._venv.states()[self.index].copy()  # type: ignore[no-any-return]

    @property
    def last_info(self) -> Optional[EnvInfo]:
        """The sub-env's info of the last step (its final info if that step ended it) or reset."""
        return self._owner._last_infos[self.index]  # type: ignore[no-any-return]

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None
    ) -> tuple[np.ndarray, EnvInfo]:
        """Reset this sub-env alone (the others keep flying); ``(obs, info)`` as the single env."""
        return self._owner._reset_one(self.index, seed, options)

    def render(self) -> Optional[np.ndarray]:
        """The sub-env's frame (``render_mode="rgb_array"``), else ``None`` with a warning."""
        return self._owner._render_one(self.index)

    # Shared, shaped like the single env.
    @property
    def observation_space(self) -> gym.Space[Any]:
        return self._venv.single_observation_space

    @property
    def action_space(self) -> gym.Space[Any]:
        return self._venv.single_action_space

    @property
    def spec(self) -> Optional[gym.envs.registration.EnvSpec]:
        return gym.spec(self._owner.env_id)

    @property
    def render_mode(self) -> Optional[str]:
        return self._venv.render_mode

    @property
    def metadata(self) -> dict[str, Any]:
        return self._venv.metadata

    @property
    def trim_action(self) -> np.ndarray:
        """The action (float32) that holds the trimmed starting condition."""
        return self._venv.trim_action

    @property
    def dt_s(self) -> float:
        return float(self._venv._batch.dt_s)

    def action_for(self, controls: Any) -> np.ndarray:
        """The action that commands the physical controls (throttle, elevator, aileron, rudder)."""
        return self._venv._batch.action_for(np.asarray(controls, dtype=np.float64))  # type: ignore[no-any-return]

    @property
    def unwrapped(self) -> "SubEnv":
        return self

    def get_wrapper_attr(self, name: str) -> Any:
        return getattr(self, name)

    def __getattr__(self, name: str) -> Any:
        # Only reached for names not found on the view: the batch's shared public attributes.
        if name.startswith("_") or name in _BATCH_ONLY:
            raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")
        try:
            return getattr(self._venv, name)
        except AttributeError:
            raise AttributeError(
                f"acsim sub-env {self.index} ({self._owner.env_id}) has no attribute {name!r}"
            ) from None

    def __repr__(self) -> str:
        return f"<SubEnv {self.index} of {self._owner.num_envs} {self._owner.env_id}>"


# ---------------------------------------------------------------------------------------------
# The VecEnv
# ---------------------------------------------------------------------------------------------


class AcsimVecEnv(VecEnv):
    """SB3 ``VecEnv`` over one native acsim vector env in ``SAME_STEP`` autoreset mode.

    ``venv`` is the native env (``F16VectorEnv``), ``envs`` the per-index :class:`SubEnv`
    views. See the module docstring for the semantics.
    """

    def __init__(self, env_id: str, n_envs: int, seed: Optional[int] = None, **env_kwargs: Any) -> None:
        self.env_id = _check_env_id(env_id)
        n = _check_n_envs(n_envs)
        bad = [k for k in _RESERVED if k in env_kwargs]
        if bad:
            raise TypeError(f"make_vec_env sets {bad} itself; do not pass them")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))):
            raise TypeError(f"seed must be an int or None, got {type(seed).__name__}")
        self.venv: F16VectorEnv = gym.make_vec(  # type: ignore[assignment]
            env_id,
            num_envs=n,
            vectorization_mode="vector_entry_point",
            autoreset_mode=AutoresetMode.SAME_STEP,
            **env_kwargs,
        )
        self.envs: list[SubEnv] = [SubEnv(self, i) for i in range(n)]
        self._last_infos: list[Optional[EnvInfo]] = [None] * n
        self._actions: Optional[np.ndarray] = None
        super().__init__(n, self.venv.single_observation_space, self.venv.single_action_space)
        if seed is not None:
            self.seed(int(seed))
            self.action_space.seed(int(seed))

    # -- stepping ------------------------------------------------------------------------------
    def reset(self) -> np.ndarray:
        n = self.num_envs
        seeds = None if all(s is None for s in self._seeds) else list(self._seeds)
        if len(self._options) != n:
            raise ValueError(f"set_options: a list needs one dict per env ({n}), got {len(self._options)}")
        groups: list[tuple[dict[str, Any], list[int]]] = []
        for i, o in zip(range(n), self._options):
            for opts, rows in groups:
                if _same_options(opts, o):
                    rows.append(i)
                    break
            else:
                groups.append((dict(o) if o else {}, [i]))
        if len(groups) == 1:
            obs, info = self.venv.reset(seed=seeds, options=groups[0][0] or None)
            keys = _info_keys(info)
            self.reset_infos = [_info(info, i, keys) for i in range(n)]  # type: ignore[misc]
        else:
            # Different options per sub-env: one masked reset per distinct options dict.
            obs = np.empty((n, *self.observation_space.shape), dtype=self.observation_space.dtype)
            self.reset_infos = [{} for _ in range(n)]  # type: ignore[misc]
            for opts, rows in groups:
                mask = np.zeros(n, dtype=np.bool_)
                mask[rows] = True
                o, info = self.venv.reset(seed=seeds, options={**opts, "reset_mask": mask})
                obs[mask] = o[mask]
                keys = _info_keys(info)
                for i in rows:
                    self.reset_infos[i] = _info(info, i, keys)
        self._last_infos = list(self.reset_infos)  # type: ignore[arg-type]
        self._reset_seeds()
        self._reset_options()
        return obs  # type: ignore[no-any-return]

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.ascontiguousarray(actions, dtype=np.float32)

    def step_wait(self) -> VecEnvStepReturn:
        if self._actions is None:
            raise RuntimeError("step_wait() without step_async()")
        actions, self._actions = self._actions, None
        obs, reward, terminated, truncated, info = self.venv.step(actions)
        dones = terminated | truncated
        keys = _info_keys(info)
        timeout = (truncated & ~terminated).tolist()
        infos: list[EnvInfo] = []
        append = infos.append
        for i, t in enumerate(timeout):  # the one per-env loop: an object per sub-env
            d = EnvInfo()
            d["TimeLimit.truncated"] = t
            d._src, d._row, d._keys = info, i, keys
            append(d)
        if dones.any():
            final_obs, final_info = info["final_obs"], info["final_info"]
            fkeys = _info_keys(final_info)
            for i in np.flatnonzero(dones).tolist():
                # The step's info for a finished sub-env is its last one; the new episode's
                # reset info goes to reset_infos (as DummyVecEnv does).
                self.reset_infos[i] = infos[i]
                dict.__delitem__(infos[i], "TimeLimit.truncated")
                last = _info(final_info, i, fkeys)
                dict.__setitem__(last, "TimeLimit.truncated", timeout[i])
                dict.__setitem__(last, "terminal_observation", final_obs[i])
                infos[i] = last
        self._last_infos = infos  # type: ignore[assignment]
        return obs, reward.astype(np.float32), dones, infos  # type: ignore[return-value]

    def close(self) -> None:
        self.venv.close()

    # -- rendering -----------------------------------------------------------------------------
    def get_images(self) -> Sequence[Optional[np.ndarray]]:
        if self.render_mode != "rgb_array":
            warnings.warn(
                f"The render mode is {self.render_mode}, but get_images() needs render_mode='rgb_array'"
            )
            return [None] * self.num_envs
        return list(self.venv.render() or ())

    def _render_one(self, i: int) -> Optional[np.ndarray]:
        if self.render_mode != "rgb_array":
            gym.logger.warn("render() called without render_mode='rgb_array'")
            return None
        frames = self.venv.render()
        return None if frames is None else frames[i]

    def _reset_one(
        self, i: int, seed: Optional[int], options: Optional[dict[str, Any]]
    ) -> tuple[np.ndarray, EnvInfo]:
        n = self.num_envs
        mask = np.zeros(n, dtype=np.bool_)
        mask[i] = True
        seeds: Optional[list[Optional[int]]] = None
        if seed is not None:
            seeds = [None] * n
            seeds[i] = seed
        obs, info = self.venv.reset(seed=seeds, options={**(options or {}), "reset_mask": mask})
        one = _info(info, i, _info_keys(info))
        self.reset_infos[i] = one
        self._last_infos[i] = one
        return obs[i], one

    # -- per-env access ------------------------------------------------------------------------
    def _get_indices(self, indices: VecEnvIndices) -> list[int]:
        n = self.num_envs
        if indices is None:
            return list(range(n))
        if isinstance(indices, (int, np.integer)) and not isinstance(indices, (bool, np.bool_)):
            items: Iterable[Any] = [indices]
        elif isinstance(indices, Iterable) and not isinstance(indices, (str, bytes, dict)):
            items = indices
        else:
            raise TypeError(f"indices must be None, an int or an iterable of ints, got {indices!r}")
        out = []
        for i in items:
            if isinstance(i, (bool, np.bool_)) or not isinstance(i, (int, np.integer)):
                raise TypeError(f"indices must be ints, got {i!r} ({type(i).__name__})")
            if not -n <= i < n:
                raise IndexError(f"env index {int(i)} out of range for {n} envs")
            out.append(int(i) % n)
        return out

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        return [getattr(self.envs[i], attr_name) for i in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        for i in self._get_indices(indices):
            setattr(self.envs[i], attr_name, value)

    def env_method(
        self, method_name: str, *method_args: Any, indices: VecEnvIndices = None, **method_kwargs: Any
    ) -> list[Any]:
        return [
            getattr(self.envs[i], method_name)(*method_args, **method_kwargs)
            for i in self._get_indices(indices)
        ]

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]

    def seed(self, seed: Optional[int] = None) -> Sequence[Union[None, int]]:
        """Seeds for the next ``reset()``: sub-env ``i`` gets ``seed + i`` (SB3's rule)."""
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))):
            raise TypeError(f"seed must be an int or None, got {type(seed).__name__}")
        return super().seed(None if seed is None else int(seed))

    def set_options(self, options: Optional[Union[list[dict[str, Any]], dict[str, Any]]] = None) -> None:
        """Reset options for the next ``reset()``: one dict for all sub-envs or a list of one
        dict (or ``None``) per sub-env (the env's ``reset(options=...)``: ``state``,
        ``target``, ``wind_ned_fps``, ``turbulence`` ...)."""
        if options is not None and not isinstance(options, dict):
            if isinstance(options, (str, bytes)) or not isinstance(options, Iterable):
                raise TypeError(f"options must be a dict, a list of dicts or None, got {type(options).__name__}")
            options = [{} if o is None else o for o in options]
            if len(options) != self.num_envs:
                raise ValueError(f"options: a list needs one dict per env ({self.num_envs}), got {len(options)}")
            for o in options:
                if not isinstance(o, dict):
                    raise TypeError(f"options: each entry must be a dict or None, got {type(o).__name__}")
        super().set_options(options)
