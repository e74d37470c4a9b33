#!/usr/bin/env python3
"""Checks the house rule on function size: no function longer than --max-lines lines and no
lambda nested more than --max-depth deep.

Length is what Universal Ctags reports, end - line, for every function definition
(ctags -R --languages=C++ --fields=+neZ --kinds-c++=f: the house rule's command, limited to C++
so that CMake targets are not counted), which includes the lambdas it recognises (named
__anon...). Lambda nesting is measured twice and the larger value counts:
  1. from ctags: the number of __anon function tags in a lambda's scope chain, itself included;
  2. by a brace-aware scanner (below) that blanks comments, string and character literals and
     preprocessor lines, finds lambda introducers `[...]` in expression position followed by an
     optional template parameter list, parameter list, specifiers / trailing return type and the
     body `{`, and counts how many lambda bodies are open around each one.
The scanner also catches lambdas ctags does not tag (templated lambdas `[]<class T>(T t) {...}`);
their length (closing-brace line - opening-brace line, ctags' convention for lambdas) is checked
too.

Exit status: 0 when every function and lambda is within the limits, 1 when some are not (each is
listed), 2 when the check could not be made (ctags missing or failing, a file whose braces do not
balance).

Usage: check_function_size.py [--max-lines N] [--max-depth N] [--root DIR] [PATH ...]
PATHs (default: planner_core widgets app) are relative to --root (default: the repository).
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
from dataclasses import dataclass

SOURCE_SUFFIXES = (".cpp", ".cc", ".cxx", ".hpp", ".hh", ".hxx", ".h", ".inl")
# Keywords after which `[` starts an expression (a lambda), not a subscript.
EXPRESSION_KEYWORDS = {"return", "co_return", "co_yield", "throw", "case", "else", "do", "and",
                       "or", "not"}
LAMBDA_SPECIFIERS = {"mutable", "constexpr", "consteval", "static", "noexcept", "requires"}


@dataclass
class Lambda:
    file: str
    intro_line: int  # line of the introducer `[`
    body_line: int  # line of the body's `{`
    end_line: int  # line of the body's `}`
    depth: int  # 1 = not inside another lambda


@dataclass
class Tag:
    file: str
    name: str
    scope: str
    line: int
    end: int | None


class ScanError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Brace-aware scanner


def blank_non_code(text: str) -> str:
    """text with comments, string/character literals and preprocessor lines replaced by spaces
    (newlines kept, so offsets and line numbers stay those of the file)."""
    out = list(text)
    n = len(text)
    i = 0
    line_start = True  # only whitespace since the last newline

    def blank(a: int, b: int) -> None:
        for k in range(a, min(b, n)):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = text[i]
        if c == "\n":
            line_start = True
            i += 1
            continue
        if line_start and c == "#":
            j = i
            while j < n and text[j] != "\n":
                if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n":
                    j += 2
                    continue
                if text.startswith("/*", j):  # a block comment may run past the line
                    e = text.find("*/", j + 2)
                    j = n if e < 0 else e + 2
                    continue
                j += 1
            blank(i, j)
            i = j
            continue
        if c in " \t\r\f\v":
            i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            blank(i, j)
            i = j
            continue
        if c == '"':
            # Raw string: R"delim( ... )delim", possibly prefixed by u8, u, U or L.
            k = i - 1
            while k >= 0 and (text[k].isalnum() or text[k] == "_"):
                k -= 1
            prefix = text[k + 1:i]
            if prefix in ("R", "u8R", "uR", "UR", "LR"):
                open_paren = text.find("(", i + 1)
                if open_paren < 0:
                    raise ScanError(f"unterminated raw string at offset {i}")
                delim = text[i + 1:open_paren]
                close = text.find(")" + delim + '"', open_paren + 1)
                if close < 0:
                    raise ScanError(f"unterminated raw string at offset {i}")
                j = close + len(delim) + 2
                blank(i + 1, j - 1)
                i = j
                continue
            j = i + 1
            while j < n and text[j] != '"':
                if text[j] == "\\":
                    j += 1
                elif text[j] == "\n":
                    raise ScanError(f"unterminated string literal at offset {i}")
                j += 1
            blank(i + 1, j)
            i = j + 1
            continue
        if c == "'":
            # A digit separator (1'000'000) belongs to a number token; else a character literal.
            k = i - 1
            while k >= 0 and (text[k].isalnum() or text[k] in "_.'"):
                k -= 1
            if k + 1 < i and text[k + 1].isdigit():
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != "'":
                if text[j] == "\\":
                    j += 1
                elif text[j] == "\n":
                    raise ScanError(f"unterminated character literal at offset {i}")
                j += 1
            blank(i + 1, j)
            i = j + 1
            continue
        i += 1
    return "".join(out)


TOKEN_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|\d[\w.']*|->|::|\S")


def tokenize(code: str) -> list[tuple[str, int]]:
    """Tokens of blanked code with their offsets (identifiers, numbers, `->`, `::`, one
    character otherwise)."""
    return [(m.group(0), m.start()) for m in TOKEN_RE.finditer(code)]


def match_close(tokens: list[tuple[str, int]], i: int, open_: str, close: str) -> int:
    """Index of the token closing the bracket open at tokens[i], or -1."""
    depth = 0
    for k in range(i, len(tokens)):
        t = tokens[k][0]
        if t == open_:
            depth += 1
        elif t == close:
            depth -= 1
            if depth == 0:
                return k
    return -1


def match_angle(tokens: list[tuple[str, int]], i: int) -> int:
    """Index of the `>` closing the template parameter list opening at tokens[i] (`<`), or -1;
    brackets inside are skipped whole."""
    depth = 0
    k = i
    while k < len(tokens):
        t = tokens[k][0]
        if t == "<":
            depth += 1
        elif t == ">":
            depth -= 1
            if depth == 0:
                return k
        elif t in "([{":
            k = match_close(tokens, k, t, {"(": ")", "[": "]", "{": "}"}[t])
            if k < 0:
                return -1
        elif t in ";)]}":
            return -1
        k += 1
    return -1


def lambda_body(tokens: list[tuple[str, int]], i: int) -> int:
    """When tokens[i] (`[`) introduces a lambda, the index of its body's `{`; else -1."""
    if i + 1 < len(tokens) and tokens[i + 1][0] == "[":
        return -1  # attribute [[...]]
    if i > 0:
        prev = tokens[i - 1][0]
        if prev == "[":
            return -1  # second bracket of an attribute
        if prev in (")", "]", ">") or (prev[0].isalnum() or prev[0] == "_") and \
                prev not in EXPRESSION_KEYWORDS:
            return -1  # subscript, array declarator, structured binding, delete[], operator[]
    k = match_close(tokens, i, "[", "]")
    if k < 0:
        return -1
    k += 1
    if k < len(tokens) and tokens[k][0] == "<":  # template parameter list
        k = match_angle(tokens, k)
        if k < 0:
            return -1
        k += 1
        if k < len(tokens) and tokens[k][0] == "requires":
            return _after_requires(tokens, k)
    if k < len(tokens) and tokens[k][0] == "(":
        k = match_close(tokens, k, "(", ")")
        if k < 0:
            return -1
        k += 1
    # Specifiers, attributes, noexcept(...), a trailing return type, a requires clause.
    while k < len(tokens):
        t = tokens[k][0]
        if t == "{":
            return k
        if t in LAMBDA_SPECIFIERS:
            if t == "requires":
                return _after_requires(tokens, k)
            k += 1
            if t == "noexcept" and k < len(tokens) and tokens[k][0] == "(":
                k = match_close(tokens, k, "(", ")") + 1
            continue
        if t == "[" and k + 1 < len(tokens) and tokens[k + 1][0] == "[":
            k = match_close(tokens, k, "[", "]") + 1
            continue
        if t == "->":
            return _after_requires(tokens, k)
        return -1
    return -1


