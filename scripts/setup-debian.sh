#!/usr/bin/env bash
# Installs every Debian 12 package that HandsOn's build, tests and program need.
# Non-interactive and idempotent: packages already installed are skipped, and apt is not
# touched at all when nothing is missing. Runs as root, or through sudo when not root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # core: linear algebra, rigid bodies, kd-trees; devices and CLI: JSON; scenes: Bullet's HACD
  # convex decomposition of non-convex meshes
  libeigen3-dev libbullet-dev libbullet-extras-dev libflann-dev liblz4-dev nlohmann-json3-dev
  # devices: Qt Core/Network/WebSockets (Leap service client), USB discovery, OpenXR loader
  qtbase5-dev libqt5websockets5-dev libusb-1.0-0-dev libopenxr-dev
  # scenes: CAD and scan import (PCL; its CMake config needs hdf5's headers through FLANN);
  # STEP and IGES assemblies through OpenCASCADE 7.6 (XCAF: names, colours, placements)
  libpcl-dev libhdf5-dev
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev libocct-visualization-dev
  # records: Qt SQL with its SQLite and PostgreSQL drivers; the tests start a real PostgreSQL
  # server; the report's charts are VTK's, drawn offscreen under Xvfb
  libqt5sql5-sqlite libqt5sql5-psql postgresql-15 libvtk9-dev libvtk9-qt-dev xvfb xauth
  # the workstation: Qt Widgets with VTK's Qt widget; Qt Linguist for the Chinese translation;
  # its secrets in the system keyring (QtKeychain), and the keyring the tests start (GNOME
  # Keyring's Secret Service in a D-Bus session of their own; secret-tool to look inside)
  qttools5-dev qttools5-dev-tools qtkeychain-qt5-dev gnome-keyring dbus libsecret-tools
  # the tests' certificate authority for the LRS behind TLS
  openssl
  # the experiment's shards as a Slurm job array: a single-node Slurm the tests start (munge
  # for its authentication)
  slurmctld slurmd slurm-client munge
  # a font with the Chinese characters of the translation
  fonts-wqy-microhei
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the OpenXR runtime the tests run against (Monado, built from ../shared/openxr-runtime into
  # the build tree): its build, and Mesa's software Vulkan that its null compositor opens
  libvulkan-dev glslang-tools libudev-dev libbsd-dev libcjson-dev zlib1g-dev mesa-vulkan-drivers
  # the formatting check that runs with the tests
  clang-format-14
  # learning records: HTTP(S) to the LRS (libcurl); the tests' LRS and xAPI validator run on
  # Node.js (npm packages pinned by tests/lrs/package-lock.json, installed below)
  libcurl4-openssl-dev nodejs
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Debian's nodejs comes without npm (NodeSource's has it built in)
if ! command -v npm >/dev/null 2>&1 && ! dpkg-query -W -f='${Status}' npm 2>/dev/null | grep -q "install ok installed"; then
  missing+=(npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian: all ${#packages[@]} packages already installed"
else
  as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      as_root=(sudo)
    else
      echo "setup-debian: missing packages (${missing[*]}) and not root, and sudo is not installed" >&2
      exit 1
    fi
  fi
  echo "setup-debian: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -q
  "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The tests' learning record store and xAPI validator, exactly as the lockfile pins them (as the
# user who runs this, never as root through sudo); skipped when what is installed is that lock
lrs="$(cd "$(dirname "$0")/.." && pwd)/tests/lrs"
if cmp -s "$lrs/package-lock.json" "$lrs/node_modules/.handson-lock" 2>/dev/null; then
  echo "setup-debian: the tests' LRS (tests/lrs) is installed"
else
  echo "setup-debian: npm ci in tests/lrs (the tests' LRS: xapi-statements, xapi-validation)"
  (cd "$lrs" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
  cp "$lrs/package-lock.json" "$lrs/node_modules/.handson-lock"
fi
