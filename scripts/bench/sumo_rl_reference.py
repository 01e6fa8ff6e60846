"""sumo-rl reference for greenwave's SUMO backend throughput.

Runs sumo-rl's multi-agent `SumoEnvironment` on a scenario's network and
routes with random actions (one per traffic signal whenever sumo-rl asks for
one), once over TraCI (a SUMO process and a socket, sumo-rl's default) and
once with LIBSUMO_AS_TRACI=1 (SUMO in-process through libsumo), and writes
simulated seconds per wall second for both as JSON for
worker/examples/sumo_speed.rs.

Each mode runs in a child process of its own: sumo-rl decides between TraCI
and libsumo when it is imported, from the environment.

Timing starts at `reset()` (which starts SUMO and loads the network and
routes, as greenwave's SumoSim and a standalone SUMO do) and ends when the
environment reports the episode done; the constructor's extra network-only
SUMO start (sumo-rl reads the traffic-light ids with it) is left out.

sumo-rl counts time in simulation steps and acts when the simulation time
equals its next action time exactly, so DELTA_TIME (whole seconds) must be a
whole number of steps; `auto` takes the smallest such one from sumo-rl's
default, 5 s, up (6 s for 0.75 s steps).

usage: sumo_rl_reference.py OUT.json NET ROUTES BEGIN END STEP_LENGTH DELTA_TIME|auto RUNS
"""

import json
import os
import subprocess
import sys
import time


def run_mode(net, routes, begin, end, step_length, delta_time, seed):
    """One episode in this process; returns (wall s, simulated s, env steps, agents)."""
    import numpy as np
    import sumo_rl

    env = sumo_rl.SumoEnvironment(
        net_file=net,
        route_file=routes,
        use_gui=False,
        begin_time=int(begin),
        num_seconds=int(end - begin),
        delta_time=delta_time,
        # SUMO's own default, as greenwave and the standalone run use it
        # (sumo-rl's default, -1, never teleports a stuck vehicle).
        time_to_teleport=300,
        sumo_seed=seed,
        single_agent=False,
        sumo_warnings=False,
        additional_sumo_cmd=f"--step-length {step_length} --no-step-log true",
    )
    rng = np.random.default_rng(seed)
    t0 = time.perf_counter()
    env.reset(seed=seed)
    start_time = env.sim_step
    steps = 0
    done = False
    while not done:
        actions = {ts: int(rng.integers(env.action_spaces(ts).n)) for ts in env.ts_ids}
        _obs, _rew, dones, _info = env.step(actions)
        done = dones["__all__"]
        steps += 1
    simulated = env.sim_step - start_time
    wall = time.perf_counter() - t0
    agents = len(env.ts_ids)
    env.close()
    return wall, simulated, steps, agents


def child(args):
    net, routes = args[0], args[1]
    begin, end, step_length = float(args[2]), float(args[3]), float(args[4])
    delta_time, seed = int(args[5]), int(args[6])
    wall, simulated, steps, agents = run_mode(net, routes, begin, end, step_length, delta_time, seed)
    print(json.dumps({"wall_s": wall, "sim_s": simulated, "env_steps": steps, "agents": agents}))


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "--child":
        child(sys.argv[2:])
        return
    if len(sys.argv) != 9:
        sys.exit(__doc__.strip().splitlines()[-1])
    out, net, routes, begin, end, step_length, delta_time, runs = sys.argv[1:]
    runs = int(runs)
    step = float(step_length)
    whole_steps = lambda d: abs(d / step - round(d / step)) < 1e-9
    if delta_time == "auto":
        delta_time = str(next(d for d in range(5, 1000) if whole_steps(d)))
    elif not whole_steps(int(delta_time)):
        sys.exit(
            f"delta time {delta_time} s is not a whole number of {step_length} s steps: "
            "sumo-rl would never reach its next action time"
        )
    modes = {}
    for mode, extra in (("traci", {}), ("libsumo", {"LIBSUMO_AS_TRACI": "1"})):
        env = {k: v for k, v in os.environ.items() if k != "LIBSUMO_AS_TRACI"}
        env.update(extra)
        rates = []
        detail = None
        for seed in range(runs):
            cmd = [sys.executable, __file__, "--child", net, routes, begin, end, step_length, delta_time, str(seed)]
            done = subprocess.run(cmd, env=env, capture_output=True, text=True)
            if done.returncode != 0:
                sys.exit(f"sumo-rl ({mode}, seed {seed}) failed:\n{done.stderr[-4000:]}")
            detail = json.loads(done.stdout.strip().splitlines()[-1])
            rate = detail["sim_s"] / detail["wall_s"]
            rates.append(rate)
            print(
                f"sumo-rl {mode:7} seed {seed}: {detail['sim_s']:.0f} simulated s in {detail['wall_s']:.2f} s"
                f" = {rate:.1f} sim-s/s ({detail['env_steps']} env steps, {detail['agents']} agents)",
                flush=True,
            )
        rates.sort()
        modes[mode] = {
            "sim_s_per_s": rates[len(rates) // 2],
            "runs": rates,
            "env_steps": detail["env_steps"],
            "agents": detail["agents"],
        }
    from importlib.metadata import version

    result = {
        "net": os.path.abspath(net),
        "routes": os.path.abspath(routes),
        "begin": float(begin),
        "end": float(end),
        "step_length": float(step_length),
        "delta_time": int(delta_time),
        "sumo_rl": version("sumo-rl"),
        "eclipse_sumo": version("eclipse-sumo"),
        "libsumo": version("libsumo"),
        "traci": modes["traci"],
        "libsumo_as_traci": modes["libsumo"],
    }
    with open(out, "w") as f:
        json.dump(result, f, indent=2)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
