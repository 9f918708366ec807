#!/usr/bin/env bash
# Installs the Debian packages pcflow builds with, when any is missing.
set -euo pipefail

packages=(build-essential cmake pkg-config
          libeigen3-dev libnanoflann-dev nlohmann-json3-dev libyaml-cpp-dev libopenmesh-dev
          catch2 libtbb-dev libcli11-dev libxxhash-dev liblzf-dev libpng-dev
          graphviz)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
