"""Throughput of greenwave's Python environments against sumo-rl.

Measures environment steps per second and simulated seconds per wall second
of ``greenwave.env`` on a RESCO scenario (default ``resco/cologne8``: 8
junctions, 25200-28800 s) in the ``phases`` mode, against sumo-rl's
PettingZoo parallel environment on the same network and routes, over TraCI
and with libsumo, all in one run; then the same with several processes at
once (default 2), for the aggregate throughput and its ratio to one process.

Configurations (``--only`` picks some):

- ``greenwave-micro``: ``GreenwaveParallelEnv`` on greenwave's own engine;
- ``greenwave-micro-gym``: ``GreenwaveEnv`` (all junctions one agent), same;
- ``greenwave-sumo``: ``GreenwaveParallelEnv`` on the SUMO backend (only with
  ``--greenwave-sumo`` or ``--only``: slow);
- ``sumo-rl-traci``: ``sumo_rl.parallel_env`` over TraCI (a SUMO process and
  a socket, sumo-rl's default);
- ``sumo-rl-libsumo``: the same with ``LIBSUMO_AS_TRACI=1`` (SUMO in-process).

Every configuration runs in processes of its own (sumo-rl decides between
TraCI and libsumo when it is imported). Actions are random and seeded: per
junction, uniform over its action space (greenwave's includes *keep*). A
configuration runs whole episodes until its stepping time reaches
``--budget`` seconds (or exactly ``--episodes``); the timed span starts at
the first ``reset()`` and so counts every episode's reset (SUMO's start and
load for the SUMO ones), not the constructor. The runs with several
processes start together and repeat, in each process, as many episodes as
the one-process run of that configuration did in the same round; their
aggregate is the steps (simulated seconds) of all of them over the wall time
of the slowest. Everything runs ``--rounds`` times (default 3), one
configuration after the other, so that a burst of other work on the machine
falls on one round: the table gives the median over rounds.

Every greenwave step advances TWO simulations, the agent's and the paired
baseline on the scenario's own program (its rewards are gains over the
baseline); a sumo-rl step advances one. Simulated seconds are counted once
(the episode's clock), whatever the number of simulations.

sumo-rl is configured as close to greenwave's ``phases`` defaults as it
goes: the scenario's begin and length, ``delta_time`` the decision interval
(10 s), ``yellow_time`` the program's own yellow (3 s on cologne8),
``min_green`` 5, ``max_green`` 60, SUMO's default ``time_to_teleport`` of
300 s (greenwave's; sumo-rl's own default, -1, never teleports), reward
``queue`` (halting vehicles, as greenwave's), and no per-step system or
per-agent info (greenwave's environments compute none; ``--sumo-rl-info``
turns sumo-rl's defaults back on). What still differs: sumo-rl runs SUMO's
default 1 s step and counts its timers in steps (it cannot run greenwave's
0.75 s step, with which a 10 s interval is 13 steps, 9.75 s); its yellows
are derived per pair of greens where greenwave plays the program's own;
sumo-rl 1.4.5 ignores ``max_green``.

usage: python bench_env.py [--budget S] [--rounds R] [--episodes N] [--processes 1,2]
       [--only NAMES] [--greenwave-sumo] [--json FILE] ...
(``scripts/bench-python-env`` sets up its environment and runs it.)
"""

from __future__ import annotations

import argparse
import collections
import hashlib
import importlib.util
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

MARK = "@@bench "

CONFIGS = {
    "greenwave-micro": {"kind": "greenwave", "api": "parallel", "backend": "micro", "sims": 2},
    "greenwave-micro-gym": {"kind": "greenwave", "api": "gym", "backend": "micro", "sims": 2},
    "greenwave-sumo": {"kind": "greenwave", "api": "parallel", "backend": "sumo", "sims": 2},
    "sumo-rl-traci": {"kind": "sumo-rl", "libsumo": False, "sims": 1},
    "sumo-rl-libsumo": {"kind": "sumo-rl", "libsumo": True, "sims": 1},
}
DEFAULT_ONLY = ["greenwave-micro", "greenwave-micro-gym", "sumo-rl-traci", "sumo-rl-libsumo"]
REFERENCE = "sumo-rl-libsumo"


