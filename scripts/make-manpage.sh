#!/usr/bin/env bash
# Writes the man page traction(1) from the command's own help texts, so the
# page never disagrees with `traction --help`.
# Usage: make-manpage.sh <traction exe> <version> <out.1>
set -euo pipefail
exe=$1 version=$2 out=$3
esc() { sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\\&'/"; }
{
  echo ".TH TRACTION 1 \"\" \"traction $version\" \"User Commands\""
  echo ".SH NAME"
  echo "traction \\- multibody simulation of cervical traction therapy"
  echo ".SH SYNOPSIS"
  echo ".B traction"
  echo "[\\fB\\-\\-help\\fR] [\\fB\\-\\-version\\fR] \\fICOMMAND\\fR [\\fIOPTIONS\\fR]"
  echo ".SH DESCRIPTION"
  echo ".nf"
  "$exe" --help | esc
  echo ".fi"
  echo ".SH COMMANDS"
  for cmd in $("$exe" --help | awk '/^Subcommands:/{on=1;next} on && NF{print $1}'); do
    echo ".SS $cmd"
    echo ".nf"
    "$exe" "$cmd" --help | esc
    echo ".fi"
  done
  echo ".SH EXIT STATUS"
  echo "0 done; 1 the command failed (bad model, divergence, I/O); 2 usage error (the message names the bad"
  echo "token); 3 a sweep finished with failed trials; 130 interrupted (a sweep resumes when run again)."
  echo ".SH ENVIRONMENT"
  echo ".TP"
  echo ".B TRACTION_MODEL_PATH"
  echo "Colon-separated directories searched for models (and devices/ under them) before the installed ones."
  echo ".SH SEE ALSO"
  echo "docs/user-guide.md in the source tree."
} >"$out.tmp"
mv "$out.tmp" "$out"
