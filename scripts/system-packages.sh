#!/usr/bin/env bash
# Installs the Debian packages pirl builds and tests against, if they are missing:
# libz3-dev (the Z3 solver, linked by the z3 crate), libclang-dev (its bindgen), and torcs-data
# (TORCS's tracks: the racing tests load every one of them; pirl ships the six it races on).
set -euo pipefail
missing=()
for package in libz3-dev libclang-dev torcs-data; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
[ "${#missing[@]}" -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
