#!/usr/bin/env bash
# tests/docs/docs_commands_fail_test.sh BUILD_DIR OUT_DIR — docs_commands_test.py fails, naming the
# Markdown file and line, for each kind of stale doc: a command that fails, one whose exit code is
# not the one its comment says, a pasted output that is no longer what the command prints, a
# quick start that .ci/run does not run, a broken link and anchor, and a README over 300 lines;
# and a page stops at its first failing line (the later lines may need what it made). It runs the
# checker on a small source tree made here, with the real build installed.
set -euo pipefail
build=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out/src/.ci" "$out/src/docs"
src="$out/src"
fence='```'
echo '(cmake/build.sh && ctest --preset fast)' > "$src/.ci/run"
{
  printf '# stale\n\n[a page](docs/page.md#no-such-heading) [gone](docs/gone.md)\n\n'
  printf '%ssh\ncmake/build.sh && build/vkshade --frames 1   # runs\n' "$fence"
  printf 'cmake/build.sh && build/vkshade --version\n%s\n' "$fence"
  for _ in $(seq 300); do echo; done
} > "$src/README.md"
printf '%s\n' "# page" "" "<!-- docs_commands: the output of vkshade --version -->" \
  "${fence}text" "vkshade 0.0.0-stale" "$fence" "" "${fence}sh" \
  "vkshade --frames 1 --out ok                  # exit code 0" \
  "vkshade compare ok/frame_0000.png            # exit code 3" "$fence" > "$src/docs/page.md"
printf '%s\n' "# second" "" "${fence}sh" "vkshade --frames 1 --no-such-flag" \
  "vkshade --frames 1 --out never               # not run: the line above failed" \
  "$fence" > "$src/docs/second.md"

set +e
/usr/bin/python3 "$here/docs_commands_test.py" "$src" "$build" "$out/run" \
  > "$out/stdout.txt" 2> "$out/stderr.txt"
code=$?
set -e
# A failing run keeps its scratch folders under $TMPDIR for a look; these are expected failures.
scratch=$(sed -n 's/.*; scratch folders in //p' "$out/stderr.txt")
[[ -n $scratch && -d $scratch ]] || fail "the checker did not name its scratch folders"
rm -rf "$scratch"
[[ $code == 1 ]] || fail "the checker exited $code on stale docs, want 1: $(cat "$out/stderr.txt")"
want=(
  "FAIL README.md: 308 lines, more than 300"
  "FAIL README.md:5: .ci/run does not run '(cmake/build.sh && build/vkshade --version)'"
  "FAIL README.md: link docs/page.md#no-such-heading: no heading #no-such-heading in page.md"
  "FAIL README.md: link docs/gone.md: no such file"
  "FAIL docs/page.md:4: the block is not what \`vkshade --version\` prints now"
  "FAIL docs/page.md:10: exit code 0, want 3: vkshade compare ok/frame_0000.png"
  "FAIL docs/second.md:4: exit code 2, want 0: vkshade --frames 1 --no-such-flag"
)
for line in "${want[@]}"; do
  grep -qF -- "$line" "$out/stderr.txt" || fail "no '$line' in: $(cat "$out/stderr.txt")"
done
[[ $(grep -c '^FAIL' "$out/stderr.txt") == "${#want[@]}" ]] ||
  fail "other failures than the stale docs hold: $(cat "$out/stderr.txt")"
grep -q "README.md:6: exit 0 .*build/vkshade --frames 1" "$out/stdout.txt" ||
  fail "the quick start's capture did not run: $(cat "$out/stdout.txt")"
grep -q "docs/page.md:9: exit 0" "$out/stdout.txt" || fail "page.md:9 did not run"
if grep -q "out never" "$out/stdout.txt"; then fail "a line after a failed one ran"; fi
echo "docs_commands_fail_test passed"
