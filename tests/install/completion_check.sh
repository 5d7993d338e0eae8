# tests/install/completion_check.sh — sourced by the install tests: check_completion FILE VKSHADE
# sources an installed bash completion and calls _vkshade as bash does (COMP_WORDS, COMP_CWORD;
# word 0 is "vkshade", found on PATH, or the installed VKSHADE), in a scratch folder with a model,
# a scene and a text file, and fails on the first wrong reply.

# complete_words CWORD WORD... : prints the candidates _vkshade offers, one per line, sorted.
complete_words() {
    local cword=$1
    shift
    COMP_WORDS=("$@")
    COMP_CWORD=$cword
    COMPREPLY=()
    _vkshade
    printf "%s\n" "${COMPREPLY[@]}" | LC_ALL=C sort
}

expect_reply() {  # expect_reply "WANTED (sorted, space-separated)" CWORD WORD...
    local wanted=$1 got
    shift
    got=$(complete_words "$@" | tr '\n' ' ' | sed 's/ $//')
    if [[ $got != "$wanted" ]]; then
        echo "FAIL: completing '${*:2}' (word $1) gave '$got', wanted '$wanted'" >&2
        return 1
    fi
}

check_completion() {
    local file=$1 vkshade=$2 dir
    dir=$(mktemp -d)
    (
        set -e
        # shellcheck source=/dev/null
        source "$file"
        cd "$dir"
        mkdir models
        touch bunny.obj notes.txt room.json
        expect_reply "gouraud phong" 2 vkshade --shading ""
        expect_reply "gouraud" 3 vkshade --shading = g
        expect_reply "bench compare figures help merge probe report" 1 vkshade ""
        expect_reply "bench compare figures help merge probe report" 2 vkshade help ""
        expect_reply "bunny.obj cube models plane sphere teapot torus" 2 vkshade --mesh ""
        expect_reply "models room.json" 2 ./vkshade --scene ""  # no vkshade here: no samples
        # The installed sample scenes, by the path of the vkshade typed or found on PATH.
        expect_reply "teapot.json torus_coarse.json torus_fine.json" 2 "$vkshade" --scene t
        expect_reply "room.json" 2 "$vkshade" --scene r
        PATH="$(dirname "$vkshade"):$PATH" expect_reply "sphere_coarse.json sphere_fine.json" \
            2 vkshade --scene sp
        expect_reply "models" 2 vkshade --out ""
        expect_reply "bunny.obj models notes.txt room.json" 2 vkshade merge ""
        expect_reply "none png ppm" 4 vkshade --frames 1 --format ""
        expect_reply "" 2 vkshade --frames ""
        expect_reply "--shading --shard --shininess" 1 vkshade --sh
        expect_reply "--validation --verbose --version --video --view --vsync" 3 vkshade --frames 2 --v
        complete -p vkshade | grep -q -- "-F _vkshade"
    )
    local status=$?
    rm -rf "$dir"
    return $status
}
