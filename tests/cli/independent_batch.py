#!/usr/bin/env python3
"""Draws several pictures with tests/cli/independent_cube.py in one Python process: each line of
stdin is a JSON list, that renderer's command line for one picture (with its -o). Exits non-zero
at the first picture that fails."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import independent_cube  # noqa: E402

for line in sys.stdin:
    if line.strip():
        status = independent_cube.main(json.loads(line))
        if status:
            sys.exit(status)
