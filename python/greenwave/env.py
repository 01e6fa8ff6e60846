"""gymnasium and PettingZoo environments on greenwave's paired episodes.

Every episode runs two simulations of the same scenario and seed: the
*agent*, whose traffic lights follow the actions, and the *baseline* on the
scenario's own program. Rewards are gains over the baseline, as in
greenwave's distributed pipeline (the same code computes them), so an
action that keeps the own timings earns exactly 0.

Two control modes:

``phases`` (acyclic phase selection, as RESCO and sumo-rl do)
    Every decision interval (10 s by default) each junction picks its next
    green among its program's greens; a change plays the program's own
    yellow/red first; min/max-green guards have the last word. A junction's
    action is a green index, or ``greens`` (one past the last) to *keep*:
    the own program until a green is first picked, the green shown after.
    Its reward is how many fewer vehicles halt on its incoming lane-area
    detectors than in the baseline. Observation ``"lanes"``: per lane of
    its greens (in-lanes, then out-lanes) halting vehicles, vehicles,
    occupancy, mean speed over the limit; the green shown one-hot; seconds
    shown over max green. Observation ``"greens"``: the green rows greenwave's
    DQN reads (``max_greens`` × 12 values, flattened).

``splits`` (the paper's)
    Every episode step (120 s by default) each junction's controlled phases
    are re-split by positive factors (the cycle stays; every phase keeps
    20 % of its own duration); ``identity_action()`` keeps the own timings.
    The observation is the speed score of every induction loop; the reward
    the mean over loops of the per-loop reward, whose vector is in
    ``info["rewards"]``.

At the episode's end (the scenario's end time, reported as truncation)
``info`` carries the measures of both simulations: ``delay_s``,
``travel_time_s``, ``arrived``, ``delay_change_pct`` and ``outcome`` (all of
them, for agent and baseline).
"""

from __future__ import annotations

from typing import Any, Optional

import gymnasium
import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from greenwave._engine import Engine, GreenwaveError

__all__ = ["GreenwaveEnv", "GreenwaveParallelEnv", "GreenwaveError", "make_engine"]

# Registered below for gymnasium.make.
ENV_ID = "greenwave/Junctions-v0"


def make_engine(
    scenario: str,
    backend: str = "micro",
    mode: str = "phases",
    observation: str = "lanes",
    decision_interval: Optional[float] = None,
    min_green: Optional[float] = None,
    max_green: Optional[float] = None,
    max_red: Optional[float] = None,
) -> Engine:
    """The engine under both environments (``greenwave._engine.Engine``)."""
    if not isinstance(scenario, str):
        raise TypeError(f"scenario must be a name or a folder (str), not {type(scenario).__name__}")
    return Engine(
        scenario,
        backend=backend,
        mode=mode,
        observation=observation,
        decision_interval=decision_interval,
        min_green=min_green,
        max_green=max_green,
        max_red=max_red,
    )


