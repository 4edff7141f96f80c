# Sourced by scripts/cross and scripts/board-emulated: Debian packages on the build machine, and the mirror it
# installs from (the one the armhf trees are made from).

# What runs a command as root: nothing when this is root, else sudo.
covis_as_root=()
[ "$(id -u)" -eq 0 ] || covis_as_root=(sudo)

# covis_install_host_packages CALLER PKG...: installs those of PKG that are not installed (as root, or with sudo).
covis_install_host_packages() {
  local caller=$1
  shift
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -gt 0 ] || return 0
  echo "$caller: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive "${covis_as_root[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${covis_as_root[@]}" apt-get install -y -q "${missing[@]}"
}

# covis_debian_mirror: prints the Debian mirror of this machine's apt sources (deb.debian.org when none is found).
covis_debian_mirror() {
  local mirror
  mirror=$(sed -n 's/^URIs: *\(http[^ ]*debian\)$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -1)
  [ -n "$mirror" ] || mirror=$(awk '$1=="deb" && $2 ~ /debian\/?$/ {print $2; exit}' /etc/apt/sources.list 2>/dev/null)
  echo "${mirror:-http://deb.debian.org/debian}"
}
