#!/bin/sh
# The page checks fail where they must: each rule broken once, on a small book of its own.
#   pagecheck_rules.sh PAGECHECK DOCSYNC DIR
# pagecheck --history on a page that tells the code's history, --words on a chapter page that
# is too long, --commands on a bare program name and on a flag the program does not have,
# --anchors on a link to a heading that is not there, --measured on a measured figure no
# report of the page prints; docsync on a printed report whose command is not run from the
# root as written, and on one whose "$ command" line is not the command that printed it. A
# clean page passes all of them.
set -u
pagecheck=$1
docsync=$2
dir=$3
rm -rf "$dir"
mkdir -p "$dir/root/docs" "$dir/root/chapters/02_closest_hit" "$dir/bin"
status=0
fail() { echo "FAILED: $*"; status=1; }

cat > "$dir/bin/02_closest_hit" <<'SCRIPT'
#!/bin/sh
case "$1" in
  --help) printf 'usage: 02_closest_hit [options]\n  --size WxH\n  --frames N\n' ;;
  *) printf 'primary rays   307,200\n' ;;
esac
SCRIPT
chmod +x "$dir/bin/02_closest_hit"

clean='# 02 · A page

The program traces one ray a pixel. Either way it is no longer "free".

```sh
build/release/bin/02_closest_hit --frames 5
```

<!-- output: build/release/bin/02_closest_hit --frames 5 -->
```text
$ build/release/bin/02_closest_hit --frames 5
primary rays   307,200
```'
page="$dir/root/docs/02-page.md"
run() {  # run NAME TOOL ARGS...: the tool on the book, its output in DIR/NAME.out; its status
    name=$1
    shift
    "$@" > "$dir/$name.out" 2>&1
}
book() { printf '%s\n' "$1" > "$page"; }

book "$clean"
run clean_history "$pagecheck" --root "$dir/root" --history || fail "a clean page failed --history: $(cat "$dir/clean_history.out")"
run clean_words "$pagecheck" --root "$dir/root" --words 4000 || fail "a short page failed --words: $(cat "$dir/clean_words.out")"
run clean_commands "$pagecheck" --root "$dir/root" --bin "$dir/bin" --commands ||
    fail "a clean page failed --commands: $(cat "$dir/clean_commands.out")"
run clean_docsync "$docsync" --check --root "$dir/root" --bin "$dir/bin" --work "$dir/work" ||
    fail "a clean page failed docsync: $(cat "$dir/clean_docsync.out")"

book "$clean

Either way it is no longer free."
run not_allowed "$pagecheck" --root "$dir/root" --history && fail "--history passed a sentence not on the allowed list"

for history in "The loop used to count in memory." "An earlier version of this chapter turned the table." \
               "Fused multiply-adds were tried and rejected." "The function now fills a record it is given." \
               "We measured eight runs of the two builds, swapped each run."; do
    book "$clean

$history"
    run history "$pagecheck" --root "$dir/root" --history && fail "--history passed: $history"
done

book "$clean

$(yes word | head -n 4001 | tr '\n' ' ')"
run words "$pagecheck" --root "$dir/root" --words 4000 && fail "--words passed a page of more than 4000 words"

book "$clean

\`02_closest_hit --frames 5\` draws it."
run bare_span "$pagecheck" --root "$dir/root" --bin "$dir/bin" --commands && fail "--commands passed a bare program name"
book "$clean

\`build/release/bin/02_closest_hit --scene bench\` draws it."
run no_flag "$pagecheck" --root "$dir/root" --bin "$dir/bin" --commands && fail "--commands passed a flag the program lacks"
book "$clean

\`build/release/bin/08_fast --steps\` draws it."
run no_program "$pagecheck" --root "$dir/root" --bin "$dir/bin" --commands && fail "--commands passed a program that does not exist"

book "$clean

See [the page](#02--a-page) and [its command](02-page.md#no-such-section)."
run anchor "$pagecheck" --root "$dir/root" --anchors && fail "--anchors passed a link to a missing heading"
grep -q "no heading '#no-such-section'" "$dir/anchor.out" || fail "--anchors did not name the missing heading"
grep -q "#02--a-page" "$dir/anchor.out" && fail "--anchors refused the page's own heading"

book "$clean

It runs in ~0.51 ms."
run measured "$pagecheck" --root "$dir/root" --measured && fail "--measured passed a figure no report on the page prints"
book "$(printf '%s\n' "$clean" | sed 's/primary rays   307,200/primary rays   307,200\ntime           ~ 0.512 ms/')

It runs in ~0.51 ms."
run measured_shown "$pagecheck" --root "$dir/root" --measured || fail "--measured refused a figure its report prints: $(cat "$dir/measured_shown.out")"

book "$(printf '%s\n' "$clean" | sed 's#<!-- output: build/release/bin/#<!-- output: #')"
run bare_output "$docsync" --check --root "$dir/root" --bin "$dir/bin" --work "$dir/work" &&
    fail "docsync ran a printed command that does not start at the root"
book "$(printf '%s\n' "$clean" | sed 's#^\$ build/release/bin/02_closest_hit --frames 5#$ build/release/bin/02_closest_hit --frames 9#')"
run other_command "$docsync" --check --root "$dir/root" --bin "$dir/bin" --work "$dir/work" &&
    fail "docsync passed a block whose \$ line is not the command that printed it"

[ $status -eq 0 ] && echo "the page checks fail on every rule broken"
exit $status