def emit(obj: dict) -> None:
    print(MARK + json.dumps(obj), flush=True)


# -- children: one configuration in this process ------------------------------


class GreenwaveRunner:
    def __init__(self, spec: dict):
        from greenwave.env import GreenwaveEnv, GreenwaveParallelEnv

        self.api = spec["api"]
        cls = GreenwaveParallelEnv if self.api == "parallel" else GreenwaveEnv
        self.env = cls(spec["scenario"], backend=spec["backend"], mode="phases")
        self.agents = len(self.env.description["junctions"])

    def episode(self, seed: int, rng) -> dict:
        env = self.env
        t0 = time.perf_counter()
        if self.api == "parallel":
            _obs, infos = env.reset(seed=seed)
            start = next(iter(infos.values()))["time"]
            reset_s = time.perf_counter() - t0
            sizes = {a: env.action_space(a).n for a in env.possible_agents}
            steps, info = 0, {}
            while env.agents:
                actions = {a: int(rng.integers(sizes[a])) for a in env.agents}
                _obs, _rew, _term, _trunc, infos = env.step(actions)
                steps += 1
            info = next(iter(infos.values()))
        else:
            _obs, info = env.reset(seed=seed)
            start = info["time"]
            reset_s = time.perf_counter() - t0
            nvec = env.action_space.nvec
            steps, done = 0, False
            while not done:
                _obs, _rew, term, trunc, info = env.step(rng.integers(nvec))
                done = term or trunc
                steps += 1
        outcome = info["outcome"]
        return {
            "steps": steps,
            "sim_s": info["time"] - start,
            "reset_s": reset_s,
            "delay_s": outcome["agent"]["mean_delay_s"],
            "baseline_delay_s": outcome["baseline"]["mean_delay_s"],
        }

    def close(self):
        self.env.close()


class SumoRlRunner:
    def __init__(self, spec: dict):
        if spec["libsumo"]:
            os.environ["LIBSUMO_AS_TRACI"] = "1"
        else:
            os.environ.pop("LIBSUMO_AS_TRACI", None)
        import sumo_rl  # after LIBSUMO_AS_TRACI: sumo-rl reads it when imported

        self.env = sumo_rl.parallel_env(
            net_file=spec["net"],
            route_file=spec["routes"],
            use_gui=False,
            begin_time=spec["begin"],
            num_seconds=spec["num_seconds"],
            delta_time=spec["delta_time"],
            yellow_time=spec["yellow_time"],
            min_green=spec["min_green"],
            max_green=spec["max_green"],
            time_to_teleport=spec["time_to_teleport"],
            reward_fn=spec["reward_fn"],
            add_system_info=spec["info"],
            add_per_agent_info=spec["info"],
            sumo_warnings=False,
            additional_sumo_cmd="--no-step-log true",
        )
        self.agents = len(self.env.possible_agents)

    def _sim(self):
        # parallel wrapper -> SumoEnvironmentPZ -> SumoEnvironment
        return self.env.unwrapped.env

    def episode(self, seed: int, rng) -> dict:
        env = self.env
        t0 = time.perf_counter()
        env.reset(seed=seed)
        start = self._sim().sim_step
        reset_s = time.perf_counter() - t0
        sizes = {a: env.action_space(a).n for a in env.possible_agents}
        steps = 0
        while env.agents:
            actions = {a: int(rng.integers(sizes[a])) for a in env.agents}
            env.step(actions)
            steps += 1
        return {"steps": steps, "sim_s": self._sim().sim_step - start, "reset_s": reset_s}

    def close(self):
        self.env.close()