def _after_requires(tokens: list[tuple[str, int]], k: int) -> int:
    """Index of the first `{` outside brackets after a trailing return type or requires clause,
    or -1 when a `;`, `,`, `=` or closing bracket comes first."""
    while k < len(tokens):
        t = tokens[k][0]
        if t == "{":
            return k
        if t in "([":
            k = match_close(tokens, k, t, ")" if t == "(" else "]")
            if k < 0:
                return -1
        elif t in ";,=)]}":
            return -1
        k += 1
    return -1


def scan_lambdas(path: str, text: str) -> list[Lambda]:
    """Every lambda in one file with its nesting depth."""
    code = blank_non_code(text)
    line_of_offset = []
    line = 1
    for ch in code:
        line_of_offset.append(line)
        if ch == "\n":
            line += 1
    line_of_offset.append(line)
    tokens = tokenize(code)
    body_starts: dict[int, int] = {}  # token index of a lambda body's `{` -> its introducer
    stack: list[tuple[str, int]] = []  # open brackets: (token, token index)
    lambdas: list[Lambda] = []
    open_lambda: dict[int, Lambda] = {}
    for i, (t, off) in enumerate(tokens):
        if t == "[":
            b = lambda_body(tokens, i)
            if b >= 0:
                body_starts[b] = i
        if t in "([{":
            if t == "{" and i in body_starts:
                depth = 1 + sum(1 for _, k in stack if k in open_lambda)
                lam = Lambda(path, line_of_offset[tokens[body_starts[i]][1]],
                             line_of_offset[off], 0, depth)
                lambdas.append(lam)
                open_lambda[i] = lam
            stack.append((t, i))
        elif t in ")]}":
            want = {")": "(", "]": "[", "}": "{"}[t]
            if not stack or stack[-1][0] != want:
                raise ScanError(f"{path}:{line_of_offset[off]}: unbalanced '{t}'")
            _, k = stack.pop()
            if k in open_lambda:
                open_lambda.pop(k).end_line = line_of_offset[off]
    if stack:
        t, k = stack[-1]
        raise ScanError(f"{path}:{line_of_offset[tokens[k][1]]}: '{t}' is never closed")
    return lambdas


