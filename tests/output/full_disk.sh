#!/usr/bin/env bash
# A run whose disk fills up stops with the first failure named in gsdem's one line (none of VTK's
# error blocks), exit 2, and leaves every file it had finished whole: run.json "failed" with the
# error, history.csv ending in a whole row, each .pvd listing only whole snapshots and every
# snapshot on disk listed, no temporary files. Three disks: 600 KB (full at a checkpoint), 450 KB
# (full at a .pvd's rewrite, after its snapshot was written) and 200 KB (less than the run's
# reserve for its last run.json). Needs a small tmpfs (root); skipped (77) without.
set -u
gsdem=$1 scene=$2
disk=$(mktemp -d)
trap 'umount "$disk" 2>/dev/null; rm -rf "$disk" "$disk.err"' EXIT
fail() { echo "FAIL ($size): $*"; exit 1; }
for size in 600k 450k 200k; do
  mount -t tmpfs -o size=$size tmpfs "$disk" 2>/dev/null || { echo "no tmpfs to fill (not root?): skipped"; exit 77; }
  "$gsdem" run "$scene" -o "$disk/run" --quiet 2> "$disk.err"; rc=$?
  [ $rc -eq 2 ] || fail "exit $rc, expected 2"
  [ "$(wc -l < "$disk.err")" -eq 1 ] || fail "more than gsdem's line: $(head -c 600 "$disk.err")"
  grep -q "gsdem: error: cannot \(write\|start a run in\) $disk/run" "$disk.err" || fail "message: $(tail -1 "$disk.err")"
  python3 - "$disk/run" "$size" <<'PY' || exit 1
import json, os, sys, xml.etree.ElementTree as ET
d, size = sys.argv[1], sys.argv[2]
info = json.load(open(os.path.join(d, "run.json")))
assert info["status"] == "failed", info["status"]
assert "cannot" in info["error"] and ".tmp" not in info["error"], info["error"]
rows = open(os.path.join(d, "history.csv")).read().split("\n")
assert rows[-1] == "", "history.csv does not end in a newline"
width = rows[0].count(",")
assert all(r.count(",") == width for r in rows[1:-1]), "history.csv has a partial row"
for pvd in ("particles.pvd", "walls.pvd"):
    name = pvd[:-4]
    listed = set()
    if os.path.exists(os.path.join(d, pvd)):
        for ds in ET.parse(os.path.join(d, pvd)).getroot().iter("DataSet"):
            f = os.path.join(d, ds.get("file"))
            data = open(f, "rb").read()
            assert data.startswith(b"<VTKFile") and data.rstrip().endswith(b"</VTKFile>"), f
            listed.add(ds.get("file"))
    on_disk = {name + "/" + f for f in os.listdir(os.path.join(d, name))} if os.path.isdir(os.path.join(d, name)) else set()
    assert on_disk <= listed, "snapshots on disk that %s does not list: %s" % (pvd, on_disk - listed)
left = [f for f in os.listdir(d) if f.endswith(".tmp")]
assert not left, left
print("full disk of %s: %s; %d history rows kept" % (size, info["error"], len(rows) - 2))
PY
  umount "$disk"
done