def child(spec: dict) -> None:
    import numpy as np

    t0 = time.perf_counter()
    runner = GreenwaveRunner(spec) if spec["kind"] == "greenwave" else SumoRlRunner(spec)
    emit({"ready": True, "construct_s": time.perf_counter() - t0})
    if sys.stdin.readline().strip() != "go":
        return
    rng = np.random.default_rng(spec["seed"])
    episodes = []
    t_start = time.perf_counter()
    while True:
        e = runner.episode(spec["seed"] + len(episodes), rng)
        e["wall_s"] = time.perf_counter() - t_start - sum(x["wall_s"] for x in episodes)
        episodes.append(e)
        elapsed = time.perf_counter() - t_start
        if spec["episodes"] is not None:
            if len(episodes) >= spec["episodes"]:
                break
        elif len(episodes) >= spec["max_episodes"] or (
            elapsed >= spec["budget"] and len(episodes) >= spec["min_episodes"]
        ):
            break
    wall = time.perf_counter() - t_start
    runner.close()
    emit(
        {
            "result": True,
            "agents": runner.agents,
            "episodes": len(episodes),
            "steps": sum(e["steps"] for e in episodes),
            "sim_s": sum(e["sim_s"] for e in episodes),
            "reset_s": sum(e["reset_s"] for e in episodes),
            "wall_s": wall,
            "per_episode": episodes,
        }
    )


# -- the parent: specs, processes, the table -------------------------------------


