#!/bin/sh
# The test suite writes nothing outside its build and temporary folders. Two CTest fixtures
# around every other test (the last block of tests/CMakeLists.txt):
#   outside_writes.sh snapshot FILE SOURCE    lists what lies outside them into FILE
#   outside_writes.sh check FILE SOURCE       lists again; fails, naming each entry, when
#                                             one appeared, went, or changed kind
# What is listed: every entry of /dev with its kind (not /dev/pts, /dev/shm and /dev/mqueue,
# where terminals and shared memory come and go), the entries at the top of / and of the
# home folder, and the files in the source tree that git does not track (collapsed by
# folder, so the build folder is one line).
set -u
what=$1
file=$2
source=$3

list() {
    find /dev -xdev \( -path /dev/pts -o -path /dev/shm -o -path /dev/mqueue \) -prune -o -printf '%y %p\n'
    find / "${HOME:-/root}" -mindepth 1 -maxdepth 1 -printf '%y %p\n' 2>/dev/null
    if git -C "$source" rev-parse 2>/dev/null; then
        git -C "$source" status --porcelain --ignored | grep -E '^(\?\?|!!) ' | sed "s|^...|source: |"
    fi
}

case $what in
    snapshot)
        list | LC_ALL=C sort >"$file"
        echo "outside the build and temporary folders: $(wc -l <"$file") entries"
        ;;
    check)
        list | LC_ALL=C sort >"$file.after"
        changed=$(LC_ALL=C comm -3 "$file" "$file.after")
        if [ -n "$changed" ]; then
            echo "FAILED: the tests changed what lies outside their folders (left: before, right: after):"
            echo "$changed"
            exit 1
        fi
        echo "nothing appeared, went or changed outside the build and temporary folders"
        ;;
esac
