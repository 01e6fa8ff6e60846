# greenwave on one Docker host: one learner, N workers.
#
#   openssl rand -hex 32 > deploy/greenwave_token
#   docker compose -f deploy/docker-compose.yml up -d --build --scale worker=4
#
# Every process reads the same token from the `greenwave_token` secret; the
# learner's state lives on the `learner-state` volume and survives `down`
# (only `down -v` deletes it).

name: greenwave

x-image: &image
  image: ${GREENWAVE_IMAGE:-greenwave:latest}
  # Both services name the same build, so whichever compose builds first
  # produces the image the other one runs.
  build:
    context: ..
    dockerfile: deploy/Dockerfile

services:
  learner:
    <<: *image
    command:
      - learner
      - --scenario
      - ${GREENWAVE_SCENARIO:-network-a}
      - --algo
      - ${GREENWAVE_ALGO:-ddpg}
      - --listen
      - 0.0.0.0:50051
      - --state-dir
      - /var/lib/greenwave
      - --token-file
      - /run/secrets/greenwave_token
      - --metrics-listen
      - 0.0.0.0:9090
    secrets:
      - greenwave_token
    volumes:
      - learner-state:/var/lib/greenwave
    ports:
      # gRPC for workers on other machines and `greenwave status`.
      - "${GREENWAVE_GRPC_PORT:-50051}:50051"
      # Prometheus /metrics.
      - "${GREENWAVE_METRICS_PORT:-9090}:9090"
    healthcheck:
      # The image carries no grpc_health_probe; GetStatus answering proves
      # the learner serves (it needs the token, as every learner RPC does).
      test:
        - CMD
        - greenwave
        - status
        - --learner
        - http://127.0.0.1:50051
        - --token-file
        - /run/secrets/greenwave_token
        - --json
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 30s
    # SIGTERM lets the learner flush its store before it stops.
    stop_grace_period: 30s
    restart: unless-stopped

  worker:
    <<: *image
    command:
      - worker
      - --learner
      - http://learner:50051
      - --token-file
      - /run/secrets/greenwave_token
    secrets:
      - greenwave_token
    depends_on:
      learner:
        condition: service_healthy
    # Workers are interchangeable and hold no state: scale with
    # `docker compose up -d --scale worker=N`. podman-compose reads replicas
    # only with the mode named (the Compose default, stated).
    deploy:
      mode: replicated
      replicas: 2
    stop_grace_period: 10s
    restart: unless-stopped

secrets:
  greenwave_token:
    # Not in git (deploy/.gitignore); create it before `up`.
    file: ./greenwave_token

volumes:
  learner-state:
