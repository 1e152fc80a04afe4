#!/usr/bin/env bash
# `traction --version` (and so the provenance of every output) names the
# commit the binary was built from: the header is regenerated at every build
# (cmake/GitCommit.cmake), so a build directory configured at an older commit
# does not report that one. Outside a git checkout: skipped (77). Compares the
# 12 hex digits; "-dirty" is set when tracked files differ from the commit.
# Run after building: a commit made since the last build fails it (rebuild).
# Args: traction exe, source dir, tests binary dir.
set -uo pipefail
EXE=$1 SRC=$2
command -v git >/dev/null && git -C "$SRC" rev-parse --git-dir >/dev/null 2>&1 || { echo "not a git checkout: skipped"; exit 77; }
want=$(git -C "$SRC" rev-parse --short=12 HEAD)
out=$("$EXE" --version) || { echo "FAIL: traction --version failed: $out" >&2; exit 1; }
got=$(sed -n 's/^git commit: //p' <<<"$out")
[ "${got%-dirty}" = "$want" ] || { echo "FAIL: traction --version names commit '$got', the checkout is at $want (a binary built before the last commit: rebuild)" >&2; exit 1; }
echo "ok: $got"
