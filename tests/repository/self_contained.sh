#!/usr/bin/env bash
# A clone of the repository holds everything it reads. Clones HEAD of the source tree given as $1 into an
# empty folder and checks there that
#   - no tracked file names a path outside the repository (the folders that sit beside it on the machines it
#     was written on, or their files),
#   - every map a scenario in maps/ names, and every relative link of a tracked markdown file, is a file of
#     the clone,
#   - data/ holds exactly the files of data/SHA256SUMS (besides READMEs and .gitattributes), with those sums.
set -euo pipefail
src="${1:?usage: self_contained.sh SOURCE_DIR}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
git clone --quiet "$src" "$tmp/repo"
cd "$tmp/repo"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Built from pieces so that this file does not match itself.
outside="\.\./shar""ed|/wo""rk/|shar""ed/(data|thesis|references)|NOT""ES\.md"
if hits="$(git grep -n -I -E "$outside" -- .)"; then
  fail "tracked files name paths outside the repository:"
  echo "$hits" | head -20
fi

for scenario in maps/*.yaml; do
  # map: {kind: FILE, ...}: FILE is relative to the scenario file.
  file="$(sed -n -E 's/^map: *\{ *[a-z]+: *([^,} ]+).*/\1/p' "$scenario")"
  [ -n "$file" ] || continue
  resolved="$(realpath -m "maps/$file")"
  case "$resolved" in "$PWD"/*) ;; *) fail "$scenario: map $file is outside the repository" ;; esac
  [ -f "$resolved" ] || fail "$scenario: map $file does not exist in the clone"
done

while IFS= read -r md; do
  dir="$(dirname "$md")"
  # Inline links [text](target); targets with a scheme or only an anchor are not files.
  while IFS= read -r target; do
    target="${target%%#*}"
    case "$target" in ''|http://*|https://*|mailto:*) continue ;; esac
    resolved="$(realpath -m "$dir/$target")"
    case "$resolved" in "$PWD"/*) ;; *) fail "$md: link $target leaves the repository"; continue ;; esac
    [ -e "$resolved" ] || fail "$md: link $target does not exist"
  done < <(grep -o -E '\]\([^) ]+\)' "$md" | sed -E 's/^\]\((.*)\)$/\1/')
done < <(git ls-files '*.md')

if [ ! -f data/SHA256SUMS ]; then
  fail "data/SHA256SUMS is missing"
else
  (cd data && sha256sum --check --quiet --strict SHA256SUMS) || fail "data/ does not match data/SHA256SUMS"
  listed="$(sed -E 's/^[0-9a-f]{64}  //' data/SHA256SUMS | sort)"
  present="$(cd data && git ls-files | grep -v -E '(^|/)README\.md$|^\.gitattributes$|^SHA256SUMS$' | sort)"
  if [ "$listed" != "$present" ]; then
    fail "data/SHA256SUMS and the tracked data files differ:"
    diff <(echo "$listed") <(echo "$present") || true
  fi
fi
[ "$(git check-attr text -- data/movingai/street/Berlin_0_256.map | sed 's/.*: //')" = "unset" ] ||
  fail "data/.gitattributes does not keep the data files' bytes (text must be unset)"

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "self-contained: $(git ls-files | wc -l) tracked files, $(grep -c . data/SHA256SUMS) data files verified"