class _Paired:
    """What both environments share: the engine, its description, and the
    conversion of its observations, actions and end-of-episode measures."""

    @classmethod
    def open(
        cls, scenario, backend, mode, observation, decision_interval, min_green, max_green, render_mode, max_red=None
    ):
        """What both environments' constructors do with their arguments."""
        if render_mode is not None:
            raise ValueError(f"render_mode {render_mode!r}: greenwave's environments do not render")
        # The engine checks the mode, the observation and their pairing.
        engine = make_engine(
            scenario, backend, mode, observation, decision_interval, min_green, max_green, max_red
        )
        return cls(engine)

    def __init__(self, engine: Engine):
        self.engine = engine
        self.info = engine.describe()
        self.mode = self.info["mode"]
        self.junctions = self.info["junctions"]
        self.ids = [j["id"] for j in self.junctions]
        # Where each junction's observation lies in the engine's buffer.
        if self.mode == "splits":
            self.picks = [np.asarray(self.junction_detectors(k), dtype=np.intp) for k in range(len(self.junctions))]
        else:
            ends = np.cumsum([j["obs_size"] for j in self.junctions])
            self.spans = [slice(int(e - j["obs_size"]), int(e)) for e, j in zip(ends, self.junctions)]
        if self.mode == "splits":
            sizes = [j["actions"] for j in self.junctions]
            self.action_slices = []
            k = 0
            for n in sizes:
                self.action_slices.append(slice(k, k + n))
                k += n
            self.identity = np.asarray(self.info["identity_factors"], dtype=np.float32)

    # -- observations ------------------------------------------------------

    def junction_obs_space(self, k: int) -> spaces.Box:
        n = len(self.picks[k]) if self.mode == "splits" else self.junctions[k]["obs_size"]
        if self.mode == "splits":
            return spaces.Box(0.0, 1.0, shape=(n,), dtype=np.float32)
        # Green rows hold pressures, which may be negative.
        low = -np.inf if self.info["observation"] == "greens" else 0.0
        return spaces.Box(low, np.inf, shape=(n,), dtype=np.float32)

    def junction_detectors(self, k: int) -> list:
        dets = self.junctions[k]["detectors"]
        return dets if dets else list(range(len(self.info["detectors"])))

    @staticmethod
    def flat(out: dict) -> np.ndarray:
        """The engine's observation buffer as one float32 array (a copy the
        caller owns)."""
        return np.frombuffer(out["obs"], dtype=np.float32).copy()

    def junction_obs(self, flat: np.ndarray, k: int) -> np.ndarray:
        if self.mode == "splits":
            return flat[self.picks[k]]
        return flat[self.spans[k]]

    # -- actions -------------------------------------------------------------

    def phase_choice(self, k: int, a: Any) -> Optional[int]:
        """A junction's discrete action as the engine takes it."""
        greens = self.junctions[k]["greens"]
        arr = np.asarray(a)
        if arr.shape not in ((), (1,)):
            raise ValueError(
                f"junction '{self.ids[k]}': action has shape {arr.shape}, expected one integer"
            )
        v = arr.reshape(())[()]
        if isinstance(v, (float, np.floating)):
            if not np.isfinite(v) or v != int(v):
                raise ValueError(
                    f"junction '{self.ids[k]}': action {v!r} is not an integer green index"
                )
        elif not isinstance(v, (int, np.integer)):
            raise ValueError(f"junction '{self.ids[k]}': action {v!r} is not an integer green index")
        g = int(v)
        if not 0 <= g <= greens:
            raise ValueError(
                f"junction '{self.ids[k]}': action {g}, expected 0 to {greens - 1} "
                f"(a green) or {greens} (keep)"
            )
        return None if g == greens else g

    def factors(self, a: Any, n: int, what: str) -> np.ndarray:
        arr = np.asarray(a, dtype=np.float64)
        if arr.shape != (n,):
            raise ValueError(f"{what}: action has shape {arr.shape}, expected ({n},) factors")
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{what}: action {arr.tolist()} has a NaN or infinite factor")
        if np.any(arr < 0):
            raise ValueError(f"{what}: action {arr.tolist()} has a negative factor, expected ≥ 0")
        return arr

    # -- episode end ----------------------------------------------------------

    @staticmethod
    def measures(outcome: dict) -> dict:
        agent = outcome["agent"]
        return {
            "delay_s": agent["mean_delay_s"],
            "travel_time_s": agent["mean_travel_time_s"],
            "arrived": agent["vehicles_arrived"],
            "delay_change_pct": outcome["delay_change_pct"],
            "outcome": outcome,
        }


def _engine_seed(rng: np.random.Generator) -> int:
    return int(rng.integers(0, 2**31 - 1))


