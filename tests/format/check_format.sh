#!/bin/sh
# Every C++ source and header of the repository as clang-format writes it (.clang-format at the top).
# Usage: check_format.sh CLANG_FORMAT REPO. Names each file that differs; exits 1 if any does.
# Fix with: clang-format-14 -i FILE.
set -u
format=$1
cd "$2" || exit 2
files=$(find analytic bench cli core dem io output protocols python skin tests verify \( -name '*.cpp' -o -name '*.hpp' \) | sort)
echo "$(echo "$files" | wc -l) files checked"
# One run over every file: --dry-run -Werror reports each difference as "FILE:LINE:COL: error: code
# should be clang-formatted".
if ! report=$("$format" --dry-run -Werror $files 2>&1); then
  echo "$report" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/not formatted: \1/p' | sort -u
  echo "fix each with: $format -i FILE"
  exit 1
fi
