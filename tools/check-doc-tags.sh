#!/usr/bin/env bash
# Checks that the repository's decision tags resolve inside the repository.
#
# A tag is `[A<n>]` (an ambiguity of the paper) or `[L<n>]`, `[LP<n>]`, `[LM<n>]`, ...
# (a decision of the project), also written `\[A<n>\]` in rustdoc comments. It is *used*
# wherever it appears in a tracked source or documentation file. It is *defined* by exactly
# one line under docs/ of one of these forms:
#     #### [A13] ...                               (a register entry of docs/paper-reading.md)
#     - <a id="lm2"></a>**[LM2]** ...              (a decision of docs/paper-map.md or docs/dev/)
#     - **[LM2]** ...                              (the same without an anchor)
#
# The script also checks that every Markdown link to an anchor in docs/ and README.md
# (`](file.md#id)` or `](#id)`) names an anchor that exists: an explicit `<a id="id">` or a
# heading of the target file.
#
# Usage: tools/check-doc-tags.sh [repository root]   (default: the parent of tools/)
# Exit status: 0 if everything resolves; 1 with a list of the problems otherwise.
set -euo pipefail

root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cd "$root"

tag_re='(A|L[A-Z]?)[0-9]+'

# Files to scan: tracked and untracked-but-not-ignored files, text types only.
mapfile -t files < <(
    if git rev-parse --git-dir >/dev/null 2>&1; then
        git ls-files --cached --others --exclude-standard
    else
        find . -path ./target -prune -o -path ./.git -prune -o -type f -print | sed 's|^\./||'
    fi | grep -E '\.(rs|md|toml|sh|txt)$' | grep -v '^Cargo\.lock$' | while read -r f; do
        [[ -f "$f" ]] && printf '%s\n' "$f"
    done
)

problems=0
report() {
    printf '%s\n' "$*"
    problems=$((problems + 1))
}

# Every tag used anywhere, without brackets or escapes.
mapfile -t used < <(
    grep -ohE "\\\\?\[${tag_re}\\\\?\]" "${files[@]}" 2>/dev/null \
        | tr -d '\\[]' | sort -u
)

# Every definition line under docs/, as "file<TAB>tag".
definitions=$(
    grep -rnE "^(#{2,6} \[${tag_re}\]|- (<a id=\"[^\"]*\"></a>)?\*\*\[${tag_re}\]\*\*)" \
        --include='*.md' docs 2>/dev/null \
        | sed -E 's/^([^:]*):([0-9]+):(#{2,6} |- (<a id="[^"]*"><\/a>)?\*\*)\[([A-Z]+[0-9]+)\].*/\1:\2\t\5/' \
        || true
)

defined_count() {
    printf '%s\n' "$definitions" | awk -F'\t' -v t="$1" '$2 == t' | wc -l
}

unresolved=()
for t in "${used[@]}"; do
    n=$(defined_count "$t")
    if [[ "$n" -eq 0 ]]; then
        unresolved+=("$t")
        where=$(grep -lE "\\\\?\[${t}\\\\?\]" "${files[@]}" 2>/dev/null | head -3 | paste -sd, -)
        report "unresolved tag [$t] (used in ${where})"
    elif [[ "$n" -gt 1 ]]; then
        locations=$(printf '%s\n' "$definitions" | awk -F'\t' -v t="$t" '$2 == t {print $1}' \
            | paste -sd, -)
        report "tag [$t] defined $n times: ${locations}"
    fi
done

# A definition's explicit anchor must be the tag in lower case.
while IFS= read -r line; do
    [[ -z "$line" ]] && continue
    id=$(sed -E 's/.*<a id="([^"]*)"><\/a>\*\*\[([^]]*)\].*/\1/' <<<"$line")
    tag=$(sed -E 's/.*<a id="([^"]*)"><\/a>\*\*\[([^]]*)\].*/\2/' <<<"$line")
    if [[ "$id" != "${tag,,}" ]]; then
        report "anchor \"$id\" does not match its tag [$tag]: ${line%%:*}"
    fi
done < <(grep -rnE "^- <a id=\"[^\"]*\"></a>\*\*\[${tag_re}\]\*\*" --include='*.md' docs || true)

# Anchors a Markdown file offers: explicit ids and GitHub-style heading slugs.
anchors_of() {
    grep -oE '<a id="[^"]*">' "$1" | sed -E 's/<a id="([^"]*)">/\1/' || true
    grep -E '^#{1,6} ' "$1" | sed -E 's/^#{1,6} +//' | tr '[:upper:]' '[:lower:]' \
        | sed -E 's/<[^>]*>//g; s/[^a-z0-9 _-]//g; s/ /-/g' || true
}

# Anchors per file, computed once.
declare -A anchor_cache=()
has_anchor() {
    local path="$1" id="$2"
    if [[ -z "${anchor_cache[$path]+x}" ]]; then
        anchor_cache[$path]=$'\n'"$(anchors_of "$path")"$'\n'
    fi
    [[ "${anchor_cache[$path]}" == *$'\n'"$id"$'\n'* ]]
}

# Every link to an anchor from docs/ and README.md.
mapfile -t md_files < <(printf '%s\n' "${files[@]}" | grep -E '^(docs/.*|README)\.md$')
for f in "${md_files[@]}"; do
    dir=$(dirname "$f")
    while IFS= read -r link; do
        [[ -z "$link" ]] && continue
        target="${link%%#*}"
        id="${link#*#}"
        case "$target" in
            http:* | https:*) continue ;;
        esac
        if [[ -z "$target" ]]; then
            path="$f"
        else
            path="$dir/$target"
        fi
        if [[ ! -f "$path" ]]; then
            report "broken link in $f: ($link): no file $path"
        elif ! has_anchor "$path" "$id"; then
            report "broken link in $f: ($link): no anchor \"$id\" in $path"
        fi
    done < <(grep -oE '\]\([^) ]*#[^) ]*\)' "$f" | sed -E 's/^\]\((.*)\)$/\1/' | sort -u)
done

echo "tags used: ${#used[@]}; unresolved: ${#unresolved[@]}; problems: ${problems}"
[[ "$problems" -eq 0 ]]
