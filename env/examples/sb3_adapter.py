"""A thin stable-baselines3 ``VecEnv`` over acsim's native Gymnasium vector env, and an
optional PPO example (``pip install stable-baselines3``; torch on CPU is enough).

SB3's ``VecEnv`` resets sub-envs in the same step (the last observation goes to
``infos[i]["terminal_observation"]``), which is Gymnasium's ``SAME_STEP`` autoreset: the
adapter uses the native env in that mode and only reshapes its outputs.

    python env/examples/sb3_adapter.py --timesteps 20000
"""

from __future__ import annotations

import argparse
from typing import Any, Optional

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

import acsim  # noqa: F401  (registers the envs)


class AcsimVecEnv(VecEnv):
    """SB3 view of ``gymnasium.make_vec(env_id, num_envs, autoreset_mode="same_step")``."""

    def __init__(self, env_id: str, num_envs: int, seed: Optional[int] = None, **kwargs: Any) -> None:
        self.venv = gym.make_vec(env_id, num_envs=num_envs, autoreset_mode="same_step", **kwargs)
        super().__init__(num_envs, self.venv.single_observation_space, self.venv.single_action_space)
        self._seed = seed
        self._actions: Optional[np.ndarray] = None

    def reset(self) -> np.ndarray:
        obs, _ = self.venv.reset(seed=self._seed)
        self._seed = None
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float32)

    def step_wait(self) -> Any:
        assert self._actions is not None, "step_async first"
        obs, reward, term, trunc, info = self.venv.step(self._actions)
        done = term | trunc
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(done):
            infos[i]["terminal_observation"] = info["final_obs"][i]
            infos[i]["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
        return obs, reward.astype(np.float32), done, infos

    def close(self) -> None:
        self.venv.close()

    def seed(self, seed: Optional[int] = None) -> list[Optional[int]]:
        self._seed = seed
        return [None if seed is None else seed + i for i in range(self.num_envs)]

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(self.venv, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        setattr(self.venv, attr_name, value)

    def env_method(self, method_name: str, *args: Any, indices: Any = None, **kwargs: Any) -> list[Any]:
        return [getattr(self.venv, method_name)(*args, **kwargs)] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class: Any, indices: Any = None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices: Any) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)


def main() -> None:
    from stable_baselines3 import PPO

    p = argparse.ArgumentParser()
    p.add_argument("--timesteps", type=int, default=20_000)
    p.add_argument("--num-envs", type=int, default=16)
    a = p.parse_args()
    env = AcsimVecEnv("acsim/F16AltitudeHold-v0", a.num_envs, seed=0)
    model = PPO("MlpPolicy", env, n_steps=128, batch_size=256, verbose=1, device="cpu", seed=0)
    model.learn(total_timesteps=a.timesteps)


if __name__ == "__main__":
    main()
