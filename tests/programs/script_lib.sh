# What the shell scripts in tests/programs/ share, sourced (`. script_lib.sh`) before they
# start: an empty folder to work in, failures counted in $status, the width a PNG and a
# JSON report give, and the check of what a private /dev (private_dev.sh) held afterwards.
start_in() { rm -rf "$1" && mkdir -p "$1" && cd "$1" || exit 1; }
status=0
fail() { echo "FAILED: $*"; status=1; }
png_width() { od -An -tu1 -j16 -N4 "$1" | awk '{ print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4 }'; }
json_width() { sed -n 's/^  "width": \([0-9]*\),$/\1/p' "$1"; }
# The file dev-after, when private_dev.sh wrote one, must list only the nodes it made.
dev_unchanged() {
    [ ! -f dev-after ] ||
        [ "$(tr '\n' ' ' <dev-after)" = "fd l full c null c random c stderr l stdin l stdout l tty c urandom c zero c " ] ||
        fail "$1: the private /dev holds afterwards: $(tr '\n' ' ' <dev-after)"
    rm -f dev-after
}
