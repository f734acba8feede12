"""iwmlib.__main__: ``python -m iwmlib`` is the ``iwm`` command."""

import subprocess
import sys


def test_python_m_iwmlib_runs_the_cli():
    done = subprocess.run([sys.executable, "-m", "iwmlib", "--help"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0
    assert "usage: iwm" in done.stdout
    assert "reproduce" in done.stdout and "optimise" in done.stdout
