"""The layout keeps its promises: the core reaches navigation only through the plug-in
interface, decides nothing by a domain's or a teacher's name (a teacher's options and facts are
its own, asked of the teacher registry), and each package imports only what
docs/architecture.md allows.

The plug-in interface is the domain registry, ``currigen/domains/__init__.py``: its
``"module:attr"`` strings are the only places outside ``currigen.domains.navigation`` that name
the plug-in's modules, and ``importlib`` resolves them by name when they are needed (the
plug-in factory, the prompt presets it ships, the table of its commands). Everything else goes
through the objects those return (``DomainPlugin``: domain, optimizer, assessor, view).
"""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).parents[1] / "src"
PACKAGE = SRC / "currigen"
NAVIGATION = PACKAGE / "domains" / "navigation"
REGISTRY = PACKAGE / "domains" / "__init__.py"

#: The registry's entries into the plug-in: exactly these, nothing else.
INTERFACE = {
    "currigen.domains.navigation._plugin:make_plugin",  # the plug-in factory
    "currigen.domains.navigation:prompts/paper",  # the prompt preset it ships
    "currigen.domains.navigation.cli:COMMANDS",  # the commands it adds to `currigen`
}

#: What each package may import besides itself and the helpers ``currigen._*``
#: (docs/architecture.md, "What each package may import").
MAY_IMPORT: dict[str, set[str]] = {
    "currigen._*": set(),
    "currigen.curriculum": set(),
    "currigen.gp": set(),
    "currigen.llm": set(),
    "currigen.qd": {"currigen.curriculum"},
    "currigen.domains": {"currigen.curriculum"},
    "currigen.teachers": {"currigen.curriculum", "currigen.domains", "currigen.llm"},
    "currigen.estimate": {
        "currigen.curriculum",
        "currigen.domains",
        "currigen.llm",
        "currigen.teachers",
    },
    "currigen.experiments": {
        "currigen.curriculum",
        "currigen.domains",
        "currigen.estimate",
        "currigen.llm",
        "currigen.teachers",
    },
    "currigen.report": {
        "currigen.curriculum",
        "currigen.domains",
        "currigen.estimate",
        "currigen.experiments",
        "currigen.teachers",
    },
    "currigen.cli": {
        "currigen.curriculum",
        "currigen.domains",
        "currigen.estimate",
        "currigen.experiments",
        "currigen.gp",
        "currigen.llm",
        "currigen.report",
        "currigen.teachers",
    },
    "currigen.domains.navigation": {"currigen.curriculum", "currigen.gp", "currigen.qd"},
    "currigen.domains.navigation.cli": {
        "currigen.cli",
        "currigen.curriculum",
        "currigen.domains.navigation",
        "currigen.gp",
        "currigen.qd",
    },
}


def _modules(root: Path = PACKAGE):
    for path in sorted(root.rglob("*.py")):
        yield path, ast.parse(path.read_text(encoding="utf-8"), filename=str(path))


def _outside_navigation():
    return ((p, t) for p, t in _modules() if NAVIGATION not in p.parents)


def _group(module: str) -> str:
    """The row of MAY_IMPORT a dotted module name falls in."""
    parts = module.split(".")
    if module.startswith("currigen.domains.navigation.cli"):
        return "currigen.domains.navigation.cli"
    if module.startswith("currigen.domains.navigation"):
        return "currigen.domains.navigation"
    if len(parts) > 1 and parts[1].startswith("_"):
        return "currigen._*"
    return ".".join(parts[:2])


