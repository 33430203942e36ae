"""Every public function documents itself: a numpydoc docstring whose Examples run as shown."""

import doctest

import numpy as np
import pytest

from expcoords import so3

PUBLIC = [getattr(so3, name) for name in so3.__all__]


@pytest.mark.parametrize("func", PUBLIC, ids=lambda f: f.__name__)
def test_docstring_has_the_numpydoc_sections(func: object) -> None:
    doc = getattr(func, "__doc__", None) or ""
    first = doc.strip().splitlines()[0]
    assert first.endswith(".") and len(first) <= 100, first
    for section in ("Parameters", "Returns", "Examples"):
        assert f"\n{section}\n" in doc, f"{func} lacks {section}"


@pytest.mark.parametrize("func", PUBLIC, ids=lambda f: f.__name__)
def test_docstring_examples_run(func: object) -> None:
    doc = getattr(func, "__doc__", None) or ""
    parser = doctest.DocTestParser()
    test = parser.get_doctest(doc, {"np": np, "so3": so3}, func.__name__, None, 0)  # type: ignore[attr-defined]
    assert test.examples, "no examples"
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0


# --- se3, so2, se2: the same checks. ---
from expcoords import se2, se3, so2  # noqa: E402

RIGID = [getattr(m, name) for m in (se3, so2, se2) for name in m.__all__]


@pytest.mark.parametrize("func", RIGID, ids=lambda f: f"{f.__module__}.{f.__name__}")
def test_rigid_docstring_has_the_numpydoc_sections(func: object) -> None:
    test_docstring_has_the_numpydoc_sections(func)


@pytest.mark.parametrize("func", RIGID, ids=lambda f: f"{f.__module__}.{f.__name__}")
def test_rigid_docstring_examples_run(func: object) -> None:
    doc = getattr(func, "__doc__", None) or ""
    parser = doctest.DocTestParser()
    globs = {"np": np, "so3": so3, "se3": se3, "so2": so2, "se2": se2}
    test = parser.get_doctest(doc, globs, func.__name__, None, 0)  # type: ignore[attr-defined]
    assert test.examples, "no examples"
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.summarize(verbose=False).failed == 0
