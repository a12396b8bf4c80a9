#include "GreenSandRanks.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

namespace greensand
{
Ranks::Ranks()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  this->Controller = c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

int Ranks::Count() const
{
  return this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
}

int Ranks::Rank() const
{
  return this->Controller ? this->Controller->GetLocalProcessId() : 0;
}

bool Ranks::Any(bool mine) const
{
  int v = mine ? 1 : 0, any = v;
  if (this->Controller)
  {
    this->Controller->AllReduce(&v, &any, 1, vtkCommunicator::MAX_OP);
  }
  return any != 0;
}

namespace
{
template <class T>
void Reduce(vtkMultiProcessController* c, T* values, long long count, int op)
{
  if (!c || count == 0)
  {
    return;
  }
  std::vector<T> mine(values, values + count);
  c->AllReduce(mine.data(), values, static_cast<vtkIdType>(count), op);
}
}

void Ranks::Sum(double* values, long long count) const
{
  Reduce(this->Controller, values, count, vtkCommunicator::SUM_OP);
}

void Ranks::Sum(long long* values, long long count) const
{
  Reduce(this->Controller, values, count, vtkCommunicator::SUM_OP);
}

void Ranks::Min(double* values, long long count) const
{
  Reduce(this->Controller, values, count, vtkCommunicator::MIN_OP);
}

void Ranks::Max(double* values, long long count) const
{
  Reduce(this->Controller, values, count, vtkCommunicator::MAX_OP);
}

double Ranks::Sum(double mine) const
{
  this->Sum(&mine, 1);
  return mine;
}

long long Ranks::Sum(long long mine) const
{
  this->Sum(&mine, 1);
  return mine;
}

double Ranks::Max(double mine) const
{
  this->Max(&mine, 1);
  return mine;
}

template <class T>
std::vector<T> Ranks::GatherAll(const std::vector<T>& mine) const
{
  if (!this->Controller)
  {
    this->Sizes.assign(1, static_cast<long long>(mine.size()));
    return mine;
  }
  const int ranks = this->Count();
  vtkIdType size = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> sizes(ranks), offsets(ranks, 0);
  this->Controller->AllGather(&size, sizes.data(), 1);
  vtkIdType total = 0;
  this->Sizes.resize(ranks);
  for (int k = 0; k < ranks; ++k)
  {
    offsets[k] = total;
    total += sizes[k];
    this->Sizes[k] = sizes[k];
  }
  std::vector<T> all(static_cast<size_t>(total));
  this->Controller->AllGatherV(mine.data(), all.data(), size, sizes.data(), offsets.data());
  return all;
}

std::vector<double> Ranks::Gather(const std::vector<double>& mine) const
{
  return this->GatherAll(mine);
}

std::vector<long long> Ranks::Gather(const std::vector<long long>& mine) const
{
  return this->GatherAll(mine);
}
}
