"""The Numba kernel modules are listed once (`exo_estimation.kernel_warmup.KERNEL_MODULES`): every
module that compiles kernels is in it, has a `warm_up()`, and is among the files whose hash tells
tools/setup.sh to compile the cache again; `compile_all` names a module it cannot warm."""
import importlib
import re
from pathlib import Path

import pytest

from exo_estimation import kernel_warmup

TOP = Path(__file__).resolve().parents[1]
PKG = TOP / "exo_ws" / "src" / "exo_estimation"


def _module_file(name: str) -> Path:
    return PKG / Path(*name.split(".")).with_suffix(".py")


def test_every_module_with_kernels_is_listed_and_can_be_warmed():
    with_kernels = {".".join(p.relative_to(PKG).with_suffix("").parts)
                    for p in (PKG / "exo_estimation").rglob("*.py")
                    if "from exo_estimation.numba_jit import" in p.read_text(encoding="utf-8")}
    assert with_kernels == set(kernel_warmup.KERNEL_MODULES)
    for name in kernel_warmup.KERNEL_MODULES:
        assert callable(importlib.import_module(name).warm_up)


def test_setup_hashes_the_file_of_every_listed_module():
    setup = (TOP / "tools" / "setup.sh").read_text(encoding="utf-8")
    variables = dict(re.findall(r'^(\w+)="\$WS/src/exo_estimation/([^"]+)"$', setup, flags=re.M))
    hash_line = next(line for line in setup.splitlines() if line.startswith("kern_hash="))
    hashed = set()
    for ref in re.findall(r'"(\$\w+(?:/[\w.-]+)?)"', hash_line):
        ref = re.sub(r"\$(\w+)", lambda m: variables.get(m.group(1), m.group(0)), ref)
        hashed.add(ref)
    for name in kernel_warmup.KERNEL_MODULES:
        rel = _module_file(name).relative_to(PKG).as_posix()
        assert rel in hashed, f"tools/setup.sh does not hash {rel}: an edit would not recompile its cache"
    assert "python -m exo_estimation.kernel_warmup" in setup


def test_compile_all_names_a_module_it_cannot_warm():
    assert kernel_warmup.compile_all(modules=("exo_estimation.no_such_kernels",), skip_missing=True) == []
    with pytest.raises(RuntimeError, match="no_such_kernels failed: not found"):
        kernel_warmup.compile_all(modules=("exo_estimation.no_such_kernels",))
