# script-version: 2
# gsdem Catalyst script: writes the particles (all point arrays of the output contract) and the
# walls as VTP files every N steps, with a .pvd collection of each kept up to date, so a long run
# keeps a sparse record without writing every step.
#
#   gsdem run SCENE --catalyst pipelines/catalyst/extract_vtp.py
#
# Settings (environment, read when the script is loaded):
#   GSDEM_CATALYST_EVERY   steps between extracts (default 100)
#   GSDEM_CATALYST_OUTPUT  folder of the extracts (default RUN_DIR/catalyst; gsdem sets
#                          GSDEM_RUN_DIR to the run directory before loading the script)
# Files: particles_SSSSSS.vtp and walls_SSSSSS.vtp (SSSSSS = solver step), particles.pvd and
# walls.pvd (time = simulated time) that ParaView opens as time series. On R ranks (mpirun) each
# rank writes its elements as particles_SSSSSS_RANK.vtp and the first rank their index
# particles_SSSSSS.pvtp (VTK's parallel format), which particles.pvd lists, and the walls.
#
# The files are VTK XML PolyData, appended raw binary (what vtkXMLPolyDataWriter writes with
# EncodeAppendedDataOff and no compressor; any VTK reader opens them), written by write_vtp below
# with one writev of the channel's own array memory. VTK's XML writer made the same files at 2-2.5x
# the cost in situ: it flushes and seeks back to fill in each array's offset and range, about 600
# system calls per particles file (bench/catalyst, docs/catalyst.md). ParaView's VTP extractor
# (CreateExtractor("VTP", ...)) goes through that writer and the proxy layer, and writes parallel
# .pvtp files.
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst, servermanager

_pm = servermanager.vtkProcessModule.GetProcessModule()
RANK, RANKS = _pm.GetPartitionId(), _pm.GetNumberOfLocalPartitions()
EVERY = int(os.environ.get("GSDEM_CATALYST_EVERY", "100"))
OUT = os.environ.get("GSDEM_CATALYST_OUTPUT",
                     os.path.join(os.environ.get("GSDEM_RUN_DIR", "."), "catalyst"))

particles = TrivialProducer(registrationName="particles")
walls = TrivialProducer(registrationName="walls")

options = catalyst.Options()
# Steps between extracts cost a trigger check in C++ only: no Python call, no VTK data built.
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY

# VTK XML type names of the buffer formats VTK's arrays expose (memoryview(array).format).
_XML_TYPE = {"d": "Float64", "f": "Float32", "q": "Int64", "l": "Int64", "i": "Int32",
             "h": "Int16", "b": "Int8", "Q": "UInt64", "L": "UInt64", "I": "UInt32",
             "H": "UInt16", "B": "UInt8"}
_CELLS = ("Verts", "Lines", "Strips", "Polys")


def write_vtp(path, data):
    """Writes vtkPolyData DATA (points, cells, point, cell and field data) to PATH as VTK XML
    PolyData with raw appended data: the XML first, then each array as a UInt64 byte count and its
    bytes, taken from VTK's memory without a copy. String arrays (field data) are written inline."""
    xml, blocks = [], []
    offset = 0  # of the next array in the appended data

    def appended(m, attributes):  # m: memoryview of a VTK array
        nonlocal offset
        xml.append('<DataArray type="%s"%s format="appended" offset="%d"/>\n'
                   % (_XML_TYPE[m.format], attributes, offset))
        blocks.append(m.nbytes.to_bytes(8, "little"))
        blocks.append(m.cast("B") if m.nbytes else b"")
        offset += 8 + m.nbytes

    def arrays(tag, attributes):
        xml.append("<%s>\n" % tag)
        for i in range(attributes.GetNumberOfArrays()):
            a = attributes.GetAbstractArray(i)
            name = a.GetName()
            try:
                m = memoryview(a)
                if m.format == "B" and a.IsA("vtkBitArray"):  # (its buffer holds 8 values a byte)
                    raise ValueError
            except ValueError:  # no buffer: a string array (VTK's ASCII form: the bytes, then 0)
                if not a.IsA("vtkStringArray"):
                    raise TypeError("write_vtp: cannot write %s %s" % (a.GetClassName(), name))
                values = " ".join(" ".join(map(str, a.GetValue(k).encode())) + " 0"
                                  for k in range(a.GetNumberOfValues()))
                xml.append('<Array type="String" Name="%s" NumberOfTuples="%d" format="ascii">%s'
                           "</Array>\n" % (name, a.GetNumberOfTuples(), values))
                continue
            appended(m, ' Name="%s" NumberOfComponents="%d" NumberOfTuples="%d"'
                     % (name, m.shape[1] if m.ndim == 2 else 1, m.shape[0]))
        xml.append("</%s>\n" % tag)

    cells = [(tag, getattr(data, "Get" + tag)()) for tag in _CELLS]
    xml.append('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
               'byte_order="LittleEndian" header_type="UInt64">\n<PolyData>\n')
    arrays("FieldData", data.GetFieldData())
    xml.append('<Piece NumberOfPoints="%d" %s>\n' % (data.GetNumberOfPoints(), " ".join(
        'NumberOf%s="%d"' % (tag, c.GetNumberOfCells()) for tag, c in cells)))
    arrays("PointData", data.GetPointData())
    arrays("CellData", data.GetCellData())
    if data.GetPoints():
        xml.append("<Points>\n")
        appended(memoryview(data.GetPoints().GetData()), ' NumberOfComponents="3"')
        xml.append("</Points>\n")
    for tag, c in cells:
        if c.GetNumberOfCells():
            xml.append("<%s>\n" % tag)
            appended(memoryview(c.GetConnectivityArray()), ' Name="connectivity"')
            # VTK keeps n + 1 offsets from 0; the file lists each cell's end.
            appended(memoryview(c.GetOffsetsArray())[1:], ' Name="offsets"')
            xml.append("</%s>\n" % tag)
    xml.append('</Piece>\n</PolyData>\n<AppendedData encoding="raw">\n_')
    blocks.insert(0, "".join(xml).encode())
    blocks.append(b"\n</AppendedData>\n</VTKFile>\n")
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        if os.writev(fd, blocks) != sum(len(b) for b in blocks):
            raise OSError("short write (disk full?)")
    except OSError:
        if os.path.isfile(path):
            os.unlink(path)  # no half-written extract is left behind
        raise
    finally:
        os.close(fd)


