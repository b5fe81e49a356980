"""samples/python/bag_analysis.ipynb runs from top to bottom under `jupyter nbconvert --execute`."""

import json
import os
import subprocess
import sys

from conftest import SAMPLES


def test_notebook_executes(tmp_path):
    notebook = SAMPLES / "python" / "bag_analysis.ipynb"
    env = dict(os.environ, APFM_BAG=str(SAMPLES / "bags" / "cluttered_run.mcap"),
               APFM_FIGURE=str(tmp_path / "figure.png"))
    done = subprocess.run(
        [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
         "--ExecutePreprocessor.kernel_name=python3", "--ExecutePreprocessor.timeout=120",
         "--output-dir", str(tmp_path), "--output", "executed.ipynb", str(notebook)],
        cwd=notebook.parent, env=env, capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    executed = json.loads((tmp_path / "executed.ipynb").read_text())
    # A stream's text is a str or a list of lines.
    text = "".join("".join(o.get("text", "")) for c in executed["cells"]
                   if c["cell_type"] == "code" for o in c.get("outputs", []))
    assert "the kernels disagree on" in text
    assert "<apfm.Run 90 frames>" in text
    assert (tmp_path / "figure.png").stat().st_size > 10_000
