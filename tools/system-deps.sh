#!/usr/bin/env bash
# Debian packages the tests need: libclang-dev (bindgen in the fmi importer used by the Rust
# integration tests) and libtbb12 (the ecos importer). Installs them only if missing.
set -euo pipefail
need=()
dpkg -s libclang-dev >/dev/null 2>&1 || need+=(libclang-dev)
dpkg -s libtbb12 >/dev/null 2>&1 || need+=(libtbb12)
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need[@]}" >/dev/null
fi
