#include "vtkGreenSandCoordination.h"

#include "GreenSandUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkGreenSandCoordination);

vtkGreenSandCoordination::vtkGreenSandCoordination()
{
  this->SetNumberOfOutputPorts(2);
  this->SetRadiusArrayName("radius");
  this->SetClassArrayName("class");
}

vtkGreenSandCoordination::~vtkGreenSandCoordination()
{
  this->SetRadiusArrayName(nullptr);
  this->SetClassArrayName(nullptr);
}

int vtkGreenSandCoordination::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* network = vtkPolyData::GetData(outputVector, 1);
  output->ShallowCopy(input);

  std::vector<double> r;
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0 || !greensand::FlattenRadius(input, this->RadiusArrayName, r))
  {
    // Not a particle set (e.g. the walls block of a run): pass it through untouched.
    return 1;
  }
  std::vector<double> x;
  greensand::FlattenPoints(input, x);
  const double rmax = *std::max_element(r.begin(), r.end());
  const double f = 1.0 + this->Tolerance;

  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(input);
  // A few points per bucket keeps the bucket walk short for the ~2r search radius.
  locator->SetNumberOfPointsPerBucket(2);
  locator->BuildLocator();

  std::vector<int> count(static_cast<size_t>(n), 0);
  const bool wantNetwork = this->GenerateContactNetwork;
  std::vector<std::vector<vtkIdType>> pairs; // per thread: i, j, i, j...

#pragma omp parallel
  {
    vtkNew<vtkIdList> ids;
    std::vector<vtkIdType> mine;
#pragma omp for schedule(dynamic, 2048)
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double* xi = &x[3 * i];
      locator->FindPointsWithinRadius((r[i] + rmax) * f, xi, ids);
      int c = 0;
      for (vtkIdType k = 0, m = ids->GetNumberOfIds(); k < m; ++k)
      {
        const vtkIdType j = ids->GetId(k);
        if (j == i)
        {
          continue;
        }
        const double* xj = &x[3 * j];
        const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
        const double reach = (r[i] + r[j]) * f;
        if (dx * dx + dy * dy + dz * dz < reach * reach)
        {
          ++c;
          if (wantNetwork && j > i)
          {
            mine.push_back(i);
            mine.push_back(j);
          }
        }
      }
      count[i] = c;
    }
#pragma omp critical
    pairs.push_back(std::move(mine));
  }

  vtkNew<vtkIntArray> coord;
  coord->SetName("coordination");
  coord->SetNumberOfTuples(n);
  long long sum = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    coord->SetValue(i, count[i]);
    sum += count[i];
  }
  output->GetPointData()->AddArray(coord);

  // Field data: copy the input's and add the means (a new object so the input is untouched).
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
  vtkNew<vtkDoubleArray> mean;
  mean->SetName("mean_coordination");
  mean->InsertNextValue(static_cast<double>(sum) / static_cast<double>(n));
  fd->AddArray(mean);
  vtkNew<vtkIdTypeArray> contacts;
  contacts->SetName("contacts");
  contacts->InsertNextValue(static_cast<vtkIdType>(sum / 2));
  fd->AddArray(contacts);

  vtkDataArray* cls = this->ClassArrayName
    ? input->GetPointData()->GetArray(this->ClassArrayName)
    : nullptr;
  if (!cls)
  {
    cls = input->GetPointData()->GetArray("type");
  }
  if (cls && cls->GetNumberOfComponents() == 1)
  {
    std::map<long long, std::pair<long long, long long>> byClass; // class -> (n, sum)
    for (vtkIdType i = 0; i < n; ++i)
    {
      auto& e = byClass[static_cast<long long>(cls->GetComponent(i, 0))];
      e.first += 1;
      e.second += count[i];
    }
    vtkNew<vtkIntArray> ids;
    ids->SetName("class_ids");
    vtkNew<vtkIdTypeArray> counts;
    counts->SetName("class_count");
    vtkNew<vtkDoubleArray> means;
    means->SetName("class_mean_coordination");
    for (const auto& e : byClass)
    {
      ids->InsertNextValue(static_cast<int>(e.first));
      counts->InsertNextValue(static_cast<vtkIdType>(e.second.first));
      means->InsertNextValue(static_cast<double>(e.second.second) / e.second.first);
    }
    fd->AddArray(ids);
    fd->AddArray(counts);
    fd->AddArray(means);
  }
  output->SetFieldData(fd);

  if (wantNetwork)
  {
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkDoubleArray> overlap;
    overlap->SetName("overlap");
    vtkNew<vtkDoubleArray> distance;
    distance->SetName("distance");
    for (const auto& list : pairs)
    {
      for (size_t k = 0; k + 1 < list.size(); k += 2)
      {
        const vtkIdType i = list[k], j = list[k + 1];
        const double dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1],
                     dz = x[3 * i + 2] - x[3 * j + 2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        const vtkIdType cell[2] = { i, j };
        lines->InsertNextCell(2, cell);
        overlap->InsertNextValue(r[i] + r[j] - d);
        distance->InsertNextValue(d);
      }
    }
    network->SetPoints(input->GetPoints());
    network->SetLines(lines);
    network->GetCellData()->AddArray(overlap);
    network->GetCellData()->AddArray(distance);
    network->GetCellData()->SetActiveScalars("overlap");
  }
  return 1;
}

void vtkGreenSandCoordination::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusArrayName: " << (this->RadiusArrayName ? this->RadiusArrayName : "(none)")
     << "\n";
  os << indent << "ClassArrayName: " << (this->ClassArrayName ? this->ClassArrayName : "(none)")
     << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "GenerateContactNetwork: " << this->GenerateContactNetwork << "\n";
}
