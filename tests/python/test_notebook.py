"""examples/notebooks/hold_and_release.ipynb runs headless (Debian's python3-nbclient with the
python3-ipykernel kernel) and its last cell's assertions hold: after the release ILAR's RMS error
is below ILA's. The notebook is committed without outputs."""

import os

import nbformat
from nbclient import NotebookClient

import seaforce

NOTEBOOK = os.path.join(os.environ.get("SEAFORCE_SOURCE_DIR", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..")), "examples", "notebooks",
    "hold_and_release.ipynb")


def code_cells(notebook):
    return [cell for cell in notebook.cells if cell.cell_type == "code"]


def test_notebook_is_committed_without_outputs():
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    nbformat.validate(notebook)
    for cell in code_cells(notebook):
        assert cell.outputs == [] and cell.execution_count is None, cell.source[:60]


def test_notebook_runs_and_ilar_beats_ila_after_the_release():
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    client = NotebookClient(notebook, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": os.path.dirname(NOTEBOOK)}})
    # The kernel imports the package under test, whatever the working directory.
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [os.path.dirname(os.path.dirname(seaforce.__file__))] +
        [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    env["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"  # ipykernel's debugger warns about frozen modules
    client.execute(env=env)  # raises CellExecutionError, with the cell and traceback, on failure
    cells = code_cells(notebook)
    outputs = [output for cell in cells for output in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    figures = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(figures) >= 2  # ILAR's four panels and the comparison
    tables = [o for o in outputs if "text/html" in o.get("data", {})
              and "rms [1e-3 Nm]" in o["data"]["text/html"]]
    assert tables, "the pandas table of per-period errors is displayed"
    last = "".join(o.get("text", "") for o in cells[-1].outputs)
    assert "after the release ILAR's RMS error is" in last
    ratio = float(last.split(" is ")[1].split()[0])
    assert 0.0 < ratio < 1.0