def _dotted(path: Path) -> str:
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(tree: ast.AST):
    """``(line, module)`` of every absolute import of a currigen module."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        else:
            continue
        yield from ((node.lineno, n) for n in names if n.startswith("currigen."))


def _docstrings(tree: ast.AST) -> set[int]:
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            for stmt in node.body[:1]:
                if isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant):
                    found.add(id(stmt.value))
    return found


def test_no_module_outside_the_plug_in_imports_it():
    found = [
        f"{path.relative_to(SRC)}:{line}: {name}"
        for path, tree in _outside_navigation()
        for line, name in _imports(tree)
        if name == "currigen.domains.navigation" or name.startswith("currigen.domains.navigation.")
    ]
    assert found == []


def test_only_the_registry_names_the_plug_in_and_only_through_its_interface():
    named = {}
    for path, tree in _outside_navigation():
        docs = _docstrings(tree)
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Constant)
                and isinstance(node.value, str)
                and id(node) not in docs
                and "currigen.domains.navigation" in node.value
            ):
                named[node.value] = path
    assert set(named.values()) == {REGISTRY}, named
    assert set(named) == INTERFACE


def test_each_package_imports_only_what_the_architecture_allows():
    wrong = []
    for path, tree in _modules():
        own = _group(_dotted(path))
        for line, name in _imports(tree):
            other = _group(name)
            if other not in (own, "currigen._*") and other not in MAY_IMPORT[own]:
                wrong.append(f"{path.relative_to(SRC)}:{line}: {own} imports {name}")
    assert wrong == []


def _strings(node: ast.AST):
    """The string constants of a comparison operand (a literal, or a literal collection)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        yield node.value
    elif isinstance(node, ast.Tuple | ast.List | ast.Set):
        for item in node.elts:
            yield from _strings(item)
    elif isinstance(node, ast.Call) and getattr(node.func, "id", "") in ("frozenset", "set"):
        for arg in node.args:
            yield from _strings(arg)


def _named_collections(names: set[str]) -> dict[tuple[str, str], set[str]]:
    """Module-level constants whose literal value holds some of ``names`` (a frozenset of
    teacher names, say), by ``(module, constant)``."""
    found: dict[tuple[str, str], set[str]] = {}
    for path, tree in _modules():
        for node in tree.body:
            if isinstance(node, ast.Assign | ast.AnnAssign) and node.value is not None:
                held = {s for s in _strings(node.value) if s in names}
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                for target in targets:
                    if held and isinstance(target, ast.Name):
                        found[(_dotted(path), target.id)] = held
    return found


def _visible(path: Path, tree: ast.AST) -> dict[str, tuple[str, str]]:
    """Names a module can use for module constants: its own, and those it imports by name."""
    here = _dotted(path)
    seen = {node.id: (here, node.id) for node in ast.walk(tree) if isinstance(node, ast.Name)}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            for alias in node.names:
                seen[alias.asname or alias.name] = (node.module, alias.name)
    return seen


def compared_names(names: set[str], skip: Path) -> list[str]:
    """``path:line: name`` of every comparison (``==``, ``!=``, ``in``, ``not in``, a ``match``
    case) with a string in ``names``, or with a module constant that holds one, in the modules
    outside the folder ``skip``."""
    collections = _named_collections(names)
    found = []
    for path, tree in _modules():
        if skip in path.parents:
            continue
        visible = _visible(path, tree)
        for node in ast.walk(tree):
            if isinstance(node, ast.Compare):
                operands = [node.left, *node.comparators]
            elif isinstance(node, ast.MatchValue):
                operands = [node.value]
            else:
                continue
            hits = {s for op in operands for s in _strings(op) if s in names}
            for op in operands:
                if isinstance(op, ast.Name) and op.id in visible:
                    hits |= collections.get(visible[op.id], set())
            found += [f"{path.relative_to(SRC)}:{node.lineno}: {n!r}" for n in sorted(hits)]
    return found


def test_no_domain_name_is_compared_outside_its_own_plug_in():
    from currigen.domains import available_domains

    built_in = [d for d in available_domains() if (PACKAGE / "domains" / d).is_dir()]
    assert "navigation" in built_in
    for domain in built_in:
        assert compared_names({domain}, skip=PACKAGE / "domains" / domain) == [], domain


def test_no_teacher_name_is_compared_outside_the_teachers_package():
    from currigen.teachers import available_teachers

    names = {n for n in available_teachers() if n != "stepping-stones"}  # the example's
    assert {"procedural", "expert", "llm", "hybrid", "manual", "replay", "file"} <= names
    assert compared_names(names, skip=PACKAGE / "teachers") == []


def test_the_core_prompt_presets_hold_no_navigation_wording():
    words = ("arena", "grid", "robot", "wall")
    for template in (PACKAGE / "prompts").rglob("*.md"):
        text = template.read_text(encoding="utf-8").lower()
        assert not [w for w in words if w in text], template