class GreenwaveEnv(gymnasium.Env):
    """All controlled junctions as one agent.

    ``phases``: ``MultiDiscrete`` over each junction's greens plus keep;
    the observation is every junction's, concatenated; the reward their sum.
    ``splits``: a ``Box`` of factors, one per controlled phase; the
    observation every loop's speed score; the reward the mean per loop.
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        scenario: str = "resco/cologne8",
        backend: str = "micro",
        mode: str = "phases",
        observation: str = "lanes",
        decision_interval: Optional[float] = None,
        min_green: Optional[float] = None,
        max_green: Optional[float] = None,
        render_mode: Optional[str] = None,
        max_red: Optional[float] = None,
    ):
        self._p = _Paired.open(
            scenario, backend, mode, observation, decision_interval, min_green, max_green, render_mode, max_red
        )
        p = self._p
        n = len(p.junctions)
        if p.mode == "splits":
            self.observation_space = spaces.Box(
                0.0, 1.0, shape=(len(p.info["detectors"]),), dtype=np.float32
            )
            self.action_space = spaces.Box(
                0.0, 1.0, shape=(len(p.identity),), dtype=np.float32
            )
        else:
            parts = [p.junction_obs_space(k) for k in range(n)]
            low = np.concatenate([s.low for s in parts])
            high = np.concatenate([s.high for s in parts])
            self.observation_space = spaces.Box(low, high, dtype=np.float32)
            self.action_space = spaces.MultiDiscrete([j["greens"] + 1 for j in p.junctions])
        self._obs: Optional[dict] = None
        self._done = False

    @property
    def description(self) -> dict:
        """The scenario, mode and junctions (``Engine.describe()``)."""
        return self._p.info

    def identity_action(self) -> np.ndarray:
        """The action that keeps the scenario's own timings (reward 0)."""
        if self._p.mode == "splits":
            return self._p.identity.copy()
        return np.asarray([j["greens"] for j in self._p.junctions], dtype=np.int64)


    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        engine_seed = seed if seed is not None else _engine_seed(self.np_random)
        if engine_seed < 0:
            raise ValueError(f"seed {engine_seed}: expected a non-negative integer")
        out = self._p.engine.reset(int(engine_seed))
        self._obs, self._done = out, False
        return self._p.flat(out), {"time": out["time"], "seed": int(engine_seed)}

    def step(self, action):
        if self._obs is None:
            raise GreenwaveError("step() before reset(): call reset() first")
        if self._done:
            raise GreenwaveError("step() after the episode's end: call reset() to start another")
        p = self._p
        if p.mode == "splits":
            out = p.engine.step(splits=p.factors(action, len(p.identity), "splits").tolist())
            reward = float(np.mean(out["rewards"])) if out["rewards"] else 0.0
        else:
            arr = np.asarray(action)
            n = len(p.junctions)
            if arr.shape != (n,):
                raise ValueError(
                    f"action has shape {arr.shape}, expected ({n},): one per junction ({', '.join(p.ids)})"
                )
            out = p.engine.step(phases=[p.phase_choice(k, arr[k]) for k in range(n)])
            reward = float(np.sum(out["rewards"]))
        self._obs, self._done = out, out["done"]
        info = {"rewards": out["rewards"], "time": out["time"]}
        if p.mode == "phases":
            info["applied"] = out["applied"]
        if out["done"]:
            info.update(p.measures(out["outcome"]))
        return self._p.flat(out), reward, False, bool(out["done"]), info

    def close(self):
        self._p.engine.close()


