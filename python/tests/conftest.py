"""Shared fixtures of the Python tests: the repository, the greenwave binary,
and real learner processes on loopback, killed when a test ends."""

from __future__ import annotations

import importlib.util
import os
import queue
import signal
import subprocess
import sys
import threading
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

# Until greenwave is installed, import it from python/.
if importlib.util.find_spec("greenwave") is None:
    sys.path.insert(0, str(REPO / "python"))


def in_ci() -> bool:
    """Under CI a missing tool fails a test instead of skipping it."""
    return os.environ.get("CI") == "true"


def skip_or_fail(why: str) -> None:
    if in_ci():
        pytest.fail(f"{why} (CI=true)")
    pytest.skip(why)


@pytest.fixture(scope="session")
def greenwave_bin() -> Path:
    """The greenwave binary: $GREENWAVE_BIN, else target/debug/greenwave."""
    path = Path(os.environ.get("GREENWAVE_BIN", REPO / "target" / "debug" / "greenwave"))
    if not path.is_file():
        skip_or_fail(f"{path} does not exist: run `cargo build --bin greenwave` or set GREENWAVE_BIN")
    return path


class LearnerProcess:
    """A running `greenwave learner`; `addr` is the host:port it listens on."""

    def __init__(self, proc: subprocess.Popen, log: Path):
        self.proc = proc
        self.log = log
        self.addr = ""
        self._pump = None

    @property
    def port(self) -> int:
        return int(self.addr.rsplit(":", 1)[1])

    @property
    def url(self) -> str:
        return f"http://{self.addr}"

    def stop(self) -> int:
        """SIGTERM, then the exit code (SIGKILL after 30 s)."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                pass
        return self.kill()

    def kill(self) -> int:
        """SIGKILL unless it has exited; closes its stdout; the exit code."""
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait()
        if self._pump is not None:
            self._pump.join(timeout=10)
        self.proc.stdout.close()
        return self.proc.returncode


def _wait_listening(learner: LearnerProcess, timeout: float) -> None:
    """Reads the learner's stdout until "greenwave learner listening on ADDR"
    and keeps draining it afterwards so that the pipe never fills."""
    lines: "queue.Queue[str | None]" = queue.Queue()

    def pump():
        for line in learner.proc.stdout:
            lines.put(line)
        lines.put(None)

    learner._pump = threading.Thread(target=pump, daemon=True)
    learner._pump.start()
    prefix = "greenwave learner listening on "
    while True:
        try:
            line = lines.get(timeout=timeout)
        except queue.Empty:
            learner.kill()
            raise AssertionError(f"learner did not listen within {timeout} s; see {learner.log}")
        if line is None:
            code = learner.kill()
            raise AssertionError(
                f"learner exited ({code}) before listening:\n{learner.log.read_text()}"
            )
        if line.startswith(prefix):
            learner.addr = line[len(prefix):].strip()
            return


@pytest.fixture
def start_learner(greenwave_bin, tmp_path):
    """Starts `greenwave learner --scenario network-a --listen 127.0.0.1:0`
    plus extra flags, waits until it listens, and returns a LearnerProcess;
    every learner started is killed when the test ends."""
    started = []

    def start(*extra: str, scenario: str = "network-a", timeout: float = 60.0) -> LearnerProcess:
        n = len(started)
        state = tmp_path / f"learner{n}"
        log = tmp_path / f"learner{n}.log"
        env = {k: v for k, v in os.environ.items() if k != "GREENWAVE_TOKEN"}
        env["RUST_LOG"] = "info"
        with open(log, "wb") as err:
            proc = subprocess.Popen(
                [str(greenwave_bin), "learner", "--scenario", scenario,
                 "--listen", "127.0.0.1:0", "--state-dir", str(state), *extra],
                stdout=subprocess.PIPE, stderr=err, env=env, text=True,
            )
        learner = LearnerProcess(proc, log)
        started.append(learner)
        _wait_listening(learner, timeout)
        return learner

    yield start
    for learner in started:
        learner.kill()


@pytest.fixture
def start_worker(greenwave_bin, tmp_path):
    """Starts `greenwave worker --learner URL --name NAME` plus extra flags;
    killed when the test ends."""
    started = []

    def start(url: str, name: str, *extra: str) -> subprocess.Popen:
        log = tmp_path / f"worker-{name}.log"
        env = {k: v for k, v in os.environ.items() if k != "GREENWAVE_TOKEN"}
        with open(log, "wb") as err:
            proc = subprocess.Popen(
                [str(greenwave_bin), "worker", "--learner", url, "--name", name, *extra],
                stdout=subprocess.DEVNULL, stderr=err, env=env,
            )
        started.append(proc)
        return proc

    yield start
    for proc in started:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
