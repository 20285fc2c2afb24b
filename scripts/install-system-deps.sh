#!/usr/bin/env bash
# Install the Debian packages that off-screen rendering (dragon_mj.render), the
# figures' Chinese labels and the report page's browser test need.
#
#   libegl1          the EGL loader (libEGL.so.1, glvnd)
#   libopengl0       the GL dispatch library PyOpenGL loads with EGL (libOpenGL.so.0)
#   libegl-mesa0     Mesa's EGL vendor: runs on the CPU (llvmpipe) when there is no GPU
#   libgl1-mesa-dri  Mesa's drivers, swrast_dri.so (llvmpipe) among them
#   libosmesa6       OSMesa, the fallback when EGL cannot start (optional: skipped
#                    where the release no longer ships it)
#   fonts-noto-cjk   Noto Sans CJK, the font of the figures' Chinese labels (--lang zh)
#   chromium         the headless browser the report page's test drives through Playwright
#
# Idempotent: installs nothing when every package is already there. Runs as
# root without sudo, or through sudo when it is not root.
set -euo pipefail

REQUIRED=(libegl1 libopengl0 libegl-mesa0 libgl1-mesa-dri fonts-noto-cjk chromium)
OPTIONAL=(libosmesa6)

installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

missing=()
for pkg in "${REQUIRED[@]}" "${OPTIONAL[@]}"; do
  installed "$pkg" || missing+=("$pkg")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-system-deps: system packages already installed (${REQUIRED[*]} ${OPTIONAL[*]})"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  echo "install-system-deps: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq

to_install=()
for pkg in "${missing[@]}"; do
  # (apt-cache's output is captured first: grep -q closing the pipe early
  # would fail the pipeline under pipefail.)
  policy="$(apt-cache policy "$pkg" 2>/dev/null || true)"
  if [[ " ${OPTIONAL[*]} " == *" $pkg "* ]] && [[ "$policy" != *"Candidate: "[0-9]* ]]; then
    echo "install-system-deps: optional $pkg is not in this release; skipping it"
    continue
  fi
  to_install+=("$pkg")
done

if [ ${#to_install[@]} -gt 0 ]; then
  "${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${to_install[@]}"
fi
echo "install-system-deps: installed ${to_install[*]:-nothing}"
