# script-version: 2
# bench/catalyst: pipelines/catalyst/extract_vtp.py with VTK's XML writer in place of its
# write_vtp (the same files: appended raw binary, no compression), to measure in the same run what
# the script's own writer saves.
import os

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

_here = os.path.dirname(os.path.abspath(__file__))
exec(open(os.path.join(_here, "..", "..", "pipelines", "catalyst", "extract_vtp.py")).read())

_writer = vtkXMLPolyDataWriter()
_writer.SetDataModeToAppended()
_writer.EncodeAppendedDataOff()
_writer.SetCompressorTypeToNone()


def write_vtp(path, data):  # noqa: F811 (replaces the script's; catalyst_execute calls this one)
    _writer.SetFileName(path)
    _writer.SetInputData(data)
    ok = _writer.Write()
    _writer.SetInputData(None)
    if ok != 1:
        raise OSError("vtkXMLPolyDataWriter failed")
