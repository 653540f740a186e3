"""The README's Python programs run as written (extracted from README.md, run as scripts
with the checkout's package), and print a shadow that is neither nothing nor everything."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path
from typing import List

import pytest

from conftest import PACKAGE_ROOT, REPO_ROOT, artefact


def readme_programs() -> List[str]:
    text = (REPO_ROOT / "README.md").read_text()
    section = text[text.index("## Use it from Python"):]
    section = section[:section.index("\n## ", 3)]
    return re.findall(r"```python\n(.*?)```", section, re.S)


def test_the_readme_has_both_programs() -> None:
    programs = readme_programs()
    assert len(programs) == 2
    assert '"shadowmap"' in programs[0] and '"volumes"' in programs[1]


@pytest.mark.parametrize("index", [0, 1])
def test_a_readme_program_runs_as_written(index: int, tmp_path: Path) -> None:
    artefact("ANTUMBRA_LIBRARY", "libantumbra")
    script = tmp_path / f"readme_{index}.py"
    script.write_text(readme_programs()[index])
    env = dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT))
    result = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                            env=env, cwd=tmp_path, timeout=180)
    assert result.returncode == 0, result.stderr
    assert result.stderr == "", result.stderr  # no warning, no log line
    shadowed = float(re.match(r"(\d+\.\d)% ", result.stdout).group(1))  # type: ignore[union-attr]
    assert 2.0 < shadowed < 60.0, result.stdout
