#!/usr/bin/env bash
# Would a newer oneDNN run the autoencoder's convolutions faster than Debian's 2.6 on this CPU?
# Builds dnnl_ceiling.cpp twice, against Debian's oneDNN 2.6 and against oneDNN 3.13 (the
# JavaCPP presets' CPU build of it, OpenMP, fetched by `mvn dependency:copy`: the one
# 3.x CPU build our package sources carry; PyPI's is a SYCL build that finds no engine here),
# then runs them in alternating rounds on both networks:
#   experiments/nn-speed/onednn3_ceiling.sh [ROUNDS] [RES] [NETWORKS] > results/NAME.txt
# RES: 64 (default), 128, 256; NETWORKS: "thesis default" (default), or one of them.
# Needs mvn, unzip, g++ and libdnnl-dev; OMP_NUM_THREADS defaults to 2.
set -euo pipefail
case "${1:-}" in -h | --help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
rounds=${1:-3}
resolution=${2:-64}
networks=${3:-thesis default}
here=$(cd "$(dirname "$0")" && pwd)
work=${ONEDNN3_DIR:-/tmp/hernav-onednn3}
version=3.13-1.5.14
root="$work/org/bytedeco/dnnl/linux-x86_64"
mkdir -p "$work"
if [ ! -f "$root/libdnnl.so.3" ]; then
  echo "onednn3_ceiling: fetching org.bytedeco:dnnl:$version (linux-x86_64) into $work" >&2
  (cd "$work" && mvn -q -B dependency:copy -Dartifact="org.bytedeco:dnnl:$version:jar:linux-x86_64" \
    -DoutputDirectory="$work" > /dev/null)
  unzip -q -o "$work/dnnl-$version-linux-x86_64.jar" 'org/bytedeco/dnnl/linux-x86_64/*' -d "$work"
fi
g++ -O2 -std=c++17 "$here/dnnl_ceiling.cpp" -o "$work/ceiling2" -ldnnl
g++ -O2 -std=c++17 -I"$root/include" "$here/dnnl_ceiling.cpp" -o "$work/ceiling3" "$root/libdnnl.so.3" \
  -Wl,-rpath,"$root"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
model=$(python3 "$here/../../scripts/cpu_name.py")
echo "# experiments/nn-speed/onednn3_ceiling.sh $rounds $resolution '$networks', OMP_NUM_THREADS=$OMP_NUM_THREADS, $model, $(date -u +%FT%TZ)"
for r in $(seq "$rounds"); do
  for net in $networks; do
    for binary in ceiling2 ceiling3; do
      echo "## round $r, $net, load $(cut -d' ' -f1 /proc/loadavg)"
      "$work/$binary" "$net" "$resolution"
    done
  done
done
