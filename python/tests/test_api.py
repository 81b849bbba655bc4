"""The package's surface: every public name has a docstring and a stub in the .pyi
files installed beside the package; the error classes' hierarchy."""

import ast
import inspect
import os

import pytest

import sdmesh
import sdmesh.generate

PKG = os.path.dirname(sdmesh.__file__)


def stub_names(path):
    """Top-level names a .pyi defines, and {class: its member names}."""
    tree = ast.parse(open(path).read())
    names, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.ImportFrom):
            names.update(a.asname or a.name for a in node.names if a.asname)
    return names, members


@pytest.mark.parametrize("module,stub", [(sdmesh, "__init__.pyi"), (sdmesh.generate, "generate.pyi")])
def test_every_public_name_has_a_stub_and_a_docstring(module, stub):
    path = os.path.join(PKG, stub)
    assert os.path.isfile(path)
    assert os.path.isfile(os.path.join(PKG, "py.typed"))
    names, members = stub_names(path)
    public = set(module.__all__)
    assert public == names, (public ^ names)
    assert module.__doc__ and module.__doc__.strip()
    for name in public:
        obj = getattr(module, name)
        if isinstance(obj, (str, float, int)) or inspect.ismodule(obj):
            continue
        assert obj.__doc__ and obj.__doc__.strip(), name
        if inspect.isclass(obj):
            own = {n for n in vars(obj) if not n.startswith("_")} | (
                {"__init__"} if inspect.isfunction(vars(obj).get("__init__")) else set())
            if issubclass(obj, BaseException):
                own |= set(getattr(obj("m"), "__dict__", {}))
            assert own <= members[name], (name, own - members[name])
            for m in own:
                attr = vars(obj).get(m)
                if inspect.ismemberdescriptor(attr):
                    assert m in obj.__doc__, f"{name}.{m}"  # a slot: documented in the class's docstring
                elif callable(attr) or isinstance(attr, property) or inspect.isdatadescriptor(attr):
                    assert attr.__doc__ and attr.__doc__.strip(), f"{name}.{m}"


def test_the_errors_derive_from_error():
    for cls in (sdmesh.InputError, sdmesh.IoError, sdmesh.MeshError, sdmesh.Cancelled):
        assert issubclass(cls, sdmesh.Error) and issubclass(cls, Exception)
    e = sdmesh.InputError("f.mpc: line 3: bad", file="f.mpc", line=3, problem="bad")
    assert (e.file, e.line, e.problem, str(e)) == ("f.mpc", 3, "bad", "f.mpc: line 3: bad")


def test_the_version_is_the_librarys(cli):
    from conftest import run
    assert run([cli, "--version"]).stdout.strip() == "sdmesh " + sdmesh.__version__


def test_the_extension_module_documents_every_function():
    from sdmesh import _sdmesh
    names = [n for n in dir(_sdmesh) if not n.startswith("_") and callable(getattr(_sdmesh, n))]
    assert {"mesh", "validate", "read_model", "write_mesh", "generate_torus", "Progress"} <= set(names)
    for n in names:
        assert getattr(_sdmesh, n).__doc__, n
