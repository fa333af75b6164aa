# Sourced by tools/sanitize.sh and tools/fuzz.sh: sets launcher, the CMake option of the compiler
# launcher. ccache only when the caller names a cache (CCACHE_DIR set, as a developer's shared cache
# is); otherwise none, so that the big targets compile with precompiled headers (NTRAILER_PCH in
# CMakeLists.txt; ccache cannot cache those compiles) — on a clean clone a cold cache only costs.
# The option is always passed, empty or not: a build folder configured before keeps its cached one.
launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=)
if [ -n "${CCACHE_DIR:-}" ] && command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
