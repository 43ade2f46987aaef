#!/usr/bin/env python3
"""Fails on tracked files that speak of how the work was organised, or that
point outside the repository.

  check_tree.py SOURCE_DIR

Reads every text file `git ls-files` lists and reports, as FILE:LINE: WHAT,
  - work-log words (WORDS below: how the work was divided and numbered);
  - a path into a shared folder outside the tree;
  - a design document named other than as a path under docs/ (DOC_NAME),
    and any docs/NAME.md that is not in the tree.
The patterns are written in fragments, so that no line of this file spells
what it looks for; the file itself is not read either.
Exit 0 when nothing is found, 1 otherwise (77: not a git checkout, skipped)."""
import os
import re
import subprocess
import sys

SELF = "tests/docs/check_tree.py"
WORDS = [
    (re.compile(r"\bsess" r"ions?\s+\d+", re.I), "work-log word (a numbered sitting)"),
    (re.compile(r"\bthe\s+le" r"ad\b", re.I), "work-log word (a role)"),
    (re.compile(r"\bhel" r"pers?\b", re.I), "work-log word (a role)"),
    (re.compile(r"\biss" r"ue\s+#?\d+", re.I), "work-log word (a tracker number)"),
    (re.compile(r"/work/" r"shared|\.\./" r"shared\b|\bshared/(docs|seed)\b"), "path outside the repository"),
]
DOC_NAME = re.compile(r"(?<![\w.-])((?:[\w./-]*/)?)(formulation|bench" r"marks|archi" r"tecture)\.md")
DOCS_PATH = re.compile(r"(?<![\w.-])((?:\.\./)*docs/)([\w-]+\.md)")


def tracked(src):
    try:
        out = subprocess.run(["git", "-C", src, "ls-files", "-z"], check=True, capture_output=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return [p for p in out.decode().split("\0") if p]


def is_text(path):
    with open(path, "rb") as f:
        head = f.read(8192)
    return b"\0" not in head


def check_line(rel, line, files, docs):
    found = []
    for rx, what in WORDS:
        m = rx.search(line)
        if m:
            found.append(f"{what}: '{m.group(0)}'")
    in_docs = rel.startswith("docs/")
    for m in DOC_NAME.finditer(line):
        prefix, name = m.group(1), m.group(2) + ".md"
        if prefix.endswith("docs/") or (in_docs and prefix == ""):
            continue
        found.append(f"'{m.group(0)}' is not a path under docs/")
    for m in DOCS_PATH.finditer(line):
        name = m.group(2)
        if name not in docs:
            found.append(f"'{m.group(0)}' names a file that is not in the tree")
    if in_docs:  # relative links between the docs
        for m in re.finditer(r"\]\(([\w-]+\.md)(#[\w-]*)?\)", line):
            if m.group(1) not in docs:
                found.append(f"link to '{m.group(1)}', which is not in docs/")
    return found


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    src = argv[1]
    files = tracked(src)
    if files is None:
        print(f"check_tree: {src} is not a git checkout; skipped")
        return 77
    docs = {p[len("docs/"):] for p in files if p.startswith("docs/") and p.count("/") == 1}
    # files added but not yet committed are part of the tree too
    for p in os.listdir(os.path.join(src, "docs")) if os.path.isdir(os.path.join(src, "docs")) else []:
        docs.add(p)
    problems = 0
    for rel in files:
        if rel == SELF:
            continue
        path = os.path.join(src, rel)
        if not os.path.isfile(path) or not is_text(path):
            continue
        with open(path, encoding="utf-8", errors="replace") as f:
            for n, line in enumerate(f, 1):
                for what in check_line(rel, line, files, docs):
                    print(f"{rel}:{n}: {what}")
                    problems += 1
    if problems:
        print(f"check_tree: {problems} finding(s) in the tracked files")
        return 1
    print(f"check_tree: {len(files)} tracked files, nothing found")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