# ---------------------------------------------------------------------------------------------
# Universal Ctags


def universal_ctags() -> str:
    """The Universal Ctags command: ctags-universal (Debian's name) or ctags."""
    for name in ("ctags-universal", "ctags"):
        try:
            res = subprocess.run([name, "--version"], capture_output=True, text=True, check=False)
        except FileNotFoundError:
            continue
        if res.stdout.startswith("Universal Ctags"):
            return name
    raise ScanError("Universal Ctags is not installed (Debian package universal-ctags)")


def run_ctags(root: str, paths: list[str]) -> list[Tag]:
    """Function tags (lambdas included) with their end lines, from Universal Ctags."""
    cmd = [universal_ctags(), "-R", "--languages=C++", "--fields=+neZ", "--kinds-c++=f", "-x",
           "--_xformat=%{end}\t%{line}\t%N\t%{scope}\t%F", *paths]
    res = subprocess.run(cmd, cwd=root, capture_output=True, text=True, check=False)
    if res.returncode != 0:
        raise ScanError(f"ctags failed ({res.returncode}): {res.stderr.strip()}")
    tags = []
    for row in res.stdout.splitlines():
        if not row.strip():
            continue
        parts = row.split("\t")
        if len(parts) != 5:
            raise ScanError(f"unexpected ctags line: {row!r}")
        end, line, name, scope, file = parts
        if not line.isdigit():
            raise ScanError(f"ctags gave no line for {name} in {file}")
        tags.append(Tag(os.path.normpath(file), name, scope, int(line),
                        int(end) if end.isdigit() else None))
    return tags


def ctags_lambda_depths(tags: list[Tag]) -> dict[tuple[str, int], int]:
    """(file, line of the body's `{`) -> nesting depth of every lambda ctags tags."""
    anon = {(t.file, t.name) for t in tags if t.name.startswith("__anon")}
    depths = {}
    for t in tags:
        if not t.name.startswith("__anon"):
            continue
        chain = [p for p in t.scope.split("::") if p] + [t.name]
        key = (t.file, t.line)  # two lambdas may open on one line: keep the deeper
        depths[key] = max(depths.get(key, 0), sum(1 for p in chain if (t.file, p) in anon))
    return depths


# ---------------------------------------------------------------------------------------------


def source_files(root: str, paths: list[str]) -> list[str]:
    files = []
    for p in paths:
        full = os.path.join(root, p)
        if os.path.isfile(full):
            files.append(p)
            continue
        if not os.path.isdir(full):
            raise ScanError(f"{p}: no such file or directory under {root}")
        for dirpath, dirnames, filenames in os.walk(full):
            dirnames.sort()
            for f in sorted(filenames):
                if f.endswith(SOURCE_SUFFIXES):
                    files.append(os.path.relpath(os.path.join(dirpath, f), root))
    return files


