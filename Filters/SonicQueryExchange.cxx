#include "SonicQueryExchange.h"

#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <utility>

namespace sonicvolume
{
namespace adapter
{

// Every rank's runs, its whole rays' match records and its longest ray's runs on rank 0, in
// one gather (each collective call costs a round trip; a rank's block starts with its sizes).
void GatherOnRoot(vtkMultiProcessController* controller, const PieceRuns& mine,
  const std::vector<std::int64_t>& records, std::int64_t maxRuns, PieceRuns& all,
  std::vector<std::int64_t>& allRecords, std::int64_t& allMaxRuns)
{
  const std::vector<std::int64_t>* parts[4] = { &mine.segments, &mine.runs, &mine.complete, &records };
  vtkNew<vtkTypeInt64Array> send, recv;
  vtkTypeInt64* out = nullptr;
  vtkIdType size = 5;
  for (const auto* part : parts)
  {
    size += static_cast<vtkIdType>(part->size());
  }
  send->SetNumberOfValues(size);
  out = send->GetPointer(0);
  *out++ = maxRuns;
  for (const auto* part : parts)
  {
    *out++ = static_cast<std::int64_t>(part->size());
  }
  for (const auto* part : parts)
  {
    out = std::copy(part->begin(), part->end(), out);
  }
  controller->GatherV(send, recv, 0);
  std::vector<std::int64_t>* into[4] = { &all.segments, &all.runs, &all.complete, &allRecords };
  const vtkTypeInt64* in = recv->GetPointer(0);
  const vtkTypeInt64* end = in + recv->GetNumberOfValues();
  while (in + 5 <= end)
  {
    allMaxRuns = std::max<std::int64_t>(allMaxRuns, in[0]);
    const vtkTypeInt64* data = in + 5;
    for (int k = 0; k < 4; ++k)
    {
      into[k]->insert(into[k]->end(), data, data + in[1 + k]);
      data += in[1 + k];
    }
    in = data;
  }
}

// Matches as records: ray, first and last sample, the matched keys (and run lengths).
void PackMatches(const PatternScanResults& found, std::size_t patternLength, bool runLengths,
  std::vector<std::int64_t>& packed)
{
  for (const FoundMatch& f : found.found)
  {
    packed.insert(packed.end(), { f.ray, f.firstSample, f.lastSample });
    const int* keys = found.KeysOf(f);
    packed.insert(packed.end(), keys, keys + patternLength);
    if (runLengths)
    {
      const std::int64_t* lengths = found.LengthsOf(f);
      packed.insert(packed.end(), lengths, lengths + patternLength);
    }
  }
}

// The records in ray order, then along the ray, each once: a ray held whole by two pieces (on
// the layer they share) is matched by both, identically, and a ray's matches have distinct
// first samples.
void SortRecords(std::vector<std::int64_t>& packed, std::size_t stride)
{
  const std::size_t n = packed.size() / stride;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    order[i] = i;
  }
  const auto key = [&](std::size_t i) { return std::make_pair(packed[i * stride], packed[i * stride + 1]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<std::int64_t> sorted;
  sorted.reserve(packed.size());
  for (std::size_t k = 0; k < n; ++k)
  {
    if (k > 0 && key(order[k]) == key(order[k - 1]))
    {
      continue;
    }
    sorted.insert(sorted.end(), packed.begin() + order[k] * stride, packed.begin() + (order[k] + 1) * stride);
  }
  packed.swap(sorted);
}

// Rank 0's records and the longest ray's runs to every rank, in one broadcast.
void BroadcastMatches(vtkMultiProcessController* controller, std::vector<std::int64_t>& packed, std::int64_t& maxRuns)
{
  vtkNew<vtkTypeInt64Array> data;
  if (controller->GetLocalProcessId() == 0)
  {
    data->SetNumberOfValues(static_cast<vtkIdType>(packed.size()) + 1);
    data->SetValue(0, maxRuns);
    std::copy(packed.begin(), packed.end(), data->GetPointer(1));
  }
  controller->Broadcast(data, 0);
  maxRuns = data->GetNumberOfValues() > 0 ? data->GetValue(0) : 0;
  packed.assign(data->GetPointer(0) + std::min<vtkIdType>(1, data->GetNumberOfValues()),
    data->GetPointer(0) + data->GetNumberOfValues());
}

} // namespace adapter
} // namespace sonicvolume
