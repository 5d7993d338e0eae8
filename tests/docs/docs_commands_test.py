#!/usr/bin/env python3
"""tests/docs/docs_commands_test.py SOURCE_DIR BUILD_DIR OUT_DIR: the docs cannot go stale.

Every command line of every ```sh block in README.md and docs/*.md is run, in order, in one scratch
folder per Markdown file, so a block can use the files an earlier block of the same file made. The
scratch folders are in a new folder under $TMPDIR (kept, and named, when something fails): outside
the build folder, because their `build` link would make it a symlink loop that stalls cpack. The docs call the program `vkshade`, as installed: BUILD_DIR is installed once with
`cmake --install BUILD_DIR --prefix OUT_DIR/prefix`, whose bin/ is first on PATH (so sample scenes
are found by name). Each scratch folder has build (a link to BUILD_DIR, for the quick start's
`build/vkshade` and the install block's `cmake --install build` and `(cd build && cpack -G DEB)`,
which writes its .deb into BUILD_DIR as it would for a user) and is HOME (`~/.local` is in it).

What is not run as written, and why:
- `cmake/build.sh && REST` (the quick start): this test runs after the build that cmake/build.sh
  makes, so only REST runs; and the quick start's last command must be exactly what .ci/run runs,
  `(cmake/build.sh && ctest --preset default)`.
- `ctest ...` lines run in SOURCE_DIR with `-N` appended: the preset, regex or label must select at
  least one test (running the suite from inside the suite would recurse).
- A `vkshade` line that opens the viewer (no --frames, no subcommand, no --help, --version,
  --list-gpus or --save-scene) runs under xvfb-run with the viewer's `--quit-after 3` appended.
- A line whose comment says `exit code N` must exit with N; every other line must exit with 0.

A ```text block right after a line `<!-- docs_commands: the output of CMD -->` must be exactly
what CMD prints (the flag list that `vkshade --help` prints, pasted into docs/capture.md).

```bash blocks are not run: each shows a script the tests run (the Slurm job array that
scheduler_slurm submits), and its text must equal the file that the three lines above the block
name in backticks (`tests/...`). ```text blocks are output or recorded commands (docs/bench.md's
measurements need the OpenGL peer and quiet minutes), not commands to run, unless marked as above.

Also checked: README.md is at most 300 lines (a guide, the manual is docs/), and every relative
link and image in these files names a file that exists and, with #anchor, a heading in it.
A failure names the Markdown file and line.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SUBCOMMANDS = {"compare", "merge", "report", "bench", "figures", "probe", "help"}
NOT_VIEWER_FLAGS = {"--frames", "--help", "-h", "--version", "--list-gpus", "--save-scene"}
QUICK_START_BUILD = "cmake/build.sh && "
README_MAX_LINES = 300
COMMAND_TIMEOUT_S = 180

failures = []


def fail(where, message):
    failures.append(f"{where}: {message}")
    print(f"FAIL {where}: {message}", file=sys.stderr)


def fenced_blocks(path):
    """Yields (language, first line number, [(line number, text)]) for each fenced block."""
    language, start, lines = None, 0, []
    for number, text in enumerate(path.read_text(encoding="utf-8").split("\n"), 1):
        stripped = text.strip()
        if stripped.startswith("```"):
            if language is None:
                language, start, lines = stripped[3:].strip(), number, []
            else:
                yield language, start, lines
                language = None
            continue
        if language is not None:
            lines.append((number, text))


def command_lines(lines):
    """Joins backslash continuations; drops blank and comment-only lines."""
    pending, first = "", 0
    for number, text in lines:
        if not pending:
            first = number
        if text.rstrip().endswith("\\"):
            pending += text.rstrip()[:-1] + " "
            continue
        line = (pending + text).strip()
        pending = ""
        if line and not line.startswith("#"):
            yield first, line


def split_comment(line):
    """'cmd   # note' -> ('cmd', 'note'); a '#' not after whitespace is part of the command."""
    match = re.search(r"\s+#\s(.*)$", line)
    if not match:
        return line, ""
    return line[: match.start()], match.group(1)


def is_viewer(command):
    words = command.split()
    if not words or Path(words[0]).name != "vkshade" or "&&" in words or "|" in words:
        return False
    if len(words) > 1 and words[1] in SUBCOMMANDS:
        return False
    return not any(w.split("=")[0] in NOT_VIEWER_FLAGS for w in words[1:])


def run(where, command, cwd, env, want_code):
    started = time.monotonic()
    try:
        done = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True,
                              text=True, timeout=COMMAND_TIMEOUT_S, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        fail(where, f"ran past {COMMAND_TIMEOUT_S} s: {command}")
        return False
    seconds = time.monotonic() - started
    print(f"{where}: exit {done.returncode} in {seconds:.1f} s: {command}")
    if done.returncode != want_code:
        tail = "\n".join((done.stdout + done.stderr).strip().split("\n")[-8:])
        fail(where, f"exit code {done.returncode}, want {want_code}: {command}\n{tail}")
        return False
    return True


def scratch_for(md, scratch_root, out_dir, build_dir):
    scratch = scratch_root / md.name.removesuffix(".md")
    scratch.mkdir()
    (scratch / "build").symlink_to(build_dir)
    env = dict(os.environ, HOME=str(scratch),
               PATH=f"{out_dir / 'prefix' / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}")
    return scratch, env


def run_markdown(md, source_dir, scratch_root, out_dir, build_dir):
    scratch, env = scratch_for(md, scratch_root, out_dir, build_dir)
    rel = md.relative_to(source_dir)
    for language, start, lines in fenced_blocks(md):
        if language == "bash":
            check_script_block(md, start, lines, source_dir)
            continue
        if language == "text":
            check_output_block(md, start, lines, scratch, env, source_dir)
        if language != "sh":
            continue
        for number, line in command_lines(lines):
            where = f"{rel}:{number}"
            command, comment = split_comment(line)
            code = re.search(r"exit code (\d+)", comment)
            want = int(code.group(1)) if code else 0
            cwd = scratch
            if command.startswith(QUICK_START_BUILD):
                command = command[len(QUICK_START_BUILD):]
            if command.startswith("ctest "):
                command, cwd = command + " -N", source_dir
                if not run(where, command + " | grep -Eq 'Total Tests: [1-9]'", cwd, env, want):
                    return
                continue
            if is_viewer(command):
                command = ("xvfb-run -a -s '-screen 0 1280x800x24' " + command.strip() +
                           " --quit-after 3")
            if not run(where, command, cwd, env, want):
                return  # the later lines may need what this one failed to make


def check_output_block(md, start, lines, scratch, env, source_dir):
    text = md.read_text(encoding="utf-8").split("\n")
    marker = re.fullmatch(r"<!-- docs_commands: the output of (.+) -->", text[start - 2].strip()
                          if start >= 2 else "")
    if not marker:
        return
    where = f"{md.relative_to(source_dir)}:{start}"
    done = subprocess.run(["bash", "-c", marker.group(1)], cwd=scratch, env=env,
                          capture_output=True, text=True, timeout=COMMAND_TIMEOUT_S)
    shown = "\n".join(t for _, t in lines)
    if done.returncode != 0 or done.stdout.rstrip("\n") != shown.rstrip("\n"):
        fail(where, f"the block is not what `{marker.group(1)}` prints now: paste it again")
    else:
        print(f"{where}: the block is what `{marker.group(1)}` prints")


def check_script_block(md, start, lines, source_dir):
    text = md.read_text(encoding="utf-8").split("\n")
    above = " ".join(text[max(0, start - 4): start - 1])
    named = re.findall(r"`(tests/[^`]+)`", above)
    where = f"{md.relative_to(source_dir)}:{start}"
    if not named:
        fail(where, "a ```bash block must show a script the tests run, named `tests/...` above it")
        return
    script = (source_dir / named[-1]).read_text(encoding="utf-8")
    shown = "\n".join(t for _, t in lines) + "\n"
    if shown != script:
        fail(where, f"the block is not {named[-1]} as it is")


def slug(heading):
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    found = set()
    in_code = False
    for line in path.read_text(encoding="utf-8").split("\n"):
        if line.strip().startswith("```"):
            in_code = not in_code
        elif not in_code and re.match(r"#{1,6} ", line):
            found.add(slug(line.lstrip("#")))
    return found


def check_links(md, source_dir):
    text = md.read_text(encoding="utf-8")
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target):
            continue
        file_part, _, anchor = target.partition("#")
        linked = (md.parent / file_part).resolve() if file_part else md
        where = f"{md.relative_to(source_dir)}: link {target}"
        if not linked.exists():
            fail(where, "no such file")
        elif anchor and linked.suffix == ".md" and anchor not in anchors(linked):
            fail(where, f"no heading #{anchor} in {linked.name}")


def check_quick_start(source_dir):
    readme = source_dir / "README.md"
    ci = (source_dir / ".ci" / "run").read_text(encoding="utf-8")
    for language, start, lines in fenced_blocks(readme):
        commands = [split_comment(line)[0].strip() for _, line in command_lines(lines)]
        if language == "sh" and commands and commands[0].startswith(QUICK_START_BUILD):
            if f"({commands[-1]})" not in ci:
                fail(f"README.md:{start}", f".ci/run does not run '({commands[-1]})'")
            return
    fail("README.md", "no quick start block (cmake/build.sh && ...)")


def main():
    source_dir, build_dir, out_dir = (Path(a).resolve() for a in sys.argv[1:4])
    pages = [source_dir / "README.md"] + sorted((source_dir / "docs").glob("*.md"))
    lines = len((source_dir / "README.md").read_text(encoding="utf-8").split("\n")) - 1
    if lines > README_MAX_LINES:
        fail("README.md", f"{lines} lines, more than {README_MAX_LINES}: move the detail to docs/")
    check_quick_start(source_dir)
    for md in pages:
        check_links(md, source_dir)
    subprocess.run(["rm", "-rf", str(out_dir)], check=True)
    out_dir.mkdir(parents=True)
    subprocess.run(["cmake", "--install", str(build_dir), "--prefix", str(out_dir / "prefix")],
                   check=True, stdout=subprocess.DEVNULL)
    scratch_root = Path(tempfile.mkdtemp(prefix="vkshade-docs-"))
    for md in pages:
        run_markdown(md, source_dir, scratch_root, out_dir, build_dir)
    if failures:
        print(f"docs_commands: {len(failures)} failure(s); scratch folders in {scratch_root}",
              file=sys.stderr)
        return 1
    shutil.rmtree(scratch_root)
    print("docs_commands: every sh block of README.md and docs/*.md ran as documented")
    return 0


if __name__ == "__main__":
    sys.exit(main())
