# Sourced by tools/setup.sh and .ci/run. With ccache installed, every clone of the project on
# this machine shares one compiler cache: paths are made relative to the clone, so a fresh
# clone reuses what an earlier one compiled. Without ccache nothing changes.
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
  export CCACHE_DIR="${CCACHE_DIR:-${HOME:-/root}/.cache/ccache}"
  export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-20G}"
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
fi
