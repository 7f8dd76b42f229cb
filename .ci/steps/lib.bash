# Shared by the .ci/steps/*.sh scripts of the embedding surface (sourced,
# not run).  .ci/run gives COIL_ROOT, COIL_CI_DIR and COIL_JOBS; run alone,
# a step sets them itself and builds what it needs.
COIL_ROOT=${COIL_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
COIL_CI_DIR=${COIL_CI_DIR:-$COIL_ROOT/build/ci}
COIL_JOBS=${COIL_JOBS:-2}
export COIL_ROOT COIL_CI_DIR COIL_JOBS

step_name=$(basename "${BASH_SOURCE[1]:-step}" .sh)
say() { echo "$step_name: $*"; }
die() {
  echo "$step_name: FAILED: $*" >&2
  exit 1
}

coil_abi_major() {
  sed -n 's/^set(COIL_ABI_MAJOR \([0-9]*\)).*/\1/p' "$COIL_ROOT/CMakeLists.txt"
}

# The default build of .ci/run (RelWithDebInfo, tests on); configured and
# built here when a step runs without it.  Prints its directory.
coil_default_build() {
  local build=$COIL_CI_DIR/default
  mkdir -p "$COIL_CI_DIR"
  if [[ ! -f $build/libcoil.so.$(coil_abi_major) ]]; then
    say "no default build in $build: building one" >&2
    cmake -S "$COIL_ROOT" -B "$build" -DCOIL_BUILD_BENCH=OFF >"$COIL_CI_DIR/default-configure.log" \
      2>&1 || { cat "$COIL_CI_DIR/default-configure.log" >&2; die "configure"; }
    cmake --build "$build" --parallel "$COIL_JOBS" >"$COIL_CI_DIR/default-build.log" 2>&1 ||
      { tail -n 50 "$COIL_CI_DIR/default-build.log" >&2; die "build"; }
  fi
  echo "$build"
}

# Installs the default build into $COIL_CI_DIR/embedding-prefix (fresh each
# time) and prints the prefix.
coil_install_prefix() {
  local build prefix=$COIL_CI_DIR/embedding-prefix
  mkdir -p "$COIL_CI_DIR"
  build=$(coil_default_build)
  rm -rf "$prefix"
  cmake --install "$build" --prefix "$prefix" >"$COIL_CI_DIR/embedding-install.log" 2>&1 ||
    { cat "$COIL_CI_DIR/embedding-install.log" >&2; die "cmake --install"; }
  echo "$prefix"
}

# The installed shared library's directory (lib/ or lib/<multiarch>/).
coil_libdir() {
  dirname "$(find "$1" -name "libcoil.so.$(coil_abi_major)" -print -quit)"
}
