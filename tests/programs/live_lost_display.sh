#!/bin/sh
# Chapter 11's window when its display goes away (what xkill does to the window's connection,
# and what the X server's end does): one line on stderr and exit code 1, not Xlib's two lines.
# The test starts its own Xvfb (-displayfd picks a free display), opens the window, and ends
# the server under it.
#   live_lost_display.sh PROGRAM DIR
set -u
program=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
Xvfb -displayfd 3 -nolisten tcp 3>display 2>xvfb.log &
server=$!
tries=0
while [ ! -s display ] && [ $tries -lt 100 ]; do sleep 0.1; tries=$((tries + 1)); done
[ -s display ] || { echo "FAILED: Xvfb did not start: $(cat xvfb.log)"; kill $server; exit 1; }
DISPLAY=:$(cat display) "$program" --window --size 160x120 --quiet >out 2>err &
window=$!
sleep 2  # the window is open and drawing
kill $server
wait $server
wait $window
code=$?
status=0
[ $code = 1 ] || { echo "FAILED: exit $code, expected 1"; status=1; }
lines=$(wc -l <err)
grep -q "^11_live: error: the window's display is gone" err && [ "$lines" = 1 ] ||
    { echo "FAILED: expected one line on stderr, got $lines:"; cat err; status=1; }
[ $status = 0 ] && echo "display gone: $(cat err), exit 1"
exit $status
