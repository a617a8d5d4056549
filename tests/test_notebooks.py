"""Every notebook in notebooks/ runs top to bottom, shows what it is for, and is committed clean.

The notebooks run in a python3 Jupyter kernel (nbclient) with DGG_NOTEBOOK_TEST=1, which their first
code cell reads into `running_as_test` to keep them short (short simulations, no widgets).
"""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS_DIR = Path(__file__).resolve().parents[1] / "notebooks"
NOTEBOOKS = sorted(NOTEBOOKS_DIR.glob("*.ipynb"))
CELL_TIMEOUT_S = 300  # generous for a loaded CI machine; normal cells take well under 5 s
FLAG_LINE = 'running_as_test = os.environ.get("DGG_NOTEBOOK_TEST") == "1"'

# What each notebook must display (MIME type, text it must contain), beyond running without error.
EXPECTED_DISPLAYS = {
    "grounding_explorer.ipynb": [
        ("image/svg+xml", "γ₁ = Command(place)"),
        ("text/html", "Cost parameters H"),
    ],
    "planner_explorer.ipynb": [("image/png", ""), ("text/plain", "success: True")],
    "scenario_runner.ipynb": [
        ("text/html", "<iframe srcdoc="),
        ("image/png", ""),
        ("text/plain", "real_time_factor"),
    ],
}


def _code_cells(notebook):
    return [cell for cell in notebook.cells if cell.cell_type == "code"]


def test_the_notebooks_are_there():
    assert {path.name for path in NOTEBOOKS} >= set(EXPECTED_DISPLAYS)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_notebook_is_committed_without_outputs(path):
    notebook = nbformat.read(path, as_version=4)
    nbformat.validate(notebook)
    for number, cell in enumerate(_code_cells(notebook)):
        assert cell.outputs == [], f"{path.name}: code cell {number} has outputs; clear them before committing"
        assert cell.execution_count is None, f"{path.name}: code cell {number} has an execution count"
    assert "widgets" not in notebook.metadata, f"{path.name}: widget state is committed"
    first = _code_cells(notebook)[0].source
    assert FLAG_LINE in first, f"{path.name}: the first code cell must define running_as_test"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_notebook_runs_top_to_bottom(path, monkeypatch):
    monkeypatch.setenv("DGG_NOTEBOOK_TEST", "1")  # the kernel inherits this process's environment
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(
        notebook,
        timeout=CELL_TIMEOUT_S,
        kernel_name="python3",
        resources={"metadata": {"path": str(NOTEBOOKS_DIR)}},
    )
    client.execute()  # raises CellExecutionError, with the cell and its traceback, on any error

    outputs = [output for cell in _code_cells(notebook) for output in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    texts = {}  # MIME type -> everything shown with it
    for output in outputs:
        if output.output_type == "stream":
            texts["text/plain"] = texts.get("text/plain", "") + output.text
        elif output.output_type in ("display_data", "execute_result"):
            for mime, data in output.data.items():
                texts[mime] = texts.get(mime, "") + (data if isinstance(data, str) else "".join(data))
    assert "running_as_test = True" in texts.get("text/plain", ""), "the flag did not reach the kernel"
    for mime, content in EXPECTED_DISPLAYS.get(path.name, []):
        assert mime in texts, f"{path.name} showed nothing of type {mime}"
        assert content in texts[mime], f"{path.name}: its {mime} output lacks {content!r}"
