#!/usr/bin/env bash
# Old and new builds' runtime and vehicle benchmarks alternately, their own counters, ROUNDS rounds:
#   bench/ab_runtime.sh OLD_BIN_DIR NEW_BIN_DIR [ROUNDS]
# OLD_BIN_DIR holds a build whose benchmarks take no exchange-step argument (the 1 ms cases only);
# NEW_BIN_DIR one whose cases end in the exchange step in ms (/1/ and /4/). Run on an idle machine.
set -euo pipefail
old="${1:?usage: ab_runtime.sh OLD_BIN_DIR NEW_BIN_DIR [ROUNDS]}"
new="${2:?usage: ab_runtime.sh OLD_BIN_DIR NEW_BIN_DIR [ROUNDS]}"
rounds="${3:-5}"
figure() { grep -o "$1[^ ]*\|$2=[0-9.k]*" | paste -sd' '; }
for r in $(seq 1 "$rounds"); do
  echo "round $r"
  echo "old $("$old/bench_runtime" --benchmark_filter='TwoCar.*/0/' 2>/dev/null | figure TwoCar realtime_factor)"
  echo "new $("$new/bench_runtime" --benchmark_filter='TwoCar.*/0/1/' 2>/dev/null | figure TwoCar realtime_factor)"
  echo "new $("$new/bench_runtime" --benchmark_filter='TwoCar.*/0/4/' 2>/dev/null | figure TwoCar realtime_factor)"
  echo "old $("$old/bench_runtime" --benchmark_filter='Sweep' 2>/dev/null | figure Sweep scenarios_per_s)"
  echo "new $("$new/bench_runtime" --benchmark_filter='Sweep.*/1/' 2>/dev/null | figure Sweep scenarios_per_s)"
  echo "new $("$new/bench_runtime" --benchmark_filter='Sweep.*/4/' 2>/dev/null | figure Sweep scenarios_per_s)"
  echo "old $("$old/bench_vehicle" 2>/dev/null | figure BM_Vehicle realtime_factor)"
  echo "new $("$new/bench_vehicle" --benchmark_filter='/1/' 2>/dev/null | figure BM_Vehicle realtime_factor)"
  echo "new $("$new/bench_vehicle" --benchmark_filter='/4/' 2>/dev/null | figure BM_Vehicle realtime_factor)"
done
