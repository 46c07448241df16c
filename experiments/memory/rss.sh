#!/usr/bin/env bash
# Runs a command and samples its resident memory (VmRSS of /proc/PID/status) every INTERVAL
# seconds into CSV, for the long-run memory figures of README.md beside this script:
#
#   experiments/memory/rss.sh OUT.csv INTERVAL COMMAND [ARGS...]
#
# OUT.csv gets `seconds,rss_mb`. At the end it prints the peak (VmHWM, the kernel's own high-water
# mark, so a spike between samples still counts), the last sample, and the spread of the samples
# after warm-up (the first WARMUP_FRACTION of the run's time, 0.1 unless set): (max - min) / min.
# The exit status is the command's.
set -uo pipefail
if [ $# -lt 3 ]; then
  echo "usage: experiments/memory/rss.sh OUT.csv INTERVAL COMMAND [ARGS...]" >&2
  exit 2
fi
out=$1 interval=$2
shift 2
[[ "$interval" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "rss.sh: INTERVAL must be seconds, got '$interval'" >&2; exit 2; }
warmup=${WARMUP_FRACTION:-0.1}

"$@" &
pid=$!
echo "seconds,rss_mb" > "$out"
start=$(date +%s.%N)
peak_kb=0
read_kb() { awk -v key="$1:" '$1 == key { print $2 }' "/proc/$pid/status" 2>/dev/null; }
while kill -0 "$pid" 2>/dev/null; do
  rss=$(read_kb VmRSS) hwm=$(read_kb VmHWM)
  if [ -n "$rss" ]; then
    now=$(date +%s.%N)
    awk -v t="$now" -v s="$start" -v kb="$rss" 'BEGIN { printf "%.1f,%.1f\n", t - s, kb / 1024 }' >> "$out"
    [ -n "$hwm" ] && [ "$hwm" -gt "$peak_kb" ] && peak_kb=$hwm
  fi
  sleep "$interval"
done
wait "$pid"
status=$?
awk -F, -v warmup="$warmup" -v peak="$peak_kb" '
  NR > 1 { t[NR] = $1; r[NR] = $2; last = NR }
  END {
    if (!last) { print "rss.sh: no samples (the command ended within one interval)"; exit }
    cut = t[last] * warmup; min = -1; max = 0; n = 0
    for (i = 2; i <= last; i++) if (t[i] >= cut) {
      n++; if (min < 0 || r[i] < min) min = r[i]; if (r[i] > max) max = r[i]
    }
    printf "rss.sh: %d samples over %.0f s; peak %.0f MB, last %.0f MB; after the first %.0f s: %.0f-%.0f MB, spread %.1f %%\n",
      last - 1, t[last], peak / 1024, r[last], cut, min, max, 100 * (max - min) / min
  }' "$out"
exit $status
