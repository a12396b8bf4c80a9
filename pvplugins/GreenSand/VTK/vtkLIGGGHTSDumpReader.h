/**
 * @class vtkLIGGGHTSDumpReader
 * @brief Reads LIGGGHTS / LAMMPS text `dump custom` files as time-aware particle polydata.
 *
 * A file may hold many snapshots (ITEM: TIMESTEP blocks); with ReadSeries on (default) the
 * numbered siblings of the file (dump.1000.liggghts, dump.2000.liggghts, ...) are read as one
 * series too. Columns are read by their names in the `ITEM: ATOMS` header, in any order:
 * x y z (or xu yu zu, or scaled xs ys zs) give the points; vx vy vz -> `velocity`,
 * fx fy fz -> `force`, omegax omegay omegaz -> `angular_velocity`, tqx tqy tqz -> `torque`,
 * name[1] name[2] name[3] (computes and fixes) -> vector `name`; `id` -> int64 `id`,
 * `type` -> int `type`, `radius` as is, `diameter` also gives `radius`; every other column
 * becomes a double point array of its own name.
 *
 * Time: `ITEM: TIME` when the dump has it (LAMMPS dump_modify time yes, written before
 * ITEM: TIMESTEP; after it is accepted too), else TIMESTEP x
 * TimeStepSize when TimeStepSize > 0, else the TIMESTEP number itself. Field data `timestep`
 * (the step number) and `box_bounds` (xlo xhi ylo yhi zlo zhi) come with each snapshot.
 */
#ifndef vtkLIGGGHTSDumpReader_h
#define vtkLIGGGHTSDumpReader_h

#include "GreenSandVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

class GREENSANDVTK_EXPORT vtkLIGGGHTSDumpReader : public vtkPolyDataAlgorithm
{
public:
  static vtkLIGGGHTSDumpReader* New();
  vtkTypeMacro(vtkLIGGGHTSDumpReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// Also read the numbered siblings of FileName as one time series. Default on.
  vtkSetMacro(ReadSeries, bool);
  vtkGetMacro(ReadSeries, bool);
  vtkBooleanMacro(ReadSeries, bool);

  /// Time-step size (s) to turn TIMESTEP numbers into time; 0 (default) keeps step numbers.
  vtkSetMacro(TimeStepSize, double);
  vtkGetMacro(TimeStepSize, double);

  /// Number of snapshots found (after RequestInformation / UpdateInformation).
  int GetNumberOfSnapshots() const;

  /// 1 if the file starts with `ITEM: TIMESTEP` (or LAMMPS' `ITEM: UNITS` / `ITEM: TIME`).
  int CanReadFile(const char* fname);

protected:
  vtkLIGGGHTSDumpReader();
  ~vtkLIGGGHTSDumpReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  bool ReadSeries = true;
  double TimeStepSize = 0.0;

private:
  vtkLIGGGHTSDumpReader(const vtkLIGGGHTSDumpReader&) = delete;
  void operator=(const vtkLIGGGHTSDumpReader&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
