#!/usr/bin/env bash
# Installs everything msf needs on a fresh Debian 12 machine with Python 3.11:
# the system libraries (MuJoCo's offscreen GL, open3d's libusb, OpenMP, Xvfb for
# the viewer's test) and a virtual environment in .venv with the package, its
# test tools and ray.
# Safe to run again: it skips what is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

system_packages=(libusb-1.0-0 libosmesa6 libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libgomp1 xvfb)
missing=()
for p in "${system_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "install.sh: installing system libraries: ${missing[*]}" >&2
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

python=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    if ! "$python" -m venv .venv 2>/dev/null; then
        # Debian's python3 ships venv separately.
        rm -rf .venv
        sudo=""
        [ "$(id -u)" -eq 0 ] || sudo="sudo"
        $sudo apt-get update -qq
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends python3-venv >/dev/null
        "$python" -m venv .venv
    fi
fi
# The ray extra: msf eval --ray, whose test runs a local Ray cluster.
.venv/bin/python -m pip install -q -e ".[dev]" -e ".[ray]"
echo "install.sh: ready (.venv/bin/msf)" >&2
