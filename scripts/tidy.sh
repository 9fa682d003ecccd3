#!/usr/bin/env bash
# Runs clang-tidy with the repository's .clang-tidy on every src/**/*.cpp (the headers of
# include/spindle and src/ through its HeaderFilterRegex), two files at a time. Exits non-zero on
# any finding and prints the elapsed time. Installs clang-tidy (Debian package) if it is missing.
#
#   scripts/tidy.sh [BUILD_DIR] [FILE...]
#
# BUILD_DIR (default build/release) must hold, or gets, a compile_commands.json; it is
# (re)configured so that files added under src/ since the last configure are in it. With FILE
# arguments only those files are checked.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
start=$(date +%s)

tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
if [ -z "$tidy" ]; then
  packages=(clang-tidy)
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "tidy: installing ${missing[*]}"
    sudo_cmd=()
    [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
    export DEBIAN_FRONTEND=noninteractive
    "${sudo_cmd[@]}" apt-get update -qq
    "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
  tidy=$(command -v clang-tidy-14 || command -v clang-tidy)
fi

build_dir=${1:-build/release}
shift || true
if [ "$build_dir" = build/release ]; then
  cmake --preset release >/dev/null
elif [ -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" >/dev/null
else
  cmake -S . -B "$build_dir" -G Ninja >/dev/null
fi
[ -f "$build_dir/compile_commands.json" ] || { echo "tidy: no $build_dir/compile_commands.json" >&2; exit 2; }

if (($#)); then
  files=("$@")
else
  mapfile -t files < <(find src -name '*.cpp' | sort)
fi

# The compile commands are g++'s: clang must not fail on g++-only warning flags, and the
# compiler warnings it does know (clang-diagnostic-*) count as findings like the checks.
extra=(--extra-arg=-Wno-unknown-warning-option --extra-arg=-Wno-unused-command-line-argument)
log=$(mktemp)
trap 'rm -f "$log"' EXIT

echo "tidy: $("$tidy" --version | grep -o 'version [0-9.]*'), ${#files[@]} files, build dir $build_dir"
status=0
# One clang-tidy per file, two at a time; each file's output is printed in one piece.
printf '%s\0' "${files[@]}" |
  xargs -0 -n1 -P2 sh -c 'out=$("$0" -p "$1" --quiet "$2" "$3" "$4" 2>&1); rc=$?; printf "%s\n" "$out"; exit $((rc ? 1 : 0))' \
    "$tidy" "$build_dir" "${extra[@]}" > "$log" || status=1
# Drop the "N warnings generated." chatter of suppressed (non-project) diagnostics.
grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^$' "$log" || true

# A finding in a header is reported once per file that includes it: count distinct ones.
findings=$({ grep -E '^'"$root"'/[^ ]+:[0-9]+:[0-9]+: (warning|error): ' "$log" || true; } | sort -u | wc -l)
echo "tidy: $findings findings in ${#files[@]} files, $(( $(date +%s) - start )) s"
if ((status)) || ((findings)); then
  exit 1
fi
