#!/usr/bin/env bash
# Gradescope runs this once when it builds the autograder image (choose a base image with
# Python >= 3.11, e.g. Ubuntu 24.04). The grader's pinned dependencies go into their own venv.
set -euo pipefail
cd /autograder/source
# bubblewrap isolates submissions where the container allows namespaces; libseccomp2 is the
# grader's seccomp filter, its isolation where it does not (the grader refuses to run code without)
apt-get update && apt-get install -y bubblewrap libseccomp2
if ! python3 -m venv --help >/dev/null 2>&1 || ! python3 -c "import ensurepip" 2>/dev/null; then
    apt-get install -y python3 python3-venv
fi
python3 -m venv /autograder/venv
/autograder/venv/bin/python -m pip install --no-cache-dir -r requirements.txt
