#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Stage x N table and the fitted exponent of end-to-end time against N*band.
#   tests/benchmarks/scaling.sh MOTIONCUTS_CLI SHARED_DATA_DIR [REPEATS]
# Long clips are splices of subject 118's jumps (one skeleton), at 30 fps working rate.
set -euo pipefail
cli=$1
data=$2
repeats=${3:-3}
splice_dir="$data/cmu/other/118"
printf '%-9s %-8s %-7s %10s %10s %10s %10s %10s %10s %8s\n' "working" "sigma_s" "band" "features" "w" "W" "exact" "e2e" "sigma_chg" "peak_MB"
rows=()
for working in 1000 5000 20000 60000; do
  for sigma in 0.5 5 20; do
    frames=$((working * 4))
    out=$("$cli" bench --splice "$splice_dir" --frames "$frames" --sigma-seconds "$sigma" --k 10 --repeats "$repeats" --skip-spectral 2>&1) || {
      printf '%-9s %-8s refused or failed: %s\n' "$working" "$sigma" "$(echo "$out" | tail -1)"; continue; }
    get() { echo "$out" | awk -v key="$1" 'index($0, key) { for (i = 1; i <= NF; ++i) if ($i == "ms") { print $(i-1); exit } }'; }
    band=$(echo "$out" | grep -o 'band [0-9]*,' | head -1 | tr -dc '0-9')
    peak=$(echo "$out" | sed -n 's/.*peak resident memory: \([0-9]*\).*/\1/p')
    e2e=$(get "end to end")
    printf '%-9s %-8s %-7s %10s %10s %10s %10s %10s %10s %8s\n' "$working" "$sigma" "$band" "$(get features)" "$(get "frame similarity")" \
      "$(get "MSG W")" "$(get "exact ncut")" "$e2e" "$(get "sigma change")" "$peak"
    rows+=("$working $band $e2e")
  done
done
# Least-squares slope of log(e2e) on log(N*band).
printf '%s\n' "${rows[@]}" | awk '{ x = log($1 * $2); y = log($3); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
  END { if (n > 1) printf "fitted exponent of end-to-end time vs N*band: %.2f (%d runs)\n", (n * sxy - sx * sy) / (n * sxx - sx * sx), n }'
