# A composite GitHub Action: lint .contact models, annotate the pull request
# and write SARIF for code scanning.
#
#   - uses: <owner>/contact-lint@<tag or commit>   # the version is this ref
#     with:
#       paths: models/
#   - uses: github/codeql-action/upload-sarif@v3
#     if: always()
#     with:
#       sarif_file: contact-lint.sarif
#
# The `contact-lint` on PATH is used when there is one; otherwise this
# revision of the action is built with `cargo install --locked` (Rust 1.90 or
# newer, preinstalled on GitHub's runners). tests/action.rs runs these steps
# with bash against the built binary.
name: contact-lint
description: Lint .contact models (identifiability and distinguishability of contact states), with annotations and SARIF
branding:
  icon: check-square
  color: blue
inputs:
  paths:
    description: Files and directories to check, separated by spaces (every *.contact below a directory)
    required: false
    default: "."
  sarif-file:
    description: Where to write the SARIF 2.1.0 log; empty for none
    required: false
    default: contact-lint.sarif
  args:
    description: More options for `contact-lint check`, e.g. `--select RULE,...` or `--config FILE`
    required: false
    default: ""
outputs:
  sarif-file:
    description: The SARIF log written (empty when none)
    value: ${{ steps.check.outputs.sarif-file }}
runs:
  using: composite
  steps:
    - name: Install contact-lint
      shell: bash
      run: |
        if command -v contact-lint >/dev/null 2>&1; then
          echo "using $(command -v contact-lint) ($(contact-lint --version))"
        else
          root="$RUNNER_TEMP/contact-lint"
          cargo install --locked --root "$root" --path "$GITHUB_ACTION_PATH"
          echo "$root/bin" >> "$GITHUB_PATH"
        fi
    - name: Check
      id: check
      shell: bash
      env:
        INPUT_PATHS: ${{ inputs.paths }}
        INPUT_SARIF_FILE: ${{ inputs.sarif-file }}
        INPUT_ARGS: ${{ inputs.args }}
      run: |
        # Unquoted on purpose: several paths, several options.
        set -u
        status=0
        if [ -n "$INPUT_SARIF_FILE" ]; then
          # Written even when the check fails: a failed run's log says so
          # (executionSuccessful: false) rather than closing every alert.
          contact-lint check --format sarif --output-file "$INPUT_SARIF_FILE" $INPUT_ARGS -- $INPUT_PATHS || true
        fi
        echo "sarif-file=$INPUT_SARIF_FILE" >> "$GITHUB_OUTPUT"
        # Workflow commands on stdout: the runner turns them into annotations.
        contact-lint check --format github $INPUT_ARGS -- $INPUT_PATHS || status=$?
        exit "$status"
