# Build stage: compile chainsight (the AprilTag C library is built from bundled source).
FROM rust:1.95-slim-bookworm AS build
RUN apt-get update && apt-get install -y --no-install-recommends gcc libc6-dev make cmake clang \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
# The whole tree (see .dockerignore): Cargo checks every target the manifest names.
COPY . .
RUN cargo build --release --locked --bin chainsight

# Runtime stage: a slim image, a non-root user, the database on a volume.
FROM debian:bookworm-slim
RUN apt-get update && apt-get install -y --no-install-recommends ca-certificates curl \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --uid 10001 --home-dir /data --create-home chainsight
COPY --from=build /src/target/release/chainsight /usr/local/bin/chainsight
USER chainsight
VOLUME ["/data"]
ENV CHAINSIGHT_LISTEN=0.0.0.0:8080 \
    CHAINSIGHT_DATABASE=/data/chainsight.db
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=3s CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
ENTRYPOINT ["chainsight"]
CMD ["serve"]
