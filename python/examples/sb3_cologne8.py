"""Trains Stable-Baselines3's PPO on resco/cologne8 in `phases` mode for a few
minutes on greenwave's engine, then evaluates it beside the fixed programs
and max-pressure on held-out seeds.

    pip install ./python stable-baselines3        # stable-baselines3 brings torch
    greenwave scenario fetch resco                # or: cargo run --release -- scenario fetch resco
    python python/examples/sb3_cologne8.py --minutes 5 [--eval-backend sumo]

The environment is `greenwave.env.GreenwaveEnv`: all eight junctions as one
agent (a MultiDiscrete action, one green or "keep" per junction), every
junction's lane-area detector observation concatenated, the reward the sum
over junctions of how many fewer vehicles halt than in the paired baseline.
Training runs in `--envs` processes (SB3's SubprocVecEnv; the engine
releases the interpreter lock while it steps, so DummyVecEnv in threads
works too).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from greenwave.env import GreenwaveEnv, GreenwaveParallelEnv

SCENARIO = "resco/cologne8"
# Held out: training draws its seeds from SB3's own seeding, far below these.
EVAL_SEEDS = (900001, 900002, 900003)


def make_env(seed: int):
    def thunk():
        from stable_baselines3.common.monitor import Monitor

        env = Monitor(GreenwaveEnv(SCENARIO, mode="phases"))
        env.reset(seed=seed)
        return env

    return thunk


def evaluate_policy(model, norm, backend: str, seed: int) -> dict:
    """One episode of the trained policy, deterministic actions."""
    env = GreenwaveEnv(SCENARIO, backend=backend, mode="phases")
    obs, _ = env.reset(seed=seed)
    while True:
        action, _ = model.predict(norm.normalize_obs(obs[None, :]), deterministic=True)
        obs, _, _, truncated, info = env.step(action[0])
        if truncated:
            env.close()
            return info


def evaluate_max_pressure(backend: str, seed: int) -> dict:
    """max-pressure written over the green rows observation: each junction
    shows the allowed green whose streams have the largest pressure."""
    env = GreenwaveParallelEnv(SCENARIO, backend=backend, mode="phases", observation="greens")
    names = env.description["feature_names"]
    col = {key: next(i for i, n in enumerate(names) if n.startswith(key)) for key in ("valid", "allowed", "pressure")}
    width = env.description["green_features"]
    obs, _ = env.reset(seed=seed)
    infos = {}
    while env.agents:
        actions = {}
        for agent, o in obs.items():
            rows = o.reshape(-1, width)
            usable = (rows[:, col["valid"]] > 0) & (rows[:, col["allowed"]] > 0)
            actions[agent] = int(np.argmax(np.where(usable, rows[:, col["pressure"]], -np.inf)))
        obs, _, _, _, infos = env.step(actions)
    env.close()
    return next(iter(infos.values()))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--minutes", type=float, default=5.0, help="training time budget (default 5)")
    ap.add_argument("--envs", type=int, default=2, help="training environments, one process each (default 2)")
    ap.add_argument("--eval-backend", choices=["micro", "sumo"], default="micro")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()

    try:
        from stable_baselines3 import PPO
        from stable_baselines3.common.callbacks import BaseCallback
        from stable_baselines3.common.vec_env import SubprocVecEnv, VecNormalize
    except ImportError as e:
        raise SystemExit(f"error: this example needs stable-baselines3 ({e}); pip install stable-baselines3")

    class Budget(BaseCallback):
        """Stops training when the time budget is spent; prints progress."""

        def __init__(self, seconds: float):
            super().__init__()
            self.seconds, self.start, self.last = seconds, time.monotonic(), 0.0

        def _on_step(self) -> bool:
            elapsed = time.monotonic() - self.start
            if elapsed - self.last >= 30:
                self.last = elapsed
                eps = [e["r"] for e in self.model.ep_info_buffer]
                mean = f"{np.mean(eps):.0f}" if eps else "-"
                print(f"  {elapsed:5.0f} s  {self.num_timesteps:7d} steps  mean episode reward {mean}", flush=True)
            return elapsed < self.seconds

    venv = SubprocVecEnv([make_env(args.seed * 1000 + i) for i in range(args.envs)])
    norm = VecNormalize(venv, norm_obs=True, norm_reward=True)
    model = PPO("MlpPolicy", norm, n_steps=360, batch_size=360, learning_rate=3e-4,
                gamma=0.9, ent_coef=0.01, seed=args.seed, verbose=0)
    print(f"training PPO on {SCENARIO} (phases, micro) for {args.minutes:g} min with {args.envs} environments")
    t0 = time.monotonic()
    model.learn(total_timesteps=10**9, callback=Budget(args.minutes * 60))
    print(f"trained {model.num_timesteps} steps in {time.monotonic() - t0:.0f} s")
    norm.training = False
    venv.close()

    print(f"\nevaluation on {args.eval_backend}, seeds {', '.join(map(str, EVAL_SEEDS))}: mean delay per vehicle")
    rows = {"fixed": [], "max-pressure": [], "ppo": []}
    for seed in EVAL_SEEDS:
        ppo = evaluate_policy(model, norm, args.eval_backend, seed)
        mp = evaluate_max_pressure(args.eval_backend, seed)
        rows["fixed"].append(ppo["outcome"]["baseline"]["mean_delay_s"])
        rows["max-pressure"].append(mp["delay_s"])
        rows["ppo"].append(ppo["delay_s"])
    fixed = np.mean(rows["fixed"])
    print(f"{'controller':<14}{'delay s':>9}{'ratio to fixed':>16}")
    for name, values in rows.items():
        print(f"{name:<14}{np.mean(values):9.1f}{np.mean(values) / fixed:16.2f}")


if __name__ == "__main__":
    main()
