#!/usr/bin/env bash
# Install the Debian packages that rendering (dragon_mj.outputs.render, dragon_mj.view), the
# figures' Chinese labels and the report page's browser test need.
#
# The GL packages are read from GL_PACKAGES in dragon_mj/outputs/render/gl.py (the one list):
#   libegl1          the EGL loader (libEGL.so.1, glvnd)
#   libopengl0       the GL dispatch library PyOpenGL loads with EGL (libOpenGL.so.0)
#   libegl-mesa0     Mesa's EGL vendor: runs on the CPU (llvmpipe) when there is no GPU
#   libgl1-mesa-dri  Mesa's drivers, swrast_dri.so (llvmpipe) among them
#   libosmesa6       OSMesa, the fallback when EGL cannot start (optional: skipped
#                    where the release no longer ships it)
#   libgl1, libglx-mesa0  GLX for MuJoCo's viewer (GLFW on X11; llvmpipe without a GPU)
# and, for the viewer's test on a machine without a display:
#   xvfb             a virtual X server (Xvfb, xvfb-run)
#   x11-apps         xwd, to take a screenshot of it
#   fonts-noto-cjk   Noto Sans CJK, the font of the figures' Chinese labels (--lang zh)
#   chromium         the headless browser the report page's test drives through Playwright
#
#   bash scripts/install-system-deps.sh --list   prints the required, then the optional packages
#
# Idempotent: installs nothing when every package is already there. Runs as
# root without sudo, or through sudo when it is not root.
set -euo pipefail

GL_LISTS="$(python3 - "$(dirname "$0")/../dragon_mj/outputs/render/gl.py" <<'PY'
import ast, sys
tree = ast.parse(open(sys.argv[1]).read())
names = {t.id: node.value for node in tree.body if isinstance(node, ast.Assign) for t in node.targets}
packages, optional = ast.literal_eval(names["GL_PACKAGES"]), ast.literal_eval(names["GL_OPTIONAL_BACKENDS"])
print(" ".join(p for b, ps in packages.items() if b not in optional for p in ps))
print(" ".join(p for b in optional for p in packages[b]))
PY
)"
read -r -a REQUIRED <<< "$(sed -n 1p <<< "$GL_LISTS") xvfb x11-apps fonts-noto-cjk chromium"
read -r -a OPTIONAL <<< "$(sed -n 2p <<< "$GL_LISTS")"
if [ "${1:-}" = "--list" ]; then
  echo "${REQUIRED[*]}"
  echo "${OPTIONAL[*]}"
  exit 0
fi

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
