#include "GreenSandUtilities.h"

#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

namespace greensand
{
namespace
{
template <class Pred>
vtkPolyData* FirstLeaf(vtkDataObject* input, Pred pred)
{
  if (auto* pd = vtkPolyData::SafeDownCast(input))
  {
    return pred(pd) ? pd : nullptr;
  }
  auto* cds = vtkCompositeDataSet::SafeDownCast(input);
  if (!cds)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cds->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (pd && pred(pd))
    {
      return pd;
    }
  }
  return nullptr;
}
}

vtkPolyData* FindParticles(vtkDataObject* input, const char* radiusName)
{
  return FirstLeaf(input, [radiusName](vtkPolyData* pd) {
    return radiusName && pd->GetPointData()->GetArray(radiusName) != nullptr;
  });
}

vtkPolyData* FindWalls(vtkDataObject* input)
{
  return FirstLeaf(input, [](vtkPolyData* pd) {
    return pd->GetFieldData() && pd->GetFieldData()->GetArray("plate_z_m") != nullptr;
  });
}

vtkPolyData* FindWallSurface(vtkDataObject* input)
{
  return FirstLeaf(input, [](vtkPolyData* pd) {
    return pd->GetNumberOfPolys() > 0 && pd->GetCellData()->GetArray("wall") != nullptr;
  });
}

double FieldValue(vtkFieldData* fd, const char* name, double fallback)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a || a->GetNumberOfTuples() < 1)
  {
    return fallback;
  }
  return a->GetComponent(0, 0);
}

void FlattenPoints(vtkPolyData* pd, std::vector<double>& xyz)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  xyz.resize(3 * static_cast<size_t>(n));
  if (n == 0)
  {
    return;
  }
  vtkDataArray* a = pd->GetPoints()->GetData();
  for (vtkIdType i = 0; i < n; ++i)
  {
    a->GetTuple(i, &xyz[3 * i]);
  }
}

vtkSmartPointer<vtkPolyData> PointCloud(const std::vector<double>& xyz)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &xyz[3 * i]);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

bool FlattenRadius(vtkPolyData* pd, const char* radiusName, std::vector<double>& r)
{
  vtkDataArray* a = radiusName ? pd->GetPointData()->GetArray(radiusName) : nullptr;
  if (!a || a->GetNumberOfComponents() != 1)
  {
    return false;
  }
  const vtkIdType n = pd->GetNumberOfPoints();
  r.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    r[i] = a->GetComponent(i, 0);
  }
  return true;
}

std::string Trim(const std::string& s)
{
  const char* ws = " \t\r\n";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos)
  {
    return std::string();
  }
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}
int EmptyStep(vtkDataObject* output)
{
  if (output)
  {
    output->Initialize();
  }
  return 1;
}
}
