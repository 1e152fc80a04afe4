#!/usr/bin/env bash
# Every C++ file is formatted by the project's .clang-format.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
git ls-files '*.cpp' '*.hpp' '*.h' | xargs clang-format --dry-run -Werror
echo "format: $(git ls-files '*.cpp' '*.hpp' '*.h' | wc -l) files clean"
