"""Print a running learner's training status, once or as it goes.

    python examples/learner_status.py --learner http://127.0.0.1:50051
    python examples/learner_status.py --learner https://learner:50051 \\
        --token-file token --tls-ca ca.pem --watch --interval-ms 500

The flags are those of `greenwave status`; the token comes from
--token-file, else GREENWAVE_TOKEN.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
from pathlib import Path

try:
    import greenwave.client  # noqa: F401
except ImportError:  # not installed: run from the repository's python/ folder
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from greenwave.client import DEFAULT_ADDRESS, Client, ClientError, Status


def text(s: Status) -> str:
    lines = [
        f"{s.algo} on {s.scenario}: {s.episodes_completed} episodes of {s.episodes_target or 'unbounded'}"
        f" ({s.evaluations_completed} evaluations), {s.learner_steps} updates,"
        f" policy v{s.policy_version}, gamma {s.gamma:.3f}{', finished' if s.finished else ''}",
        f"  transitions {s.transitions_received} received, {s.transitions_rejected} rejected;"
        f" replay {s.replay_size}",
        f"  recent evaluation: reward {s.recent_avg_reward:.4f},"
        f" delay change {s.recent_delay_change_pct:+.1f} %",
    ]
    if s.best_policy_version:
        lines.append(
            f"  best: policy v{s.best_policy_version} at episode {s.best_at_episode},"
            f" delay change {s.best_delay_change_pct:+.1f} %"
        )
    for w in s.workers:
        lines.append(
            f"  worker {w.id} ({w.name}): {w.episodes} episodes,"
            f" seen {w.last_seen_s:.1f} s ago, policy lag {w.policy_lag}"
        )
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--learner", default=DEFAULT_ADDRESS, help="the learner's URL or host:port")
    p.add_argument("--token-file", help="file holding the bearer token (else GREENWAVE_TOKEN)")
    p.add_argument("--tls-ca", help="CA certificate (PEM) of the learner's TLS certificate")
    p.add_argument("--json", action="store_true", help="one JSON object per status")
    p.add_argument("--watch", action="store_true", help="keep printing, once per interval")
    p.add_argument("--interval-ms", type=int, default=1000, help="interval for --watch")
    p.add_argument("--count", type=int, default=0, help="with --watch: stop after this many (0: never)")
    args = p.parse_args(argv)

    def show(s: Status) -> None:
        print(json.dumps(s.as_dict()) if args.json else text(s), flush=True)

    try:
        with Client(args.learner, token_file=args.token_file, tls_ca=args.tls_ca) as c:
            if not args.watch:
                show(c.status())
                return 0
            updates = c.watch_status(interval_ms=args.interval_ms)
            for s in itertools.islice(updates, args.count or None):
                show(s)
            updates.close()
    except ClientError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
