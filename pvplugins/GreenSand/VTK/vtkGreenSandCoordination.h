/**
 * @class vtkGreenSandCoordination
 * @brief Coordination number of a sphere packing (contacts per particle).
 *
 * Two spheres i, j are in contact when |x_i - x_j| < (r_i + r_j) (1 + Tolerance).
 * Neighbours are found in the buckets of a vtkStaticPointLocator sized to the contact reach
 * 2 r_max (1 + Tolerance), each particle checking its own and the 26 neighbouring buckets (a
 * cell list), so the cost grows as N, not N^2.
 *
 * Output port 0: the input particles with point data `coordination` (int) and field data
 * `mean_coordination`, `contacts` (pairs) and, when the class array (default `class`, then
 * `type` as the LIGGGHTS reader names it) exists, `class_ids`, `class_count` and
 * `class_mean_coordination` (one tuple per class, in increasing class order).
 * Output port 1 (when GenerateContactNetwork is on): the contact network as one line cell per
 * pair with cell data `overlap` (m, r_i + r_j - d) and `distance` (m); `overlap` is what a
 * Hertz/Hooke normal force grows with, so colouring by it shows the force chains.
 */
#ifndef vtkGreenSandCoordination_h
#define vtkGreenSandCoordination_h

#include "GreenSandVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

class GREENSANDVTK_EXPORT vtkGreenSandCoordination : public vtkPolyDataAlgorithm
{
public:
  static vtkGreenSandCoordination* New();
  vtkTypeMacro(vtkGreenSandCoordination, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name of the point-data radius array (m). Default `radius`.
  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);

  /// Name of the integer size-class array. Default `class`; `type` is tried when absent.
  vtkSetStringMacro(ClassArrayName);
  vtkGetStringMacro(ClassArrayName);

  /// Relative contact tolerance: contact if d < (r_i + r_j)(1 + Tolerance). Default 0
  /// (strict overlap, as the solver's own `coordination`).
  vtkSetClampMacro(Tolerance, double, -0.5, 1.0);
  vtkGetMacro(Tolerance, double);

  /// Also produce the contact network (line cells) on output port 1. Default off.
  vtkSetMacro(GenerateContactNetwork, bool);
  vtkGetMacro(GenerateContactNetwork, bool);
  vtkBooleanMacro(GenerateContactNetwork, bool);

protected:
  vtkGreenSandCoordination();
  ~vtkGreenSandCoordination() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* RadiusArrayName = nullptr;
  char* ClassArrayName = nullptr;
  double Tolerance = 0.0;
  bool GenerateContactNetwork = false;

private:
  vtkGreenSandCoordination(const vtkGreenSandCoordination&) = delete;
  void operator=(const vtkGreenSandCoordination&) = delete;
};

#endif