def qualified(t: Tag) -> str:
    """scope::name with anonymous namespaces shown as (anonymous)."""
    parts = [p for p in t.scope.split("::") if p] + [t.name]
    return "::".join("(anonymous)" if p.startswith("__anon") else p for p in parts)


def enclosing(tags: list[Tag], file: str, line: int) -> str:
    """Name of the innermost named function (not a lambda) around a line, for messages."""
    best = None
    for t in tags:
        if t.file == file and not t.name.startswith("__anon") and t.end is not None and \
                t.line <= line <= t.end and (best is None or t.line >= best.line):
            best = t
    return "(namespace scope)" if best is None else qualified(best)


def check(root: str, paths: list[str], max_lines: int, max_depth: int) -> int:
    tags = run_ctags(root, paths)
    too_long = []  # (lines, name, file, line)
    for t in tags:
        if t.end is None:
            raise ScanError(f"ctags gave no end line for {t.name} at {t.file}:{t.line}")
        if t.end - t.line > max_lines:
            name = f"lambda in {enclosing(tags, t.file, t.line)}" \
                if t.name.startswith("__anon") else qualified(t)
            too_long.append((t.end - t.line, name, t.file, t.line))

    ctags_depth = ctags_lambda_depths(tags)
    scanned = []
    for f in source_files(root, paths):
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
            scanned.extend(scan_lambdas(f, fh.read()))
    deep = {}  # (file, body line) -> (depth, enclosing)
    scanned_keys = set()
    for lam in scanned:
        key = (lam.file, lam.body_line)
        scanned_keys.add(key)
        depth = max(lam.depth, ctags_depth.get(key, 0))
        if depth > max_depth:
            deep[key] = depth
        if key not in ctags_depth and lam.end_line - lam.body_line > max_lines:
            too_long.append((lam.end_line - lam.body_line,
                             f"lambda in {enclosing(tags, lam.file, lam.body_line)} "
                             "(not tagged by ctags)", lam.file, lam.body_line))
    for key, depth in ctags_depth.items():
        if depth > max_depth and key not in deep:
            deep[key] = depth
    only_ctags = sorted(k for k in ctags_depth if k not in scanned_keys)

    print(f"Checked {len(tags)} functions (ctags; {len(ctags_depth)} of them lambdas) and "
          f"{len(scanned)} lambdas (scanner) in: {' '.join(paths)}")
    if only_ctags:
        print(f"note: {len(only_ctags)} lambda(s) tagged by ctags but not found by the scanner "
              "(their ctags depth is used):")
        for f, line in only_ctags:
            print(f"  {f}:{line}")
    if too_long:
        print(f"\nFunctions longer than {max_lines} lines (end - line):")
        print(f"  {'lines':>5}  {'function':<48} location")
        for lines, name, f, line in sorted(too_long, key=lambda r: (-r[0], r[2], r[3])):
            print(f"  {lines:>5}  {name:<48} {f}:{line}")
    if deep:
        print(f"\nLambdas nested more than {max_depth} deep:")
        print(f"  {'depth':>5}  {'in function':<48} location")
        for (f, line), depth in sorted(deep.items(), key=lambda r: (-r[1], r[0])):
            print(f"  {depth:>5}  {enclosing(tags, f, line):<48} {f}:{line}")
    if too_long or deep:
        print(f"\nFAILED: {len(too_long)} function(s) over {max_lines} lines, "
              f"{len(deep)} lambda(s) nested over {max_depth} deep")
        return 1
    print(f"OK: no function over {max_lines} lines, no lambda nested over {max_depth} deep")
    return 0


def main() -> int:
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--max-lines", type=int, default=100)
    ap.add_argument("--max-depth", type=int, default=3)
    ap.add_argument("--root", default=os.path.dirname(here))
    ap.add_argument("paths", nargs="*", default=["planner_core", "widgets", "app"])
    args = ap.parse_args()
    try:
        return check(os.path.abspath(args.root), args.paths, args.max_lines, args.max_depth)
    except ScanError as e:
        print(f"check_function_size: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
