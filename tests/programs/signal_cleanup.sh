#!/bin/sh
# A program killed by SIGTERM, SIGINT or SIGHUP while it writes its files leaves no temporary
# file behind, and dies of that signal.
#   signal_cleanup.sh PROGRAM DIR
# Chapter 05 writes its image, then its linear image. The linear image goes to a named pipe
# that this script holds open but never reads, so the program blocks in that write after
# 64 KiB, with its main image staged as a temporary file: the moment to send the signal,
# reached without guessing at timings.
set -u
program=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
status=0
for signal in TERM INT HUP; do
    rm -f x.png x-linear.png .raystep-*
    mkfifo x-linear.png
    exec 3<>x-linear.png              # a reader that never reads (O_RDWR never blocks)
    # A background job of a non-interactive shell starts with SIGINT ignored, and a shell
    # cannot undo that (POSIX): env --default-signal (coreutils 8.31) does.
    env --default-signal=INT,TERM,HUP "$program" --size 1024x1024 --out x.png --quiet &
    pid=$!
    waited=0
    until [ -n "$(ls -A | grep -E '^\.raystep-|\.tmp-')" ] || [ $waited -ge 600 ]; do
        sleep 0.1
        waited=$((waited + 1))
    done
    sleep 0.5                          # into the blocked write of the linear image
    kill -s "$signal" $pid
    # A program that ignores the signal would block for ever: give it 30 s, then kill it.
    waited=0
    while kill -0 $pid 2>/dev/null && [ $waited -lt 300 ]; do
        sleep 0.1
        waited=$((waited + 1))
    done
    kill -0 $pid 2>/dev/null && { echo "SIG$signal: still running after 30 s"; kill -KILL $pid; }
    wait $pid
    code=$?
    exec 3<&-
    left=$(ls -A | grep -v '^x-linear.png$' | tr '\n' ' ')
    case $signal in TERM) number=15 ;; INT) number=2 ;; HUP) number=1 ;; esac
    expected=$((128 + number))
    if [ -n "$left" ] || [ "$code" -ne "$expected" ]; then
        echo "SIG$signal: exit $code (expected $expected), left behind: ${left:-nothing}"
        status=1
    else
        echo "SIG$signal: exit $code, nothing left behind"
    fi
done
exit $status
