#!/bin/sh
# Runs a command with a system keyring of its own: inside `dbus-run-session`, GNOME Keyring's
# Secret Service started and its login keyring unlocked, in a temporary home (issue 37: the
# workstation's secrets). Usage: dbus-run-session -- sh with-keyring.sh COMMAND [ARGS...]
set -eu
home=$(mktemp -d)
# the daemon ends with the D-Bus session; stopped here too when it says its process id
trap 'if [ -n "${GNOME_KEYRING_PID:-}" ]; then kill "$GNOME_KEYRING_PID" 2>/dev/null || true; fi; rm -rf "$home"' EXIT
export HOME="$home" XDG_DATA_HOME="$home/data" XDG_RUNTIME_DIR="$home/run"
mkdir -p "$XDG_DATA_HOME" "$XDG_RUNTIME_DIR"
chmod 700 "$XDG_RUNTIME_DIR"
eval "$(printf 'test-keyring' | gnome-keyring-daemon --unlock --components=secrets)"
export GNOME_KEYRING_CONTROL
export HANDSON_TEST_KEYRING=running
"$@"
