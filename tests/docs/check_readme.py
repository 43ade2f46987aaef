#!/usr/bin/env python3
"""Keeps README.md true to the tree.

  check_readme.py SOURCE_DIR

- The tutorial is the shipped deck: the ```lua blocks between the markers
  <!-- tutorial: PATH --> and <!-- end of tutorial -->, joined by one newline,
  are byte for byte the file PATH (a diff is printed otherwise).
- The README's test command line is the one .ci/run runs.
- Every relative link and picture the README names exists.
- The README stays a manual: at most MAX_LINES lines.
Exit 0 when all hold, 1 otherwise."""
import difflib
import os
import re
import sys

MAX_LINES = 420
BEGIN = re.compile(r"<!-- tutorial: (\S+) -->")
END = "<!-- end of tutorial -->"


def tutorial(text):
    m = BEGIN.search(text)
    if not m or END not in text[m.end():]:
        return None, None
    body = text[m.end():text.index(END, m.end())]
    blocks = re.findall(r"^```lua\n(.*?)^```$", body, re.S | re.M)
    return m.group(1), "\n".join(blocks)


def anchors(markdown):
    """GitHub's anchors of a Markdown file's headings."""
    out = set()
    for h in re.findall(r"^#+ (.+)$", markdown, re.M):
        slug = re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-")
        out.add(slug)
    return out


def main(argv):
    src = argv[1]
    readme = open(os.path.join(src, "README.md")).read()
    ok = True

    path, code = tutorial(readme)
    if path is None:
        print(f"FAIL README.md: no tutorial between '<!-- tutorial: PATH -->' and '{END}'")
        ok = False
    else:
        deck = open(os.path.join(src, path)).read()
        if code != deck:
            print(f"FAIL README.md's tutorial differs from {path} (- README, + deck):")
            sys.stdout.writelines(difflib.unified_diff(code.splitlines(True), deck.splitlines(True),
                                                       "README.md", path))
            ok = False
        else:
            print(f"PASS the tutorial is {path} ({len(deck.splitlines())} lines)")

    ci = [l.strip() for l in open(os.path.join(src, ".ci", "run")) if l.startswith("bash tools/bootstrap.sh")]
    if not ci or ci[-1] not in [l.strip() for l in readme.splitlines()]:
        print(f"FAIL README.md does not give .ci/run's command line: {ci[-1] if ci else '(none in .ci/run)'}")
        ok = False
    else:
        print("PASS the README's test command is .ci/run's")

    missing = []
    for target in re.findall(r"\]\(([^)\s]+)\)", readme):
        if re.match(r"[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        full = os.path.join(src, path) if path else os.path.join(src, "README.md")
        if not os.path.exists(full):
            missing.append(target)
        elif anchor and full.endswith(".md") and anchor not in anchors(open(full).read()):
            missing.append(target + " (no such heading)")
    if missing:
        print("FAIL README.md links to files that do not exist: " + ", ".join(missing))
        ok = False
    else:
        print("PASS every file the README links to exists")

    n = len(readme.splitlines())
    if n > MAX_LINES:
        print(f"FAIL README.md has {n} lines (at most {MAX_LINES}: move material to docs/)")
        ok = False
    else:
        print(f"PASS README.md has {n} lines")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
