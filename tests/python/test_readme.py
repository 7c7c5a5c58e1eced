# SPDX-License-Identifier: MIT
"""Runs the README's ```python example (section "Python") so that it cannot drift: every
`print(...)  # text` line must print exactly `text`."""
import contextlib
import io
import os
import re

import conftest


def readme_example():
    readme = (conftest.SOURCE_DIR / "README.md").read_text(encoding="utf-8")
    section = readme.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_python_example(monkeypatch):
    conftest.require_file(conftest.SHARED_DATA / "cmu" / "86" / "86_01.amc", "the shared CMU data")
    code = readme_example()
    expected = [m.group(1) for m in re.finditer(r"^\s*print\(.*\)\s+# (.*)$", code, re.M)]
    assert expected, "the README example states what it prints"
    monkeypatch.setenv("MOTIONCUTS_SHARED_DATA", str(conftest.SHARED_DATA))
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md (Python section)", "exec"), {"__name__": "readme"})
    assert out.getvalue().splitlines() == expected
