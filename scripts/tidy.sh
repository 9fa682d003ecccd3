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
# Eigen's product and solve temporaries (ei_declare_aligned_stack_constructed_variable) take
# alloca below EIGEN_STACK_ALLOCATION_LIMIT and aligned_malloc above it, and evaluate the
# caller's buffer pointer twice; on the malloc branch the analyzer lets the two evaluations
# disagree (null, then not), an infeasible path on which it reports leaks and garbage reads in
# Eigen's headers. With the limit at the largest size_t it analyses the alloca branch only; the
# analysed spindle code is the same, and the build itself keeps Eigen's default.
extra+=("--extra-arg=-DEIGEN_STACK_ALLOCATION_LIMIT=(~0UL)")
log=$(mktemp)
trap 'rm -f "$log"' EXIT

echo "tidy: $("$tidy" --version | grep -o 'version [0-9.]*'), ${#files[@]} files, build dir $build_dir"
status=0
# One clang-tidy per file, two at a time; each file's output is printed in one piece.
# sh -c gets: the clang-tidy binary ($0), the build dir ($1), the extra arguments, the file (last).
printf '%s\0' "${files[@]}" |
  xargs -0 -n1 -P2 sh -c 'b=$1; shift; out=$("$0" -p "$b" --quiet "$@" 2>&1); rc=$?; printf "%s\n" "$out"; exit $((rc ? 1 : 0))' \
    "$tidy" "$build_dir" "${extra[@]}" > "$log" || status=1
# Drop the "N warnings generated." chatter of suppressed (non-project) diagnostics.
grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^$' "$log" || true

# A finding in a header is reported once per file that includes it: count distinct ones. Those
# located in a system header (an analyzer path from spindle's code into Eigen) fail the run as
# well, so they are counted too.
findings=$({ grep -E '^/[^ ]+:[0-9]+:[0-9]+: (warning|error): ' "$log" || true; } | sort -u | wc -l)
echo "tidy: $findings findings in ${#files[@]} files, $(( $(date +%s) - start )) s"
if ((status)) || ((findings)); then
  exit 1
fi
