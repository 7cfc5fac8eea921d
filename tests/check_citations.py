#!/usr/bin/env python3
"""Every repository path that the code, the README and docs/ cite must exist.

Scans README.md, docs/*.md and the project's source files (C++, CMake, shell, Python, TOML,
Markdown under the repository, not build trees) for

  * paths that start with a top-level folder of the repository (docs/, inner/, scripts/,
    results/, bench/, tests/, ...): the file or folder must exist (a glob must match);
  * citations of the theory, `docs/theory.md §N` (or `§N.M`, or "section N"): the heading
    must exist in docs/theory.md, and a bare `theory.md` (the developer notes that are not
    part of the repository) is an error.

usage: check_citations.py REPO_ROOT        exit 0 when everything resolves, 1 otherwise
"""
import glob
import os
import re
import sys

TOP_DIRS = ["docs", "inner", "outer", "app", "reference", "lcmtypes", "tests", "bench",
            "scripts", "results", "campaigns", "data", ".ci"]
SOURCE_EXT = (".cpp", ".hpp", ".h", ".cmake", ".sh", ".py", ".toml", ".md", ".lcm", ".java",
              ".gp", ".txt")
SOURCE_NAMES = ("CMakeLists.txt", "run", "lcm-spy")
# Paths that are written by an example rather than cited, with the reason.
NOT_CITATIONS = {
    "results/my-campaign": "README, Slurm example: the output folder `ttsep merge` creates",
}

# A line that shows a stale citation on purpose (this checker's own test) carries this mark.
IGNORE_MARK = "check_citations: not a citation"

PATH_RE = re.compile(r"(?<![A-Za-z0-9_./$}-])((?:%s)/[A-Za-z0-9_.*/+-]*)"
                     % "|".join(re.escape(d) for d in TOP_DIRS))
THEORY_RE = re.compile(r"(?<![A-Za-z0-9_/.-])((?:docs/)?theory\.md)(?:,?\s*(?:§\s*|sections?\s+)"
                       r"([0-9]+(?:\.[0-9]+)?))?")


def source_files(root):
    for dirpath, dirnames, filenames in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        dirnames[:] = [d for d in dirnames
                       if not (d.startswith("build") or (d.startswith(".") and d != ".ci"))
                       and not (rel == "." and d in ("jobs", "profiles"))]
        # Generated campaign records and profiles cite nothing.
        if os.path.basename(dirpath) in ("jobs", "profiles") and "results" in rel.split(os.sep):
            continue
        for f in filenames:
            if f.endswith(SOURCE_EXT) or f in SOURCE_NAMES:
                yield os.path.join(dirpath, f)


def theory_sections(root):
    path = os.path.join(root, "docs", "theory.md")
    if not os.path.exists(path):
        return None
    sections = set()
    for line in open(path, encoding="utf-8"):
        m = re.match(r"#{2,4}\s+([0-9]+(?:\.[0-9]+)?)[.\s]", line)
        if m:
            sections.add(m.group(1))
    return sections


def check(root):
    errors = []
    sections = theory_sections(root)
    for path in sorted(source_files(root)):
        rel = os.path.relpath(path, root)
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        for lineno, line in enumerate(text.split("\n"), 1):
            where = f"{rel}:{lineno}"
            if IGNORE_MARK in line:
                continue
            for m in PATH_RE.finditer(line):
                cited = m.group(1).rstrip(".,:;)")
                cited = cited.split("<")[0]
                if cited in NOT_CITATIONS or cited.rstrip("/") in NOT_CITATIONS:
                    continue
                if any(c in cited for c in "*?["):
                    if not glob.glob(os.path.join(root, cited)):
                        errors.append(f"{where}: '{cited}' matches no file")
                elif not os.path.exists(os.path.join(root, cited)):
                    errors.append(f"{where}: '{cited}' does not exist")
            if rel == os.path.join("tests", "check_citations.py"):
                continue  # this file's own examples
            for m in THEORY_RE.finditer(line):
                name, number = m.group(1), m.group(2)
                if name != "docs/theory.md":
                    errors.append(f"{where}: '{m.group(0)}': cite docs/theory.md (theory.md "
                                  "alone is not a file of the repository)")
                elif sections is None:
                    errors.append(f"{where}: cites docs/theory.md, which does not exist")
                elif number and number not in sections:
                    errors.append(f"{where}: '{m.group(0)}': docs/theory.md has no section {number}")
    return errors


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    errors = check(sys.argv[1])
    for e in errors:
        print(e)
    print(f"{len(errors)} unresolved citation(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
