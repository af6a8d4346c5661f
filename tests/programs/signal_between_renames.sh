#!/bin/sh
# A signal between the renames of a run that writes an image and a JSON: the pair stays a
# pair (both new: the signal waits until the renames are done), the program dies of the
# signal, and no temporary file or old copy is left.
#   signal_between_renames.sh PROGRAM SIGNAL_AFTER_RENAME_LIBRARY DIR
# The library (tests/tools/signal_after_rename.cpp) sends SIGTERM right after the first
# rename: the moment to test, reached without guessing at timings.
set -u
program=$1
library=$2
. "$(dirname "$0")/script_lib.sh"
start_in "$3"

"$program" --size 8x8 --out x.png --json x.json --quiet || { echo "FAILED: the earlier pair"; exit 1; }
# A sanitizer's runtime wants to be the first library loaded: let the preloaded one come first.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" LD_PRELOAD=$library \
    env --default-signal "$program" --size 16x16 --out x.png --json x.json --quiet
code=$?
[ $code = 143 ] || fail "exit $code, expected 143 (SIGTERM)"
image=$(png_width x.png)
json=$(json_width x.json)
[ "$image" = "$json" ] || fail "the image is ${image}px wide, the JSON says ${json}"
left=$(ls -A | grep -v '^x\.png$' | grep -v '^x\.json$' | tr '\n' ' ')
[ -z "$left" ] || fail "left behind: $left"
[ $status = 0 ] && echo "SIGTERM between the renames: exit 143, image and JSON both ${image}px, nothing else left"
exit $status
