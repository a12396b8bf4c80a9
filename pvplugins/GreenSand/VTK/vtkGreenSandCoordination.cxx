#include "vtkGreenSandCoordination.h"

#include "GreenSandRanks.h"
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

#ifdef _OPENMP
#include <omp.h>
#endif

vtkStandardNewMacro(vtkGreenSandCoordination);

namespace
{
// On ranks, the other ranks' particles within `reach` of this rank's own (the ghosts): x, y, z, r
// of each, and the rank it is on. Each rank offers the particles within reach of another rank's
// bounds; all offers are gathered, and each keeps those within reach of its own bounds.
void GatherGhosts(const greensand::Ranks& ranks, const std::vector<double>& x,
  const std::vector<double>& r, double reach, std::vector<double>& ghosts, std::vector<int>& from)
{
  ghosts.clear();
  from.clear();
  if (ranks.Count() == 1)
  {
    return;
  }
  const size_t n = r.size();
  std::vector<double> box(6);
  for (int a = 0; a < 3; ++a)
  {
    box[2 * a] = std::numeric_limits<double>::max();
    box[2 * a + 1] = -std::numeric_limits<double>::max();
    for (size_t i = 0; i < n; ++i)
    {
      box[2 * a] = std::min(box[2 * a], x[3 * i + a] - reach);
      box[2 * a + 1] = std::max(box[2 * a + 1], x[3 * i + a] + reach);
    }
  }
  const std::vector<double> boxes = ranks.Gather(box);
  auto within = [&](const double* p, int k) {
    const double* b = &boxes[6 * k];
    return p[0] >= b[0] && p[0] <= b[1] && p[1] >= b[2] && p[1] <= b[3] && p[2] >= b[4] &&
      p[2] <= b[5];
  };
  const int me = ranks.Rank();
  std::vector<double> offer;
  for (size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < ranks.Count(); ++k)
    {
      if (k != me && within(&x[3 * i], k))
      {
        offer.insert(offer.end(), { x[3 * i], x[3 * i + 1], x[3 * i + 2], r[i] });
        break;
      }
    }
  }
  const std::vector<double> offers = ranks.Gather(offer);
  size_t at = 0;
  for (int k = 0; k < ranks.Count(); ++k)
  {
    const size_t end = at + static_cast<size_t>(ranks.Gathered()[k]);
    for (; at < end; at += 4)
    {
      if (k != me && within(&offers[at], me))
      {
        ghosts.insert(ghosts.end(), offers.begin() + at, offers.begin() + at + 4);
        from.push_back(k);
      }
    }
  }
}
}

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

  // On ranks each holds its piece of the bed; the contacts across the pieces are found with the
  // other ranks' particles within reach (ghosts), and the means are over all ranks.
  const greensand::Ranks ranks;
  std::vector<double> r;
  const bool mine = input->GetNumberOfPoints() > 0 &&
    greensand::FlattenRadius(input, this->RadiusArrayName, r);
  if (!ranks.Any(mine))
  {
    // Not a particle set (e.g. the walls block of a run): pass it through untouched.
    return 1;
  }
  r.resize(mine ? r.size() : 0);
  const vtkIdType n = static_cast<vtkIdType>(r.size());
  std::vector<double> x;
  if (mine)
  {
    greensand::FlattenPoints(input, x);
  }
  const double rmax = ranks.Max(n > 0 ? *std::max_element(r.begin(), r.end()) : 0.0);
  const double f = 1.0 + this->Tolerance;

  // This rank's particles, then its ghosts: the pairs are searched among them all.
  std::vector<double> ghosts;
  std::vector<int> ghostRank;
  GatherGhosts(ranks, x, r, 2.0 * rmax * f, ghosts, ghostRank);
  vtkSmartPointer<vtkPolyData> searched = input;
  if (ranks.Count() > 1)
  {
    for (size_t g = 0; g < ghostRank.size(); ++g)
    {
      x.insert(x.end(), ghosts.begin() + 4 * g, ghosts.begin() + 4 * g + 3);
      r.push_back(ghosts[4 * g + 3]);
    }
    searched = greensand::PointCloud(x);
  }
  const vtkIdType all = static_cast<vtkIdType>(r.size());

  // Buckets of a static point locator at least one contact reach wide: every contact of a
  // particle is then in its own or one of the 26 neighbouring buckets (a cell list), so the
  // search is O(N). Buckets are capped at ~8 per particle for sparse data (wider buckets
  // stay correct, they only hold more candidates).
  const double reach = 2.0 * rmax * f;
  double b[6];
  searched->GetBounds(b);
  int div[3];
  double cells = 1;
  for (int a = 0; a < 3; ++a)
  {
    div[a] = std::max(1, static_cast<int>((b[2 * a + 1] - b[2 * a]) / reach));
    cells *= div[a];
  }
  const double cap = 8.0 * static_cast<double>(all) + 1000.0;
  if (cells > cap)
  {
    const double shrink = std::cbrt(cap / cells);
    for (int a = 0; a < 3; ++a)
    {
      div[a] = std::max(1, static_cast<int>(div[a] * shrink));
    }
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(searched);
  locator->AutomaticOff();
  locator->SetDivisions(div);
  if (all > 0)
  {
    locator->BuildLocator();
    locator->GetDivisions(div);
  }
  const double* h = locator->GetSpacing();
  int narrow = -1;
  for (int a = 0; a < 3 && all > 0; ++a)
  {
    // One bucket along an axis holds everything; more must each be at least a reach wide.
    narrow = div[a] > 1 && h[a] < reach ? a : narrow;
  }
  if (ranks.Any(narrow >= 0))
  {
    vtkErrorMacro("Locator buckets narrower than the contact reach along axis " << narrow);
    return 0;
  }

  // The bucket lists copied once into flat arrays (CSR), so the pair loops touch plain memory.
  const vtkIdType nb = all > 0 ? static_cast<vtkIdType>(div[0]) * div[1] * div[2] : 0;
  std::vector<vtkIdType> start(static_cast<size_t>(nb) + 1, 0), members;
  members.reserve(static_cast<size_t>(all));
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType k = 0; k < nb; ++k)
    {
      start[k] = static_cast<vtkIdType>(members.size());
      if (locator->GetNumberOfPointsInBucket(k) > 0)
      {
        locator->GetBucketIds(k, ids);
        for (vtkIdType m = 0; m < ids->GetNumberOfIds(); ++m)
        {
          members.push_back(ids->GetId(m));
        }
      }
    }
    start[nb] = static_cast<vtkIdType>(members.size());
  }

  std::vector<int> count(static_cast<size_t>(n), 0);
  const bool wantNetwork = this->GenerateContactNetwork;
  // Per thread: i, j, i, j... A static schedule hands out the buckets in contiguous blocks in
  // thread order, so joining the lists in thread order gives the same network for any number
  // of threads.
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  std::vector<std::vector<vtkIdType>> pairs(static_cast<size_t>(threads));
  const int nx = div[0], ny = div[1], nz = div[2];

