/**
 * @class vtkGreenSandMoldHardness
 * @brief The mold's hardness against a surface: the solid fraction of the sand in a layer of
 * given thickness next to each of the surface's cells.
 *
 * A foundry judges a mold by how dense (hard) its sand is against the pattern: a soft spot
 * there is where the casting's surface comes out rough or swollen. For each cell of the surface
 * (a gsdem run's walls: the flask, the plate and the patterns' triangles), the layer is the
 * prism from the cell out to LayerThickness along its normal, on the side where the sand is
 * (of the two sides the one with more solid: the other is inside the pattern or behind the
 * wall). Its solid fraction is the share of sample points, on a lattice SampleSpacing apart
 * through the prism, that fall inside a sphere. Spheres are found through a static point
 * locator, so the cost grows with the sample points and the spheres near each.
 *
 * Output: the surface with cell data `solid_fraction`, `void_fraction` (1 - solid) and, when
 * GrainDensity > 0, `bulk_density_kg_per_m3` (the sand's density in the layer, what a mold
 * hardness tester reads as hardness); NaN on cells not measured (Wall selects one kind of wall
 * by the cell data `wall`: 3 for the patterns). Field data `layer_thickness_m`. With an
 * AveragingRadius, each value is the area-weighted mean over the cells near it that face the
 * same way.
 */
#ifndef vtkGreenSandMoldHardness_h
#define vtkGreenSandMoldHardness_h

#include "GreenSandVTKModule.h"
#include "vtkPolyDataAlgorithm.h"

class GREENSANDVTK_EXPORT vtkGreenSandMoldHardness : public vtkPolyDataAlgorithm
{
public:
  static vtkGreenSandMoldHardness* New();
  vtkTypeMacro(vtkGreenSandMoldHardness, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name of the point-data radius array (m). Default `radius`.
  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);

  /// Thickness of the layer next to the surface (m). Default 0.005 (about one element).
  vtkSetClampMacro(LayerThickness, double, 1e-9, 1e9);
  vtkGetMacro(LayerThickness, double);

  /// Distance between the sample points (m); 0: a twelfth of the layer thickness.
  vtkSetClampMacro(SampleSpacing, double, 0.0, 1e9);
  vtkGetMacro(SampleSpacing, double);

  /// Only the cells whose cell data `wall` is this (3: the patterns); -1: every cell.
  vtkSetMacro(Wall, int);
  vtkGetMacro(Wall, int);

  /// Each cell's value averaged, by area, over the cells whose centres are within this (m) and
  /// that face the same way (normals within 45 degrees): what a hardness tester's footprint
  /// reads, rather than one grain more or less in a small cell. 0: each cell alone. Default 0.
  vtkSetClampMacro(AveragingRadius, double, 0.0, 1e9);
  vtkGetMacro(AveragingRadius, double);

  /// The grains' density (kg/m^3) for `bulk_density_kg_per_m3`; 0: not computed.
  vtkSetClampMacro(GrainDensity, double, 0.0, 1e9);
  vtkGetMacro(GrainDensity, double);

protected:
  vtkGreenSandMoldHardness();
  ~vtkGreenSandMoldHardness() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* RadiusArrayName = nullptr;
  double LayerThickness = 0.005;
  double SampleSpacing = 0.0;
  int Wall = -1;
  double AveragingRadius = 0.0;
  double GrainDensity = 0.0;

private:
  vtkGreenSandMoldHardness(const vtkGreenSandMoldHardness&) = delete;
  void operator=(const vtkGreenSandMoldHardness&) = delete;
};

#endif
