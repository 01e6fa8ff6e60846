"""greenwave.env: the API checkers, identity against `greenwave simulate`,
determinism under a seed, both backends, vectorised use, and bad input."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test

from conftest import REPO, skip_or_fail

env_mod = pytest.importorskip("greenwave.env", reason="greenwave._engine is not built (maturin develop)")
GreenwaveEnv = env_mod.GreenwaveEnv
GreenwaveParallelEnv = env_mod.GreenwaveParallelEnv
GreenwaveError = env_mod.GreenwaveError

MODES = ["phases", "splits"]


def sumo_available() -> bool:
    for candidate in (os.environ.get("SUMO_BINARY"), str(REPO / ".venv" / "bin" / "sumo")):
        if candidate and Path(candidate).is_file():
            return True
    return shutil.which("sumo") is not None


@pytest.fixture
def sumo():
    if not sumo_available():
        skip_or_fail("SUMO is not installed: run scripts/setup-sumo")


def simulate(greenwave_bin, *args: str) -> dict:
    out = subprocess.run(
        [str(greenwave_bin), "simulate", "--json", *args],
        check=True, capture_output=True, text=True, timeout=600,
    )
    return json.loads(out.stdout)


def run_episode(env, policy):
    """Steps `env` to its end with `policy(obs)`; every step's (obs, reward)
    and the last info."""
    obs, _ = env.reset(seed=env._seed)
    trace = []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        trace.append((obs.copy(), reward, tuple(info["rewards"])))
        assert not terminated
        if truncated:
            return trace, info


# -- the API checkers --------------------------------------------------------


@pytest.mark.parametrize("mode", MODES)
def test_gymnasium_env_checker(mode):
    env = GreenwaveEnv("network-a", mode=mode)
    check_env(env, skip_render_check=True)
    env.close()


# splits observes the induction loops only: its observation is always "lanes".
@pytest.mark.parametrize("mode,observation", [("phases", "lanes"), ("phases", "greens"), ("splits", "lanes")])
def test_pettingzoo_parallel_api(mode, observation):
    env = GreenwaveParallelEnv("network-b", mode=mode, observation=observation)
    assert len(env.possible_agents) >= 2
    parallel_api_test(env, num_cycles=40)
    env.close()


def test_gymnasium_make_finds_the_environment():
    env = gymnasium.make(env_mod.ENV_ID, scenario="network-a", mode="splits")
    obs, _ = env.reset(seed=1)
    assert obs.shape == env.observation_space.shape
    _, reward, _, _, _ = env.step(env.unwrapped.identity_action())
    assert reward == 0.0
    env.close()


def test_spaces_follow_the_scenario():
    env = GreenwaveEnv("resco/cologne8", mode="phases")
    junctions = env.description["junctions"]
    assert len(junctions) == 8
    assert list(env.action_space.nvec) == [j["greens"] + 1 for j in junctions]
    assert env.observation_space.shape == (sum(j["observation"] for j in junctions),)
    splits = GreenwaveEnv("resco/cologne8", mode="splits")
    assert splits.action_space.shape == (len(splits.identity_action()),)
    assert splits.observation_space.shape == (len(splits.description["detectors"]),)
    greens = GreenwaveParallelEnv("resco/cologne8", observation="greens")
    width = greens.description["max_greens"] * greens.description["green_features"]
    assert all(greens.observation_space(a).shape == (width,) for a in greens.possible_agents)


def test_the_observation_buffer_is_what_the_junctions_show():
    from greenwave._engine import Engine

    for observation, key in (("lanes", "observations"), ("greens", "features")):
        engine = Engine("resco/cologne8", mode="phases", observation=observation)
        n = len(engine.describe()["junctions"])
        engine.reset(2)
        for _ in range(20):
            out = engine.step(phases=[None] * n)
        view = engine.view()
        flat = np.frombuffer(out["obs"], dtype=np.float32)
        np.testing.assert_array_equal(flat, np.concatenate([np.float32(v) for v in view[key]]))
        assert out["time"] == view["time"] > 25200
    splits = Engine("network-b", mode="splits")
    splits.reset(2)
    out = splits.step(splits=None)
    np.testing.assert_array_equal(
        np.frombuffer(out["obs"], dtype=np.float32), np.float32(splits.view()["state"])
    )


# -- identity: the own timings earn 0 and measure what simulate measures -------


def keep(env):
    identity = env.identity_action()
    return lambda _obs: identity


@pytest.mark.parametrize("mode", MODES)
def test_the_own_timings_earn_zero_and_match_simulate(greenwave_bin, mode):
    env = GreenwaveEnv("network-a", mode=mode)
    env._seed = 5
    trace, info = run_episode(env, keep(env))
    assert len(trace) == (370 if mode == "phases" else 30)
    assert all(r == 0.0 and all(x == 0.0 for x in rs) for _, r, rs in trace)
    outcome = info["outcome"]
    assert outcome["agent"] == outcome["baseline"]
    assert info["delay_change_pct"] == 0.0
    ref = simulate(greenwave_bin, "--scenario", "network-a", "--controller", "fixed", "--seed", "5")
    agent = outcome["agent"]
    for key in ("vehicles_inserted", "vehicles_arrived", "vehicles_unfinished",
                "mean_travel_time_s", "mean_delay_s", "vehicle_steps"):
        assert agent[key] == ref[key], key
    assert info["arrived"] == ref["vehicles_arrived"] > 1000
    assert info["delay_s"] == ref["mean_delay_s"]


def test_max_pressure_in_python_matches_the_cli(greenwave_bin):
    """A controller written in Python over the environment gives what
    greenwave's own max-pressure gives with the same seed: one engine."""
    env = GreenwaveParallelEnv("resco/cologne1", mode="phases", observation="greens")
    names = env.description["feature_names"]
    valid = next(i for i, n in enumerate(names) if n.startswith("valid"))
    pressure = next(i for i, n in enumerate(names) if n.startswith("pressure"))
    allowed = next(i for i, n in enumerate(names) if n.startswith("allowed"))
    width = env.description["green_features"]
    obs, _ = env.reset(seed=3)
    info = {}
    while env.agents:
        actions = {}
        for agent, o in obs.items():
            rows = o.reshape(-1, width)
            score = np.where((rows[:, valid] > 0) & (rows[:, allowed] > 0), rows[:, pressure], -np.inf)
            actions[agent] = int(np.argmax(score))
        obs, _, _, _, info = env.step(actions)
    ref = simulate(greenwave_bin, "--scenario", "resco/cologne1", "--mode", "phases",
                   "--controller", "max-pressure", "--seed", "3")
    outcome = next(iter(info.values()))["outcome"]
    got, ref = outcome["agent"], ref["agent"]
    assert ref["mean_delay_s"] > 0
    assert abs(got["mean_delay_s"] - ref["mean_delay_s"]) < 1e-9 * ref["mean_delay_s"], (got, ref)
    assert got["vehicles_arrived"] == ref["vehicles_arrived"]


