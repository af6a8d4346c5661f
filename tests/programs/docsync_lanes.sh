#!/bin/sh
# The docs check's rule for a report recorded with another packet width:
#   docsync_lanes.sh DOCSYNC DIR
# A page's block that names "16 lanes", checked against a program that prints "8 lanes", is
# checked by its lines and labels only: other counts pass, a changed label or an extra line
# fails, and --update keeps the block as it was. With the same width, a changed count fails.
# The program is a stand-in script whose report is chosen by the REPORT variable.
set -u
docsync=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir/root/docs" "$dir/bin"
status=0
fail() { echo "FAILED: $*"; status=1; }

cat > "$dir/bin/report" <<'EOF'
#!/bin/sh
case "$REPORT" in
  same_width) printf 'renderer  16 lanes\ntests     1,234\ntime      ~ 5.0 ms\n' ;;
  other_counts) printf 'renderer   8 lanes\ntests     98,765\ntime      ~ 9.1 ms\n' ;;
  other_label) printf 'renderer   8 lanes\ntested    98,765\ntime      ~ 9.1 ms\n' ;;
  extra_line) printf 'renderer   8 lanes\ntests     98,765\nhits      12\ntime      ~ 9.1 ms\n' ;;
  same_width_other_count) printf 'renderer  16 lanes\ntests     1,235\ntime      ~ 5.0 ms\n' ;;
esac
EOF
chmod +x "$dir/bin/report"

page="$dir/root/docs/page.md"
cat > "$page" <<'EOF'
# A page

<!-- output: build/release/bin/report -->
```text
$ build/release/bin/report
renderer  16 lanes
tests     1,234
time      ~ 4.2 ms
```
EOF
cp "$page" "$dir/page.recorded"

check() {  # check MODE: docsync --check with the stand-in printing report MODE; its status
    REPORT=$1 "$docsync" --check --root "$dir/root" --bin "$dir/bin" --work "$dir/work" > "$dir/$1.out" 2>&1
}

check same_width || fail "the recorded width and counts were refused: $(cat "$dir/same_width.out")"
check same_width_other_count && fail "a changed count with the recorded width passed"
check other_counts || fail "another width's counts were refused: $(cat "$dir/other_counts.out")"
grep -q "recorded with 16 lanes, this build has 8" "$dir/other_counts.out" ||
    fail "the check did not say it compared lines and labels only"
check other_label && fail "a changed label passed under another width"
check extra_line && fail "an extra line passed under another width"

REPORT=other_counts "$docsync" --update --root "$dir/root" --bin "$dir/bin" --work "$dir/work" > "$dir/update.out" 2>&1 ||
    fail "--update failed: $(cat "$dir/update.out")"
cmp -s "$page" "$dir/page.recorded" || fail "--update replaced a block recorded with another width"

[ $status -eq 0 ] && echo "docsync's lane-width rule holds"
exit $status
