#!/bin/sh
# How every output is written, run on one program:
#   file_rules.sh PROGRAM DIR
# - a new file follows the umask; a replaced file keeps its mode (0600 stays 0600);
# - a symbolic link is written through: its target changes, the link stays a link, and a
#   dangling link creates its target;
# - /dev/stdout with stdout closed is an error, and /dev/stdout stays the link it was. Tried
#   inside a private mount namespace with its own /dev (unshare, as root): the real /dev is
#   never touched. Skipped, saying so, where unshare cannot do that.
# - a pipe with a reader is written (`--out /dev/stdout --quiet | wc -c`); a report into a
#   pipe whose reader has gone ends quietly.
set -u
program=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
status=0
fail() { echo "FAILED: $*"; status=1; }
mode() { stat -c %a "$1"; }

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

bytes=$("$program" --size 8x8 --out /dev/stdout --quiet | wc -c)
[ "$bytes" -gt 8 ] || fail "a PNG through a pipe to wc: $bytes bytes"

# A reader that has gone (`| true`): the program ends quietly (SIGPIPE), never with a message.
err=$( { env --default-signal=PIPE "$program" --size 8x8 --out piped.png | true; } 2>&1 )
[ -z "$err" ] || fail "a pipe closed early gave a message: $err"

if [ "$(id -u)" = 0 ] && unshare -m true 2>/dev/null; then
    # In the namespace: a tmpfs over /dev holding only the stdout link, then stdout closed.
    unshare -m sh -c '
        mount -t tmpfs raystep-test-dev /dev || exit 3
        ln -s /proc/self/fd/1 /dev/stdout
        "$0" --size 8x8 --out /dev/stdout --quiet >&- 2>stdout-closed.err
        echo $? >stdout-closed.code
        if [ -L /dev/stdout ]; then echo link >stdout-after; else echo replaced >stdout-after; fi
        ls -A /dev >dev-after' "$program"
    if [ ! -f stdout-closed.code ]; then
        echo "SKIP: cannot mount a private /dev here"
    else
        [ "$(cat stdout-closed.code)" = 1 ] || fail "--out /dev/stdout with stdout closed exited $(cat stdout-closed.code)"
        [ "$(cat stdout-after)" = link ] || fail "/dev/stdout was replaced"
        [ "$(cat dev-after)" = stdout ] || fail "left in /dev: $(cat dev-after | tr '\n' ' ')"
        grep -q "cannot write /dev/stdout: file descriptor 1 is closed" stdout-closed.err ||
            fail "stdout closed: the message was: $(cat stdout-closed.err)"
        echo "stdout closed: $(cat stdout-closed.err)"
    fi
else
    echo "SKIP: not root, or no unshare: the /dev/stdout case is not tried"
fi
left=$(ls -A | grep -E '^\.raystep-|\.tmp-' | tr '\n' ' ')
[ -z "$left" ] || fail "temporary files left: $left"
[ $status = 0 ] && echo "all file rules hold"
exit $status
