#!/usr/bin/env bash
# Idempotent setup: Debian packages, then the project virtual environment with host/ editable.
set -euo pipefail
packages="$1"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "blobtrack setup: missing Debian packages:$missing" >&2
    echo "run as root:  sudo apt-get update && sudo apt-get install -y$missing" >&2
    exit 1
  fi
  echo "blobtrack setup: installing$missing"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
fi
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -e "host[dev]"
echo "blobtrack setup: done"
