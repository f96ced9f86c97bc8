# The build trees the test and fuzz scripts share, configured in one place (sourced, not run).
#   configure_tree release   build/release: Release, gcc, every target (the tests, Python, benchmarks)
#   configure_tree asan      build/asan: clang, AddressSanitizer + UndefinedBehaviorSanitizer and
#                            libFuzzer's coverage instrumentation, at -O1 with line tables only: the
#                            unit, planning and render tests and the fuzz targets, from one set of
#                            objects (tools/test.sh --sanitize, tools/fuzz.sh)
#   configure_tree tsan      build/tsan: clang, ThreadSanitizer, -O1 with line tables only
# Every tree is built with Ninja and compiled through ccache when they are installed
# (tools/install-deps.sh installs both): a second build of unchanged sources, in this tree or a
# fresh clone on the same machine, compiles nothing.
# shellcheck shell=bash

build_jobs=$(nproc 2>/dev/null || echo 2)

configure_tree() {
  local kind=$1
  local args=(-S . -B "build/$kind" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
  command -v ninja > /dev/null && args+=(-G Ninja)
  # Sanitizer runs want line numbers in their reports, not a debugger's view: line tables cost a
  # fraction of -g's compile time and object size. -O1 is what ASan's and TSan's documentation
  # recommend for reports that match the source.
  local sanitizer_flags=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only"
    -DDEFVOL_BUILD_BENCHMARKS=OFF)
  case "$kind" in
    release) args+=(-DCMAKE_BUILD_TYPE=Release) ;;
    asan) args+=("${sanitizer_flags[@]}" -DDEFVOL_FUZZ=ON) ;;
    tsan) args+=("${sanitizer_flags[@]}" -DDEFVOL_SANITIZE_THREAD=ON) ;;
    *) echo "configure_tree: unknown tree $kind (release, asan, tsan)" >&2; return 2 ;;
  esac
  # A tree configured by another generator (an older checkout's Makefiles) cannot be reused.
  if [ -f "build/$kind/CMakeCache.txt" ] && [ -f "build/$kind/Makefile" ] &&
    command -v ninja > /dev/null; then
    rm -rf "build/$kind"
  fi
  mkdir -p build
  cmake "${args[@]}" > "build/configure_$kind.log" 2>&1 || {
    cat "build/configure_$kind.log" >&2
    return 1
  }
}

# The ten slowest tests of a ctest output file (lines "N/M Test #K: name ... Passed 1.23 sec").
slowest_tests() {
  echo "ten slowest tests ($1):"
  grep -E 'Test +#[0-9]+: ' "$1" |
    sed -E 's/.*Test +#[0-9]+: ([^ ]+) .* ([0-9]+\.[0-9]+) sec.*/\2 \1/' |
    sort -rn | awk 'NR <= 10 { printf "  %8.2f s  %s\n", $1, $2 }'
  # (awk reads to the end: `head` would close the pipe early, and under pipefail sort's SIGPIPE
  # failed the run)
}
