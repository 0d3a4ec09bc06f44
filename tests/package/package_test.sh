#!/usr/bin/env bash
# ./run package-tests: the Debian package as a lab's administrator and a student would use it.
#   1. ./run package builds build/package/mathsynth_*.deb for the release this runs on;
#   2. a fresh root of that release (debootstrap --variant=minbase, the base cached under
#      ${FRESH_DIR:-/var/tmp/fresh-debian}/SUITE and reused; each run works on a copy, removed after,
#      its mounts undone whatever happens), `apt install ./mathsynth_*.deb` there (with man-db, to read
#      the page);
#   3. as an ordinary user (useradd), with no source tree: each chapter renders offscreen (a PNG
#      written, not empty, not one colour), mathsynth-check copies the stubs into
#      ~/mathsynth-exercises and gives "done" to a right translation and "failing" to a wrong
#      rotation_i, `man mathsynth` shows its page (and `man -L fr mathsynth` the French one);
#   4. `apt remove --purge mathsynth`: no file the package listed (dpkg -L, before) is left.
# Needs root (debootstrap, chroot, mount) and the network (the mirror this machine's apt uses).
# Inside tests/fresh/debian.sh's root (Debian 13: tests/fresh/debian.sh 13 './run package-tests')
# the same steps run one level down, a chroot in the chroot (docs/packaging.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root_dir="$(cd "$here/../.." && pwd)"
fail() { echo "package-tests: FAIL: $*" >&2; exit 1; }
step() { echo "package-tests: $*"; }
[[ $(id -u) -eq 0 ]] || fail "needs root (debootstrap, chroot, mount): run it with sudo"

. /etc/os-release
suite="${VERSION_CODENAME:-}"
[[ -n $suite ]] || fail "no VERSION_CODENAME in /etc/os-release: cannot tell which release to bootstrap"

