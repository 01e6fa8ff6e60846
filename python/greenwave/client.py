"""A client for a running greenwave learner, over gRPC.

It asks what ``greenwave status`` asks, with the same inputs::

    from greenwave.client import Client

    with Client("http://127.0.0.1:50051", token_file="token") as learner:
        print(learner.health())              # "SERVING"
        s = learner.status()                 # a Status
        print(s.episodes_completed, "of", s.episodes_target)
        for s in learner.watch_status(interval_ms=500):
            if s.finished:
                break

The address is the CLI's ``--learner``: ``http://host:port``,
``https://host:port`` or a bare ``host:port`` (read as ``http://``). The
bearer token comes from ``token``, else ``token_file`` (``--token-file``),
else the ``GREENWAVE_TOKEN`` environment variable, and is sent as
``authorization: Bearer <token>`` on every call. With an ``https://``
address the learner's certificate is checked against ``tls_ca`` (a PEM file,
``--tls-ca``) or, without it, the system's roots; its name must match the
address's host.

Every failure is a :class:`ClientError` that names the learner's address and
what went wrong: unreachable, no answer in time, a missing or wrong token, a
TLS mismatch, or a call the learner refused.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator, List, Optional, Union
from urllib.parse import urlsplit

import grpc
from grpc_health.v1 import health_pb2, health_pb2_grpc

from greenwave._proto import greenwave_pb2, greenwave_pb2_grpc

__all__ = [
    "Client",
    "ClientError",
    "DEFAULT_ADDRESS",
    "LEARNER_SERVICE",
    "Status",
    "WorkerStatus",
]

#: The CLI's default ``--learner``.
DEFAULT_ADDRESS = "http://127.0.0.1:50051"

#: The name the learner's health service reports its gRPC service under; the
#: empty name is the server's overall health. Both answer without a token.
LEARNER_SERVICE = "greenwave.v1.Learner"

PathLike = Union[str, "os.PathLike[str]"]


class ClientError(Exception):
    """A call to a learner failed.

    ``address`` is the learner's URL, ``code`` the gRPC status code
    (``grpc.StatusCode``) when the failure came from a call, else ``None``
    (a bad argument, an unreadable file).
    """

    def __init__(self, address: str, message: str, code: Optional[grpc.StatusCode] = None):
        super().__init__(f"learner {address}: {message}")
        self.address = address
        self.message = message
        self.code = code


@dataclass(frozen=True)
class WorkerStatus:
    """One worker in the learner's table (proto ``WorkerStatus``)."""

    id: int
    name: str
    episodes: int
    last_seen_s: float
    policy_lag: int
    transitions: int
    policy_version: int
    backend: str


@dataclass(frozen=True)
class Status:
    """A learner's training status (proto ``Status``), field for field."""

    algo: str
    scenario: str
    episodes_completed: int
    episodes_target: int
    learner_steps: int
    transitions_received: int
    transitions_rejected: int
    replay_size: int
    policy_version: int
    gamma: float
    recent_avg_reward: float
    recent_delay_change_pct: float
    actor_grad_norm: float
    critic_loss: float
    requests_rejected: int
    uptime_s: float
    finished: bool
    evaluations_completed: int
    unauthenticated: int
    best_policy_version: int
    best_at_episode: int
    best_delay_change_pct: float
    best_avg_reward: float
    eval_backend: str
    workers: List[WorkerStatus] = field(default_factory=list)

    @classmethod
    def from_proto(cls, msg: greenwave_pb2.Status) -> "Status":
        values = {
            f.name: getattr(msg, f.name) for f in dataclasses.fields(cls) if f.name != "workers"
        }
        workers = [
            WorkerStatus(**{f.name: getattr(w, f.name) for f in dataclasses.fields(WorkerStatus)})
            for w in msg.workers
        ]
        return cls(workers=workers, **values)

    def as_dict(self) -> dict:
        """The status as plain dicts and lists (workers included), e.g. for JSON."""
        return dataclasses.asdict(self)


def _url(address: str) -> str:
    """``host:port`` → ``http://host:port``, as the CLI reads ``--learner``."""
    return address if "://" in address else f"http://{address}"


def _load_token(url: str, token: Optional[str], token_file: Optional[PathLike]) -> Optional[str]:
    """The token as the CLI finds it: given, else the file, else GREENWAVE_TOKEN."""
    if token is not None:
        source = "token"
    elif token_file is not None:
        source = f"token_file {os.fspath(token_file)}"
        try:
            token = Path(token_file).read_text()
        except OSError as e:
            raise ClientError(url, f"{source}: {e.strerror or e}") from e
    elif "GREENWAVE_TOKEN" in os.environ:
        source = "GREENWAVE_TOKEN"
        token = os.environ["GREENWAVE_TOKEN"]
    else:
        return None
    token = token.strip()
    if not token:
        raise ClientError(url, f"{source}: the token is empty: expected at least one character")
    if not all("!" <= c <= "~" for c in token):
        raise ClientError(
            url,
            f"{source}: the token has spaces or non-ASCII characters: expected printable ASCII",
        )
    return token


