#!/usr/bin/env bash
# The `language: system` hooks of .pre-commit-hooks.yaml run by pre-commit
# (from PyPI) in a scratch repository: a good file passes, a broken one
# fails with its diagnostic and its formatting shown.
#
#   scripts/pre_commit_hooks.sh path/to/contact-lint
#
# The hooks come from this checkout's HEAD (pre-commit clones `repo` at
# `rev`), so commit changes to .pre-commit-hooks.yaml before running it.
set -euo pipefail
bin="$(realpath "$1")"
root="$(cd "$(dirname "$0")/.." && pwd)"
if command -v pre-commit >/dev/null 2>&1; then
  pre_commit=pre-commit
else
  # A venv of its own: Debian's Python refuses system-wide pip installs.
  venv="$root/tools/pre-commit/venv"
  if [ ! -x "$venv/bin/pre-commit" ]; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q --disable-pip-version-check pre-commit==4.7.0
  fi
  pre_commit="$venv/bin/pre-commit"
fi
"$pre_commit" --version

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export PRE_COMMIT_HOME="$work/cache" PATH="$(dirname "$bin"):$PATH"
repo="$work/repo"
git init -q "$repo"
cd "$repo"
git config user.name ci
git config user.email ci@example.invalid
cat > .pre-commit-config.yaml <<YAML
repos:
  - repo: $root
    rev: $(git -C "$root" rev-parse HEAD)
    hooks:
      - id: contact-lint-system
      - id: contact-lint-format-system
YAML
# The good file as the formatter writes it.
printf 'sensor x, f\ninput x\noutput f\nstate spring {\n    param k\n    constraint f = k*x\n}\n' |
  "$bin" format - > good.contact
git add .pre-commit-config.yaml good.contact

run() {
  local code=0
  "$pre_commit" run --all-files --color never > "$work/out.txt" 2>&1 || code=$?
  echo "$code"
}
fail() {
  echo "pre-commit hooks: $1" >&2
  cat "$work/out.txt" >&2
  exit 1
}

[ "$(run)" = 0 ] || fail "a good file did not pass"
[ "$(grep -c 'Passed$' "$work/out.txt")" = 2 ] || fail "both hooks should pass"

printf 'sensor x, f\ninput x\noutput f\nstate spring {\n    param k\n    constraint f  =  k*(x - z)\n}\n' \
  > broken.contact
git add broken.contact
[ "$(run)" = 1 ] || fail "a broken file did not fail"
[ "$(grep -c 'Failed$' "$work/out.txt")" = 2 ] || fail "both hooks should fail"
# The diagnostic as the terminal renderer writes it (miette's report, or
# `file:line:col: error[rule]: message` without the `fancy` feature).
grep -qF 'broken.contact:6:29' "$work/out.txt" && grep -qF 'undefined name `z`' "$work/out.txt" ||
  fail "the diagnostic is not shown"
grep -q 'Would reformat: broken.contact' "$work/out.txt" || fail "the formatting is not shown"
grep -q 'good.contact' "$work/out.txt" && fail "the good file is reported"
echo "pre-commit: contact-lint-system and contact-lint-format-system pass a good file and fail a broken one"
