#!/bin/sh
# A program killed while it writes its files, by any signal that ends a program from outside
# (a kill, Ctrl-C or Ctrl-\, a closed terminal or pipe, a timer, a CPU or file size limit),
# leaves no temporary file behind, and dies of that signal.
#   signal_cleanup.sh PROGRAM DIR
# Chapter 05 writes its image, then its linear image. The linear image goes to a named pipe
# that this script holds open but never reads, so the program blocks in that write after
# 64 KiB, with its main image staged as a temporary file: the moment to send the signal,
# reached without guessing at timings. SIGXFSZ comes by itself, from `ulimit -f 1`.
set -u
ulimit -c 0  # SIGQUIT's default end writes a core file
program=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
status=0
number_of() {  # Linux's numbers (signal(7)); dash's kill -l gives no number for a name
    case $1 in HUP) echo 1 ;; INT) echo 2 ;; QUIT) echo 3 ;; USR1) echo 10 ;; USR2) echo 12 ;;
        PIPE) echo 13 ;; ALRM) echo 14 ;; TERM) echo 15 ;; XCPU) echo 24 ;; XFSZ) echo 25 ;;
        VTALRM) echo 26 ;; PROF) echo 27 ;; esac
}
for signal in TERM INT HUP QUIT PIPE ALRM USR1 USR2 XCPU VTALRM PROF; do
    rm -f x.png x-linear.png .raystep-*
    mkfifo x-linear.png
    exec 3<>x-linear.png              # a reader that never reads (O_RDWR never blocks)
    # A background job of a non-interactive shell starts with SIGINT ignored, and a shell
    # cannot undo that (POSIX): env --default-signal (coreutils 8.31) does.
    env --default-signal "$program" --size 1024x1024 --out x.png --quiet &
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
    expected=$((128 + $(number_of "$signal")))
    if [ -n "$left" ] || [ "$code" -ne "$expected" ]; then
        echo "SIG$signal: exit $code (expected $expected), left behind: ${left:-nothing}"
        status=1
    else
        echo "SIG$signal: exit $code, nothing left behind"
    fi
done
rm -f x-linear.png
(ulimit -f 1 && exec env --default-signal "$program" --size 1024x1024 --out x.png --quiet)
code=$?
left=$(ls -A | tr '\n' ' ')
if [ -n "$left" ] || [ "$code" -ne $((128 + $(number_of XFSZ))) ]; then
    echo "SIGXFSZ: exit $code (expected $((128 + $(number_of XFSZ)))), left behind: ${left:-nothing}"
    status=1
else
    echo "SIGXFSZ: exit $code, nothing left behind"
fi
exit $status
