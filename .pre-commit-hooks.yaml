# Use contact-lint as a pre-commit hook:
#
#   repos:
#     - repo: <this repository>
#       rev: <a tag or commit>
#       hooks:
#         - id: contact-lint          # or contact-lint-system
#         - id: contact-lint-format   # or contact-lint-format-system
#
# `contact-lint` and `contact-lint-format` build the tool with
# `cargo install --path .` (a few minutes the first time); the `-system`
# hooks run the `contact-lint` already on PATH instead. pre-commit passes
# the staged `.contact` files in batches; `check` fails on error
# diagnostics, `format --check` on a file that is not formatted.
- id: contact-lint
  name: contact-lint
  description: Lint .contact models (identifiability and distinguishability of contact states)
  language: rust
  entry: contact-lint check
  files: \.contact$
  types: [text]
  require_serial: false
- id: contact-lint-format
  name: contact-lint format
  description: Check that .contact models are formatted (contact-lint format --check)
  language: rust
  entry: contact-lint format --check
  files: \.contact$
  types: [text]
  require_serial: false
- id: contact-lint-system
  name: contact-lint (installed)
  description: Lint .contact models with the contact-lint on PATH
  language: system
  entry: contact-lint check
  files: \.contact$
  types: [text]
  require_serial: false
- id: contact-lint-format-system
  name: contact-lint format (installed)
  description: Check formatting of .contact models with the contact-lint on PATH
  language: system
  entry: contact-lint format --check
  files: \.contact$
  types: [text]
  require_serial: false
