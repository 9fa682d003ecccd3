#!/usr/bin/env bash
# Builds spindle's API reference (HTML) from the public headers with doxygen, installing the Debian
# package if it is missing. Fails on any doxygen warning (docs/Doxyfile: WARN_AS_ERROR), after
# printing them all.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! dpkg-query -W -f='${Status}' doxygen 2>/dev/null | grep -q "install ok installed"; then
  echo "docs: installing doxygen"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends doxygen
fi

# Start clean so that pages of removed headers do not survive.
rm -rf build/docs/html
mkdir -p build/docs
log=build/docs/warnings.log
rc=0
doxygen docs/Doxyfile 2>"$log" || rc=$?
# Also fail on a non-empty log, should a doxygen exit 0 despite warnings.
if [ "$rc" -ne 0 ] || [ -s "$log" ]; then
  cat "$log" >&2
  echo "docs: doxygen failed (exit $rc) with $(grep -c . "$log" || true) warning line(s); also in $log" >&2
  exit 1
fi
echo "docs: API reference in $(pwd)/build/docs/html/index.html"
