#!/usr/bin/env bash
# Installs the Debian 12 packages agvroute needs to build, test and draw figures.
# Safe to run again: it installs only what is missing.
set -euo pipefail
packages=(build-essential cmake pkg-config git ccache
  coinor-libcbc-dev coinor-cbc nlohmann-json3-dev libcli11-dev libfmt-dev
  libtinyxml2-dev libgtest-dev libgmock-dev libbenchmark-dev python3 python3-matplotlib time
  libpaho-mqttpp-dev libpaho-mqtt-dev mosquitto libopenmpi-dev openmpi-bin glpk-utils)
if [ "${AGVROUTE_WITH_BROWSER:-1}" = 1 ]; then packages+=(chromium); fi
# Node.js drives Chromium in the replay viewer's end-to-end test (tests/e2e); a node that is
# already on the PATH (NodeSource, nvm) is used as it is.
if [ "${AGVROUTE_WITH_BROWSER:-1}" = 1 ]; then
  command -v node >/dev/null || packages+=(nodejs)
  command -v npm >/dev/null || packages+=(npm)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# The end-to-end test's npm package (playwright-core, pinned by package-lock.json). It downloads
# no browser: the test drives Debian's chromium.
e2e_dir="$(cd "$(dirname "$0")/.." && pwd)/tests/e2e"
if [ "${AGVROUTE_WITH_BROWSER:-1}" = 1 ] && [ ! -d "$e2e_dir/node_modules" ]; then
  echo "setup: npm ci in tests/e2e" >&2
  (cd "$e2e_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi
