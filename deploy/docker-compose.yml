# Two gripmap replicas sharing one PostgreSQL behind nginx, on http://localhost:8080.
#   cp deploy/env.example deploy/.env     # then set its values
#   docker compose -f deploy/docker-compose.yml up --build
name: gripmap

# What both replicas share (a YAML merge below).
x-gripmap: &gripmap
  build:
    context: ..
    dockerfile: Dockerfile
  image: gripmap:local
  # The image's entrypoint is the binary; nginx sets X-Forwarded-For.
  command: ["serve", "--trust-proxy"]
  environment:
    GRIPMAP_ADDR: "0.0.0.0:8080"
    GRIPMAP_DATABASE_URL: "postgres://gripmap:${POSTGRES_PASSWORD:?set it in deploy/.env}@postgres:5432/gripmap"
    GRIPMAP_BOOTSTRAP_ADMIN_TOKEN: "${GRIPMAP_BOOTSTRAP_ADMIN_TOKEN:?set it in deploy/.env}"
    GRIPMAP_THREADS: "2"
    GRIPMAP_LOG_FORMAT: json
  read_only: true
  depends_on:
    postgres:
      condition: service_healthy
  restart: unless-stopped

services:
  gripmap-1:
    <<: *gripmap
  gripmap-2:
    <<: *gripmap

  postgres:
    image: postgres:17-bookworm
    environment:
      POSTGRES_USER: gripmap
      POSTGRES_DB: gripmap
      POSTGRES_PASSWORD: "${POSTGRES_PASSWORD:?set it in deploy/.env}"
    volumes:
      - library:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U gripmap -d gripmap"]
      interval: 5s
      timeout: 3s
      retries: 12
    restart: unless-stopped

  nginx:
    image: nginx:1.28-bookworm
    ports:
      - "8080:80"
    volumes:
      - ./nginx.conf:/etc/nginx/conf.d/default.conf:ro
    depends_on:
      # The image's HEALTHCHECK (curl /healthz) says when a replica is up.
      gripmap-1:
        condition: service_healthy
      gripmap-2:
        condition: service_healthy
    restart: unless-stopped

volumes:
  library:
