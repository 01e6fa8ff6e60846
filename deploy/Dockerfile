# syntax=docker/dockerfile:1
#
# One image for every greenwave process: `docker run IMAGE learner ...`,
# `docker run IMAGE worker ...`, `docker run IMAGE status ...`.
# Build from the repository root:
#   docker build -f deploy/Dockerfile -t greenwave:latest .

ARG RUST_IMAGE=rust:1-bookworm
ARG RUNTIME_IMAGE=python:3.11-slim-bookworm

# ---- builder: the release binary --------------------------------------------
FROM ${RUST_IMAGE} AS builder
WORKDIR /src
# The whole workspace: build.rs embeds scenarios/, proto/ carries the wire
# contract, and every member's manifest must be present for a --locked build.
COPY . .
# The registry and target caches survive between builds on the same machine;
# a cache mount is not part of the image, so the binary is copied out of it.
RUN --mount=type=cache,target=/usr/local/cargo/registry \
    --mount=type=cache,target=/usr/local/cargo/git \
    --mount=type=cache,target=/src/target \
    cargo build --release --locked -p greenwave \
    && install -D -m 0755 target/release/greenwave /out/greenwave

# ---- runtime: greenwave plus Eclipse SUMO for --backend sumo ----------------
FROM ${RUNTIME_IMAGE} AS runtime
ARG SUMO_VERSION=1.28.0
# The eclipse-sumo wheel bundles most of its libraries but links these from
# the system (X11 and GL for the optional GUI code compiled into sumo).
RUN apt-get update \
    && apt-get install -y --no-install-recommends \
        ca-certificates libatomic1 libexpat1 libgl1 libstdc++6 \
        libx11-6 libxext6 libxrender1 zlib1g \
    && rm -rf /var/lib/apt/lists/*
# SUMO from PyPI in its own virtual environment, pinned like scripts/setup-sumo.
# /opt/sumo/home names the wheel's SUMO tree without the Python version in
# its path, so the backend runs the sumo binary itself rather than the
# wheel's Python wrapper (one process less per simulation, signals reach it).
RUN python -m venv /opt/sumo \
    && /opt/sumo/bin/pip install --no-cache-dir --disable-pip-version-check \
        "eclipse-sumo==${SUMO_VERSION}" \
    && ln -s "$(/opt/sumo/bin/python -c 'import sumo; print(sumo.SUMO_HOME)')" /opt/sumo/home \
    && SUMO_HOME=/opt/sumo/home /opt/sumo/home/bin/sumo --version > /dev/null
COPY --from=builder /out/greenwave /usr/local/bin/greenwave

# A fixed uid/gid so Kubernetes' runAsUser/fsGroup and volume owners agree.
RUN groupadd --system --gid 10001 greenwave \
    && useradd --system --uid 10001 --gid greenwave --home-dir /var/lib/greenwave \
        --shell /usr/sbin/nologin greenwave \
    && install -d -o greenwave -g greenwave -m 0750 /var/lib/greenwave /var/cache/greenwave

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
ENTRYPOINT ["greenwave"]
CMD ["--help"]
