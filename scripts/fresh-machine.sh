#!/usr/bin/env bash
# The README's two commands on a fresh Debian 12, timed: debootstraps a minbase bookworm root,
# clones this repository's committed HEAD into it (from outside: the root needs no git), and
# runs `bash scripts/demo.sh`, then `bash scripts/test.sh`, inside it as root. Prints each
# command's wall time, the packages it installed (count, download, installed size) and the
# machine's load (/proc/loadavg, sampled every 30 s into ROOT/root/loadavg.txt).
#
#   sudo bash scripts/fresh-machine.sh --root /var/tmp/ibrrt-fresh [--only demo]
#
# Needs: root (debootstrap, chroot, mount), debootstrap, git, and the Debian mirror this
# machine's apt uses (taken from /etc/apt/sources.list{,.d/*}; IBRRT_MIRROR=URL overrides).
# ROOT must not exist yet (a fresh root is the point); it is kept afterwards, unmounted, for
# inspection: remove it with rm -rf once `findmnt -R ROOT` prints nothing. No compiler cache:
# the chroot has no ccache and starts with an empty environment.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
root="" only=""
while (($#)); do
  case $1 in
    --root) root=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    *) echo "usage: $0 --root DIR [--only demo]" >&2; exit 2 ;;
  esac
done
[[ -n $root ]] || { echo "fresh-machine.sh: --root DIR is required" >&2; exit 2; }
[[ $(id -u) == 0 ]] || { echo "fresh-machine.sh: needs root (debootstrap, chroot, mount)" >&2; exit 2; }
command -v debootstrap >/dev/null || { echo "fresh-machine.sh: apt-get install debootstrap" >&2; exit 2; }
if [[ -e $root ]] && [[ -n $(ls -A "$root" 2>/dev/null) ]]; then
  echo "fresh-machine.sh: $root exists and is not empty; a fresh root is the point" >&2; exit 2
fi
root=$(realpath -m "$root")
case $root/ in "$repo"/*) echo "fresh-machine.sh: ROOT must be outside the repository" >&2; exit 2 ;; esac

# The mirror: the first deb entry of this machine's apt sources that serves bookworm itself.
mirror=${IBRRT_MIRROR:-}
if [[ -z $mirror ]]; then
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -f $f ]] || continue
    mirror=$(awk 'BEGIN { RS = ""; FS = "\n" }
      { types = uris = suites = ""
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^Types:/) types = $i
          if ($i ~ /^URIs:/) { uris = $i; sub(/^URIs:[ \t]*/, "", uris); split(uris, u, /[ \t]+/) }
          if ($i ~ /^Suites:/) suites = " " $i " "
        }
        if (types ~ /[ \t]deb([ \t]|$)/ && suites ~ /[ \t]bookworm[ \t]/) { print u[1]; exit } }' "$f")
    [[ -n $mirror ]] && break
  done
fi
if [[ -z $mirror ]]; then
  mirror=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
    sed -nE 's/^[[:space:]]*deb[[:space:]]+(\[[^]]*\][[:space:]]+)?([^[:space:]]+)[[:space:]]+bookworm[[:space:]].*/\2/p' |
    head -n1)
fi
[[ -n $mirror ]] || { echo "fresh-machine.sh: no bookworm mirror in /etc/apt; set IBRRT_MIRROR" >&2; exit 2; }

commit=$(git -C "$repo" rev-parse HEAD)
branch=$(git -C "$repo" rev-parse --abbrev-ref HEAD)
if [[ -n $(git -C "$repo" status --porcelain --untracked-files=no) ]]; then
  echo "fresh-machine.sh: note: uncommitted changes are not measured (the clone is of $commit)" >&2
fi

