#!/usr/bin/env bash
# The exit-code examples of docs/user-guide.md ("Exit codes and usage errors")
# match the tool: every row between the exit-codes markers is run from the
# source directory, and its exit code and a piece of its output are compared.
# Args: traction exe, source dir, tests binary dir.
set -uo pipefail
EXE=$1 SRC=$2
DOC="$SRC/docs/user-guide.md"
cd "$SRC"
rows=$(sed -n '/<!-- exit-codes:begin -->/,/<!-- exit-codes:end -->/p' "$DOC" | grep '^| `traction')
[ -n "$rows" ] || { echo "FAIL: no exit-code rows in $DOC" >&2; exit 1; }
n=0 bad=0
while IFS= read -r row; do
  cmd=$(sed -E 's/^\| `([^`]*)` \|.*/\1/' <<<"$row")
  want=$(sed -E 's/^\| `[^`]*` \| ([0-9]+) \|.*/\1/' <<<"$row")
  text=$(sed -E 's/^\| `[^`]*` \| [0-9]+ \| (.*) \|$/\1/' <<<"$row")
  read -r -a argv <<<"${cmd#traction}"
  out=$("$EXE" "${argv[@]}" 2>&1)
  rc=$?
  n=$((n + 1))
  if [ "$rc" != "$want" ]; then
    echo "FAIL: '$cmd' exited $rc, the table says $want; output: $out" >&2
    bad=$((bad + 1))
  elif ! grep -qF -- "$text" <<<"$out"; then
    echo "FAIL: '$cmd' output lacks \"$text\": $out" >&2
    bad=$((bad + 1))
  fi
done <<<"$rows"
# And the codes CLI11 would use on its own (104-114) never appear.
for args in "run --force" "run --engine" "study" "run extra_positional"; do
  read -r -a argv <<<"$args"
  "$EXE" "${argv[@]}" >/dev/null 2>&1
  rc=$?
  [ "$rc" = 2 ] || { echo "FAIL: 'traction $args' exited $rc, expected 2 (usage)" >&2; bad=$((bad + 1)); }
  n=$((n + 1))
done
[ "$bad" = 0 ] || exit 1
echo "ok: $n command lines match docs/user-guide.md's exit-code table"
