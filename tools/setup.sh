#!/usr/bin/env bash
# Installs what M-DART needs to build and test, and only what is missing:
# GNAT 12, gprbuild, AUnit, GNATCOLL (with its zlib coder) from Debian,
# python3 for the independent PNG check of the tests, GtkAda for the preview
# window (`--preview`; the Makefile builds app/mdart_gtk.gpr when it is
# there), and for the preview tests Xvfb, x11-utils (xdpyinfo, xwininfo),
# ImageMagick (import: screenshots) and tmux.  A second run is quick.
set -euo pipefail

packages=(gnat-12 gprbuild libaunit22-dev libgnatcoll21-dev libgnatcoll-zlib4-dev python3
          libgtkada22-dev xvfb x11-utils imagemagick tmux)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
