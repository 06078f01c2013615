#!/usr/bin/env bash
# The documentation check (CTest: docs_links, docs_commands; docs/testing.md).
#   tests/docs_check.sh SOURCE_DIR            README.md at most 250 lines; every relative link in
#                                             the Markdown files resolves to a file, and an anchor
#                                             (#...) to a heading of it; no file of the repository
#                                             refers to a folder outside it.
#   tests/docs_check.sh SOURCE_DIR FISHSIM    also: every line of a fenced sh block in README.md
#                                             and docs/*.md that runs fishsim still parses, run
#                                             from SOURCE_DIR with --help appended (exit 0).
# Prints every problem found, then exits 1 if there was any.
set -uo pipefail
src=${1:?usage: docs_check.sh SOURCE_DIR [FISHSIM]}
fishsim=${2:-}
cd "$src" || exit 2
fail=0
problem() { echo "docs_check: $*"; fail=1; }

# Markdown files of the repository (not the build trees).
mapfile -t md < <(find . -name '*.md' -not -path './build/*' -not -path './.git/*' | sed 's|^\./||' | sort)
mapfile -t docs < <(printf '%s\n' README.md docs/*.md)

# 1. The front door stays short.
lines=$(wc -l < README.md)
[ "$lines" -le 250 ] || problem "README.md has $lines lines (at most 250; move material to docs/)"

# The GitHub anchors of a Markdown file's headings, one a line: lower case, punctuation dropped
# (letters, digits, spaces, '-' and '_' kept), spaces to '-', repeats numbered -1, -2, ...
anchors() {
  awk '
    /^(```|~~~)/ { fence = !fence; next }
    fence { next }
    /^#+ / {
      h = $0; sub(/^#+ +/, "", h); sub(/ +#* *$/, "", h)
      h = tolower(h); gsub(/[^a-z0-9 _-]/, "", h); gsub(/ /, "-", h)
      if (h in seen) { n = seen[h]++; print h "-" n } else { seen[h] = 1; print h }
    }' "$1"
}

# 2. Every relative link resolves. Links are [text](target) outside fenced code and inline code.
for f in "${md[@]}"; do
  dir=$(dirname "$f")
  while IFS=$'\t' read -r lineno target; do
    case "$target" in
      http://* | https://* | mailto:*) continue ;;
    esac
    path=${target%%#*}
    anchor=
    [[ "$target" == *"#"* ]] && anchor=${target#*#}
    if [ -z "$path" ]; then
      resolved=$f
    else
      resolved=$dir/$path
      if [ ! -e "$resolved" ]; then
        problem "$f:$lineno: link to a missing file: $target"
        continue
      fi
    fi
    if [ -n "$anchor" ]; then
      if [[ "$resolved" != *.md ]]; then
        problem "$f:$lineno: anchor into a file that is not Markdown: $target"
      elif ! anchors "$resolved" | grep -qxF -- "$anchor"; then
        problem "$f:$lineno: no heading for the anchor #$anchor in $resolved"
      fi
    fi
  done < <(awk '
    /^(```|~~~)/ { fence = !fence; next }
    fence { next }
    {
      line = $0
      gsub(/`[^`]*`/, "", line)        # inline code is not a link
      while (match(line, /\]\([^) ]+\)/)) {
        t = substr(line, RSTART + 2, RLENGTH - 3)
        printf "%d\t%s\n", NR, t
        line = substr(line, RSTART + RLENGTH)
      }
    }' "$f")
done

# 3. Nothing refers to the team's folder beside the checkout, which a user's clone does not have:
# no path into it, no citation of its model reference or design guide (docs/model.md and
# docs/architecture.md are the repository's own).
pattern='\.\./shared|shared/(reference|bench|DESIGN)|tu-fish-model\.md|DESIGN\.md|reference sections? [a-o]\b'
while IFS= read -r hit; do
  problem "refers to a folder outside the repository: $hit"
done < <(grep -rInE "$pattern" . --exclude-dir=build --exclude-dir=.git \
           --exclude=docs_check.sh 2>/dev/null)

# 4. Every fishsim command quoted in a fenced sh block still parses.
if [ -n "$fishsim" ]; then
  for f in "${docs[@]}"; do
    while IFS=$'\t' read -r lineno cmd; do
      read -ra words <<< "$cmd"
      # Drop the program's path (fishsim or .../fishsim) and the comment at the end.
      args=()
      for w in "${words[@]:1}"; do
        [ "$w" = "#" ] && break
        w=${w#\"}; w=${w%\"}; w=${w#\'}; w=${w%\'}
        args+=("$w")
      done
      if ! out=$("$fishsim" "${args[@]}" --help 2>&1); then
        problem "$f:$lineno: does not parse: $cmd"
        echo "$out" | head -5 | sed 's/^/    /'
      fi
    done < <(awk '
      /^```sh *$/ { sh = 1; next }
      /^```/ { sh = 0; next }
      sh && $1 ~ /(^|\/)fishsim$/ { printf "%d\t%s\n", NR, $0 }' "$f")
  done
fi

[ "$fail" -eq 0 ] && echo "docs_check: ${#md[@]} Markdown files, README.md $lines lines: all good"
exit "$fail"
