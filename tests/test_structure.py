"""Dependencies run one way: workflow -> scripts -> API -> core; no import circles; modules
and functions of readable size.

Checked two ways: by parsing every import of the core's modules (``ast``, so that an import
inside a function counts too), and by importing a module in a fresh interpreter and listing
what it loaded.  The import graph of the whole package and the sizes of its modules and
functions are checked by parsing.
"""

from __future__ import annotations

import ast

import pytest
from workflow_helpers import REPO, run_fresh_python

SRC = REPO / "src" / "arcmax"

#: The numerical core: floats and arrays in, arrays out.
CORE = [*sorted((SRC / "core").glob("*.py")), SRC / "engine.py"]

#: What the core may import from arcmax: itself, the validated parameters and the models table.
CORE_MAY_IMPORT = ("arcmax.core", "arcmax.engine", "arcmax.params", "arcmax.models")

#: What the core never imports, inside arcmax or outside: tables, files, figures, workflow.
CORE_NEVER = ("pandas", "pyarrow", "matplotlib", "snakemake", "yaml")


def _imports(path) -> set[str]:
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module)
        elif isinstance(node, ast.ImportFrom):  # relative: resolve against the package
            package = ".".join(path.relative_to(SRC.parent).with_suffix("").parts[:-1])
            parts = package.split(".")[: len(package.split(".")) - node.level + 1]
            out.add(".".join([*parts, *([node.module] if node.module else [])]))
        elif isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
    return out


@pytest.mark.parametrize("path", CORE, ids=lambda p: p.name)
def test_core_imports_no_tables_io_plots_or_workflow(path) -> None:
    """Exact, by parsing: the core imports only itself, params and models, and no I/O."""
    for module in _imports(path):
        top = module.split(".")[0]
        assert top not in CORE_NEVER, f"{path.name} imports {module}"
        if top == "arcmax":
            assert module.startswith(CORE_MAY_IMPORT), f"{path.name} imports {module}"


def _loaded(statement: str) -> set[str]:
    code = f"import sys\n{statement}\nprint('\\n'.join(sorted(sys.modules)))"
    return set(run_fresh_python(code).split())


def test_core_loads_no_tables_io_plots_or_study() -> None:
    """Exact, by importing: the engine's import loads no table, I/O, plot or study module."""
    loaded = _loaded("import arcmax.engine, arcmax.core")
    bad = {m for m in loaded if m.split(".")[0] in CORE_NEVER}
    bad |= {
        m
        for m in loaded
        if m.startswith("arcmax.") and not m.startswith(CORE_MAY_IMPORT) and m != "arcmax"
    }
    assert not bad, sorted(bad)


def test_study_imports_no_numpy() -> None:
    """``import arcmax.study`` (what the Snakefile imports) loads the standard library only.

    Snakemake itself loads numpy and pandas; this keeps the grid bookkeeping from adding to
    that, and light wherever else it is imported.
    """
    loaded = _loaded("import arcmax.study, arcmax.models")
    bad = {m for m in loaded if m.split(".")[0] in ("numpy", "pandas", "pyarrow", "scipy", "yaml")}
    assert not bad, sorted(bad)
    arcmax_modules = {m for m in loaded if m.startswith("arcmax.")}
    # The tables the DAG is built from: the study, the models and the figures (stems, labels).
    tables = ("arcmax.study", "arcmax.models", "arcmax.figures")
    assert all(m.startswith(tables) for m in arcmax_modules), sorted(arcmax_modules)


def test_study_exports_what_it_lists() -> None:
    import arcmax.study

    assert sorted(arcmax.study.__all__) == sorted(set(arcmax.study.__all__))
    for name in arcmax.study.__all__:
        assert hasattr(arcmax.study, name), name


def test_jobs_that_need_no_special_functions_load_no_scipy() -> None:
    """No shard of any model loads scipy (``scipy.special`` alone costs a job 0.2-0.3 s): the
    vertical throw's digamma is NumPy's (``core.vertical._digamma``), linear drag's Lambert W
    the engine's own (``core.linear._lambert_w0``); nor do the maxima and fit jobs' modules,
    nor an optimum without a sweep."""
    loaded = _loaded(
        "import arcmax\n"
        "from arcmax.study import make_point\n"
        "from arcmax.data.compute import compute_shard\n"
        "import arcmax.data.study_tables, arcmax.data.shards, arcmax.data.columns\n"
        "for model in ('vacuum', 'linear', 'quadratic'):\n"
        "    pts = [make_point(model, 0.5, 1.0, None)]\n"
        "    compute_shard(model, '0000', pts, 1.0, [0.5, 20.0, 40.0, 90.0])\n"
        "    arcmax.optimum(model, n=0.0 if model == 'vacuum' else 2.0)\n"
        "pts = [make_point('power', n, 1.0, p) for n in (1e-3, 1, 1e3) for p in (0.25, 1.5, 4)]\n"
        "compute_shard('power', '0000', pts, 1.0, [20.0, 45.0, 70.0, 90.0])\n"
        "arcmax.optimum('power', n=2.0, p=0.5)"
    )
    assert not {m for m in loaded if m.split(".")[0] == "scipy"}, "scipy loaded"


def test_findings_load_no_optimizer() -> None:
    """The Findings' root finding and law fits are the package's own (``core.roots.brent``,
    ``science.asymptotics._curve_fit``): the Findings job does not import ``scipy.optimize``
    (0.15-0.25 s)."""
    loaded = _loaded(
        "import numpy as np\n"
        "import arcmax.science.findings, arcmax.science.weak_drag as w\n"
        "import arcmax.science.asymptotics as a\n"
        "w.critical_exponents()\n"
        "b = np.geomspace(10.0, 1e6, 9)\n"
        "a.strong_drag_law(4.0, b, 70.0 - 9.0 * b**-0.5)\n"
        "a.strong_drag_law(2.0, b, 90.0 - np.degrees(0.5 * b**-0.2))\n"
        "a.strong_drag_law(1.0, b, 90.0 - 1e-3 / b, -0.5 * b)"
    )
    assert not {m for m in loaded if m.startswith("scipy.optimize")}


