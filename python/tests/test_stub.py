"""The type stub beside the module (lahaut.pyi) names every public function, class and member
the module has, so an editor shows the whole API; and every one has a docstring for help()."""
import ast
import os

import lahaut

STUB = os.path.join(os.path.dirname(lahaut.__file__), "lahaut.pyi")


def stub_names():
    tree = ast.parse(open(STUB).read())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    return top, members


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_the_stub_names_the_whole_api():
    top, members = stub_names()
    assert public(lahaut) <= top
    for name in public(lahaut):
        obj = getattr(lahaut, name)
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            assert public(obj) <= members[name], name


def test_everything_has_a_docstring():
    for name in public(lahaut):
        obj = getattr(lahaut, name)
        assert obj.__doc__, name
    for cls in (lahaut.Scene, lahaut.Simulation):
        for name in public(cls):
            assert getattr(cls, name).__doc__, f"{cls.__name__}.{name}"
