#!/usr/bin/env bash
# A newcomer's machine, for maintainers: a fresh minimal Debian root (debootstrap --variant=minbase,
# from the mirror this machine's apt uses), the committed tree (git archive HEAD) copied in, and the
# README's commands run there as root. Not part of `./run tests`: it needs root and the network and
# takes ~15 minutes on 2 cores.
#   tests/fresh/debian.sh 12|13 [COMMAND]
# COMMAND defaults to the README's: `./run tests`, then `env -u DISPLAY ./run homogeneous`.
# The base root is debootstrapped once under ${FRESH_DIR:-/var/tmp/fresh-debian}/SUITE and reused;
# every run works on a copy of it, kept afterwards (its path is printed). The PNGs the commands leave
# in the tree and the CTest log are copied out to build-fresh-N/ in this checkout.
set -euo pipefail
case "${1:-}" in
  12) suite=bookworm ;;
  13) suite=trixie ;;
  *) echo "usage: tests/fresh/debian.sh 12|13 [COMMAND]  (Debian release to test on)" >&2; exit 2 ;;
esac
release=$1
cmd=${2:-'./run tests && env -u DISPLAY ./run homogeneous'}
[[ $(id -u) -eq 0 ]] || { echo "debian.sh: needs root (debootstrap, chroot, mount): run it with sudo" >&2; exit 1; }
checkout=$(git -C "$(dirname "${BASH_SOURCE[0]}")" rev-parse --show-toplevel)
dir=${FRESH_DIR:-/var/tmp/fresh-debian}
base=$dir/$suite
out=$checkout/build-fresh-$release
if ! command -v debootstrap >/dev/null; then
  apt-get update -qq && apt-get install -y -qq debootstrap ||
    { echo "debian.sh: debootstrap missing; install it with: apt-get install debootstrap" >&2; exit 1; }
fi
if [[ ! -x $base/bin/bash ]]; then
  # The first mirror apt uses here (deb822 sources first, then the one-line format).
  mirror=$(awk '/^URIs:/{print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
  [[ -n $mirror ]] || mirror=$(awk '/^deb /{print $2; exit}' /etc/apt/sources.list 2>/dev/null || true)
  [[ -n $mirror ]] || { echo "debian.sh: no apt mirror found in /etc/apt/sources.list{,.d/*.sources}" >&2; exit 1; }
  mkdir -p "$dir"
  rm -rf "$base.part"
  echo "debian.sh: debootstrap $suite from $mirror into $base"
  debootstrap --variant=minbase "$suite" "$base.part" "$mirror"
  mv "$base.part" "$base"
fi
root=$(mktemp -d "$dir/run-$suite.XXXX")
cp -a "$base/." "$root/"
cp /etc/resolv.conf "$root/etc/resolv.conf"
# This machine's trusted CAs for node (npm ci in ./run web-tests): a network that inspects TLS
# with its own CA is trusted here, not yet by the root's ca-certificates package.
extra_ca=""
if [[ -f /etc/ssl/certs/ca-certificates.crt ]]; then
  mkdir -p "$root/etc/ssl"
  cp /etc/ssl/certs/ca-certificates.crt "$root/etc/ssl/host-ca-certificates.crt"
  extra_ca=NODE_EXTRA_CA_CERTS=/etc/ssl/host-ca-certificates.crt
fi
mkdir -p "$root/src"
git -C "$checkout" archive HEAD | tar -x -C "$root/src"
echo "debian.sh: $(git -C "$checkout" log -1 --format='%h %s') in $root/src"
# The root a mount point of its own, as / is on a real machine: bwrap (./run grade's sandbox) and
# the full-disk test's tmpfs make / private or slave, which a plain chroot folder refuses (EINVAL).
mount --bind "$root" "$root"
mount -t proc proc "$root/proc"
mount --rbind /dev "$root/dev"
mount --make-rslave "$root/dev"
mount --rbind /sys "$root/sys"
mount --make-rslave "$root/sys"
cleanup() {
  umount -R "$root/proc" "$root/dev" "$root/sys" 2>/dev/null ||
    umount -l "$root/proc" "$root/dev" "$root/sys" 2>/dev/null || true
  umount -l "$root" 2>/dev/null || true
  mkdir -p "$out"
  find "$root/src" -maxdepth 1 -name '*.png' -exec cp {} "$out/" \;
  [[ -f $root/src/build/Testing/Temporary/LastTest.log ]] && cp "$root/src/build/Testing/Temporary/LastTest.log" "$out/"
  echo "debian.sh: the root is kept in $root; PNGs and the CTest log copied to $out"
}
trap cleanup EXIT
# A clean environment, as on a new machine: no DISPLAY, no variables of this shell.
chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 PATH=/usr/sbin:/usr/bin:/sbin:/bin $extra_ca \
  /bin/bash -c "echo \"debian.sh: Debian \$(cat /etc/debian_version)\" && cd /src && time ( $cmd )"
