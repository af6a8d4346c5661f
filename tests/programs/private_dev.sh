#!/bin/sh
# Runs a command that names a path in /dev with a /dev of its own, so that a program that
# wrongly writes beside a device, or renames over one, damages nothing:
#   private_dev.sh LIST COMMAND ARGS...
# As root, where `unshare -m` works: in a private mount namespace, over a fresh tmpfs /dev
# holding only the usual nodes (null, zero, full, random, urandom, tty) and links (fd,
# stdin, stdout, stderr), it runs COMMAND, then writes what that /dev holds afterwards to
# the file LIST, one "NAME TYPE" a line (c: a character device, l: a link, f: a file), and
# exits with COMMAND's status. Elsewhere
# (not root: /dev is not writable anyway) it runs COMMAND as it is and writes no LIST.
list=$1
shift
if [ "$(id -u)" != 0 ] || ! unshare -m true 2>/dev/null; then
    exec "$@"
fi
exec unshare -m sh -c '
    list=$1
    shift
    mount -t tmpfs -o mode=755 raystep-private-dev /dev || exit 125
    mknod -m 666 /dev/null c 1 3 && mknod -m 666 /dev/zero c 1 5 && mknod -m 666 /dev/full c 1 7 &&
        mknod -m 666 /dev/random c 1 8 && mknod -m 666 /dev/urandom c 1 9 &&
        mknod -m 666 /dev/tty c 5 0 || exit 125
    ln -s /proc/self/fd /dev/fd && ln -s /proc/self/fd/0 /dev/stdin &&
        ln -s /proc/self/fd/1 /dev/stdout && ln -s /proc/self/fd/2 /dev/stderr || exit 125
    "$@"
    code=$?
    find /dev -mindepth 1 -maxdepth 1 -printf "%f %y\n" | LC_ALL=C sort >"$list"
    exit $code' sh "$list" "$@"
