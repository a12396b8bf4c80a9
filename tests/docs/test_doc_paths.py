#!/usr/bin/env python3
"""Every repository path the README and docs/ name exists: links [text](path) (relative to the
page) and paths written in the text that start with one of the repository's folders (relative to
the root). Placeholders (NAME, *, ...) and what a run writes (out/, build/) are not paths of the
repository. Usage: test_doc_paths.py [repository root]"""
import os
import re
import sys

root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
folders = sorted(d for d in os.listdir(root) if os.path.isdir(os.path.join(root, d)) and not d.startswith(".")
                 and d not in ("build", "out"))
pages = [os.path.join(root, "README.md")] + sorted(
    os.path.join(dp, f) for dp, _, fs in os.walk(os.path.join(root, "docs")) for f in fs if f.endswith(".md"))
text_path = re.compile(r"(?<![\w./~-])((?:%s)/[\w./+-]*[\w/])" % "|".join(map(re.escape, folders)))
link = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")
placeholder = re.compile(r"[A-Z]{2,}|\*|\.\.\.|<|>")
missing = []
for page in pages:
    with open(page) as f:
        for n, line in enumerate(f, 1):
            for target in link.findall(line):
                if "://" in target or placeholder.search(target):
                    continue
                path = os.path.normpath(os.path.join(os.path.dirname(page), target))
                if not os.path.exists(path):
                    missing.append("%s:%d: link %s" % (os.path.relpath(page, root), n, target))
            for m in text_path.finditer(line):
                target = m.group(1)
                # A pattern (catalyst_adaptor.{hpp,cpp}, test_*.cpp) or a placeholder is no one path.
                if placeholder.search(target) or re.match(r"\.?[{*]", line[m.end():]):
                    continue
                if not os.path.exists(os.path.join(root, target.rstrip("."))):
                    missing.append("%s:%d: %s" % (os.path.relpath(page, root), n, target))
if missing:
    print("paths the docs name that the repository does not have:")
    print("\n".join(missing))
    sys.exit(1)
print("%d pages, every path they name exists" % len(pages))
