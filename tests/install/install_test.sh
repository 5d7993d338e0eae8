#!/usr/bin/env bash
# tests/install/install_test.sh BUILD_DIR OUT_DIR SOURCE_DIR — `cmake --install BUILD_DIR --prefix
# OUT_DIR/prefix` installs what README "Install" says, and the installed tree works from anywhere:
# --version, a capture of a sample scene named as in the README (--scene teapot.json from a folder
# that has no such file), the viewer module found in lib/vkshade/ (under Xvfb), the man page and
# the bash completion. Runs on lavapipe (ctest sets the ICD).
set -euo pipefail
build=$1 out=$2 source=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/completion_check.sh"
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out/cwd"
prefix="$out/prefix"
cmake --install "$build" --prefix "$prefix" > "$out/install.log"

for f in bin/vkshade lib/vkshade/libvkshade_viewer.so share/man/man1/vkshade.1 \
         share/bash-completion/completions/vkshade share/vkshade/report_plots.py; do
    [[ -f $prefix/$f ]] || fail "$f is not installed"
done
[[ -x $prefix/bin/vkshade ]] || fail "bin/vkshade is not executable"
want=$(cd "$source/scenes" && ls ./*.json | sort)
got=$(cd "$prefix/share/vkshade/scenes" && ls ./*.json | sort)
[[ $want == "$got" ]] || fail "share/vkshade/scenes has '$got', want '$want'"

vk="$prefix/bin/vkshade"
"$vk" --version | grep -Eq '^vkshade [0-9]+\.[0-9]+\.[0-9]+' || fail "--version"

# A sample scene by name, from a folder without it: the installed scenes folder.
cd "$out/cwd"
"$vk" --frames 1 --scene teapot.json --out frames --quiet || fail "capture of teapot.json"
[[ -f frames/frame_0000.png ]] || fail "no frame_0000.png"
grep -q '"teapot"' frames/capture.json || fail "capture.json is not the teapot scene"
# A file of that name in the current folder wins; a path with a folder never falls back.
mkdir mine
echo '{"mesh": {"kind": "sphere"}}' > mine/teapot.json
(cd mine && "$vk" --frames 1 --scene teapot.json --out frames --quiet) || fail "own teapot.json"
grep -q '"sphere"' mine/frames/capture.json || fail "the cwd's teapot.json was not the one read"
for scene in no_such_scene.json ./teapot.json; do
    set +e
    "$vk" --frames 1 --scene "$scene" --out nothing 2> err.txt
    code=$?
    set -e
    [[ $code == 2 ]] || fail "--scene $scene exited $code, want 2"
    grep -qF "$scene" err.txt || fail "the error does not name $scene: $(cat err.txt)"
    [[ ! -e nothing ]] || fail "a refused run wrote --out"
done

# The viewer, from lib/vkshade/: two frames in a real window and quit.
xvfb-run -a -s "-screen 0 1024x768x24" "$vk" --quit-after 2 > viewer.txt 2>&1 ||
    fail "the installed viewer did not run: $(cat viewer.txt)"
grep -qi "frames" viewer.txt || fail "the viewer printed no summary: $(cat viewer.txt)"

# The man page renders without warnings; the completion completes.
warnings=$(groff -man -Tutf8 -ww -z "$prefix/share/man/man1/vkshade.1" 2>&1)
[[ -z $warnings ]] || fail "groff warns: $warnings"
man -l "$prefix/share/man/man1/vkshade.1" 2>/dev/null | grep -q -- "--shading" ||
    fail "man -l shows no --shading"
check_completion "$prefix/share/bash-completion/completions/vkshade" "$prefix/bin/vkshade" || fail "completion"
echo "install test passed"
