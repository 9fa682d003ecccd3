#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang 14, ASan + UBSan) and runs each for a bounded
# time on a copy of its seed corpus. Usage:
#
#   scripts/fuzz.sh [seconds_per_target] [target ...]      # default 30 s, all targets
#
# Targets: urdf submechanism_yaml smurf vector_parse csv_table. Every target first replays its
# kept regression inputs (fuzz/regressions/<target>/), then fuzzes. The committed corpus is never
# written: the run works on build/fuzz/run/<target>/corpus. Exits non-zero if any target reports
# a crash, a leak, a timeout (> 10 s for one input) or runs out of memory (> 2048 MB); the input is
# kept as build/fuzz/run/<target>/crash-* (or leak-*, timeout-*, oom-*). Installs clang-14 and
# libclang-rt-14-dev with apt-get if missing. See docs/fuzzing.md.
#
# Long runs: FUZZ_RUNS=1000000 scripts/fuzz.sh 0 [target ...] stops each target after that many
# executions instead of after a time (0 = no time limit). FUZZ_SKIP_BUILD=1 uses the built targets.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-30}
shift || true
case "$seconds" in '' | *[!0-9]*) echo "fuzz: seconds_per_target must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
all_targets=(urdf submechanism_yaml smurf vector_parse csv_table)
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")

packages=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "fuzz: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

start=$SECONDS
if [ "${FUZZ_SKIP_BUILD:-0}" != 1 ]; then
  cmake --preset fuzz >/dev/null
  nice cmake --build --preset fuzz --target spindle_fuzzers
  echo "fuzz: build took $((SECONDS - start)) s"
fi
limits=(-max_total_time="$seconds")
[ -n "${FUZZ_RUNS:-}" ] && limits+=(-runs="$FUZZ_RUNS")

dict_of() {
  case "$1" in
    urdf) echo fuzz/urdf.dict ;;
    submechanism_yaml | smurf) echo fuzz/yaml.dict ;;
    *) echo fuzz/vector.dict ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
summary=()
for t in "${targets[@]}"; do
  bin=build/fuzz/fuzz/bin/fuzz_$t
  if [ ! -x "$bin" ]; then
    echo "fuzz: no target '$t' (have: ${all_targets[*]})" >&2
    failed+=("$t")
    continue
  fi
  run=${FUZZ_RUN_DIR:-build/fuzz/run}/$t
  rm -rf "$run"
  mkdir -p "$run/corpus"
  cp fuzz/corpus/"$t"/* "$run/corpus/"
  log=$run/log.txt

  # 1. The kept regression inputs, each run once.
  if compgen -G "fuzz/regressions/$t/*" >/dev/null; then
    if ! "$bin" -timeout=10 -rss_limit_mb=2048 fuzz/regressions/"$t"/* >"$run/regressions.txt" 2>&1; then
      echo "fuzz: $t: a regression input fails again:" >&2
      tail -n 40 "$run/regressions.txt" >&2
      failed+=("$t")
      continue
    fi
  fi

  # 2. Bounded fuzzing on the copy of the corpus.
  status=0
  t0=$SECONDS
  nice "$bin" "${limits[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -dict="$(dict_of "$t")" -artifact_prefix="$run/" -print_final_stats=1 "$run/corpus" >"$log" 2>&1 || status=$?
  elapsed=$((SECONDS - t0))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -Eo 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -n 1 || true)
  artifacts=$(find "$run" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'leak-*' -o -maxdepth 1 -name 'timeout-*' -o -maxdepth 1 -name 'oom-*' | tr '\n' ' ')
  line=$(printf '%-18s %10s executions in %5s s  %s' "$t" "${execs:-?}" "$elapsed" "$cov")
  if [ "$status" -ne 0 ] || [ -n "$artifacts" ]; then
    echo "fuzz: $t FAILED (exit $status) ${artifacts}" >&2
    grep -E -A 30 '==ERROR|ERROR: libFuzzer|runtime error|deadly signal|expectation failed|terminate called' "$log" | head -n 60 >&2 || tail -n 40 "$log" >&2
    failed+=("$t")
    line="$line  FAILED"
  fi
  summary+=("$line")
  echo "fuzz: $line"
done

echo
echo "fuzz: summary ($((SECONDS - start)) s in total)"
for l in "${summary[@]}"; do echo "  $l"; done
if ((${#failed[@]})); then
  echo "fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
