# syntax=docker/dockerfile:1
# Build: the same cargo build CI runs, in the official Rust image.
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock build.rs ./
COPY .cargo ./.cargo
COPY src ./src
COPY benches ./benches
COPY presets ./presets
COPY migrations ./migrations
COPY tyres ./tyres
COPY static ./static
COPY openapi.yaml ./
RUN cargo build --release --locked --bin gripmap

# Run: a small Debian image, a non-root user, the one binary (the page, the presets
# and the tyre library are embedded in it).
FROM debian:bookworm-slim
RUN apt-get update \
    && apt-get install -y --no-install-recommends curl=7.88.* ca-certificates=20230311* \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --uid 10001 --no-create-home gripmap
COPY --from=build /src/target/release/gripmap /usr/local/bin/gripmap
USER 10001
ENV GRIPMAP_ADDR=0.0.0.0:8080
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
    CMD ["curl", "-fsS", "http://127.0.0.1:8080/healthz"]
ENTRYPOINT ["/usr/local/bin/gripmap"]
CMD ["serve"]
