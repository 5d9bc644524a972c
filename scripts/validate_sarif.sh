#!/usr/bin/env bash
# `check --format sarif` validated by Microsoft's SARIF validator (npm
# @microsoft/sarif-multitool, locked in tools/sarif/; it runs offline):
# relative paths, absolute paths with error results, and a failed run (a
# missing file). Fails on any error-level result of the validator, and
# checks that it does report one on a log with a bare absolute URI.
#
#   scripts/validate_sarif.sh path/to/contact-lint
set -euo pipefail
bin="$(realpath "$1")"
root="$(cd "$(dirname "$0")/.." && pwd)"
tool="$root/tools/sarif"
multitool="$tool/node_modules/.bin/sarif-multitool"
if [ ! -x "$multitool" ]; then
  # No install scripts: the only one is a chmod, done here.
  (cd "$tool" && npm ci --ignore-scripts --no-audit --no-fund)
fi
chmod u+x "$tool"/node_modules/@microsoft/sarif-multitool-linux/Sarif.Multitool

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf 'sensor x, f\ninput x\noutput f\nstate spring {\n    param k, c\n    constraint f = k*(x - z)\n}\n' \
  > "$work/broken.contact"

# Exit 0 or 1 (findings) where the run succeeds; 2 for the missing file.
expect() {
  local want="$1" out="$2"
  shift 2
  local code=0
  "$@" > "$out" 2> "$out.stderr" || code=$?
  case " $want " in
    *" $code "*) ;;
    *) cat "$out.stderr" >&2; echo "$* exited $code, expected $want" >&2; exit 1 ;;
  esac
}
(
  cd "$root"
  expect "0 1" "$work/relative.sarif" "$bin" check --format sarif examples/
  expect "1" "$work/absolute.sarif" "$bin" check --format sarif \
    "$root/examples/peg_in_hole.contact" "$work/broken.contact"
  expect "2" "$work/failed.sarif" "$bin" check --format sarif \
    examples/peg_in_hole.contact no-such-file.contact
)
# The control: an absolute path as a bare URI (SARIF1004 in the validator).
python3 - "$work/absolute.sarif" "$work/control.sarif" <<'PY'
import json, sys
log = json.load(open(sys.argv[1]))
for r in log["runs"][0]["results"]:
    r["locations"][0]["physicalLocation"]["artifactLocation"] = {"uri": "/tmp/broken.contact"}
json.dump(log, open(sys.argv[2], "w"))
PY

"$multitool" validate "$work/relative.sarif" "$work/absolute.sarif" "$work/failed.sarif" \
  "$work/control.sarif" -o "$work/validation.sarif" --log ForceOverwrite > "$work/console.txt" || {
  cat "$work/console.txt"
  exit 1
}
python3 - "$work/validation.sarif" <<'PY'
import json, sys
log = json.load(open(sys.argv[1]))
errors = {}
for run in log["runs"]:
    for r in run.get("results", []):
        if r.get("level", "warning") != "error":
            continue
        loc = r.get("locations", [{}])[0].get("physicalLocation", {})
        name = loc.get("artifactLocation", {}).get("uri", "?").rsplit("/", 1)[-1]
        errors.setdefault(name, []).append(f'{r["ruleId"]}: {r["message"].get("text", r["message"])}')
    for inv in run.get("invocations", []):
        for n in inv.get("toolExecutionNotifications", []):
            if n.get("level") == "error":
                errors.setdefault("validator", []).append(n["message"].get("text", ""))
control = errors.pop("control.sarif", [])
if not any(e.startswith("SARIF1004") for e in control):
    sys.exit(f"the validator reported no SARIF1004 on the control log: {control}")
for name, found in sorted(errors.items()):
    print(f"{name}:", *found, sep="\n  ")
if errors:
    sys.exit("SARIF validation failed")
print("SARIF valid (Microsoft SARIF Multitool): relative.sarif, absolute.sarif, failed.sarif")
PY
