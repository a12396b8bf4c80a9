#!/usr/bin/env python3
"""The output contract in one place: docs/output.md's table "The contract, field by field" against
what a run writes and what the plugin, the Catalyst adaptor and the pipelines read and make.

Fails when a run's files hold a name the table does not list for that place, when a name the table
lists (not marked `run?`) is missing from the files, or when a consumer's source reads or makes an
array by a name the table does not have. A run of examples/pattern-step.yaml, cut short, gives every
place (its walls carry the pattern's cells).

    test_output_contract.py SOURCE_DIR GSDEM WORK_DIR"""
import json
import pathlib
import re
import subprocess
import sys

PLACES = {"points", "walls", "fields", "history", "run", "run?", "final", "plugin"}

# How the consumers name an array: VTK's accessors in C++, paraview.simple's in Python, and the
# plugin's helpers (GreenSandUtilities.h).
CPP_USES = re.compile(r'\b(?:GetArray|GetAbstractArray|HasArray|RemoveArray|SetName|SetActiveScalars|Scalar|'
                      r'SetScalar\s*\([^,()]+,|FieldValue\s*\([^,()]+,)\s*\(?\s*"([A-Za-z_][A-Za-z0-9_]*)"')
PY_USES = re.compile(r'(?:(?:PointData|CellData|FieldData|RowData)\[|GetArray\(|'
                     r'\(\s*["\'](?:POINTS|CELLS|FIELD|ROWS)["\']\s*,)\s*["\']([A-Za-z_][A-Za-z0-9_]*)["\']')


def contract(src):
    text = (src / "docs" / "output.md").read_text()
    section = text.split("## The contract, field by field", 1)[1].split("\n## ", 1)[0]
    table = {}
    for line in section.splitlines():
        m = re.match(r"\|([^|]*`[^|]*)\|([^|]+)\|", line)  # a row: `name`[, `name` ...] | places | ...
        if not m:
            continue
        places = {p.strip() for p in m.group(2).split(",")}
        unknown = places - PLACES
        if unknown:
            raise SystemExit("docs/output.md: %s: unknown place %s" % (m.group(1).strip(), sorted(unknown)))
        for name in re.findall(r"`([^`]+)`", m.group(1)):
            table.setdefault(name, set()).update(places)
    if len(table) < 50:
        raise SystemExit("docs/output.md: found only %d names in the contract's table" % len(table))
    return table


def vtp_names(path):
    """The array names of a .vtp's sections, from its XML head (the data is appended after it)."""
    head = path.read_bytes().split(b"<AppendedData", 1)[0].decode()
    out = {}
    for section in ("PointData", "CellData", "FieldData"):
        m = re.search(r"<%s[^>]*>(.*?)</%s>" % (section, section), head, re.S)
        out[section] = set(re.findall(r'Name="([^"]+)"', m.group(1))) if m else set()
    m = re.search(r"<Points>(.*?)</Points>", head, re.S)
    out["Points"] = set(re.findall(r'Name="([^"]+)"', m.group(1))) if m else set()
    return out


def written(gsdem, src, work):
    run = work / "contract_run"
    short = ["--set", "phases.0.max_time_s=0.05", "--set", "phases.1.max_time_s=0.01", "--set",
             "phases.2.max_time_s=0.002", "--threads", "1", "--quiet", "--overwrite"]
    subprocess.run([gsdem, "run", str(src / "examples" / "pattern-step.yaml"), "-o", str(run)] + short, check=True,
                   stdout=subprocess.DEVNULL)
    particles = vtp_names(sorted((run / "particles").glob("*.vtp"))[-1])
    walls = vtp_names(sorted((run / "walls").glob("*.vtp"))[-1])
    history = set((run / "history.csv").read_text().splitlines()[0].split(","))
    j = json.loads((run / "run.json").read_text())
    return {
        "points": particles["PointData"] | particles["Points"],
        "walls": walls["CellData"],
        "fields": particles["FieldData"] | walls["FieldData"],
        "fields of the walls": walls["FieldData"],
        "fields of the particles": particles["FieldData"],
        "history": history,
        "run": set(j),
        "final": set(j["final"]),
    }


def consumers(src):
    """(file, name) of each array a consumer's source reads or makes by name."""
    uses = []
    files = sorted((src / "pvplugins").rglob("*.cxx")) + sorted((src / "catalyst").glob("*.cpp"))
    for f in files:
        uses += [(f, n) for n in CPP_USES.findall(f.read_text())]
    for f in sorted((src / "pipelines").rglob("*.py")) + sorted((src / "catalyst").rglob("*.py")):
        uses += [(f, n) for n in PY_USES.findall(f.read_text())]
    return uses


def main(src, gsdem, work):
    src, work = pathlib.Path(src), pathlib.Path(work)
    table = contract(src)
    files = written(gsdem, src, work)
    broken = []
    listed = lambda place: {n for n, p in table.items() if place in p}
    for place in ("points", "walls", "history", "final"):
        for n in sorted(files[place] - listed(place)):
            broken.append("%s: the run writes '%s', which the contract's table does not list there" % (place, n))
        for n in sorted(listed(place) - files[place]):
            broken.append("%s: the contract lists '%s', which the run does not write" % (place, n))
    for series in ("fields of the particles", "fields of the walls"):
        for n in sorted(files[series] ^ listed("fields")):
            broken.append("%s: '%s' is %s" % (series, n, "not in the table" if n in files[series] else "missing"))
    always, sometimes = listed("run"), listed("run?")
    for n in sorted(files["run"] - always - sometimes):
        broken.append("run.json: the run writes '%s', which the contract's table does not list" % n)
    for n in sorted(always - files["run"]):
        broken.append("run.json: the contract lists '%s', which the run does not write" % n)
    uses = consumers(src)
    for f, n in uses:
        if n not in table:
            broken.append("%s: names the array '%s', which the contract's table does not list"
                          % (f.relative_to(src), n))
    for b in broken:
        print(b)
    if broken:
        return 1
    print("test_output_contract: %d names, the run's files and %d uses in the plugin, the adaptor and the "
          "pipelines agree with docs/output.md" % (len(table), len(uses)))
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
