#!/usr/bin/env bash
# A fresh clone's whole `make demo` on a bare Debian 12, as a new user's first command: makes a
# minimal Debian (debootstrap --variant=minbase bookworm) in DIR, and inside it (chroot) installs
# git and make, clones this repository's HEAD and runs `make demo` with ccache off, timing the
# Debian packages (`make deps`, what make demo does first), then the rest (configure, build, the
# pipeline). Writes DIR.log (make's output without apt's unpacking lines) beside DIR and adds the
# times to results.json (fresh_clone.py). Needs root and debootstrap; run it on an idle machine.
#   sudo experiments/default-preset/bare_machine.sh [DIR]   (default /tmp/hernav-bare)
set -euo pipefail
case "${1:-}" in -h | --help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
root=${1:-/tmp/hernav-bare}
[ "$(id -u)" -eq 0 ] || { echo "bare_machine: needs root (debootstrap, chroot, mount)" >&2; exit 1; }
command -v debootstrap > /dev/null || { echo "bare_machine: needs debootstrap (apt-get install debootstrap)" >&2; exit 1; }
[ ! -e "$root" ] || { echo "bare_machine: $root exists; give a new folder" >&2; exit 1; }
revision=$(git -C "$repo" rev-parse --short HEAD)
# debootstrap's own default mirror: the one a new user's Debian gets.
debootstrap --variant=minbase bookworm "$root" > "$root.debootstrap.log" \
  || { echo "bare_machine: debootstrap failed; see $root.debootstrap.log" >&2; exit 1; }
mkdir -p "$root/src"
unmount() { for m in src sys dev proc; do umount -R "$root/$m" 2> /dev/null || true; done; }
trap unmount EXIT
mount --bind "$repo" "$root/src" && mount -o remount,ro,bind "$root/src"
mount -t proc proc "$root/proc" && mount --rbind /dev "$root/dev" && mount --rbind /sys "$root/sys"
cp /etc/resolv.conf "$root/etc/"
cat > "$root/root/demo.sh" << 'EOF'
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive HOME=/root LANG=C.UTF-8 CCACHE_DISABLE=1
apt-get update -qq && apt-get install -y -qq --no-install-recommends git make ca-certificates > /dev/null
git clone -q /src /root/hernav && cd /root/hernav
t0=$(date +%s%N); make deps; t1=$(date +%s%N); make demo; t2=$(date +%s%N)
echo "bare_machine: deps_ms=$(( (t1 - t0) / 1000000 )) rest_ms=$(( (t2 - t1) / 1000000 ))"
EOF
model=$(python3 "$repo/scripts/cpu_name.py")
echo "# experiments/default-preset/bare_machine.sh: a fresh clone of $revision in a bare Debian 12 (debootstrap" \
  "--variant=minbase bookworm), make demo with CCACHE_DISABLE=1; $model, $(nproc) cores, $(date -u +%FT%TZ)" > "$root.log"
if ! chroot "$root" /bin/bash /root/demo.sh 2>&1 \
  | grep -v -E "^(Preparing to unpack|Unpacking|Setting up|Selecting previously|\(Reading database|Processing triggers|update-alternatives)" \
  >> "$root.log"; then
  echo "bare_machine: make demo failed in the bare machine; see $root.log" >&2
  exit 1
fi
# Two words, deps_ms=... rest_ms=..., passed to fresh_clone.py as two arguments.
times=$(grep -o "deps_ms=[0-9]* rest_ms=[0-9]*" "$root.log")
pipeline=$(grep -o "demo: done in [0-9]* s" "$root.log" | grep -o "[0-9]*")
python3 "$here/fresh_clone.py" $times pipeline_s="$pipeline" --revision "$revision" --log "$root.log" \
  --summary "$root/root/hernav/runs/demo/ae_summary.json"
