#!/usr/bin/env python3
"""The repository's docs stand alone: no tracked file cites a file outside the repository,
and every `docs/reference.md §N` / `docs/models_opencv.md §N` cited names a section that
exists there (a heading `## N.` / `### N.M`, or a numbered item `**N.M**`).

Usage: check_citations.py <source dir>. Prints each offence as path:line: text; exit 1 if any.
Run by CTest (docs_citations)."""
import pathlib
import re
import subprocess
import sys

# Spelled in two pieces so that this file does not cite them itself.
FORBIDDEN = ["tango" + "_spec", "models_opencv" + "46", "DESIGN" + ".md", "STYLE" + ".md", "spec" + " §",
             "Spec" + " §", "../" + "shared"]
CITED_DOCS = ["docs/reference.md", "docs/models_opencv.md"]
# "docs/reference.md §11.3", "`docs/reference.md` §4–§6", "docs/reference.md §8-9", "§11.1-11.2".
CITATION = re.compile(r"(docs/(?:reference|models_opencv)\.md)`?\s*§(\d+(?:\.\d+)?)(?:\s*[-–]\s*§?(\d+(?:\.\d+)?))?")


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], capture_output=True, check=True).stdout
        return [root / p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):  # not a git checkout (a tarball)
        return [p for p in root.rglob("*") if p.is_file() and "build" not in p.relative_to(root).parts[:1]]


def sections(doc):
    found = set()
    for line in doc.read_text(encoding="utf-8").splitlines():
        m = re.match(r"#+\s+(\d+(?:\.\d+)?)[.\s]", line) or re.match(r"\s*[-*]\s+\*\*(\d+\.\d+)\*\*", line)
        if m:
            found.add(m.group(1))
    return found


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    known = {name: sections(root / name) for name in CITED_DOCS}
    offences = []
    for path in tracked_files(root):
        if not path.is_file():
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # binary
        rel = path.relative_to(root)
        for number, line in enumerate(text.splitlines(), 1):
            for word in FORBIDDEN:
                if word in line:
                    offences.append(f"{rel}:{number}: cites '{word}' (outside the repository): {line.strip()}")
            for m in CITATION.finditer(line):
                for section in filter(None, (m.group(2), m.group(3))):
                    if section not in known[m.group(1)]:
                        offences.append(f"{rel}:{number}: {m.group(1)} has no §{section}: {line.strip()}")
    for offence in offences:
        print(offence)
    print(f"check_citations: {len(offences)} offence(s)")
    return 1 if offences else 0


if __name__ == "__main__":
    sys.exit(main())
