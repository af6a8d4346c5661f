#!/bin/sh
# Chapter 11's window ends cleanly on SIGINT and SIGTERM: exit 0, the report printed, and no
# file left in its folder (no screenshot was asked for).
#   live_signal.sh PROGRAM XVFB_RUN DIR
set -u
program=$1
xvfb=$2
dir=$3
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
status=0
for signal in INT TERM; do
    # xvfb-run stays the parent; the signal goes to the program itself, found by its pid file.
    "$xvfb" -a sh -c 'echo $$ >pid; exec "$0" --window --size 160x120 --quiet' "$program" 2>err &
    runner=$!
    tries=0
    while [ ! -s pid ] && [ $tries -lt 100 ]; do sleep 0.1; tries=$((tries + 1)); done
    sleep 2  # the window is open and drawing
    kill -"$signal" "$(cat pid)"
    wait $runner
    code=$?
    [ $code = 0 ] || { echo "FAILED: SIG$signal: exit $code: $(cat err)"; status=1; }
    rm -f pid err
    left=$(ls -A | tr '\n' ' ')
    [ -z "$left" ] || { echo "FAILED: SIG$signal left: $left"; status=1; }
done
[ $status = 0 ] && echo "SIGINT and SIGTERM: exit 0, nothing left"
exit $status
