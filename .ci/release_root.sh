#!/usr/bin/env bash
# Runs one of setup.sh's actions in a Debian root of another release, as a new user of that
# release would: a minimal root made by debootstrap from this machine's own Debian mirror, a
# fresh clone of this checkout inside it, then `bash setup.sh ACTION` there (which installs the
# release's packages itself).
#
#   bash .ci/release_root.sh prepare RELEASE        make (or reuse) the root, nothing else
#   bash .ci/release_root.sh run RELEASE ACTION...  clone the checkout into the root and run
#                                                   `bash setup.sh ACTION` for each ACTION
#
# The root lives in $SONICVOLUME_ROOTS (default /var/tmp/sonicvolume-roots)/RELEASE. It is
# reused while it records the same package list as setup.sh's for that release (packages are
# the slow part: ~900 of them); SONICVOLUME_FRESH_ROOT=1 throws it away first, as a clean CI
# run on a new machine starts. The clone, its build folders and its outputs are new on every
# run. Needs root (debootstrap, chroot, mount); debootstrap itself comes from setup.sh
# (`bash setup.sh root-deps`).
#
# The root's /proc, /sys, /dev, /dev/pts and /dev/shm are mounted only while this script
# runs and unmounted on every exit: deleting a root with /dev still bind-mounted would delete
# the host's device nodes, so nothing here removes a root that is still mounted.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
verb=${1:?usage: release_root.sh prepare|run RELEASE [ACTION...]}
release=${2:?usage: release_root.sh prepare|run RELEASE [ACTION...]}
shift 2
roots=${SONICVOLUME_ROOTS:-/var/tmp/sonicvolume-roots}
root=$roots/$release
clone=/root/sonicvolume

# This machine's Debian mirror: the first URIs: of its deb822 sources, else the first deb line.
mirror() {
  local uri
  uri=$(grep -h '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}' |
        grep -m1 '/debian/*$' || true)
  [ -n "$uri" ] || uri=$(grep -h '^deb ' /etc/apt/sources.list 2>/dev/null | awk '{print $2}' |
                         grep -m1 '/debian/*$' || true)
  echo "${uri:-http://deb.debian.org/debian}"
}

mounted() { mountpoint -q "$1" 2>/dev/null; }

unmount_all() {
  local m
  for m in dev/shm dev/pts dev sys proc; do
    if mounted "$root/$m"; then umount -l "$root/$m" || true; fi
  done
}

mount_all() {
  mounted "$root/proc" || mount -t proc proc "$root/proc"
  mounted "$root/sys" || mount -t sysfs sys "$root/sys"
  mounted "$root/dev" || mount --bind /dev "$root/dev"
  mounted "$root/dev/pts" || mount --bind /dev/pts "$root/dev/pts"
  # Open MPI and Qt want a writable /dev/shm of their own, not the host's.
  mounted "$root/dev/shm" || mount -t tmpfs -o mode=1777 shm "$root/dev/shm"
}

# What the root was made for: setup.sh's package list (its text, whatever the release).
package_key() {
  sed -n '/^case "$RELEASE" in/,/^missing=()/p' "$repo/setup.sh" | sha256sum | cut -c1-16
}

prepare() {
  local key
  key=$(package_key)
  if [ "${SONICVOLUME_FRESH_ROOT:-0}" = 1 ] && [ -d "$root" ]; then
    echo "release_root: SONICVOLUME_FRESH_ROOT=1: removing $root"
    unmount_all
    if mounted "$root/dev" || mounted "$root/proc"; then
      echo "release_root: $root is still mounted; not removing it" >&2
      exit 1
    fi
    rm -rf --one-file-system "$root"
  fi
  if [ -f "$root/.sonicvolume-root" ] && [ "$(cat "$root/.sonicvolume-root")" = "$key" ]; then
    echo "release_root: reusing the $release root in $root (packages $key)"
    return 0
  fi
  if [ ! -x "$root/usr/bin/apt-get" ]; then
    local url
    url=$(mirror)
    echo "release_root: debootstrap --variant=minbase $release $root $url"
    mkdir -p "$roots"
    rm -rf --one-file-system "$root.partial"
    debootstrap --variant=minbase "$release" "$root.partial" "$url" >"$roots/$release-debootstrap.log" 2>&1 ||
      { tail -n 30 "$roots/$release-debootstrap.log" >&2; exit 1; }
    mv "$root.partial" "$root"
    # The archive here is a dated snapshot: its Release files have expired.
    echo 'Acquire::Check-Valid-Until "false";' >"$root/etc/apt/apt.conf.d/99sonicvolume-snapshot"
  fi
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  mount_all
  # The release's packages, as setup.sh installs them for its users.
  rm -rf --one-file-system "$root$clone"
  git clone -q "$repo" "$root$clone"
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 PATH=/usr/sbin:/usr/bin:/sbin:/bin \
    DEBIAN_FRONTEND=noninteractive bash -c "cd $clone && bash setup.sh deps"
  echo "$key" >"$root/.sonicvolume-root"
}

trap unmount_all EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
case "$verb" in
  prepare)
    prepare ;;
  run)
    prepare
    mount_all
    rm -rf --one-file-system "$root$clone"
    git clone -q "$repo" "$root$clone"
    for action in "$@"; do
      echo "release_root: Debian $release: bash setup.sh $action"
      chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 \
        PATH=/usr/sbin:/usr/bin:/sbin:/bin CI="${CI:-}" JOBS="${JOBS:-}" \
        bash -c "cd $clone && bash setup.sh $action"
    done ;;
  *)
    echo "usage: release_root.sh prepare|run RELEASE [ACTION...]" >&2; exit 2 ;;
esac
