#!/usr/bin/env bash
# Installs every Debian 12 package tandem needs to build, test, fuzz and benchmark.
# Idempotent: packages already present are left alone, and apt-get update runs only
# when something is missing. Needs root (or sudo).
set -euo pipefail

packages=(
  # toolchain and build
  build-essential cmake ninja-build ccache pkg-config git python3
  clang-14 libfuzzer-14-dev libclang-rt-14-dev clang-format
  # libraries (DESIGN.md "Dependencies")
  libbullet-dev libeigen3-dev libosmesa6-dev libassimp-dev liboctomap-dev
  libpcl-dev libtinyxml2-dev nlohmann-json3-dev libcurl4-openssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev libsqlite3-dev sqlite3
  # the site-wide Global Blackboard (libpq) and the server its tests start
  libpq-dev postgresql
  liburdfdom-dev libcli11-dev libpng-dev libcpp-httplib-dev
  # the report opened in a real browser by the tests (headless)
  chromium
  # whole-program timings
  time
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
