# Sourced by .ci/run: brand-new Debian 12 roots (debootstrap minbase, then git), as a new user's
# machine is, with this machine's own apt sources and the certificates its proxy needs.
#
# What may be kept between runs, because none of it can stand in for a package that the README's
# set-up must install:
# - the bare root as a tarball (minbase and git, nothing else), outside the clone;
# - the .deb files apt downloads (they are still installed, or not, by the set-up);
# - the compiler cache (it holds object files, never headers or libraries);
# - npm's download cache (npm ci still installs exactly what the lock file names).

ci_cache_dir="${APFM_CI_CACHE:-/var/cache/apfm-ci}"
# A new bare root every week, so that a stale one cannot drift far from what a new user gets.
ci_root_max_age_days=7

# Prints the path of the bare root's tarball, making it first when missing or old.
fresh_root_tarball() {
  local tarball="$ci_cache_dir/bookworm-minbase-git.tar" mirror tmp
  mkdir -p "$ci_cache_dir"
  if [ -s "$tarball" ] && [ -z "$(find "$tarball" -mtime +"$ci_root_max_age_days")" ]; then
    echo "$tarball"
    return
  fi
  command -v debootstrap >/dev/null 2>&1 || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
  }
  mirror=$(ci_debian_mirror)
  tmp=$(mktemp -d "$ci_cache_dir/debootstrap.XXXXXX")
  echo "ci: debootstrap --variant=minbase --include=git bookworm from $mirror" >&2
  debootstrap --variant=minbase --include=git bookworm "$tmp" "$mirror" >"$tmp.log" 2>&1 || {
    tail -n 30 "$tmp.log" >&2
    rm -rf "$tmp" "$tmp.log"
    return 1
  }
  # Nothing that debootstrap downloaded stays in the root: a new user's root starts empty there too.
  find "$tmp"/var/cache/apt/archives "$tmp"/var/lib/apt/lists -type f -delete
  chmod 755 "$tmp"
  tar -C "$tmp" -cf "$tarball.part" .
  mv "$tarball.part" "$tarball"
  rm -rf "$tmp" "$tmp.log"
  echo "$tarball"
}

# The Debian mirror of this machine's own apt sources (deb822 or one-line form).
ci_debian_mirror() {
  local uri
  uri=$(awk '/^URIs:/ { print $2; exit }' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
  [ -n "$uri" ] || uri=$(awk '$1 == "deb" { print $2; exit }' /etc/apt/sources.list 2>/dev/null || true)
  echo "${uri:-http://deb.debian.org/debian}"
}

# fresh_root_make DIR: a bare root in DIR, given this machine's set-up (apt sources and their
# Acquire settings, name resolution, the proxy's CA certificates) and nothing else.
fresh_root_make() {
  local root=$1 tarball f
  tarball=$(fresh_root_tarball)
  mkdir -p "$root"
  tar -C "$root" -xf "$tarball"
  chmod 755 "$root"  # a root's / as a Debian install has it, whatever mktemp gave the folder
  rm -f "$root"/etc/apt/sources.list
  rm -f "$root"/etc/apt/sources.list.d/*
  [ -f /etc/apt/sources.list ] && cp /etc/apt/sources.list "$root/etc/apt/"
  for f in /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] && cp "$f" "$root/etc/apt/sources.list.d/"
  done
  # Only the machine's Acquire settings (how it reaches its mirror), not its other apt habits.
  for f in /etc/apt/apt.conf.d/*; do
    [ -f "$f" ] || continue
    if grep -q '^Acquire::' "$f" && ! grep -qv -e '^Acquire::' -e '^//' -e '^$' "$f"; then
      cp "$f" "$root/etc/apt/apt.conf.d/"
    fi
  done
  cp -L /etc/resolv.conf "$root/etc/resolv.conf"
  # The proxy's CA certificates, which this machine trusts on top of Debian's bundle: in the
  # place Debian's ca-certificates reads them from, and as one file for Node.js.
  mkdir -p "$root/usr/local/share/ca-certificates"
  : >"$root/usr/local/share/ca-certificates/ci-extra.pem"
  for f in /usr/local/share/ca-certificates/*.crt; do
    [ -f "$f" ] || continue
    cp "$f" "$root/usr/local/share/ca-certificates/"
    cat "$f" >>"$root/usr/local/share/ca-certificates/ci-extra.pem"
  done
  if [ ! -s "$root/usr/local/share/ca-certificates/ci-extra.pem" ] && [ -n "${NODE_EXTRA_CA_CERTS:-}" ]; then
    cp "$NODE_EXTRA_CA_CERTS" "$root/usr/local/share/ca-certificates/ci-extra.pem"
  fi
}

# fresh_root_mount DIR [shared]: /proc and /dev; with "shared", also the caches above.
fresh_root_mount() {
  local root=$1
  mount -t proc proc "$root/proc"
  mount --rbind /dev "$root/dev"
  mount --make-rslave "$root/dev"
  if [ "${2:-}" = shared ]; then
    mkdir -p "$ci_cache_dir/apt-archives/partial" "$ci_cache_dir/npm" \
      "${CCACHE_DIR:-/root/.cache/ccache}" "$root/root/.cache/ccache" "$root/root/.npm"
    mount --bind "$ci_cache_dir/apt-archives" "$root/var/cache/apt/archives"
    mount --bind "$ci_cache_dir/npm" "$root/root/.npm"
    mount --bind "${CCACHE_DIR:-/root/.cache/ccache}" "$root/root/.cache/ccache"
    # apt keeps what it downloads here (a new user's apt does too), so the next run reuses it.
    rm -f "$root/etc/apt/apt.conf.d/docker-clean"
  fi
  # apt downloads as its own user, into folders that user owns.
  mkdir -p "$root/var/lib/apt/lists/partial" "$root/var/cache/apt/archives/partial"
  chroot "$root" chown _apt:root /var/lib/apt/lists/partial /var/cache/apt/archives/partial
}

# fresh_root_remove DIR: unmounts everything below DIR, then deletes it, never through a mount.
fresh_root_remove() {
  local root=$1
  [ -d "$root" ] || return 0
  umount -R "$root/proc" 2>/dev/null || true
  umount -R "$root/dev" 2>/dev/null || umount -lR "$root/dev" 2>/dev/null || true
  for m in var/cache/apt/archives root/.npm root/.cache/ccache; do
    umount "$root/$m" 2>/dev/null || true
  done
  if findmnt -rn -o TARGET | grep -q "^$root/"; then
    echo "ci: $root still has mounts; left in place" >&2
    return 1
  fi
  rm -rf "$root"
}

# in_root DIR COMMAND: runs COMMAND with bash inside DIR as root, in a clean environment.
in_root() {
  local root=$1
  shift
  chroot "$root" /usr/bin/env -i HOME=/root USER=root LOGNAME=root TERM=dumb CI="${CI:-true}" \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
    NODE_EXTRA_CA_CERTS=/usr/local/share/ca-certificates/ci-extra.pem \
    APFM_FUZZ_SECONDS="${APFM_FUZZ_SECONDS:-30}" \
    /bin/bash -c "$*"
}
