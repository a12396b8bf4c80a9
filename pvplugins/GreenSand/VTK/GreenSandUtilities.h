// Small helpers shared by the GreenSand filters (not part of the public API).
#ifndef GreenSandUtilities_h
#define GreenSandUtilities_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
class vtkFieldData;
class vtkPolyData;

namespace greensand
{
// The particle set inside a data object: the polydata itself, or the first leaf of a
// composite data set (the run reader's multiblock) that carries the radius array.
vtkPolyData* FindParticles(vtkDataObject* input, const char* radiusName);

// The first leaf with field data `plate_z_m` (the walls block; the run reader's particles carry it
// too), or nullptr.
vtkPolyData* FindWalls(vtkDataObject* input);
// The first leaf with polygons and cell data `wall` (the walls' surface), or nullptr.
vtkPolyData* FindWallSurface(vtkDataObject* input);

// A scalar read from field data, or `fallback` if the array is absent or empty.
double FieldValue(vtkFieldData* fd, const char* name, double fallback);

// Points and radii copied to flat double arrays, so the hot loops never go through
// vtkDataArray's virtual accessors (points may be float or double in the input files).
void FlattenPoints(vtkPolyData* pd, std::vector<double>& xyz);
bool FlattenRadius(vtkPolyData* pd, const char* radiusName, std::vector<double>& r);
// The other way: points (double) at the flat xyz, a polydata of points only (for a locator over
// particles gathered from other ranks).
vtkSmartPointer<vtkPolyData> PointCloud(const std::vector<double>& xyz);

// The text without leading and trailing white space (CSV cells, dump lines).
std::string Trim(const std::string& s);

// What a reader's RequestData returns for a time step it cannot read, after its error: 1, with
// `output` emptied. A failed step would hang a filter that asks for two steps in one update (Layer
// Colouring's reference step, then the one shown): VTK's executive asks again for as long as the
// filter's last pass said to continue, and a failed upstream never lets the filter say otherwise.
int EmptyStep(vtkDataObject* output);
}

#endif