step "building the package (./run package)"
"$root_dir/run" package >/dev/null
debs=("$root_dir"/build/package/mathsynth_*.deb)
[[ -f ${debs[0]} && ${#debs[@]} -eq 1 ]] || fail "expected one build/package/mathsynth_*.deb, found: ${debs[*]}"
deb="${debs[0]}"
step "built $(basename "$deb")"

# The menu entries as the desktop specification wants them (one main category, known keys).
step "desktop-file-validate on the package's menu entries"
entries=$(mktemp -d)
trap 'rm -rf "$entries"' EXIT
dpkg-deb -x "$deb" "$entries"
for f in "$entries"/usr/share/applications/*.desktop; do
  out=$(desktop-file-validate "$f" 2>&1) || fail "desktop-file-validate $(basename "$f"): $out"
  [[ -z $out ]] || fail "desktop-file-validate $(basename "$f"): $out"
done
rm -rf "$entries"
trap - EXIT

# The fresh base: debootstrapped once, reused.
dir="${FRESH_DIR:-/var/tmp/fresh-debian}"
base="$dir/$suite"
if [[ ! -x $base/bin/bash ]]; then
  command -v debootstrap >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap; } ||
    fail "debootstrap missing; install it with: apt-get install debootstrap"
  mirror=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
  [[ -n $mirror ]] || mirror=$(awk '/^deb /{print $2; exit}' /etc/apt/sources.list 2>/dev/null || true)
  [[ -n $mirror ]] || fail "no apt mirror found in /etc/apt/sources.list{,.d/*.sources}"
  mkdir -p "$dir"
  rm -rf "$base.part"
  step "debootstrap $suite from $mirror into $base (once)"
  debootstrap --variant=minbase "$suite" "$base.part" "$mirror" >/dev/null
  mv "$base.part" "$base"
fi

# A copy of it for this run; the mounts undone and the copy removed on any exit.
mkdir -p "$dir"
work=$(mktemp -d "$dir/package-$suite.XXXX")
mounted=()
cleanup() {
  local m
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    m="${mounted[i]}"
    umount -R "$m" 2>/dev/null || umount -R -l "$m" 2>/dev/null || true
  done
  # Only a root whose mounts are all gone is removed (never through a live /dev or /proc).
  if ! grep -q " $work/" /proc/mounts && ! grep -q " $work " /proc/mounts; then rm -rf "$work"
  else echo "package-tests: mounts left under $work; not removed" >&2; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP  # a signal goes through the EXIT trap too: the mounts are undone
cp -a "$base/." "$work/"
cp /etc/resolv.conf "$work/etc/resolv.conf"
mount --bind "$work" "$work" && mounted+=("$work")
mount -t proc proc "$work/proc" && mounted+=("$work/proc")
mount --rbind /dev "$work/dev" && mount --make-rslave "$work/dev" && mounted+=("$work/dev")
mount --rbind /sys "$work/sys" && mount --make-rslave "$work/sys" && mounted+=("$work/sys")
# The downloaded .debs kept between runs (apt's own cache, outside the copy): a rerun does not fetch them again.
mkdir -p "$dir/apt-archives-$suite/partial"
mount --bind "$dir/apt-archives-$suite" "$work/var/cache/apt/archives" && mounted+=("$work/var/cache/apt/archives")
in_root() { chroot "$work" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 PATH=/usr/sbin:/usr/bin:/sbin:/bin DEBIAN_FRONTEND=noninteractive "$@"; }
as_student() {
  chroot --userspec=student:student "$work" /usr/bin/env -i HOME=/home/student USER=student TERM=dumb LANG=C.UTF-8 \
    PATH=/usr/bin:/bin /bin/bash -c "cd /home/student && $1"
}

step "apt install ./$(basename "$deb") in a fresh $suite root"
cp "$deb" "$work/tmp/"
in_root apt-get update -qq
in_root apt-get install -y -qq "/tmp/$(basename "$deb")" man-db >"$work/tmp/apt.log" 2>&1 ||
  { tail -20 "$work/tmp/apt.log" >&2; fail "apt install of the package failed"; }
in_root dpkg -L mathsynth >"$work/tmp/files.txt"
[[ -d $work/src || -d $work/home/student/mathsynth ]] && fail "a source tree is in the root"
in_root useradd -m -s /bin/bash student

step "each chapter renders offscreen, as the student"
mkdir -p "$work/tmp/shots"
chmod 777 "$work/tmp/shots"
for chapter in homogeneous transforms projections rotations lighting shading; do
  as_student "mathsynth-$chapter --offscreen --size 320x180 --screenshot /tmp/shots/$chapter.png" >/dev/null ||
    fail "mathsynth-$chapter --offscreen failed"
  python3 "$here/png_check.py" "$work/tmp/shots/$chapter.png" || fail "mathsynth-$chapter: its picture is not a real render"
done
as_student "mathsynth --chapter lighting --offscreen --size 320x180 --screenshot /tmp/shots/host.png" >/dev/null ||
  fail "mathsynth --chapter lighting (the host) failed"
python3 "$here/png_check.py" "$work/tmp/shots/host.png" || fail "the host's picture is not a real render"
# (the output kept first: grep -q stopping early would fail the pipe under pipefail)
help_fr=$(as_student "mathsynth-homogeneous --lang fr --help") || fail "mathsynth-homogeneous --lang fr --help failed"
grep -q "Coordonnées homogènes" <<<"$help_fr" || fail "mathsynth-homogeneous --lang fr: no French: $(head -1 <<<"$help_fr")"

step "mathsynth-check copies the stubs and judges a right and a wrong exercise"
out=$(as_student "mathsynth-check translation" 2>&1) || true
grep -q "mathsynth-exercises" <<<"$out" || fail "mathsynth-check did not say it copied the stubs: $out"
stubs=$(find "$work/home/student/mathsynth-exercises" -type f | wc -l)
shipped=$(find "$work/usr/share/mathsynth/exercises" -type f | wc -l)
[[ $stubs -eq $shipped && $stubs -gt 0 ]] || fail "$stubs stubs copied, $shipped shipped"
ex="$work/home/student/mathsynth-exercises/02_transforms"
cat >"$ex/translation.cpp" <<'EOF'
#include "exercise.hpp"

namespace student {

glm::mat4 translation(const glm::vec3& t) {
    return mat4FromRows(1, 0, 0, t.x,
                         0, 1, 0, t.y,
                         0, 0, 1, t.z,
                         0, 0, 0, 1);
}

}  // namespace student

MS_EXERCISE(translation)
EOF
cat >"$ex/rotation_i.cpp" <<'EOF'
#include <cmath>

#include "exercise.hpp"

namespace student {

// Wrong on purpose: the sine's signs swapped (the rotation by -alpha).
glm::mat4 rotationI(float alphaRad) {
    const float c = std::cos(alphaRad), s = std::sin(alphaRad);
    return mat4FromRows(1, 0, 0, 0,
                         0, c, s, 0,
                         0, -s, c, 0,
                         0, 0, 0, 1);
}

}  // namespace student

MS_EXERCISE(rotationI)
EOF
in_root chown student:student /home/student/mathsynth-exercises/02_transforms/translation.cpp /home/student/mathsynth-exercises/02_transforms/rotation_i.cpp
as_student "mathsynth-check translation --json /tmp/shots/right.json" >/dev/null || fail "mathsynth-check: the right translation did not pass"
grep -q '"status": "done"' "$work/tmp/shots/right.json" || fail "the right translation is not done: $(cat "$work/tmp/shots/right.json")"
if as_student "mathsynth-check rotation_i --json /tmp/shots/wrong.json" >/dev/null; then fail "mathsynth-check passed a wrong rotation_i"; fi
grep -q '"status": "failing"' "$work/tmp/shots/wrong.json" || fail "the wrong rotation_i is not failing: $(cat "$work/tmp/shots/wrong.json")"
echo "// the student's own line" >>"$ex/translation.cpp"
as_student "mathsynth-check translation" >/dev/null || true
grep -q "the student's own line" "$ex/translation.cpp" || fail "a second run overwrote the student's file"

step "man mathsynth shows its page, in English and French"
page=$(as_student "MANPAGER=cat MANWIDTH=80 man mathsynth 2>/dev/null") || fail "man mathsynth failed"
grep -q "chooser" <<<"$page" || fail "man mathsynth does not show the page"
page=$(as_student "MANPAGER=cat MANWIDTH=80 man -L fr mathsynth 2>/dev/null") || fail "man -L fr mathsynth failed"
grep -q "Ouvre la fenêtre de choix" <<<"$page" || fail "man -L fr mathsynth does not show the French page"

step "apt remove --purge leaves no file of the package"
in_root apt-get remove --purge -y -qq mathsynth >/dev/null 2>&1 || fail "apt remove --purge mathsynth failed"
left=0
while read -r path; do
  [[ -e $work$path && ! -d $work$path ]] && { echo "left: $path" >&2; left=1; }
done <"$work/tmp/files.txt"
for d in /usr/share/mathsynth /usr/include/mathsynth /usr/lib/mathsynth /usr/share/doc/mathsynth; do
  [[ -e $work$d ]] && { echo "left: $d" >&2; left=1; }
done
[[ $left -eq 0 ]] || fail "files of the package are left after apt remove --purge"
step "PASS: $(wc -l <"$work/tmp/files.txt") paths installed and removed; 6 chapters and the host rendered; check done/failing; man page shown"
