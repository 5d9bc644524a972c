#!/usr/bin/env bash
# A short libFuzzer run of every target in fuzz/ (about SECONDS per target,
# 60 by default), seeded from fuzz/seeds/ (examples and test models) with
# the language's dictionary. Exits non-zero on the first crash; the
# crashing input is left in fuzz/artifacts/TARGET/.
#   scripts/fuzz_smoke.sh [SECONDS] [TARGET...]
# FUZZ_SANITIZER=none skips AddressSanitizer (the code is safe Rust: a
# build several times faster, for CI); the default is cargo-fuzz's.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(parse lower check lsp)
fi

if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
  cargo install cargo-fuzz --locked
fi

for t in "${targets[@]}"; do
  corpus="fuzz/corpus/$t"
  mkdir -p "$corpus"
  # The seeds are .contact files; the lsp target reads its own structured
  # input, for which they are merely starting bytes.
  cp -n fuzz/seeds/* "$corpus"/ 2>/dev/null || true
  echo "== fuzz $t (${seconds}s)"
  cargo +nightly fuzz run --sanitizer "${FUZZ_SANITIZER:-address}" "$t" "$corpus" -- \
    -dict=fuzz/contact.dict -max_total_time="$seconds" -max_len=4096 \
    -timeout=30 -rss_limit_mb=2048 -print_final_stats=1
done
