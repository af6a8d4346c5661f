#!/bin/sh
# The outputs that are not regular files, and the report beside them, on one program (the
# shell's code is the same for every chapter):
#   stdout_rules.sh PROGRAM DIR PRIVATE_DEV
# Every case names /dev/stdout, and a program that renamed over it would replace the
# machine's: as root the whole script runs with a /dev of its own (private_dev.sh), which
# must hold at the end what it held at the start.
# - /dev/stdout is written through the descriptor, as cat would: appended to a `>>` file,
#   between what the shell wrote before and after, and never renamed over, even when it is
#   a deleted file or a link to /proc/self/fd/1 (two runs `>> file` were enough, with a
#   program that renamed over the file: the second found its stdout deleted);
# - a JSON on stdout is the whole of stdout (the report is not printed after it);
# - a FIFO that a program reads gets the image, however early the reader came;
# - the report prints a path's escape codes as \xNN;
# - two runs at once into the same image and JSON leave a pair from one run.
set -u
program=$1
private_dev=$3
. "$(dirname "$0")/script_lib.sh"
if [ "$(id -u)" = 0 ] && [ -z "${RAYSTEP_IN_PRIVATE_DEV:-}" ]; then
    RAYSTEP_IN_PRIVATE_DEV=1 "$private_dev" "$2.dev-after" "$0" "$@"
    code=$?
    [ -f "$2.dev-after" ] || { echo "SKIP: no /dev of its own here (unshare -m): not tried as root"; exit 0; }
    cd "$2" && mv "$2.dev-after" dev-after && status=$code
    dev_unchanged "the script"
    exit $status
fi
start_in "$2"

for size in 8x8 16x16; do "$program" --size $size --out j.png --json /dev/stdout --quiet; done >>r.jsonl
[ "$(grep -c '"chapter"' r.jsonl)" = 2 ] || fail "two runs >> r.jsonl kept $(grep -c '"chapter"' r.jsonl) JSON objects, not 2"

{ echo a; "$program" --size 8x8 --out /dev/stdout --quiet; echo b; } >f
[ "$(head -n 1 f)" = a ] && [ "$(tail -c 2 f)" = b ] && [ "$(head -c 6 f | tail -c 3)" = PNG ] ||
    fail "{ echo a; --out /dev/stdout; echo b; } > f is not a, the PNG, b"

# Stdout a deleted file: written through, and /dev/stdout stays the link it is.
sh -c 'exec >gone; rm gone; exec "$0" --size 8x8 --out x.png --json /dev/stdout --quiet' "$program" ||
    fail "--json /dev/stdout into a deleted file"
[ -L /dev/stdout ] || fail "--json /dev/stdout into a deleted file replaced /dev/stdout"
ln -s /proc/self/fd/1 L
sh -c 'exec >gone; rm gone; exec "$0" --size 8x8 --out x.png --json L --quiet' "$program" || fail "--json L (a link to fd 1)"
[ -L L ] || fail "the link L to /proc/self/fd/1 was replaced"

"$program" --size 8x8 --out x.png --json /dev/stdout >got.json || fail "--json /dev/stdout"
[ "$(head -c 1 got.json)" = "{" ] && [ "$(tail -n 1 got.json)" = "}" ] || fail "stdout is not the JSON alone: $(cat got.json)"
if python3 -c 1 2>/dev/null; then python3 -m json.tool got.json >/dev/null || fail "python3 -m json.tool refuses stdout"; fi

mkfifo f.png
cat f.png >got.png &
reader=$!
tries=0  # until the reader waits in open() for a writer (Linux names that wait wait_for_partner)
until [ "$(cat /proc/$reader/wchan 2>/dev/null)" = wait_for_partner ] || [ $tries -ge 50 ]; do
    sleep 0.1
    tries=$((tries + 1))
done
"$program" --size 8x8 --out f.png --quiet || fail "--out a FIFO that cat reads"
wait $reader
[ "$(head -c 4 got.png | tail -c 3)" = PNG ] || fail "the FIFO's reader got $(wc -c <got.png) bytes, not a PNG"

escaped=$(printf 'e\033[2Jx.png')
"$program" --size 8x8 --out "$escaped" >report.txt || fail "--out with an escape code in its name"
grep -q 'image written *e\\x1b\[2Jx.png (8x8)' report.txt || fail "the report does not show the path escaped"
! grep -q "$(printf '\033')" report.txt || fail "the report printed a raw escape code"

mismatched=0
for round in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do
    "$program" --size 8x8 --out pair.png --json pair.json --quiet &
    "$program" --size 16x16 --out pair.png --json pair.json --quiet
    wait
    [ "$(png_width pair.png)" = "$(json_width pair.json)" ] || mismatched=$((mismatched + 1))
done
[ $mismatched = 0 ] || fail "two runs at once left an image and a JSON of different runs $mismatched times in 20"

left=$(ls -A | grep -E '^\.raystep-' | tr '\n' ' ')
[ -z "$left" ] || fail "temporary files left: $left"
[ $status = 0 ] && echo "every rule for stdout, FIFOs and two runs at once holds"
exit $status
