#!/usr/bin/env bash
# A run whose disk fills up stops with the first failure named, exit 2, and leaves every file it had
# finished whole: run.json "failed" with the error, history.csv ending in a whole row, each .pvd
# listing only whole snapshots, no temporary files. Needs a small tmpfs (root); skipped (77) without.
set -u
gsdem=$1 scene=$2
disk=$(mktemp -d)
trap 'umount "$disk" 2>/dev/null; rm -rf "$disk"' EXIT
mount -t tmpfs -o size=600k tmpfs "$disk" 2>/dev/null || { echo "no tmpfs to fill (not root?): skipped"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
"$gsdem" run "$scene" -o "$disk/run" --quiet 2> "$disk.err"; rc=$?
[ $rc -eq 2 ] || fail "exit $rc, expected 2"
grep -q "gsdem: error: cannot write $disk/run/" "$disk.err" || fail "message: $(cat "$disk.err" | tail -1)"
python3 - "$disk/run" <<'PY' || exit 1
import json, os, sys, xml.etree.ElementTree as ET
d = sys.argv[1]
info = json.load(open(os.path.join(d, "run.json")))
assert info["status"] == "failed", info["status"]
assert "cannot write" in info["error"] and ".tmp" not in info["error"], info["error"]
rows = open(os.path.join(d, "history.csv")).read().split("\n")
assert rows[-1] == "", "history.csv does not end in a newline"
width = rows[0].count(",")
assert all(r.count(",") == width for r in rows[1:-1]), "history.csv has a partial row"
for pvd in ("particles.pvd", "walls.pvd"):
    for ds in ET.parse(os.path.join(d, pvd)).getroot().iter("DataSet"):
        f = os.path.join(d, ds.get("file"))
        data = open(f, "rb").read()
        assert data.startswith(b"<VTKFile") and data.rstrip().endswith(b"</VTKFile>"), f
    listed = {ds.get("file") for ds in ET.parse(os.path.join(d, pvd)).getroot().iter("DataSet")}
    name = pvd[:-4]
    on_disk = {name + "/" + f for f in os.listdir(os.path.join(d, name))}
    assert on_disk <= listed, "snapshots on disk that the .pvd does not list: %s" % (on_disk - listed)
left = [f for f in os.listdir(d) if f.endswith(".tmp")]
assert not left, left
print("full disk: %s; %d history rows kept" % (info["error"], len(rows) - 2))
PY
