"""greenwave.client against real learner processes: status, the status
stream, health, bearer tokens, TLS, and failures that say what went wrong.
Also: the committed stubs are what the proto generates today."""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from greenwave._proto import greenwave_pb2
from greenwave.client import LEARNER_SERVICE, Client, ClientError, Status, WorkerStatus

REPO = Path(__file__).resolve().parents[2]
TOKEN = "s3cret-token"


@pytest.fixture
def token_file(tmp_path) -> Path:
    p = tmp_path / "token"
    p.write_text(TOKEN + "\n")
    return p


@pytest.fixture
def no_env_token(monkeypatch):
    monkeypatch.delenv("GREENWAVE_TOKEN", raising=False)


@pytest.fixture(scope="module")
def tls_certs(tmp_path_factory) -> dict:
    """A test CA, a server certificate for localhost and 127.0.0.1 it signed
    (as tests/tls.rs makes them), and a second CA that signed nothing."""
    if shutil.which("openssl") is None:
        why = "openssl is not installed (Debian package openssl)"
        if os.environ.get("CI") == "true":
            pytest.fail(why)
        pytest.skip(why)
    d = tmp_path_factory.mktemp("tls")

    def openssl(*args: str) -> None:
        out = subprocess.run(["openssl", *args], cwd=d, capture_output=True, text=True)
        assert out.returncode == 0, f"openssl {args}: {out.stderr}"

    openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", "ca.key",
            "-out", "ca.pem", "-days", "2", "-subj", "/CN=greenwave test CA")
    openssl("req", "-newkey", "rsa:2048", "-nodes", "-keyout", "server.key",
            "-out", "server.csr", "-subj", "/CN=localhost")
    (d / "san.ext").write_text("subjectAltName=DNS:localhost,IP:127.0.0.1\n")
    openssl("x509", "-req", "-in", "server.csr", "-CA", "ca.pem", "-CAkey", "ca.key",
            "-CAcreateserial", "-out", "server.pem", "-days", "2", "-extfile", "san.ext")
    openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", "other.key",
            "-out", "other-ca.pem", "-days", "2", "-subj", "/CN=another CA")
    return {"ca": d / "ca.pem", "cert": d / "server.pem", "key": d / "server.key",
            "other_ca": d / "other-ca.pem"}