now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", b - a }'; }
in_root() {  # an empty environment: no compiler cache, no host paths
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$@"
}
# shellcheck disable=SC2016  # ${Installed-Size} is dpkg-query's field, not a shell variable
packages() { in_root dpkg-query -W -f='${Installed-Size}\n' | awk '{ n++; kib += $1 } END { print n, kib }'; }
debs() { find "$root/var/cache/apt/archives" -name '*.deb' -printf '%s\n' 2>/dev/null |
         awk '{ b += $1 } END { print b + 0 }'; }
history_lines() { wc -l 2>/dev/null <"$root/var/log/apt/history.log" || echo 0; }
apt_secs() {  # seconds spent in apt-get install since line $1 of the root's apt history
  local line s=0 start=""
  while read -r line; do
    case $line in
      Start-Date:*) start=$(date -u -d "${line#Start-Date: }" +%s) ;;
      End-Date:*) [[ -n $start ]] && s=$((s + $(date -u -d "${line#End-Date: }" +%s) - start)) ;;
    esac
  done < <(tail -n +$(($1 + 1)) "$root/var/log/apt/history.log" 2>/dev/null)
  echo "$s"
}
load() { cut -d' ' -f1-3 /proc/loadavg; }

echo "fresh-machine: $(date -u '+%F %T UTC'), $(nproc) cores, load $(load); $branch at $commit"
t0=$(now)
mkdir -p "$root"
debootstrap --variant=minbase bookworm "$root" "$mirror" >"$root.debootstrap.log" 2>&1 ||
  { echo "fresh-machine.sh: debootstrap failed, see $root.debootstrap.log" >&2; exit 1; }
read -r base_n _ < <(packages)
echo "debootstrap: $(secs "$t0" "$(now)") s, minbase bookworm, $base_n packages"

cp /etc/resolv.conf "$root/etc/resolv.conf"
git clone -q --no-hardlinks "$repo" "$root/root/ibrrt"
git -C "$root/root/ibrrt" checkout -q "$commit"

mounted=()
# shellcheck disable=SC2317  # called by the EXIT trap
cleanup() {
  if [[ -n ${sampler:-} ]]; then kill "$sampler" 2>/dev/null || true; fi
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount "${mounted[i]}" || umount -l "${mounted[i]}"; done
}
trap cleanup EXIT
mount -t proc proc "$root/proc"; mounted+=("$root/proc")
mount -t sysfs sysfs "$root/sys"; mounted+=("$root/sys")
mount --bind /dev "$root/dev"; mounted+=("$root/dev")
mount --bind /dev/pts "$root/dev/pts"; mounted+=("$root/dev/pts")
( while sleep 30; do echo "$(date -u +%T) $(cat /proc/loadavg)"; done ) >"$root/root/loadavg.txt" &
sampler=$!

run() {  # run NAME: time `bash scripts/NAME.sh` in the root, then what it installed
  local name=$1 n0 k0 b0 h0 n1 k1 b1 t l0 rc=0
  read -r n0 k0 < <(packages); b0=$(debs); h0=$(history_lines); l0=$(load)
  t=$(now)
  in_root bash -c "cd /root/ibrrt && bash scripts/$name.sh" >"$root/root/$name.log" 2>&1 || rc=$?
  t=$(secs "$t" "$(now)")
  read -r n1 k1 < <(packages); b1=$(debs)
  echo "$name.sh: exit $rc, $t s wall, of which $(apt_secs "$h0") s in apt-get install;" \
       "installed $((n1 - n0)) packages ($(((b1 - b0) / 1048576)) MiB downloaded," \
       "$(((k1 - k0) / 1024)) MiB installed);" \
       "load $l0 before, $(load) after; log $root/root/$name.log"
  return "$rc"
}
status=0
run demo || status=1
tail -n 3 "$root/root/demo.log" | sed 's/^/  demo: /'
if [[ $only != demo ]]; then
  run test || status=1
  grep -E 'tests passed|tests failed' "$root/root/test.log" | sed 's/^/  test: /'
fi
echo "fresh-machine: load samples in $root/root/loadavg.txt"
exit "$status"
