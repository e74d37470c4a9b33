#!/usr/bin/env python3
"""Tests of tools/check_function_size.py on the fixtures in tests/data/function_size/.

  check_function_size_selftest.py reject   the check fails (exit 1) on reject.cpp and lists
                                           exactly its four violations
  check_function_size_selftest.py accept   the check passes on accept.cpp, whose functions and
                                           lambdas sit exactly at the limits, and fails on it
                                           when each limit is lowered by one
  check_function_size_selftest.py errors   a path that does not exist or a file whose braces
                                           do not balance gives exit 2, not a pass

Exit 0 when every expectation holds; otherwise 1 with what differed.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CHECKER = os.path.join(HERE, "check_function_size.py")
FIXTURES = "tests/data/function_size"

failures: list[str] = []


def expect(cond: bool, what: str) -> None:
    if not cond:
        failures.append(what)


def run(*args: str, root: str = ROOT) -> tuple[int, str]:
    res = subprocess.run([sys.executable, CHECKER, "--root", root, *args], capture_output=True,
                         text=True, check=False)
    return res.returncode, res.stdout + res.stderr


def line_of(rel: str, needle: str) -> int:
    """1-based line of the first line of a fixture containing needle."""
    with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
        for n, text in enumerate(f, 1):
            if needle in text:
                return n
    raise AssertionError(f"{needle!r} not in {rel}")


def rows(out: str) -> set[tuple[int, str]]:
    """(number, location) of every table row: lines or depth, then file:line."""
    return {(int(m.group(1)), m.group(2))
            for m in re.finditer(r"^\s+(\d+)\s+.*?\s(\S+:\d+)$", out, re.MULTILINE)}


def case_reject() -> None:
    rel = f"{FIXTURES}/reject.cpp"
    rc, out = run(rel)
    expect(rc == 1, f"reject.cpp: exit {rc}, expected 1\n{out}")
    want = {
        (101, f"{rel}:{line_of(rel, 'int over_limit(')}"),
        (101, f"{rel}:{line_of(rel, 'const auto long_templated_lambda')}"),
        (4, f"{rel}:{line_of(rel, 'auto four = ')}"),
        (4, f"{rel}:{line_of(rel, 'return []<class T>(T t)')}"),
    }
    got = rows(out)
    expect(got == want, f"reject.cpp: listed {sorted(got)}, expected {sorted(want)}\n{out}")
    expect("FAILED: 2 function(s) over 100 lines, 2 lambda(s) nested over 3 deep" in out,
           f"reject.cpp: summary line missing\n{out}")


def case_accept() -> None:
    rel = f"{FIXTURES}/accept.cpp"
    rc, out = run(rel)
    expect(rc == 0, f"accept.cpp: exit {rc}, expected 0\n{out}")
    expect("OK: no function over 100 lines" in out, f"accept.cpp: no OK line\n{out}")
    # The fixture really is at the limits: one less and the same items fail.
    rc, out = run("--max-lines", "99", rel)
    want = {(100, f"{rel}:{line_of(rel, 'int at_limit(')}"),
            (100, f"{rel}:{line_of(rel, 'const auto lambda_at_limit')}")}
    expect(rc == 1 and rows(out) == want,
           f"accept.cpp --max-lines 99: exit {rc}, listed {sorted(rows(out))}, expected "
           f"{sorted(want)}\n{out}")
    rc, out = run("--max-depth", "2", rel)
    want = {(3, f"{rel}:{line_of(rel, 'auto three = ')}"),
            (3, f"{rel}:{line_of(rel, 'return [a]<typename U>')}")}
    expect(rc == 1 and rows(out) == want,
           f"accept.cpp --max-depth 2: exit {rc}, listed {sorted(rows(out))}, expected "
           f"{sorted(want)}\n{out}")


def case_errors() -> None:
    rc, out = run(f"{FIXTURES}/no_such_file.cpp")
    expect(rc == 2, f"missing path: exit {rc}, expected 2\n{out}")
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "open.cpp"), "w", encoding="utf-8") as f:
            f.write("int f() {\n    auto g = [] { return 1;\n    return g();\n}\n")
        rc, out = run("open.cpp", root=tmp)
        expect(rc == 2, f"unbalanced braces: exit {rc}, expected 2\n{out}")


def main() -> int:
    cases = {"reject": case_reject, "accept": case_accept, "errors": case_errors}
    names = sys.argv[1:] or list(cases)
    for name in names:
        if name not in cases:
            print(f"unknown case {name!r}; cases: {' '.join(cases)}", file=sys.stderr)
            return 2
        cases[name]()
    for f in failures:
        print(f"FAIL: {f}")
    if not failures:
        print(f"OK: {' '.join(names)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
