# Use contact-lint as a pre-commit hook:
#
#   repos:
#     - repo: <this repository>
#       rev: <a tag or commit>
#       hooks:
#         - id: contact-lint
#
# pre-commit builds the tool with `cargo install --path .` and passes the
# staged `.contact` files in batches; the hook fails on error diagnostics.
- id: contact-lint
  name: contact-lint
  description: Lint .contact models (identifiability and distinguishability of contact states)
  language: rust
  entry: contact-lint check
  files: \.contact$
  types: [text]
  require_serial: false
