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
 * wall). Its solid fraction is the share of sample points inside a sphere: over each triangle
 * four points per SampleSpacing squared of its area, spread evenly (a low-discrepancy sequence),
 * each at heights SampleSpacing apart through the layer. The cost is the surface's area over
 * the spacing squared, whatever its triangles' shapes; the spheres by each point are found once
 * through a static point locator.
 *
 * The surface: the Surface input, else the walls in the input, else the walls' file that the
 * run reader names in its particles' field data (`walls_file`): a run's particles alone suffice.
 *
 * Output: the surface (its cells cut into triangles no longer than CellSize) with cell data `solid_fraction`, `void_fraction` (1 - solid) and, when
 * GrainDensity > 0, `bulk_density_kg_per_m3` (the sand's density in the layer, what a mold
 * hardness tester reads as hardness); NaN and hidden (vtkGhostType) on cells not measured (Wall
 * selects one kind of wall by the cell data `wall`: 3 for the patterns) or with no sand by
 * them. Field data `layer_thickness_m`, `mean_solid_fraction` (over the measured cells, by
 * area) and `surface_sample_points`. With an AveragingRadius, each value is the area-weighted
 * mean over the cells near it that face the same way.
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

  /// Only the cells whose cell data `wall` is this (3: the patterns); ALL (-1): every cell; AUTO
  /// (-2, the default): the patterns' cells when there are any, else every cell.
  enum
  {
    AUTO = -2,
    ALL = -1
  };
  vtkSetMacro(Wall, int);
  vtkGetMacro(Wall, int);

  /// The surface's cells cut into triangles no longer than this (m) along any edge, each painted
  /// on its own: a flask's side, a few strips as tall as the flask, shows the hardness by height.
  /// 0: the surface's own cells. Default 0.01 (about one of the paper's elements).
  vtkSetClampMacro(CellSize, double, 0.0, 1e9);
  vtkGetMacro(CellSize, double);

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
  int Wall = AUTO;
  double CellSize = 0.01;
  double AveragingRadius = 0.0;
  double GrainDensity = 0.0;

private:
  vtkGreenSandMoldHardness(const vtkGreenSandMoldHardness&) = delete;
  void operator=(const vtkGreenSandMoldHardness&) = delete;
};

#endif
