#!/usr/bin/env bash
# Runs the fuzz targets for a bounded time each, from build/fuzz (preset "fuzz", clang).
#   tests/fuzz/run.sh TARGET SECONDS      one target (fuzz_intersect, fuzz_cli, fuzz_cases, fuzz_render,
#                                         fuzz_scene, fuzz_obj)
#   tests/fuzz/run.sh all SECONDS         every target, SECONDS each
# Each target keeps its corpus in build/fuzz/corpus/TARGET (so runs build on each other) and
# writes any crashing input to build/fuzz/findings/. Prints one summary line per target:
# executions, corpus size, and whether it found anything (exit 1 if it did).
set -euo pipefail
cd "$(dirname "$0")/../.."
targets=(fuzz_intersect fuzz_cli fuzz_cases fuzz_render fuzz_scene fuzz_obj)
[ $# -eq 2 ] || { echo "usage: tests/fuzz/run.sh TARGET|all SECONDS" >&2; exit 2; }
[[ "$2" =~ ^[0-9]+$ ]] && [ "$2" -gt 0 ] || { echo "run.sh: SECONDS must be a positive whole number" >&2; exit 2; }
if [ "$1" = all ]; then selected=("${targets[@]}"); else selected=("$1"); fi

# The seeds of fuzz_obj, made afresh in build/fuzz/seeds/fuzz_obj (libFuzzer would read every
# file of a folder it is given, and assimp's has pictures beside its models): each .obj of
# assimp's folder, and for each that names a .mtl of that folder, the OBJ with its "mtllib"
# lines saying x.mtl, the separator line, then the .mtl, as fuzz_obj.cpp splits an input.
obj_seeds() {
    local from=/usr/share/assimp/models/OBJ to=build/fuzz/seeds/fuzz_obj obj mtl
    rm -rf "$to"
    mkdir -p "$to"
    [ -d "$from" ] || { echo "$to"; return; }
    for obj in "$from"/*.obj; do
        [ -f "$obj" ] || continue
        cp "$obj" "$to/"
        mtl=$(sed -n 's/^mtllib *\(\.\/\)\{0,1\}\([^ ]*\.mtl\) *\r\{0,1\}$/\2/p' "$obj" | head -1)
        [ -n "$mtl" ] && [ -f "$from/$mtl" ] || continue
        { sed 's/^mtllib .*/mtllib x.mtl/' "$obj"; printf '#--mtl--\n'; cat "$from/$mtl"; } \
            >"$to/$(basename "$obj" .obj)+mtl.obj"
    done
    echo "$to"
}

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j2
status=0
for target in "${selected[@]}"; do
    binary=build/fuzz/fuzz/$target
    [ -x "$binary" ] || { echo "run.sh: no fuzz target '$target' (have: ${targets[*]})" >&2; exit 2; }
    corpus=build/fuzz/corpus/$target
    findings=build/fuzz/findings
    log=build/fuzz/$target.log
    mkdir -p "$corpus" "$findings"
    set +e
    dict=()
    seeds=()
    max_len=256
    case $target in fuzz_cli|fuzz_render) dict=(-dict=tests/fuzz/cli.dict) ;; esac
    # The scene reader starts from the scenes in scenes/ (read, never written: the corpus
    # libFuzzer adds to is the first folder), whole files of up to 8 KiB.
    case $target in fuzz_scene) dict=(-dict=tests/fuzz/scene.dict) seeds=(scenes) max_len=8192 ;; esac
    # The OBJ reader starts from assimp's test models (Debian's assimp-testmodels, installed by
    # ./raystep deps; read, never written), whole files of up to 16 KiB: obj_seeds copies them
    # into the build folder (it may be absent: then no seeds, and no error).
    case $target in fuzz_obj) dict=(-dict=tests/fuzz/obj.dict) seeds=("$(obj_seeds)") max_len=16384 ;; esac
    "$binary" "${dict[@]}" -max_total_time="$2" -max_len="$max_len" -timeout=10 -rss_limit_mb=1024 -print_final_stats=1 \
        -artifact_prefix="$findings/$target-" "$corpus" "${seeds[@]}" >"$log" 2>&1
    code=$?
    set -e
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    size=$(find "$corpus" -type f | wc -l)
    if [ "$code" -eq 0 ]; then
        echo "$target: ${runs:-?} executions in $2 s, corpus $size inputs, no findings"
        grep "^tally" "$log" || true
    else
        echo "$target: FOUND a problem after ${runs:-?} executions (exit $code); see $log and $findings/"
        grep -m3 -E "fuzz_|ERROR|runtime error" "$log" || true
        status=1
    fi
done
exit $status
