# AuRA on ROS 1, from Debian's own ROS packages.
#   docker build -f docker/Dockerfile -t aura .
#   docker run --rm aura                 # ./aura demo
#   docker run --rm aura ./aura test
FROM debian:bookworm

ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8
RUN apt-get update && apt-get install -y --no-install-recommends ca-certificates sudo \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /aura
# The package list lives in ./aura; copy it alone first so the apt layer is cached.
COPY aura /aura/aura
RUN apt-get update && ./aura setup && rm -rf /var/lib/apt/lists/*

COPY . /aura
RUN ./aura build

CMD ["./aura", "demo"]
