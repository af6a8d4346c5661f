#!/usr/bin/env bash
# Static analysis of common/ and chapters/: clang-tidy (checks chosen in .clang-tidy) and
# cppcheck (suppressions, each with its reason, in tests/tools/cppcheck-suppressions.txt), both
# reading the compile commands of an already configured build (default build/ci-clang:
# clang's view of the flags). common/'s headers are read through the one-line sources
# tests/cmake/unit.cmake generates per header (build/.../tests/headers/*.cpp), and the
# scene-file library's sources (common/scene/*.cpp) as they are.
#   tests/tools/analyse.sh [BUILD_DIR]
# Exit 0 when both are clean, 1 with their findings otherwise.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/ci-clang}
[ -f "$build/compile_commands.json" ] ||
    { echo "analyse.sh: no $build/compile_commands.json (configure that build first)" >&2; exit 2; }
mapfile -t sources < <(ls chapters/*/*.cpp common/*/*.cpp "$build"/tests/headers/*.cpp)
status=0

echo "clang-tidy: ${#sources[@]} sources"
printf '%s\n' "${sources[@]}" |
    xargs -P 2 -n 4 clang-tidy -p "$build" --quiet 2>/dev/null >"$build/clang-tidy.log" || status=1
if grep -q "warning:\|error:" "$build/clang-tidy.log"; then
    # Each header's finding repeats once per source that includes it: show each once.
    grep -E "^/.*: (warning|error):" "$build/clang-tidy.log" | sort -u
    status=1
fi

echo "cppcheck: the same sources"
# (cppcheck matches the filters against the paths made relative to this folder: chapters/...,
# common/..., never tests/unit/chapters/...)
cppcheck --project="$build/compile_commands.json" "--file-filter=chapters/*" "--file-filter=common/*" \
    "--file-filter=*tests/headers/*" --enable=warning,style,performance,portability \
    --inline-suppr --suppressions-list=tests/tools/cppcheck-suppressions.txt \
    --error-exitcode=1 --quiet -j 2 --template='{file}:{line}: {severity} ({id}): {message}' ||
    status=1

[ $status -eq 0 ] && echo "analyse.sh: clang-tidy and cppcheck clean"
exit $status