def free_port() -> int:
    """A loopback port nothing listens on (bound, then released)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_status_has_the_runs_fields(start_learner, no_env_token):
    learner = start_learner("--algo", "dqn", "--episodes", "7")
    # A bare host:port reads as http://, as with `greenwave status --learner`.
    with Client(learner.addr) as c:
        assert c.url == learner.url
        s = c.status()
    assert isinstance(s, Status)
    assert s.scenario == "network-a"
    assert s.algo == "dqn"
    assert (s.episodes_completed, s.episodes_target, s.evaluations_completed) == (0, 7, 0)
    assert s.transitions_received == 0 and s.workers == []
    assert not s.finished
    assert s.uptime_s >= 0.0
    d = s.as_dict()
    assert d["scenario"] == "network-a" and d["workers"] == []
    json.dumps(d)


def test_status_dataclasses_hold_every_proto_field():
    for cls, msg in ((Status, greenwave_pb2.Status), (WorkerStatus, greenwave_pb2.WorkerStatus)):
        assert {f.name for f in dataclasses.fields(cls)} == set(msg.DESCRIPTOR.fields_by_name), (
            f"{cls.__name__} and proto {msg.DESCRIPTOR.name} differ"
        )


def test_watch_status_follows_a_worker_to_the_end_of_the_run(
    start_learner, start_worker, no_env_token
):
    learner = start_learner("--episodes", "2")
    with Client(learner.url) as c:
        first = next(iter(c.watch_status(interval_ms=100)))
        assert first.scenario == "network-a" and first.episodes_target == 2
        start_worker(learner.url, "py-worker")
        seen = []
        for s in c.watch_status(interval_ms=100):
            seen.append(s)
            if s.finished or len(seen) > 600:
                break
    last = seen[-1]
    assert last.finished, f"the run did not finish in {len(seen)} updates: {last}"
    assert last.episodes_completed == 2
    assert last.transitions_received >= 30
    assert [w.name for w in last.workers] == ["py-worker"]
    assert last.workers[0].episodes == 2
    assert [s.uptime_s for s in seen] == sorted(s.uptime_s for s in seen)


def test_watch_status_ends_when_the_learner_stops_or_the_client_closes(
    start_learner, no_env_token
):
    learner = start_learner()
    with Client(learner.url) as c:
        updates = c.watch_status(interval_ms=50)
        next(updates)
        c2 = Client(learner.url)
        following = c2.watch_status(interval_ms=50)
        next(following)
        c2.close()
        assert list(following) == []
        assert learner.stop() == 0
        list(updates)  # ends without an error


def test_a_learner_that_does_not_answer_times_out(no_env_token):
    # Accepts connections (the kernel's backlog) and never speaks HTTP/2.
    with socket.socket() as mute:
        mute.bind(("127.0.0.1", 0))
        mute.listen(8)
        url = f"http://127.0.0.1:{mute.getsockname()[1]}"
        with pytest.raises(ClientError) as e:
            Client(url, timeout=0.5).status()
    assert e.value.code.name == "DEADLINE_EXCEEDED"
    assert url in str(e.value) and "no answer within 0.5 s" in str(e.value), str(e.value)


def test_health_is_serving_for_the_learner_and_the_server(start_learner, token_file):
    learner = start_learner("--token-file", str(token_file))
    # Health checks answer without a token.
    with Client(learner.url) as c:
        assert c.health() == "SERVING"
        assert c.health(LEARNER_SERVICE) == "SERVING"
        assert c.health("") == "SERVING"
        with pytest.raises(ClientError) as e:
            c.health("greenwave.v1.Nothing")
    assert e.value.code.name == "NOT_FOUND"
    assert learner.url in str(e.value) and "greenwave.v1.Nothing" in str(e.value)


def test_tokens_are_sent_and_refusals_say_why(start_learner, token_file, monkeypatch):
    monkeypatch.delenv("GREENWAVE_TOKEN", raising=False)
    learner = start_learner("--token-file", str(token_file))
    url = learner.url

    with pytest.raises(ClientError) as e:
        Client(url).status()
    msg = str(e.value)
    assert e.value.code.name == "UNAUTHENTICATED" and e.value.address == url
    assert url in msg and "needs a bearer token" in msg and "missing bearer token" in msg, msg

    with pytest.raises(ClientError) as e:
        Client(url, token="s3cret-tokex").status()
    msg = str(e.value)
    assert e.value.code.name == "UNAUTHENTICATED"
    assert url in msg and "refused the bearer token" in msg and "wrong bearer token" in msg, msg

    with pytest.raises(ClientError) as e:
        next(Client(url, token="s3cret-tokex").watch_status())
    assert e.value.code.name == "UNAUTHENTICATED" and "WatchStatus" in str(e.value)

    # The right token, from each place the CLI takes it.
    assert Client(url, token=TOKEN).status().scenario == "network-a"
    assert Client(url, token_file=token_file).status().scenario == "network-a"
    monkeypatch.setenv("GREENWAVE_TOKEN", TOKEN)
    with Client(url) as c:
        s = next(c.watch_status(interval_ms=50))
    assert s.unauthenticated >= 3, s


def test_bad_tokens_are_refused_before_any_call(tmp_path, no_env_token):
    for token, why in (("", "empty"), ("two words", "printable ASCII"), ("naïve", "printable ASCII")):
        with pytest.raises(ClientError, match=why):
            Client("127.0.0.1:1", token=token)
    with pytest.raises(ClientError, match="token_file .*missing"):
        Client("127.0.0.1:1", token_file=tmp_path / "missing")


def test_an_unreachable_learner_is_named(no_env_token):
    url = f"http://127.0.0.1:{free_port()}"
    c = Client(url, timeout=5)
    for call in (c.status, c.health, lambda: next(c.watch_status())):
        with pytest.raises(ClientError) as e:
            call()
        msg = str(e.value)
        assert url in msg and "unreachable" in msg, msg
        assert e.value.code.name == "UNAVAILABLE"
    c.close()


def test_bad_addresses_are_refused(no_env_token):
    for address in ("ftp://127.0.0.1:50051", "http://127.0.0.1", "127.0.0.1:port",
                    "http://127.0.0.1:50051/x", "http://:50051"):
        with pytest.raises(ClientError) as e:
            Client(address)
        assert address in str(e.value)


def test_tls_with_the_learners_ca(start_learner, tls_certs, no_env_token):
    learner = start_learner("--tls-cert", str(tls_certs["cert"]), "--tls-key", str(tls_certs["key"]))
    https = f"https://localhost:{learner.port}"
    with Client(https, tls_ca=tls_certs["ca"]) as c:
        assert c.status().scenario == "network-a"
        assert c.health() == "SERVING"
        assert next(c.watch_status(interval_ms=50)).scenario == "network-a"

    # Plain text against a TLS learner.
    with pytest.raises(ClientError) as e:
        Client(learner.url).status()
    assert learner.url in str(e.value) and "https://" in str(e.value), str(e.value)
    # A CA that did not sign the learner's certificate, and the system roots.
    for kw in ({"tls_ca": tls_certs["other_ca"]}, {}):
        with pytest.raises(ClientError) as e:
            Client(https, **kw).status()
        assert https in str(e.value) and "TLS handshake failed" in str(e.value), str(e.value)
    # tls_ca only goes with https://, as the CLI's --tls-ca.
    with pytest.raises(ClientError, match="not an https:// URL"):
        Client(learner.url, tls_ca=tls_certs["ca"])


def test_tls_against_a_plain_text_learner(start_learner, tls_certs, no_env_token):
    learner = start_learner()
    https = f"https://127.0.0.1:{learner.port}"
    with pytest.raises(ClientError) as e:
        Client(https, tls_ca=tls_certs["ca"]).status()
    assert https in str(e.value) and "does not serve TLS" in str(e.value), str(e.value)


def test_the_example_prints_a_learners_status(start_learner, token_file, no_env_token):
    learner = start_learner("--token-file", str(token_file))
    example = REPO / "python" / "examples" / "learner_status.py"
    run = lambda *args: subprocess.run(  # noqa: E731
        [sys.executable, str(example), *args], capture_output=True, text=True, timeout=60,
        env={**os.environ, "PYTHONPATH": str(REPO / "python")},
    )
    out = run("--learner", learner.url, "--token-file", str(token_file))
    assert out.returncode == 0, out.stderr
    assert "ddpg on network-a: 0 episodes" in out.stdout, out.stdout
    out = run("--learner", learner.url, "--token-file", str(token_file), "--json",
              "--watch", "--interval-ms", "50", "--count", "2")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert len(lines) == 2 and all(json.loads(l)["scenario"] == "network-a" for l in lines)
    out = run("--learner", learner.url)
    assert out.returncode == 1 and "needs a bearer token" in out.stderr, out.stderr
    assert "Traceback" not in out.stderr


def test_committed_stubs_match_the_proto(tmp_path):
    """scripts/gen-python-proto into a temporary folder gives the committed stubs."""
    subprocess.run(
        ["bash", str(REPO / "scripts" / "gen-python-proto"), str(tmp_path)],
        check=True, env={**os.environ, "PYTHON": sys.executable},
    )
    committed = REPO / "python" / "greenwave" / "_proto"
    for name in ("greenwave_pb2.py", "greenwave_pb2_grpc.py"):
        assert (tmp_path / name).read_text() == (committed / name).read_text(), (
            f"{committed / name} is not what proto/greenwave.proto generates: "
            "run scripts/gen-python-proto and commit the result"
        )
