/**
 * @class vtkGreenSandVoidFraction
 * @brief Void fraction of a sphere packing: global in a region, on voxels, and by height.
 *
 * Input port 0: the particles (vtkPolyData with a radius array, or a composite data set such as
 * the gsdem run reader's multiblock, whose particles and walls blocks are found by their
 * arrays). Input port 1 (optional): the walls, whose field data `plate_z_m` gives the plate.
 *
 * Region (RegionMode):
 * - Auto (0): the flask below the plate when the data say where they are: a cylinder of radius
 *   `flask_radius_m` (field data, else the radial extent of the walls' points) from z = 0 up to
 *   the lower of the plate (`plate_z_m`) and the top of the bed (max z + r). Without any of
 *   that, the box bounding the spheres.
 * - Cylinder (1): CylinderRadius, CylinderBottom and CylinderHeight (height <= 0: up to the
 *   plate or the bed top, as in Auto).
 * - Box (2): Bounds (when empty, the box bounding the spheres).
 *
 * Output port 0: one-row table (and the same values as field data on every output):
 * time_s, void_fraction = 1 - V_solid / V_region, solid_volume_m3 (volumes of the spheres whose
 * centre is in the region, the solver's definition), region_volume_m3, region_height_m,
 * region_radius_m (0 for a box), particles_in_region.
 * Output port 1: vtkImageData over the region's bounding box, cell data `solid_fraction` and
 * `void_fraction` from the sphere volume inside each voxel (see GreenSandSphereVoxels.h for the
 * method and its error). The pipeline needs the voxel counts before the data exist
 * (RequestInformation), so they come from the properties: cubic voxels of edge VoxelSize when
 * the region is given by the properties too (Cylinder with a height, or Box with bounds);
 * otherwise Divisions (nx, ny, nz) voxels over the region found in the data.
 * Output port 2: height profile, NumberOfSlices horizontal slices of the region, with exact
 * (spherical-cap) solid volume of the spheres whose centre is inside the region's cross-section.
 */
#ifndef vtkGreenSandVoidFraction_h
#define vtkGreenSandVoidFraction_h

#include "GreenSandVTKModule.h"
#include "vtkTableAlgorithm.h"

class vtkDataObject;

class GREENSANDVTK_EXPORT vtkGreenSandVoidFraction : public vtkTableAlgorithm
{
public:
  static vtkGreenSandVoidFraction* New();
  vtkTypeMacro(vtkGreenSandVoidFraction, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum RegionModes
  {
    AUTO = 0,
    CYLINDER = 1,
    BOX = 2
  };

  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);

  vtkSetClampMacro(RegionMode, int, AUTO, BOX);
  vtkGetMacro(RegionMode, int);

  vtkSetMacro(CylinderRadius, double);
  vtkGetMacro(CylinderRadius, double);
  vtkSetMacro(CylinderBottom, double);
  vtkGetMacro(CylinderBottom, double);
  vtkSetMacro(CylinderHeight, double);
  vtkGetMacro(CylinderHeight, double);

  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);

  vtkSetMacro(ComputeVoxels, bool);
  vtkGetMacro(ComputeVoxels, bool);
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  vtkSetVector3Macro(Divisions, int);
  vtkGetVector3Macro(Divisions, int);
  vtkSetClampMacro(SamplesPerDiameter, int, 2, 256);
  vtkGetMacro(SamplesPerDiameter, int);

  vtkSetMacro(ComputeProfile, bool);
  vtkGetMacro(ComputeProfile, bool);
  vtkSetClampMacro(NumberOfSlices, int, 1, 100000);
  vtkGetMacro(NumberOfSlices, int);

  /// Convenience for C++ users: connect the walls (optional port 1).
  void SetWallsConnection(vtkAlgorithmOutput* walls) { this->SetInputConnection(1, walls); }

protected:
  vtkGreenSandVoidFraction();
  ~vtkGreenSandVoidFraction() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Voxel counts (x, y, z) known from the properties alone, and whether VoxelSize sets them.
  void VoxelCounts(int dims[3], bool& fromSize) const;

  char* RadiusArrayName = nullptr;
  int RegionMode = AUTO;
  double CylinderRadius = 0.025;
  double CylinderBottom = 0.0;
  double CylinderHeight = 0.0;
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  bool ComputeVoxels = true;
  double VoxelSize = 0.0;
  int Divisions[3] = { 32, 32, 32 };
  int SamplesPerDiameter = 16;
  bool ComputeProfile = true;
  int NumberOfSlices = 20;

private:
  vtkGreenSandVoidFraction(const vtkGreenSandVoidFraction&) = delete;
  void operator=(const vtkGreenSandVoidFraction&) = delete;
};

#endif
