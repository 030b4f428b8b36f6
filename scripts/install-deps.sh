#!/bin/sh
# Installs the Debian packages hycoast needs, if any is missing. Quiet when all
# are present. Needs root (or sudo) only when something must be installed.
set -eu
packages="cmake make g++ pkg-config git libnetcdf-c++4-dev libnetcdf-dev netcdf-bin
libeigen3-dev libcli11-dev libtomlplusplus-dev libgtest-dev
python3 python3-numpy python3-scipy python3-netcdf4 python3-xarray python3-matplotlib"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "install-deps: installing:$missing"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
# shellcheck disable=SC2086
$sudo apt-get install -y -qq --no-install-recommends $missing
