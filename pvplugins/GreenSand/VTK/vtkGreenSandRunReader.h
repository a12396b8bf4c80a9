/**
 * @class vtkGreenSandRunReader
 * @brief Opens a gsdem run directory through its run.json: particles, walls and history.
 *
 * Output port 0: the particles (vtkPolyData) of particles.pvd for the requested time (the last
 * output at or before it), with field data `time_s`, `flask_radius_m`, `flask_height_m` (from
 * run.json) and `plate_z_m` (from the walls' field data, else history.csv at that time), which
 * the Void Fraction filter uses to find the flask below the plate, and `walls_file` (the walls'
 * snapshot of that time, which Mold Hardness reads when it is given the particles alone). `layer` is the active
 * scalars; with LayersDuringFill (default on) the outputs written during the fill, whose files
 * say -1, get each element's layer of the end of the fill (by id).
 * Output port 1: the walls (vtkPolyData) of walls.pvd at that time.
 * Output port 2: vtkTable, the whole history.csv (one column per header name, `phase` as text).
 * Output port 3: vtkTable, the compaction curve: the squeeze and hold rows of history.csv with
 * plate_pressure_MPa first, then void_fraction, bottom/side_pressure_MPa, plate_z_mm, time_s, phase.
 * Time steps are the physical times (s) of particles.pvd.
 * In parallel (ParaView on ranks, asking each for its piece) each piece reads its share of a
 * snapshot's files (a run on ranks wrote one per rank); the walls' surfaces and the tables are
 * piece 0's, the other pieces' walls carry the field data alone.
 * File names come from run.json's "outputs" object; the contract's names are the fallback.
 */
#ifndef vtkGreenSandRunReader_h
#define vtkGreenSandRunReader_h

#include "GreenSandVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

class vtkInformationDoubleKey;

class GREENSANDVTK_EXPORT vtkGreenSandRunReader : public vtkPolyDataAlgorithm
{
public:
  static vtkGreenSandRunReader* New();
  vtkTypeMacro(vtkGreenSandRunReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Path of the run's run.json.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// The fill's outputs coloured by the layers of the end of the fill (default on).
  vtkSetMacro(LayersDuringFill, bool);
  vtkGetMacro(LayersDuringFill, bool);
  vtkBooleanMacro(LayersDuringFill, bool);

  /// 1 if the file is a JSON object naming gsdem outputs (or sits beside particles.pvd).
  int CanReadFile(const char* fname);

  /// In the outputs' information, when the run has filled: the time (s) the fill ended (run.json's
  /// fill phase, else the last fill row of history.csv). Layer Colouring takes its reference there.
  static vtkInformationDoubleKey* FILL_END_TIME();

protected:
  vtkGreenSandRunReader();
  ~vtkGreenSandRunReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool LayersDuringFill = true;

private:
  vtkGreenSandRunReader(const vtkGreenSandRunReader&) = delete;
  void operator=(const vtkGreenSandRunReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