#pragma omp parallel num_threads(threads)
  {
    int tid = 0;
#ifdef _OPENMP
    tid = omp_get_thread_num();
#endif
    std::vector<vtkIdType>& mine = pairs[tid];
#pragma omp for schedule(static)
    for (vtkIdType k = 0; k < nb; ++k)
    {
      if (start[k] == start[k + 1])
      {
        continue;
      }
      const int bi = static_cast<int>(k % nx), bj = static_cast<int>((k / nx) % ny),
                bk = static_cast<int>(k / (static_cast<vtkIdType>(nx) * ny));
      for (vtkIdType p = start[k]; p < start[k + 1]; ++p)
      {
        const vtkIdType i = members[p];
        if (i >= n)
        {
          continue; // a ghost: its rank counts its contacts
        }
        const double* xi = &x[3 * i];
        int c = 0;
        for (int dk = std::max(bk - 1, 0); dk <= std::min(bk + 1, nz - 1); ++dk)
        {
          for (int dj = std::max(bj - 1, 0); dj <= std::min(bj + 1, ny - 1); ++dj)
          {
            const vtkIdType row = (static_cast<vtkIdType>(dk) * ny + dj) * nx;
            const vtkIdType lo = start[row + std::max(bi - 1, 0)];
            const vtkIdType hi = start[row + std::min(bi + 1, nx - 1) + 1];
            for (vtkIdType q = lo; q < hi; ++q) // three buckets in a row are contiguous
            {
              const vtkIdType j = members[q];
              const double* xj = &x[3 * j];
              const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
              const double sum = (r[i] + r[j]) * f;
              if (dx * dx + dy * dy + dz * dz < sum * sum && j != i)
              {
                ++c;
                // Each contact once: across ranks, the lower rank's.
                if (wantNetwork && (j < n ? j > i : ranks.Rank() < ghostRank[j - n]))
                {
                  mine.push_back(i);
                  mine.push_back(j);
                }
              }
            }
          }
        }
        count[i] = c;
      }
    }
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
  sum = ranks.Sum(sum);
  const long long particles = ranks.Sum(static_cast<long long>(n));

  // Field data: copy the input's and add the means (a new object so the input is untouched).
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
  vtkNew<vtkDoubleArray> mean;
  mean->SetName("mean_coordination");
  mean->InsertNextValue(static_cast<double>(sum) / static_cast<double>(particles));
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
  cls = cls && cls->GetNumberOfComponents() == 1 ? cls : nullptr;
  if (ranks.Any(cls != nullptr))
  {
    std::map<long long, std::pair<long long, long long>> byClass; // class -> (n, sum)
    for (vtkIdType i = 0; cls && i < n; ++i)
    {
      auto& e = byClass[static_cast<long long>(cls->GetComponent(i, 0))];
      e.first += 1;
      e.second += count[i];
    }
    if (ranks.Count() > 1)
    {
      std::vector<long long> mineByClass;
      for (const auto& e : byClass)
      {
        mineByClass.insert(mineByClass.end(), { e.first, e.second.first, e.second.second });
      }
      const std::vector<long long> all = ranks.Gather(mineByClass);
      byClass.clear();
      for (size_t k = 0; k + 2 < all.size(); k += 3)
      {
        byClass[all[k]].first += all[k + 1];
        byClass[all[k]].second += all[k + 2];
      }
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
    network->SetPoints(searched->GetPoints()); // on ranks with the ghosts, ends of contacts across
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