def test_importing_the_package_reads_no_metadata() -> None:
    """``import arcmax`` defers ``__version__`` (``importlib.metadata``) to its first use."""
    loaded = _loaded("import arcmax")
    assert "importlib.metadata" not in loaded
    assert _loaded("import arcmax; arcmax.__version__") >= {"importlib.metadata"}
    import arcmax

    assert {"__version__", "trajectory", "optimum"} <= set(dir(arcmax))


def test_plots_import_no_integrator_or_metadata() -> None:
    """``import arcmax.plots`` loads no SciPy (only a path that needs integrating does, on
    first use) and no ``importlib.metadata``: every plotting job pays for what it imports."""
    loaded = _loaded("import arcmax.plots")
    bad = {m for m in loaded if m.split(".")[0] == "scipy" or m == "importlib.metadata"}
    assert not bad, sorted(bad)


def test_trajectory_job_loads_no_tables_or_integrator() -> None:
    """The trajectory job (Figs. 2-4: sampling the paths and drawing them) loads no pandas or
    pyarrow, its paths being arrays (``arcmax.plots.trajectories.Paths``), and, for media
    that are not stiff, no ``scipy.integrate`` (their paths are Runge-Kutta's)."""
    loaded = _loaded(
        "from arcmax.plots import trajectory_figures\n"
        "from arcmax.study import make_point\n"
        "media = [make_point('linear', 1.0, 1.0, None), make_point('quadratic', 1.0, 1.0, None)]\n"
        "trajectory_figures(media, 1.0, [30.0, 48.0, 66.0, 84.0])"
    )
    bad = {m for m in loaded if m.split(".")[0] in ("pandas", "pyarrow")}
    bad |= {m for m in loaded if m.startswith("scipy.integrate")}
    assert not bad, sorted(bad)[:5]


def test_engine_imports_no_scipy() -> None:
    """Importing the engine and the API loads no SciPy: the modules that need it (Lambert W of
    the linear flight time, the vertical throw's quadratures) import it when they compute,
    so a job that reads tables (the arc-length figures) does not pay for it."""
    loaded = _loaded("import arcmax.engine, arcmax.core, arcmax.api, arcmax.data.shards")
    assert not {m for m in loaded if m.split(".")[0] == "scipy"}


#: Most lines of a module of the package.
MAX_MODULE_LINES = 350
#: Most lines of a function (its decorators, signature, docstring and body).
MAX_FUNCTION_LINES = 80
#: Numerical kernels allowed to be longer, each with its docstring saying why it is one piece.
KERNELS = {"core/roots.py::brent_many"}
#: Modules being reworked elsewhere, measured but not yet held to the limit.
OVER_MODULE_LIMIT: set[str] = set()

MODULES = sorted(SRC.rglob("*.py"))


def _module_name(path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _import_graph() -> dict[str, set[str]]:
    """Module -> the modules of arcmax it imports (at any depth of its code, as parsed).

    ``from a.b import c`` counts as an import of ``a.b.c`` when that is a module, else of
    ``a.b``; an import of a submodule is not counted as one of its parent packages.
    """
    names = {_module_name(p): p for p in MODULES}
    graph: dict[str, set[str]] = {}
    for name, path in names.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        found: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                found.update(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = package.split(".")
                    parts = parts[: len(parts) - node.level + 1]
                    base = ".".join([*parts, *([node.module] if node.module else [])])
                for alias in node.names:
                    sub = f"{base}.{alias.name}"
                    found.add(sub if sub in names else base)
        graph[name] = {m for m in found if m in names and m != name}
    return graph


def test_the_import_graph_has_no_circle() -> None:
    """Exact, by parsing: no module of arcmax imports, directly or through others, a module
    that imports it (an import inside a function counts too)."""
    graph = _import_graph()
    done: set[str] = set()

    def visit(name: str, path: list[str]) -> None:
        if name in path:
            circle = [*path[path.index(name) :], name]
            raise AssertionError("import circle: " + " -> ".join(circle))
        if name in done:
            return
        for target in sorted(graph[name]):
            visit(target, [*path, name])
        done.add(name)

    for name in sorted(graph):
        visit(name, [])


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_modules_and_functions_are_of_readable_size(path) -> None:
    """Exact, by counting: every module at most MAX_MODULE_LINES lines, every function at
    most MAX_FUNCTION_LINES, but the named kernels."""
    where = path.relative_to(SRC).as_posix()
    lines = len(path.read_text().splitlines())
    if where not in OVER_MODULE_LIMIT:
        assert lines <= MAX_MODULE_LINES, f"{where}: {lines} lines"
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            first = node.decorator_list[0].lineno if node.decorator_list else node.lineno
            length = node.end_lineno - first + 1
            if f"{where}::{node.name}" not in KERNELS:
                assert length <= MAX_FUNCTION_LINES, f"{where}:{node.lineno} {node.name}: {length}"


def test_named_kernels_exist_and_say_why() -> None:
    """Each allowed kernel is there, longer than the limit, with a docstring saying why."""
    for entry in KERNELS:
        where, name = entry.split("::")
        tree = ast.parse((SRC / where).read_text())
        (node,) = [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name == name]
        assert node.end_lineno - node.lineno + 1 > MAX_FUNCTION_LINES, entry
        assert "numerical kernel" in (ast.get_docstring(node) or ""), entry
