"""PyTorch reference for greenwave's DDPG update throughput.

The same networks and the same update as learner/src/ddpg.rs (actor: Leaky-ReLU
layers [2m, 4m] -> n_act -> batch norm -> dense + ReLU -> clip [0.2, 3] ->
phase adjustment; critic: [4m, 2m] -> n_det; m = max(n_det, n_act)), written
the way CleanRL writes DDPG, on one thread. Prints and writes updates/s per
network size as JSON for learner/examples/bench_ddpg.rs.
"""

import json
import sys
import time

import torch
import torch.nn as nn
import torch.nn.functional as F

BATCH = 64
SLOPE = 0.01
TAU = 0.005
CLIP = 0.5


def sizes():
    # network-a: 8 detectors, one junction with phases of 15 s and 70 s.
    a = (8, [[15.0, 70.0]])
    # Network C size: 29 detectors, 102 phases in 30 junctions (12 x 4, 18 x 3).
    groups = [[20.0, 30.0, 25.0, 15.0]] * 12 + [[30.0, 20.0, 40.0]] * 18
    return {"network-a": a, "network-c": (29, groups)}


class Actor(nn.Module):
    def __init__(self, n_det, groups):
        super().__init__()
        n_act = sum(len(g) for g in groups)
        m = max(n_det, n_act)
        widths = [n_det, 2 * m, 4 * m, n_act]
        self.hidden = nn.ModuleList(nn.Linear(i, o) for i, o in zip(widths, widths[1:]))
        self.bn = nn.BatchNorm1d(n_act)
        self.out = nn.Linear(n_act, n_act)
        ind = torch.zeros(n_act, len(groups))
        gain = []
        p = 0
        for j, g in enumerate(groups):
            for d in g:
                ind[p, j] = 1.0
                gain.append(0.8 * sum(g) / d)
                p += 1
        self.register_buffer("ind", ind)
        self.register_buffer("gain", torch.tensor(gain))

    def forward(self, s):
        x = s
        for layer in self.hidden:
            x = F.leaky_relu(layer(x), SLOPE)
        a = torch.clamp(F.relu(self.out(self.bn(x))), 0.2, 3.0)
        sums = (a @ self.ind) @ self.ind.t()
        return 0.2 + self.gain * a / sums


class Critic(nn.Module):
    def __init__(self, n_det, n_act):
        super().__init__()
        m = max(n_det, n_act)
        widths = [n_det + n_act, 4 * m, 2 * m, n_det]
        self.layers = nn.ModuleList(nn.Linear(i, o) for i, o in zip(widths, widths[1:]))

    def forward(self, s, a):
        x = torch.cat([s, a], 1)
        for layer in self.layers[:-1]:
            x = F.leaky_relu(layer(x), SLOPE)
        return self.layers[-1](x)


def bench(n_det, groups, seconds):
    n_act = sum(len(g) for g in groups)
    actor, critic = Actor(n_det, groups), Critic(n_det, n_act)
    actor_t, critic_t = Actor(n_det, groups), Critic(n_det, n_act)
    actor_t.load_state_dict(actor.state_dict())
    critic_t.load_state_dict(critic.state_dict())
    actor_t.eval()
    q_opt = torch.optim.Adam(critic.parameters(), lr=1e-3)
    a_opt = torch.optim.Adam(actor.parameters(), lr=1e-4)
    n = 4096
    s, a = torch.rand(n, n_det), torch.rand(n, n_act) + 0.5
    r, s2 = torch.rand(n, n_det) - 0.5, torch.rand(n, n_det)
    done = (torch.rand(n, 1) < 1 / 30).float()
    gamma = 0.9

    def update():
        idx = torch.randint(0, n, (BATCH,))
        bs, ba, br, bs2, bd = s[idx], a[idx], r[idx], s2[idx], done[idx]
        with torch.no_grad():
            y = br + gamma * (1.0 - bd) * critic_t(bs2, actor_t(bs2))
        q = critic(bs, ba)
        q_loss = F.mse_loss(q, y)
        q_opt.zero_grad()
        q_loss.backward()
        nn.utils.clip_grad_norm_(critic.parameters(), CLIP)
        q_opt.step()
        actor_loss = -critic(bs, actor(bs)).mean()
        a_opt.zero_grad()
        actor_loss.backward()
        nn.utils.clip_grad_norm_(actor.parameters(), CLIP)
        a_opt.step()
        with torch.no_grad():
            for net, tgt in ((actor, actor_t), (critic, critic_t)):
                for p, pt in zip(net.parameters(), tgt.parameters()):
                    pt.data.mul_(1 - TAU).add_(TAU * p.data)
                for b, bt in zip(net.buffers(), tgt.buffers()):
                    if b.dtype.is_floating_point:
                        bt.data.mul_(1 - TAU).add_(TAU * b.data)

    for _ in range(50):
        update()
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        update()
        count += 1
    return count / (time.perf_counter() - start)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else None
    seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 5.0
    torch.set_num_threads(1)
    torch.manual_seed(0)
    result = {"torch_version": torch.__version__, "threads": 1, "batch": BATCH}
    for name, (n_det, groups) in sizes().items():
        ups = bench(n_det, groups, seconds)
        result[name] = {"updates_per_s": ups}
        print(f"pytorch {name}: {ups:.1f} updates/s")
    if out:
        with open(out, "w") as f:
            json.dump(result, f, indent=2)
        print(f"wrote {out}")


if __name__ == "__main__":
    main()
