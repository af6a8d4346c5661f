#!/bin/sh
# Chapter 11's window on SIGINT, SIGTERM and SIGHUP: it closes as on Esc, then the program dies
# of that signal, as every other chapter does (the shell sees 128 + N): no report on stdout,
# nothing on stderr, and no file left in its folder (no screenshot was asked for).
#   live_signal.sh PROGRAM XVFB_RUN DIR
set -u
program=$1
xvfb=$2
dir=$3
rm -rf "$dir" "$dir.Xauthority"
mkdir -p "$dir"
cd "$dir" || exit 1
status=0
for pair in INT:2 TERM:15 HUP:1; do
    signal=${pair%:*}
    # xvfb-run stays the parent; the signal goes to the program itself, found by its pid file.
    # A job started with & has SIGINT ignored (as nohup would have SIGHUP), and the program
    # keeps a signal ignored: env gives it SIGINT as a terminal's foreground job has it.
    # xvfb-run keeps its display's cookie in a file of ours (-f), not in a temporary folder of
    # its own, whose removal can fail after the program has ended (exit 5).
    "$xvfb" -a -f "$dir.Xauthority" env --default-signal=INT sh -c 'echo $$ >pid; exec "$0" --window --size 160x120' "$program" \
        >out 2>err &
    runner=$!
    tries=0
    while [ ! -s pid ] && [ $tries -lt 100 ]; do sleep 0.1; tries=$((tries + 1)); done
    sleep 2  # the window is open and drawing
    kill -"$signal" "$(cat pid)"
    wait $runner
    code=$?
    expected=$((128 + ${pair#*:}))
    [ $code = $expected ] || { echo "FAILED: SIG$signal: exit $code, expected $expected: $(cat err)"; status=1; }
    [ ! -s out ] || { echo "FAILED: SIG$signal: a report on stdout: $(cat out)"; status=1; }
    # (xvfb-run's shell names a signal that killed its command: "Terminated", "Hangup".)
    said=$(grep -v -x -e Terminated -e Hangup err)
    [ -z "$said" ] || { echo "FAILED: SIG$signal: stderr: $said"; status=1; }
    rm -f pid out err
    left=$(ls -A | tr '\n' ' ')
    [ -z "$left" ] || { echo "FAILED: SIG$signal left: $left"; status=1; }
done
[ $status = 0 ] && echo "SIGINT, SIGTERM and SIGHUP: the window closed, killed by the signal, nothing left"
exit $status