class _Collection:
    """A .pvd collection that grows by one entry per extract, in place: the new entry and the
    closing tags overwrite the old closing tags (a rewrite-and-rename costs ~1 ms per file on
    ext4, more than writing the walls; bench/catalyst). After each extract the file is whole."""

    TAIL = b"  </Collection>\n</VTKFile>\n"

    def __init__(self, path):
        head = (b'<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                b"  <Collection>\n")
        self.fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.write(self.fd, head + self.TAIL)
        self.end = len(head)  # where the next entry goes

    def add(self, time, file):
        entry = ('    <DataSet timestep="%r" part="0" file="%s"/>\n' % (time, file)).encode()
        os.pwrite(self.fd, entry + self.TAIL, self.end)  # one system call
        self.end += len(entry)

    def close(self):
        os.close(self.fd)


def write_pvtp(path, data, pieces):
    """Writes the index of a snapshot in pieces (VTK's parallel PolyData format): the arrays of
    DATA (one piece, all pieces hold the same arrays) and the PIECES' file names."""
    def arrays(tag, attributes):
        out = ["<P%s>\n" % tag]
        for i in range(attributes.GetNumberOfArrays()):
            a = attributes.GetArray(i)
            if a is not None:  # (no string arrays in the point data)
                m = memoryview(a)
                out.append('<PDataArray type="%s" Name="%s" NumberOfComponents="%d"/>\n'
                           % (_XML_TYPE[m.format], a.GetName(), m.shape[1] if m.ndim == 2 else 1))
        return out + ["</P%s>\n" % tag]

    xml = ['<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="1.0" byte_order="LittleEndian" '
           'header_type="UInt64">\n<PPolyData GhostLevel="0">\n']
    xml += arrays("PointData", data.GetPointData())
    if data.GetPoints():
        xml.append('<PPoints>\n<PDataArray type="%s" NumberOfComponents="3"/>\n</PPoints>\n'
                   % _XML_TYPE[memoryview(data.GetPoints().GetData()).format])
    xml += ['<Piece Source="%s"/>\n' % p for p in pieces]
    xml.append("</PPolyData>\n</VTKFile>\n")
    with open(path, "w") as f:
        f.write("".join(xml))


_channels = []  # (name, the producer's VTK object, its collection), set up in catalyst_initialize


def catalyst_initialize():
    os.makedirs(OUT, exist_ok=True)
    for producer, name in ((particles, "particles"), (walls, "walls")):
        if RANK != 0 and name == "walls":
            continue  # the first rank's: the walls' surfaces are its partition
        # The producer's VTK object is looked up once: the look-up costs as much as a CSV row.
        _channels.append((name, producer.GetClientSideObject(),
                          _Collection(os.path.join(OUT, name + ".pvd")) if RANK == 0 else None))


def catalyst_execute(info):
    for name, source, collection in _channels:
        data = source.GetOutputDataObject(0)
        file = "%s_%06d.vtp" % (name, info.timestep)
        pieces = RANKS > 1 and name == "particles"
        try:
            if pieces:
                listed = ["%s_%06d_%d.vtp" % (name, info.timestep, r) for r in range(RANKS)]
                write_vtp(os.path.join(OUT, listed[RANK]), data)
                if RANK == 0:
                    file = "%s_%06d.pvtp" % (name, info.timestep)
                    write_pvtp(os.path.join(OUT, file), data, listed)
            else:
                write_vtp(os.path.join(OUT, file), data)
        except OSError as e:
            raise RuntimeError("extract_vtp: cannot write %s: %s" % (os.path.join(OUT, file), e))
        if collection:
            collection.add(info.time, file)


def catalyst_finalize():
    for _, _, collection in _channels:
        if collection:
            collection.close()