# -- determinism ----------------------------------------------------------------


@pytest.mark.parametrize("mode", MODES)
def test_a_seed_gives_the_same_episode(mode):
    def trace(seed, action_seed):
        env = GreenwaveEnv("network-b", mode=mode)
        env.action_space.seed(action_seed)
        env._seed = seed
        return run_episode(env, lambda _obs: env.action_space.sample())

    a, ia = trace(11, 1)
    b, ib = trace(11, 1)
    assert len(a) == len(b)
    for (oa, ra, rsa), (ob, rb, rsb) in zip(a, b):
        np.testing.assert_array_equal(oa, ob)
        assert ra == rb and rsa == rsb
    assert ia["outcome"] == ib["outcome"]
    c, ic = trace(12, 1)
    assert ic["outcome"]["baseline"] != ia["outcome"]["baseline"], "another seed, other traffic"
    assert any(r != 0.0 for _, r, _ in a), "random actions change the agent"


def test_unseeded_resets_follow_the_first_seed():
    env = GreenwaveEnv("network-a")
    _, first = env.reset(seed=4)
    seeds = [env.reset()[1]["seed"] for _ in range(3)]
    env.reset(seed=4)
    assert [env.reset()[1]["seed"] for _ in range(3)] == seeds
    assert first["seed"] == 4


# -- the SUMO backend ----------------------------------------------------------------


@pytest.mark.parametrize("mode", MODES)
def test_sumo_backend_identity_and_measures(greenwave_bin, sumo, mode):
    env = GreenwaveEnv("network-a", backend="sumo", mode=mode)
    env._seed = 2
    trace, info = run_episode(env, keep(env))
    assert all(r == 0.0 for _, r, _ in trace)
    ref = simulate(greenwave_bin, "--scenario", "network-a", "--backend", "sumo",
                   "--controller", "fixed", "--seed", "2")
    assert info["outcome"]["agent"] == info["outcome"]["baseline"]
    assert info["arrived"] == ref["vehicles_arrived"] > 1000
    assert abs(info["delay_s"] - ref["mean_delay_s"]) < 1e-6


