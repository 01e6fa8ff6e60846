# syntax=docker/dockerfile:1
#
# One image for every greenwave process: `docker run IMAGE learner ...`,
# `docker run IMAGE worker ...`, `docker run IMAGE status ...`.
# Build from the repository root:
#   docker build -f deploy/Dockerfile -t greenwave:latest .
#
# The base images are build arguments, and so is where the binary comes from:
#   GREENWAVE_BINARY=source    (default) cargo builds it in a RUST_IMAGE stage;
#   GREENWAVE_BINARY=prebuilt  it is copied from deploy/prebuilt/greenwave in
#                              the build context (a binary built on the host;
#                              no Rust toolchain in any container).
# Air-gapped, from Debian's packages only (what scripts/container-image does):
#   mmdebstrap --variant=minbase bookworm bookworm.tar
#   podman import bookworm.tar greenwave-base:bookworm
#   install -D target/release/greenwave deploy/prebuilt/greenwave
#   podman build -f deploy/Dockerfile --build-arg GREENWAVE_BINARY=prebuilt \
#     --build-arg RUNTIME_IMAGE=greenwave-base:bookworm -t greenwave:latest .
# The runtime stage works on both bases: it installs python3 and its venv
# module from Debian where the base has no python3 (the minbase one), and
# holds no compiler either way.

ARG RUST_IMAGE=rust:1-bookworm
ARG RUNTIME_IMAGE=python:3.11-slim-bookworm
ARG GREENWAVE_BINARY=source

# ---- builder: the release binary, built from the workspace ------------------
FROM ${RUST_IMAGE} AS builder
WORKDIR /src
# The whole workspace: build.rs embeds scenarios/, proto/ carries the wire
# contract, and every member's manifest must be present for a --locked build.
COPY . .
# The registry and target caches survive between builds on the same machine;
# a cache mount is not part of the image, so the binary is copied out of it.
# The release profile keeps line tables (debug = 1); the image takes the
# binary without them, as the prebuilt path does.
RUN --mount=type=cache,target=/usr/local/cargo/registry \
    --mount=type=cache,target=/usr/local/cargo/git \
    --mount=type=cache,target=/src/target \
    cargo build --release --locked -p greenwave \
    && install -D -m 0755 target/release/greenwave /out/greenwave \
    && strip --strip-debug /out/greenwave

# ---- the binary, by GREENWAVE_BINARY ----------------------------------------
FROM builder AS binary-source
# A binary built outside any container; scripts/container-image puts it here
# (deploy/prebuilt/ is not in git). BuildKit and buildah build only the
# stages the target needs, so this path pulls no RUST_IMAGE.
FROM scratch AS binary-prebuilt
COPY deploy/prebuilt/greenwave /out/greenwave
FROM binary-${GREENWAVE_BINARY} AS binary

# ---- runtime: greenwave plus Eclipse SUMO for --backend sumo ----------------
FROM ${RUNTIME_IMAGE} AS runtime
ARG SUMO_VERSION=1.28.0
# greenwave links fontconfig and freetype (the figures' text); the
# eclipse-sumo wheel bundles most of its libraries but links the others from
# the system (X11 and GL for the optional GUI code compiled into sumo).
# tini is PID 1: it passes SIGTERM on to greenwave (a worker, which sets no
# handler, would ignore it as PID 1 and wait out the stop grace period).
# A base without python3 (Debian's minbase) gets Debian's python3 and venv.
RUN apt-get update \
    && apt-get install -y --no-install-recommends \
        ca-certificates libatomic1 libexpat1 libfontconfig1 libfreetype6 \
        libgl1 libstdc++6 libx11-6 libxext6 libxrender1 tini zlib1g \
    && if ! command -v python3 > /dev/null; then \
        apt-get install -y --no-install-recommends python3 python3-venv; fi \
    && apt-get clean \
    && rm -rf /var/lib/apt/lists/* /var/cache/apt/*
# SUMO from PyPI in its own virtual environment, pinned like scripts/setup-sumo.
# /opt/sumo/home names the wheel's SUMO tree without the Python version in
# its path, so the backend runs the sumo binary itself rather than the
# wheel's Python wrapper (one process less per simulation, signals reach it).
# Behind a TLS-inspecting proxy or with a site's own PyPI mirror, pass the CA
# bundle that the host trusts as a build secret (it stays out of the image):
#   --secret id=pip_cert,src=/etc/ssl/certs/ca-certificates.crt
# and the mirror as --build-arg PIP_INDEX_URL=...
ARG PIP_INDEX_URL=https://pypi.org/simple
RUN --mount=type=secret,id=pip_cert \
    if [ -s /run/secrets/pip_cert ]; then export PIP_CERT=/run/secrets/pip_cert; fi \
    && python3 -m venv /opt/sumo \
    && /opt/sumo/bin/pip install --no-cache-dir --disable-pip-version-check \
        "eclipse-sumo==${SUMO_VERSION}" \
    && ln -s "$(/opt/sumo/bin/python -c 'import sumo; print(sumo.SUMO_HOME)')" /opt/sumo/home \
    && SUMO_HOME=/opt/sumo/home /opt/sumo/home/bin/sumo --version > /dev/null
# A fixed uid/gid so Kubernetes' runAsUser/fsGroup and volume owners agree.
RUN groupadd --system --gid 10001 greenwave \
    && useradd --system --uid 10001 --gid greenwave --home-dir /var/lib/greenwave \
        --shell /usr/sbin/nologin greenwave \
    && install -d -o greenwave -g greenwave -m 0750 /var/lib/greenwave /var/cache/greenwave
# Last, so that a new binary rebuilds one layer.
COPY --from=binary /out/greenwave /usr/local/bin/greenwave
# Fails the build where a library the binary links is missing.
RUN greenwave --version

# SUMO_BINARY is where the sumo backend looks first; SUMO_HOME and PROJ_DATA
# are what the wheel's wrapper would set. GREENWAVE_CACHE receives the
# built-in scenarios on first use and `greenwave scenario fetch resco`
# downloads.
ENV SUMO_HOME=/opt/sumo/home \
    SUMO_BINARY=/opt/sumo/home/bin/sumo \
    PROJ_DATA=/opt/sumo/home/data/proj \
    PATH=/opt/sumo/bin:$PATH \
    GREENWAVE_CACHE=/var/cache/greenwave \
    PYTHONDONTWRITEBYTECODE=1 \
    RUST_LOG=info

USER greenwave:greenwave
WORKDIR /var/lib/greenwave
# 50051: gRPC (learner service, grpc.health.v1, reflection); 9090: Prometheus.
EXPOSE 50051 9090
ENTRYPOINT ["/usr/bin/tini", "--", "greenwave"]
CMD ["--help"]