class Client:
    """A connection to one learner; also a context manager that closes it.

    Connecting is lazy: nothing touches the network until the first call, and
    each call fails on its own with a :class:`ClientError`. ``timeout`` (in
    seconds) bounds every unary call (``status``, ``health``).
    """

    def __init__(
        self,
        learner: str = DEFAULT_ADDRESS,
        *,
        token: Optional[str] = None,
        token_file: Optional[PathLike] = None,
        tls_ca: Optional[PathLike] = None,
        timeout: float = 10.0,
    ):
        self.url = _url(learner)
        parts = urlsplit(self.url)
        try:
            port = parts.port
        except ValueError:  # not a number, or out of range
            port = None
        if parts.scheme not in ("http", "https") or not parts.hostname or port is None \
                or parts.path not in ("", "/"):
            raise ClientError(
                self.url, "expected an address like http://host:50051, https://host:50051 or host:50051"
            )
        self.tls = parts.scheme == "https"
        self._tls_ca = tls_ca
        self.timeout = timeout
        tok = _load_token(self.url, token, token_file)
        self._had_token = tok is not None
        self._metadata = (("authorization", f"Bearer {tok}"),) if tok else ()

        target = parts.netloc
        if tls_ca is not None and not self.tls:
            raise ClientError(self.url, "tls_ca given but the address is not an https:// URL")
        if self.tls:
            roots = None
            if tls_ca is not None:
                try:
                    roots = Path(tls_ca).read_bytes()
                except OSError as e:
                    raise ClientError(self.url, f"tls_ca {os.fspath(tls_ca)}: {e.strerror or e}") from e
                if b"-----BEGIN CERTIFICATE-----" not in roots:
                    raise ClientError(self.url, f"tls_ca {os.fspath(tls_ca)}: not a PEM certificate")
            self._channel = grpc.secure_channel(target, grpc.ssl_channel_credentials(roots))
        else:
            self._channel = grpc.insecure_channel(target)
        self._learner = greenwave_pb2_grpc.LearnerStub(self._channel)
        self._health = health_pb2_grpc.HealthStub(self._channel)

    def __repr__(self) -> str:
        return f"Client({self.url!r})"

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Closes the channel; watch_status iterators still open end."""
        self._channel.close()

    def status(self) -> Status:
        """The learner's training status now (GetStatus)."""
        try:
            msg = self._learner.GetStatus(
                greenwave_pb2.StatusRequest(), metadata=self._metadata, timeout=self.timeout
            )
        except grpc.RpcError as e:
            raise self._error("GetStatus", e) from e
        return Status.from_proto(msg)

    def watch_status(self, interval_ms: int = 1000) -> Iterator[Status]:
        """The status once per interval (WatchStatus), until the learner stops.

        The learner clamps the interval to 50 ms .. 60 s. Stop early with
        ``break`` (or ``close()`` on the iterator): the stream is cancelled.
        """
        call = self._learner.WatchStatus(
            greenwave_pb2.StatusRequest(interval_ms=interval_ms), metadata=self._metadata
        )
        try:
            for msg in call:
                yield Status.from_proto(msg)
        except grpc.RpcError as e:
            if e.code() == grpc.StatusCode.CANCELLED and self._channel_closed(e):
                return
            raise self._error("WatchStatus", e) from e
        finally:
            call.cancel()

    def health(self, service: str = LEARNER_SERVICE) -> str:
        """The standard health check (grpc.health.v1): "SERVING", "NOT_SERVING", ...

        ``service`` is :data:`LEARNER_SERVICE` by default; ``""`` asks for
        the server's overall health. A name the learner does not serve is a
        :class:`ClientError` with code ``NOT_FOUND``.
        """
        try:
            reply = self._health.Check(
                health_pb2.HealthCheckRequest(service=service),
                metadata=self._metadata,
                timeout=self.timeout,
            )
        except grpc.RpcError as e:
            raise self._error(f"health check of {service!r}", e) from e
        return health_pb2.HealthCheckResponse.ServingStatus.Name(reply.status)

    @staticmethod
    def _channel_closed(e: grpc.RpcError) -> bool:
        return "channel closed" in (e.details() or "").lower()

    def _error(self, what: str, e: grpc.RpcError) -> ClientError:
        """A ClientError that says in words what a failed call means."""
        code = e.code()
        details = e.details() or ""
        low = details.lower()
        if code == grpc.StatusCode.UNAUTHENTICATED:
            if self._had_token:
                hint = "the learner refused the bearer token (wrong token?)"
            else:
                hint = (
                    "the learner needs a bearer token and none was given "
                    "(token=, token_file= or GREENWAVE_TOKEN)"
                )
            msg = f"{what}: {hint}: {details}"
        elif code == grpc.StatusCode.DEADLINE_EXCEEDED:
            msg = f"{what}: no answer within {self.timeout:g} s"
        elif code == grpc.StatusCode.UNAVAILABLE:
            if "wrong_version_number" in low:
                msg = (
                    f"{what}: TLS handshake failed: the learner does not serve TLS there "
                    f"(use an http:// address, or start it with --tls-cert/--tls-key): {details}"
                )
            elif any(w in low for w in ("ssl", "tls", "handshake", "certificate", "peer name")):
                msg = (
                    f"{what}: TLS handshake failed: the learner's certificate is not signed by "
                    f"{'tls_ca' if self._tls_ca else 'a CA of the system roots (pass tls_ca)'} "
                    f"or not issued for this host: {details}"
                )
            elif not self.tls and any(
                w in low for w in ("socket closed", "connection reset", "frame", "protocol", "eof")
            ):
                msg = (
                    f"{what}: the learner closed the plain-text connection "
                    f"(if it serves TLS, use an https:// address and tls_ca): {details}"
                )
            else:
                msg = f"{what}: unreachable (is a learner listening there?): {details}"
        else:
            msg = f"{what} failed with {code.name}: {details}"
        return ClientError(self.url, msg, code)