class GreenwaveParallelEnv(ParallelEnv):
    """One agent per controlled junction (PettingZoo's parallel API).

    ``phases``: each junction's action is ``Discrete(greens + 1)`` (the last
    is keep), its observation its own, its reward its own. ``splits``: each
    junction's action is a ``Box`` of factors for its controlled phases, its
    observation the speed scores of the loops on its lanes, its reward their
    mean (its loops' reward vector in ``infos[agent]["rewards"]``).
    """

    metadata = {"render_modes": [], "name": "greenwave_v0", "is_parallelizable": True}

    def __init__(
        self,
        scenario: str = "resco/cologne8",
        backend: str = "micro",
        mode: str = "phases",
        observation: str = "lanes",
        decision_interval: Optional[float] = None,
        min_green: Optional[float] = None,
        max_green: Optional[float] = None,
        render_mode: Optional[str] = None,
        max_red: Optional[float] = None,
    ):
        self._p = _Paired.open(
            scenario, backend, mode, observation, decision_interval, min_green, max_green, render_mode, max_red
        )
        p = self._p
        # In splits a junction without a controlled phase has nothing to decide.
        self._index = {
            j["id"]: k
            for k, j in enumerate(p.junctions)
            if p.mode == "phases" or j["actions"] > 0
        }
        self.possible_agents = list(self._index)
        self.agents: list = []
        self._obs_spaces = {a: p.junction_obs_space(k) for a, k in self._index.items()}
        if p.mode == "splits":
            self._act_spaces = {
                a: spaces.Box(0.0, 1.0, shape=(p.junctions[k]["actions"],), dtype=np.float32)
                for a, k in self._index.items()
            }
        else:
            self._act_spaces = {
                a: spaces.Discrete(p.junctions[k]["greens"] + 1) for a, k in self._index.items()
            }
        self._rng = np.random.default_rng()
        self._obs: Optional[dict] = None
        self.render_mode = None

    @property
    def description(self) -> dict:
        return self._p.info

    def observation_space(self, agent):
        return self._obs_spaces[agent]

    def action_space(self, agent):
        return self._act_spaces[agent]

    def identity_actions(self) -> dict:
        """Per agent, the action that keeps the own timings (reward 0)."""
        p = self._p
        if p.mode == "splits":
            return {a: p.identity[p.action_slices[k]].copy() for a, k in self._index.items()}
        return {a: p.junctions[k]["greens"] for a, k in self._index.items()}

    def _observations(self, out: dict) -> dict:
        flat = self._p.flat(out)
        return {a: self._p.junction_obs(flat, k) for a, k in self._index.items()}

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            engine_seed = int(seed)
        else:
            engine_seed = _engine_seed(self._rng)
        if engine_seed < 0:
            raise ValueError(f"seed {engine_seed}: expected a non-negative integer")
        out = self._p.engine.reset(engine_seed)
        self._obs = out
        self.agents = list(self.possible_agents)
        infos = {a: {"time": out["time"], "seed": engine_seed} for a in self.agents}
        return self._observations(out), infos

    def step(self, actions: dict):
        p = self._p
        if self._obs is None:
            raise GreenwaveError("step() before reset(): call reset() first")
        if not self.agents:
            raise GreenwaveError("step() after the episode's end: call reset() to start another")
        if not isinstance(actions, dict):
            raise ValueError(f"actions must be a dict from agent to action, not {type(actions).__name__}")
        unknown = sorted(set(actions) - set(self._index))
        if unknown:
            raise ValueError(f"actions for unknown agents {unknown}; agents are {self.possible_agents}")
        if p.mode == "splits":
            flat = p.identity.astype(np.float64)
            for a, k in self._index.items():
                if a in actions:
                    n = p.junctions[k]["actions"]
                    flat[p.action_slices[k]] = p.factors(actions[a], n, f"junction '{a}'")
            out = p.engine.step(splits=flat.tolist())
            loop_rewards = out["rewards"]
            per_agent = {}
            for a, k in self._index.items():
                dets = p.junction_detectors(k)
                vals = [loop_rewards[d] for d in dets]
                per_agent[a] = (float(np.mean(vals)) if vals else 0.0, vals)
        else:
            # A junction without an action keeps.
            wanted = [
                p.phase_choice(k, actions[a]) if a in actions else None
                for a, k in self._index.items()
            ]
            out = p.engine.step(phases=wanted)
            per_agent = {
                a: (float(out["rewards"][k]), None) for a, k in self._index.items()
            }
        self._obs = out
        done = bool(out["done"])
        obs = self._observations(out)
        rewards = {a: r for a, (r, _) in per_agent.items()}
        infos: dict = {}
        for a, (_, vals) in per_agent.items():
            infos[a] = {"time": out["time"]}
            if vals is not None:
                infos[a]["rewards"] = vals
            if p.mode == "phases":
                infos[a]["applied"] = out["applied"][self._index[a]]
            if done:
                infos[a].update(p.measures(out["outcome"]))
        terminations = {a: False for a in self.agents}
        truncations = {a: done for a in self.agents}
        if done:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def state(self) -> np.ndarray:
        """The whole observation: every junction's, concatenated (`phases`),
        or every loop's speed score (`splits`)."""
        if self._obs is None:
            raise GreenwaveError("state() before reset(): call reset() first")
        return self._p.flat(self._obs)

    def render(self):
        return None

    def close(self):
        self._p.engine.close()


# gymnasium.make("greenwave/Junctions-v0", scenario="resco/cologne8", mode="phases", ...)
gymnasium.register(id=ENV_ID, entry_point="greenwave.env:GreenwaveEnv")