def program_yellow(net: Path) -> float:
    """The most common duration of the program phases that show yellow."""
    durations = collections.Counter()
    for logic in ET.parse(net).getroot().iter("tlLogic"):
        for phase in logic.iter("phase"):
            if "y" in phase.get("state", "").lower():
                durations[float(phase.get("duration"))] += 1
    if not durations:
        raise SystemExit(f"{net}: no yellow phase to take sumo-rl's yellow_time from")
    return durations.most_common(1)[0][0]


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def versions() -> dict:
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": platform.python_version()}
    for name in ("greenwave", "sumo-rl", "eclipse-sumo", "libsumo", "traci", "pettingzoo", "gymnasium", "numpy"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = None
    return out


def run_group(name: str, spec: dict, processes: int, seed: int, episodes) -> dict:
    """Runs `processes` children of one configuration together."""
    env = {k: v for k, v in os.environ.items() if k != "LIBSUMO_AS_TRACI"}
    if spec.get("libsumo"):
        env["LIBSUMO_AS_TRACI"] = "1"
    children = []
    for p in range(processes):
        s = dict(spec, seed=seed + 1000 * p, episodes=episodes)
        err = tempfile.TemporaryFile(mode="w+")
        proc = subprocess.Popen(
            [sys.executable, os.path.abspath(__file__), "--child", json.dumps(s)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=err,
            text=True,
            env=env,
        )
        children.append((proc, err))

    def read(proc, key):
        for line in proc.stdout:
            if line.startswith(MARK):
                msg = json.loads(line[len(MARK):])
                if key in msg:
                    return msg
        return None

    def failed(proc, err):
        proc.wait()
        err.seek(0)
        tail = err.read()[-3000:]
        return f"{name}: a process failed (exit {proc.returncode}):\n{tail}"

    ready = []
    for proc, err in children:
        msg = read(proc, "ready")
        if msg is None:
            for q, _ in children:
                q.kill()
            return {"error": failed(proc, err)}
        ready.append(msg)
    for proc, _ in children:  # all constructed: start together
        proc.stdin.write("go\n")
        proc.stdin.flush()
    results = []
    for proc, err in children:
        msg = read(proc, "result")
        if msg is None:
            return {"error": failed(proc, err)}
        proc.wait()
        results.append(msg)
    wall = max(r["wall_s"] for r in results)
    steps = sum(r["steps"] for r in results)
    sim_s = sum(r["sim_s"] for r in results)
    return {
        "configuration": name,
        "processes": processes,
        "agents": results[0]["agents"],
        "simulations_per_step": spec["sims"],
        "episodes": sum(r["episodes"] for r in results),
        "episodes_per_process": [r["episodes"] for r in results],
        "steps": steps,
        "sim_s": sim_s,
        "wall_s": wall,
        "env_steps_per_s": steps / wall,
        "sim_s_per_wall_s": sim_s / wall,
        "simulation_s_per_wall_s": sim_s * spec["sims"] / wall,
        "construct_s": [m["construct_s"] for m in ready],
        "reset_s": [r["reset_s"] for r in results],
        "per_process": results,
    }


def main() -> None:
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        child(json.loads(sys.argv[2]))
        return
    ap = argparse.ArgumentParser(
        description="Steps per second of greenwave.env against sumo-rl (TraCI, libsumo), 1 and more processes.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ap.add_argument("--scenario", default="resco/cologne8", help="greenwave scenario (default resco/cologne8)")
    ap.add_argument("--sumo-rl-net", help="sumo-rl's network (default: sumo-rl's own RESCO copy of the city)")
    ap.add_argument("--sumo-rl-routes", help="sumo-rl's routes (default: sumo-rl's own RESCO copy)")
    ap.add_argument("--budget", type=float, default=10.0, help="seconds of stepping per configuration and round, whole episodes (default 10)")
    ap.add_argument("--rounds", type=int, default=3, help="rounds of every configuration; the table gives the median (default 3)")
    ap.add_argument("--episodes", type=int, help="exactly this many episodes per configuration instead of --budget")
    ap.add_argument("--min-episodes", type=int, default=1, help="with --budget, at least this many (default 1)")
    ap.add_argument("--max-episodes", type=int, default=500, help="with --budget, at most this many (default 500)")
    ap.add_argument("--processes", default="1,2", help="process counts, comma-separated; 1 always runs (default 1,2)")
    ap.add_argument("--only", help=f"configurations, comma-separated, of: {', '.join(CONFIGS)}")
    ap.add_argument("--greenwave-sumo", action="store_true", help="add greenwave-sumo (greenwave's SUMO backend; slow)")
    ap.add_argument("--seed", type=int, default=0, help="first seed (episode k of process p in round r: seed + 1000 p + 100000 r + k)")
    ap.add_argument("--yellow-time", type=int, help="sumo-rl's yellow_time (default: the program's own yellow)")
    ap.add_argument("--sumo-rl-reward", default="queue", help="sumo-rl's reward_fn (default queue)")
    ap.add_argument("--sumo-rl-info", action="store_true", help="sumo-rl's per-step system and per-agent info on (its defaults)")
    ap.add_argument("--json", metavar="FILE", help="write the table and settings as JSON")
    args = ap.parse_args()

    names = args.only.split(",") if args.only else list(DEFAULT_ONLY)
    if args.greenwave_sumo and "greenwave-sumo" not in names:
        names.insert(2, "greenwave-sumo")
    for n in names:
        if n not in CONFIGS:
            ap.error(f"configuration {n!r}: expected one of {', '.join(CONFIGS)}")
    counts = sorted({1} | {int(p) for p in args.processes.split(",")})

    # greenwave's side of the settings, as its engine reads the scenario.
    from greenwave.env import make_engine

    info = make_engine(args.scenario, mode="phases").describe()
    folder = Path(info["folder"])
    city = folder.name
    spec_root = importlib.util.find_spec("sumo_rl")
    if spec_root is None or spec_root.origin is None:
        raise SystemExit("sumo-rl is not installed (scripts/bench-python-env sets it up)")
    srl_dir = Path(spec_root.origin).parent / "nets" / "RESCO" / city
    net = Path(args.sumo_rl_net or srl_dir / f"{city}.net.xml")
    routes = Path(args.sumo_rl_routes or srl_dir / f"{city}.rou.xml")
    gw_net, gw_routes = folder / f"{city}.net.xml", folder / f"{city}.rou.xml"
    same_files = (
        gw_net.exists() and gw_routes.exists() and net.exists() and routes.exists()
        and sha256(gw_net) == sha256(net) and sha256(gw_routes) == sha256(routes)
    )
    begin, end = float(info["begin"]), float(info["end"])
    yellow = args.yellow_time if args.yellow_time is not None else program_yellow(gw_net if gw_net.exists() else net)
    settings = {
        "scenario": args.scenario,
        "greenwave_folder": str(folder),
        "begin": begin,
        "end": end,
        "greenwave_step_length": info["step_length"],
        "greenwave_decision_interval": info["seconds_per_step"],
        "greenwave_min_green": info["min_green"],
        "greenwave_max_green": info["max_green"],
        "sumo_rl_net": str(net),
        "sumo_rl_routes": str(routes),
        "sumo_rl_files_identical_to_greenwave": same_files,
        "sumo_rl_step_length": 1.0,
        "sumo_rl_delta_time": int(round(info["seconds_per_step"])),
        "sumo_rl_yellow_time": int(yellow),
        "sumo_rl_min_green": int(info["min_green"]),
        "sumo_rl_max_green": int(info["max_green"]),
        "sumo_rl_time_to_teleport": 300,
        "sumo_rl_reward_fn": args.sumo_rl_reward,
        "sumo_rl_info": args.sumo_rl_info,
        "budget_s": args.budget,
        "rounds": args.rounds,
        "episodes": args.episodes,
        "seed": args.seed,
        "random_actions": True,
    }
    base = {
        "scenario": args.scenario,
        "net": str(net),
        "routes": str(routes),
        "begin": int(begin),
        "num_seconds": int(end - begin),
        "delta_time": settings["sumo_rl_delta_time"],
        "yellow_time": settings["sumo_rl_yellow_time"],
        "min_green": settings["sumo_rl_min_green"],
        "max_green": settings["sumo_rl_max_green"],
        "time_to_teleport": 300,
        "reward_fn": args.sumo_rl_reward,
        "info": args.sumo_rl_info,
        "budget": args.budget,
        "min_episodes": args.min_episodes,
        "max_episodes": args.max_episodes,
    }
    cpus = os.cpu_count()
    load_before = os.getloadavg()
    print(
        f"{args.scenario}: {len(info['junctions'])} junctions, {begin:.0f}-{end:.0f} s; phases mode, random actions, seed {args.seed}"
    )
    print(
        f"greenwave: {info['step_length']} s steps, decision every {info['seconds_per_step']} s "
        f"(whole steps: {round(info['seconds_per_step'] / info['step_length']) * info['step_length']:g} s), "
        f"min/max green {info['min_green']:g}/{info['max_green']:g} s"
    )
    print(
        f"sumo-rl: {net.parent} ({'the same files as' if same_files else 'NOT the same files as'} greenwave's {folder}); "
        f"1 s steps, delta_time {base['delta_time']}, yellow_time {base['yellow_time']}, min/max green "
        f"{base['min_green']}/{base['max_green']}, time_to_teleport 300, reward {args.sumo_rl_reward}, "
        f"per-step info {'on' if args.sumo_rl_info else 'off'}"
    )
    print(f"{cpus} CPUs, load average {load_before[0]:.2f} at the start", flush=True)

    runs = []  # every run of every round
    for rnd in range(args.rounds):
        if args.rounds > 1:
            print(f"round {rnd + 1} of {args.rounds}", flush=True)
        single_episodes = {}
        for procs in counts:
            for name in names:
                spec = dict(base, **CONFIGS[name])
                episodes = args.episodes if procs == 1 else single_episodes.get(name, args.episodes)
                # Each round its own seeds: episode k of process p, round r: seed + 1000 p + 100000 r + k.
                t0 = time.perf_counter()
                run = run_group(name, spec, procs, args.seed + 100000 * rnd, episodes)
                if "error" in run:
                    print(run["error"], file=sys.stderr, flush=True)
                    runs.append({"configuration": name, "processes": procs, "round": rnd, "error": run["error"]})
                    continue
                run["round"] = rnd
                run["load_average"] = os.getloadavg()[0]
                if procs == 1:
                    single_episodes[name] = run["episodes"]
                runs.append(run)
                print(
                    f"  {name}, {procs} process{'es' if procs > 1 else ''}: {run['episodes']} episode(s), "
                    f"{run['steps']} steps in {run['wall_s']:.2f} s = {run['env_steps_per_s']:.1f} steps/s, "
                    f"{run['sim_s_per_wall_s']:.0f} sim s/s ({time.perf_counter() - t0:.0f} s with start-up)",
                    flush=True,
                )

    # One row per configuration and process count: the median over rounds.
    rows = []
    for procs in counts:
        for name in names:
            mine = [r for r in runs if r["configuration"] == name and r["processes"] == procs]
            good = [r for r in mine if "error" not in r]
            if not good:
                rows.append({"configuration": name, "processes": procs, "error": mine[-1]["error"] if mine else "not run"})
                continue
            rows.append(
                {
                    "configuration": name,
                    "processes": procs,
                    "agents": good[0]["agents"],
                    "simulations_per_step": good[0]["simulations_per_step"],
                    "rounds": len(good),
                    "failed_rounds": len(mine) - len(good),
                    "episodes": sum(r["episodes"] for r in good),
                    "env_steps_per_s": statistics.median(r["env_steps_per_s"] for r in good),
                    "sim_s_per_wall_s": statistics.median(r["sim_s_per_wall_s"] for r in good),
                    "simulation_s_per_wall_s": statistics.median(r["simulation_s_per_wall_s"] for r in good),
                    "env_steps_per_s_rounds": [r["env_steps_per_s"] for r in good],
                }
            )
    ok = [r for r in rows if "error" not in r]
    ref = next((r for r in ok if r["configuration"] == REFERENCE and r["processes"] == 1), None)
    single = {r["configuration"]: r for r in ok if r["processes"] == 1}
    for r in ok:
        if ref:
            r["ratio_steps_to_sumo_rl_libsumo"] = r["env_steps_per_s"] / ref["env_steps_per_s"]
            r["ratio_sim_s_to_sumo_rl_libsumo"] = r["sim_s_per_wall_s"] / ref["sim_s_per_wall_s"]
        one = single.get(r["configuration"])
        if one:
            r["scaling_to_1_process"] = r["env_steps_per_s"] / one["env_steps_per_s"]

    load_after = os.getloadavg()
    print()
    head = (
        f"{'configuration':<21} {'procs':>5} {'episodes':>8} {'env steps/s':>12} {'sim s/wall s':>13} "
        f"{'sims/step':>9} {'x libsumo (steps/s)':>20} {'x libsumo (sim s/s)':>20} {'x 1 process':>12}"
    )
    print(head)
    print("-" * len(head))
    for r in rows:
        if "error" in r:
            print(f"{r['configuration']:<21} {r['processes']:>5}   failed (see above)")
            continue
        fmt = lambda k: f"{r[k]:.2f}" if k in r else "-"
        print(
            f"{r['configuration']:<21} {r['processes']:>5} {r['episodes']:>8} {r['env_steps_per_s']:>12.1f} "
            f"{r['sim_s_per_wall_s']:>13.0f} {r['simulations_per_step']:>9} "
            f"{fmt('ratio_steps_to_sumo_rl_libsumo'):>20} {fmt('ratio_sim_s_to_sumo_rl_libsumo'):>20} "
            f"{fmt('scaling_to_1_process'):>12}"
        )
    print()
    print(
        "A greenwave step advances TWO simulations (the agent and the paired baseline on the scenario's own "
        "program, same seed); a sumo-rl step one. Simulated seconds count the episode's clock once."
    )
    print(
        f"greenwave steps every {info['seconds_per_step']:g} s on {info['step_length']} s steps "
        f"({round(info['seconds_per_step'] / info['step_length'])} steps); sumo-rl every {base['delta_time']} s "
        "on 1 s steps. Timed from the first reset() (resets included, constructors not)."
    )
    print(
        f"Each figure is the median over {args.rounds} round(s) "
        + (f"of {args.episodes} episode(s)" if args.episodes else f"of whole episodes for about {args.budget:g} s")
        + "; episodes counts all rounds. The ratios are to sumo-rl with libsumo, 1 process."
    )
    print(
        f"Several processes: aggregate = all their steps over the slowest one's wall time; "
        f"{cpus} CPUs; 1-minute load average {load_before[0]:.2f} at the start (anything that ran "
        f"just before counts), {load_after[0]:.2f} at the end."
    )
    if args.json:
        out = {
            "settings": settings,
            "versions": versions(),
            "machine": {
                "cpus": cpus,
                "platform": platform.platform(),
                "load_average_start": load_before,
                "load_average_end": load_after,
            },
            "rows": rows,
            "runs": runs,
        }
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
        print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