def test_sumo_backend_steps_a_policy(sumo):
    env = GreenwaveParallelEnv("network-a", backend="sumo", mode="phases")
    obs, _ = env.reset(seed=1)
    steps = 0
    while env.agents and steps < 60:
        obs, rewards, _, _, _ = env.step({a: env.action_space(a).sample() for a in env.agents})
        steps += 1
    assert steps == 60
    assert all(np.all(np.isfinite(o)) for o in obs.values())
    env.close()


# -- vectorised use ------------------------------------------------------------------


@pytest.mark.parametrize("vector", ["sync", "async"])
def test_gymnasium_vector_envs(vector):
    make = [lambda: GreenwaveEnv("network-a", mode="phases") for _ in range(2)]
    venv = (gymnasium.vector.SyncVectorEnv if vector == "sync" else gymnasium.vector.AsyncVectorEnv)(make)
    obs, _ = venv.reset(seed=[1, 2])
    assert obs.shape[0] == 2
    total = np.zeros(2)
    for _ in range(30):
        obs, reward, term, trunc, _ = venv.step(venv.action_space.sample())
        total += reward
    assert obs.shape == (2,) + venv.single_observation_space.shape
    assert not term.any() and not trunc.any()
    venv.close()


# -- bad input -------------------------------------------------------------------------


def test_an_unknown_scenario_is_named():
    with pytest.raises(ValueError, match="no-such-city"):
        GreenwaveEnv("no-such-city")
    with pytest.raises(ValueError, match="sumo-gui"):
        GreenwaveEnv("network-a", backend="sumo-gui")
    with pytest.raises(ValueError, match="cyclic.*splits or phases"):
        GreenwaveEnv("network-a", mode="cyclic")
    with pytest.raises(ValueError, match="observation"):
        GreenwaveParallelEnv("network-a", observation="pixels")
    with pytest.raises(ValueError, match="splits observes"):
        GreenwaveEnv("network-a", mode="splits", observation="greens")


def test_a_bad_timing_is_named():
    with pytest.raises(ValueError, match="network-a"):
        GreenwaveEnv("network-a", decision_interval=-3)


@pytest.mark.parametrize("mode", MODES)
def test_wrong_shapes_and_nan_actions_are_refused(mode):
    env = GreenwaveEnv("network-b", mode=mode)
    env.reset(seed=1)
    n = env.action_space.shape[0]
    with pytest.raises(ValueError, match=rf"shape \({n + 1},\).*\({n},\)"):
        env.step(np.zeros(n + 1))
    if mode == "splits":
        bad = env.identity_action().astype(np.float64)
        bad[0] = np.nan
        with pytest.raises(ValueError, match="NaN"):
            env.step(bad)
        bad[0] = -1
        with pytest.raises(ValueError, match="negative"):
            env.step(bad)
    else:
        bad = env.identity_action().astype(np.float64)
        bad[0] = np.nan
        with pytest.raises(ValueError, match="not an integer"):
            env.step(bad)
        bad = env.identity_action()
        bad[0] += 1
        with pytest.raises(ValueError, match=r"expected 0 to \d+"):
            env.step(bad)
    # A refused action changes nothing: the episode goes on from where it was.
    obs, reward, _, _, _ = env.step(env.identity_action())
    assert reward == 0.0


def test_parallel_env_bad_actions():
    env = GreenwaveParallelEnv("network-b")
    env.reset(seed=1)
    with pytest.raises(ValueError, match="unknown agents"):
        env.step({"no-such-junction": 0})
    with pytest.raises(ValueError, match="dict"):
        env.step([0, 1])
    agent = env.possible_agents[0]
    with pytest.raises(ValueError, match=agent):
        env.step({agent: 99})


def test_stepping_out_of_order_is_refused():
    env = GreenwaveEnv("network-a", mode="splits")
    with pytest.raises(GreenwaveError, match="before reset"):
        env.step(env.identity_action())
    env.reset(seed=1)
    while not env.step(env.identity_action())[3]:
        pass
    with pytest.raises(GreenwaveError, match="after the episode's end"):
        env.step(env.identity_action())
    from greenwave._engine import Engine

    engine = Engine("network-a", mode="phases")
    with pytest.raises(GreenwaveError, match="before reset"):
        engine.step(phases=[None])
    engine.reset(1)
    with pytest.raises(ValueError, match="one per junction"):
        engine.step(phases=[None, None])
    with pytest.raises(ValueError, match="not splits"):
        engine.step(splits=[1.0])
