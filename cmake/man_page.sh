#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes pdem(1) with help2man from the built executable's own --help texts:
# the top-level help, then each command's (pdem COMMAND --help) as a section
# of its own, and where the documentation is.
#   man_page.sh PDEM VERSION OUTPUT
set -euo pipefail
pdem=$1
version=$2
output=$3
include=$(mktemp)
trap 'rm -f "$include"' EXIT
commands=$("$pdem" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF {print $1}')
{
  for command in $commands; do
    printf '[COMMAND %s]\n.nf\n' "$command"
    # The usage line names the executable as it was run: pdem, as installed.
    "$pdem" "$command" --help | sed "s|$pdem|pdem|g" | sed 's/\\/\\\\/g; s/^\./\\\&./'
    printf '.fi\n\n'
  done
  printf '[FILES]\nPREFIX/share/pdem/scenes: the scenes a command takes by name (pdem run paper-optimum).\n'
  printf 'PREFIX/share/doc/pdem: the licence.\n\n'
  printf '[SEE ALSO]\nThe guides in the source tree: README.md, docs/scene.md (every scene key), docs/output.md (every\n'
  printf 'output file and exit code), docs/library.md (C++, C, Fortran, Python), docs/abi.md.\n'
} >"$include"
help2man --no-info --no-discard-stderr --name "discrete element simulation of particle dampers" \
  --version-string "pdem $version" --include "$include" --output "$output" "$pdem"
