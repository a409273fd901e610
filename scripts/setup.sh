#!/usr/bin/env bash
# Installs what building and testing need on a fresh machine, and nothing twice:
# Debian's libclang (bindgen in fmi-sys needs it) and valgrind; for the win64 binaries, MinGW's
# gcc (the cross linker), wine64 (tests/python/test_win64.py runs them under it) and the Rust
# target x86_64-pc-windows-gnu; and a Python venv in .venv with the pinned packages of
# requirements.txt and the project's package `ftc` (python/ftc, pyproject.toml) installed
# editable. Sourced by the other scripts.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

missing=()
ldconfig -p 2>/dev/null | grep -q 'libclang[-.0-9]*\.so' || ls /usr/lib/llvm-*/lib/libclang.so >/dev/null 2>&1 || missing+=(libclang-dev)
command -v valgrind >/dev/null || missing+=(valgrind)
# Without their recommendations (graphics, sound, fonts): the tests run wine headless.
lean=()
command -v x86_64-w64-mingw32-gcc >/dev/null || lean+=(gcc-mingw-w64-x86-64)
[ -x /usr/lib/wine/wine64 ] || lean+=(wine64)
if [ ${#missing[@]} -gt 0 ] || [ ${#lean[@]} -gt 0 ]; then
  echo "setup: installing $(echo "${missing[@]}" "${lean[@]}") (Debian packages)"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  [ ${#missing[@]} -eq 0 ] || DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
  [ ${#lean[@]} -eq 0 ] || DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${lean[@]}" >/dev/null
fi

command -v cargo >/dev/null || { echo "setup: cargo is missing: install Rust with rustup first" >&2; exit 1; }
win64_target=x86_64-pc-windows-gnu
if ! command -v rustup >/dev/null; then
  echo "setup: rustup is missing: add the Rust target $win64_target by hand, or the packager skips win64" >&2
elif ! rustup target list --installed 2>/dev/null | grep -x "$win64_target" >/dev/null; then
  echo "setup: adding the Rust target $win64_target (rustup)"
  rustup target add "$win64_target" >/dev/null 2>&1 ||
    echo "setup: could not add the Rust target $win64_target: the packager skips win64" >&2
fi

# Redone when requirements.txt, requirements-mjcf.txt or pyproject.toml change. The editable install builds with the
# pinned setuptools already in the venv (--no-build-isolation), so it needs nothing beyond PyPI.
stamp=.venv/.requirements.sha
want=$(cat requirements.txt requirements-mjcf.txt pyproject.toml | sha256sum | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "setup: creating the Python venv in .venv"
  python3 -m venv .venv
  .venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.txt
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-deps -r requirements-mjcf.txt
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-build-isolation --no-deps -e .
  # ecos loads only with PyPI tbb's libtbb.so.12 preloaded (ftc.ecos.load): fail here, not in a test.
  .venv/bin/python -c "from ftc import ecos; ecos.load()" ||
    { echo "setup: ecos (ecospy) does not load with the venv's tbb: see the message above" >&2; exit 1; }
  echo "$want" > "$stamp"
fi
