#!/bin/sh
# How every output is written, run on one program:
#   file_rules.sh PROGRAM DIR PRIVATE_DEV
# - a new file follows the umask; a replaced file keeps its mode (0600 stays 0600);
# - a symbolic link is written through: its target changes, the link stays a link, and a
#   dangling link creates its target;
# - --out /dev/stdout into a pipe writes the PNG there, and --out /dev/null writes nothing,
#   or, for a chapter that writes files beside its image, both are refused with one line
#   before any work; either way /dev holds afterwards what it held before. Tried with a
#   /dev of its own (private_dev.sh, as root), so the real /dev is never touched;
# - /dev/stdout with stdout closed is an error, and /dev/stdout stays the link it was;
# - a report into a pipe whose reader has gone ends quietly.
set -u
program=$1
private_dev=$3
. "$(dirname "$0")/script_lib.sh"
start_in "$2"
mode() { stat -c %a "$1"; }
name=$(basename "$program")

(umask 027 && "$program" --size 8x8 --out new.png --json new.json --quiet) || fail "umask 027 run"
[ "$(mode new.png)" = 640 ] || fail "new.png is $(mode new.png) under umask 027, expected 640"
[ "$(mode new.json)" = 640 ] || fail "new.json is $(mode new.json) under umask 027, expected 640"
"$program" --size 8x8 --out secret.png --quiet && chmod 600 secret.png
"$program" --size 16x16 --out secret.png --quiet || fail "replacing secret.png"
[ "$(mode secret.png)" = 600 ] || fail "a replaced 0600 file is $(mode secret.png)"

mkdir real
"$program" --size 8x8 --out real/a.png --quiet
ln -s real/a.png link.png
"$program" --size 16x16 --out link.png --quiet || fail "writing through link.png"
[ -L link.png ] || fail "link.png is no longer a link"
ln -s made.png dangling.png
"$program" --size 8x8 --out dangling.png --quiet || fail "writing through a dangling link"
[ -L dangling.png ] && [ -f made.png ] || fail "the dangling link's target was not created"

for device in /dev/stdout /dev/null; do
    "$private_dev" dev-after sh -c '"$0" --size 8x8 --out "$1" --quiet 2>device.err | wc -c >device.bytes
        code=$(cat device.err | wc -l); echo $code >device.lines' "$program" "$device"
    bytes=$(cat device.bytes)
    if [ -s device.err ]; then
        grep -qx "$name: error: --out '$device' is not a file, so '$device-[a-z-]*\.[a-z]*' cannot be written beside it" device.err &&
            [ "$(cat device.lines)" = 1 ] || fail "--out $device: $(cat device.err)"
        echo "--out $device refused: $(cat device.err)"
    elif [ $device = /dev/stdout ] && [ "$bytes" -le 8 ]; then
        fail "a PNG through a pipe to wc: $bytes bytes"
    fi
    dev_unchanged "--out $device"
done

"$private_dev" dev-after sh -c '"$0" --size 8x8 --out /dev/stdout --quiet >&- 2>stdout-closed.err
    echo $? >stdout-closed.code
    if [ -L /dev/stdout ]; then echo link >stdout-after; else echo replaced >stdout-after; fi' "$program"
[ "$(cat stdout-closed.code)" = 1 ] || fail "--out /dev/stdout with stdout closed exited $(cat stdout-closed.code)"
[ "$(cat stdout-after)" = link ] || fail "/dev/stdout was replaced"
grep -qx "$name: error: cannot write /dev/stdout: file descriptor 1 is closed" stdout-closed.err ||
    fail "stdout closed: the message was: $(cat stdout-closed.err)"
dev_unchanged "--out /dev/stdout with stdout closed"

# A reader that has gone (`| true`): the program ends quietly (SIGPIPE), never with a message.
err=$( { env --default-signal=PIPE "$program" --size 8x8 --out piped.png | true; } 2>&1 )
[ -z "$err" ] || fail "a pipe closed early gave a message: $err"

left=$(ls -A | grep -E '^\.raystep-|\.tmp-' | tr '\n' ' ')
[ -z "$left" ] || fail "temporary files left: $left"
[ $status = 0 ] && echo "all file rules hold"
exit $status
