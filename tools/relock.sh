#!/usr/bin/env bash
# Regenerate constraints/lock.txt: install the package with its test extra into a clean venv (the
# newest releases pyproject.toml's ranges admit today), then pin everything that came with it.
# Run the suite against the new lock (.ci/run does) before committing it.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=$(mktemp -d)/venv
"${PYTHON:-python3}" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet -e ".[test]"
{
  echo "# Every package of a fresh 'pip install -e \".[test]\"' on Python 3.11, pinned (pip freeze of a clean venv,"
  echo "# $(date -u +%Y-%m-%d)). CI's main job installs with '-c constraints/lock.txt' so that its runs are reproducible;"
  echo "# regenerate with tools/relock.sh when a range in pyproject.toml changes."
  "$venv/bin/python" -m pip freeze --exclude-editable | sort -f
} > constraints/lock.txt
rm -rf "$(dirname "$venv")"
echo "constraints/lock.txt: $(grep -vc '^#' constraints/lock.txt) packages pinned"
