#include "SonicFieldMarch.h"

#include "RayVoices.h"
#include "SonicFieldAccess.h"
#include "SonicFieldMarchBlock.h"
#include "SonicScanParallel.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUniformGridAMRDataIterator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sonicvolume
{
namespace adapter
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

// Every dataset leaf of `input` with its priority (the AMR level; 0 otherwise).
template <typename Visit>
void VisitLeaves(vtkDataObject* input, Visit visit)
{
  if (auto* data = vtkDataSet::SafeDownCast(input))
  {
    visit(data, 0);
    return;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    return;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (auto* data = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
    {
      auto* amr = vtkUniformGridAMRDataIterator::SafeDownCast(it);
      visit(data, amr ? static_cast<int>(amr->GetCurrentLevel()) : 0);
    }
  }
}

// Strictly monotonic coordinates (GridTraces walks them).
bool Monotonic(const std::vector<double>& x)
{
  for (std::size_t i = 1; i < x.size(); ++i)
  {
    if (!((x[1] > x[0]) ? x[i] > x[i - 1] : x[i] < x[i - 1]))
    {
      return false;
    }
  }
  return true;
}

// The leaf's array value by flat id: direct reads for one-component float and double arrays.
std::function<double(std::int64_t)> ValuesOf(vtkDataArray* array, int component)
{
  if (component == 0 && array->GetNumberOfComponents() == 1)
  {
    if (auto* f = vtkFloatArray::SafeDownCast(array))
    {
      const float* v = f->GetPointer(0);
      return [v](std::int64_t id) { return static_cast<double>(v[id]); };
    }
    if (auto* d = vtkDoubleArray::SafeDownCast(array))
    {
      const double* v = d->GetPointer(0);
      return [v](std::int64_t id) { return v[id]; };
    }
  }
  return [array, component](std::int64_t id) { return ValueOf(array, id, component); };
}

// Image cell data and rectilinear grids as axis coordinates; false when they are not monotonic.
bool AxesOf(vtkDataSet* data, vtkDataArray* array, bool onPoints, int component, AxisGrid& axes,
  std::function<void(const double[3], double[3])>& toGrid)
{
  axes.cellData = !onPoints;
  axes.value = ValuesOf(array, component);
  if (auto* image = vtkImageData::SafeDownCast(data))
  {
    int extent[6];
    double origin[3], spacing[3];
    image->GetExtent(extent);
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    for (int a = 0; a < 3; ++a)
    {
      for (int i = extent[2 * a]; i <= extent[2 * a + 1]; ++i)
      {
        axes.x[a].push_back(origin[a] + i * spacing[a]);
      }
    }
    // An oriented image: the grid's frame is origin + index * spacing (ImageField's).
    const GridField field = ImageField(image, array, component);
    toGrid = field.toGrid;
  }
  else if (auto* grid = vtkRectilinearGrid::SafeDownCast(data))
  {
    vtkDataArray* coordinates[3] = { grid->GetXCoordinates(), grid->GetYCoordinates(),
      grid->GetZCoordinates() };
    for (int a = 0; a < 3; ++a)
    {
      if (!coordinates[a] || coordinates[a]->GetNumberOfTuples() < 1)
      {
        return false;
      }
      for (vtkIdType i = 0; i < coordinates[a]->GetNumberOfTuples(); ++i)
      {
        axes.x[a].push_back(coordinates[a]->GetComponent(i, 0));
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    if (axes.x[a].empty() || !Monotonic(axes.x[a]))
    {
      return false;
    }
  }
  return true;
}

std::string Number(double x)
{
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

} // namespace

void FieldMarch::Block::TraceRay(const ScanRay& ray, FallbackCells& fallback)
{
  this->traces.Clear();
  if (this->kind == Kind::Axis)
  {
    double q1[3], q2[3];
    std::copy(ray.p1, ray.p1 + 3, q1);
    std::copy(ray.p2, ray.p2 + 3, q2);
    if (this->toGrid)
    {
      this->toGrid(ray.p1, q1);
      this->toGrid(ray.p2, q2);
    }
    GridTraces(this->axes, q1, q2, this->traces);
    const double local = std::hypot(q2[0] - q1[0], q2[1] - q1[1], q2[2] - q1[2]);
    if (this->toGrid && local > 0.0 && local != ray.length)
    {
      const double scale = ray.length / local; // the transform is affine: distances scale
      for (CellTrace& trace : this->traces.traces)
      {
        trace.start *= scale;
        trace.end *= scale;
      }
    }
  }
  else if (this->kind == Kind::Cells && this->tracer)
  {
    this->tracer->Trace(ray.p1, ray.p2, this->array, this->onPoints, this->component, this->traces,
      fallback);
  }
  SortTraces(this->traces);
}

std::vector<std::string> MarchNotes::Warnings() const
{
  std::vector<std::string> warnings;
  if (!this->fallback.empty())
  {
    std::ostringstream out;
    std::int64_t total = 0;
    std::string names;
    for (const auto& entry : this->fallback)
    {
      total += entry.second;
      names += (names.empty() ? "" : ", ") + entry.first + " (" + std::to_string(entry.second) + ")";
    }
    out << total << " cell" << (total == 1 ? "" : "s") << " of a type the exact march cannot "
        << "solve (" << names << ") " << (total == 1 ? "is" : "are") << " sampled every quarter "
        << "of " << (total == 1 ? "its" : "their") << " size along the ray (0.25 cell), with "
        << (total == 1 ? "its" : "their") << " own interpolation: there, boundaries are within "
        << "an eighth of a cell and shorter notes may be lost";
    warnings.push_back(out.str());
  }
  if (this->undecided > 0)
  {
    warnings.push_back("in " + std::to_string(this->undecided) + " cell" +
      (this->undecided == 1 ? "" : "s") + " the field equals a degree threshold along a stretch "
      "of the ray, so no single crossing exists there; the notes follow the values inside");
  }
  if (this->fixedStep && this->stepInCells > 1.0)
  {
    warnings.push_back("the fixed step " + Number(this->step) + " is " + Number(this->stepInCells) +
      " cells along the ray: notes shorter than a step may be lost and boundaries are within " +
      Number(0.5 * this->stepInCells) + " cells; set StepSize to 0 for a quarter of a cell, or "
      "use the Exact march");
  }
  return warnings;
}

bool ChosenArray(vtkAlgorithm* self, vtkDataObject* input, vtkDataArray* datasetArray,
  int datasetAssociation, std::string& name, bool& onPoints, vtkDataArray*& array,
  std::string& error)
{
  array = nullptr;
  if (vtkDataSet::SafeDownCast(input))
  {
    array = datasetArray;
    name = array && array->GetName() ? array->GetName() : "";
    onPoints = datasetAssociation == vtkDataObject::FIELD_ASSOCIATION_POINTS;
    if (array && !onPoints && datasetAssociation != vtkDataObject::FIELD_ASSOCIATION_CELLS)
    {
      error = "only point or cell arrays can be marched";
      return false;
    }
    return true;
  }
  // A composite input: the chosen name and association, looked up in every leaf.
  vtkInformation* info = self->GetInputArrayInformation(0);
  name = info && info->Has(vtkDataObject::FIELD_NAME()) ? info->Get(vtkDataObject::FIELD_NAME()) : "";
  const int association = info && info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  onPoints = association != vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    error = "only point or cell arrays can be marched";
    return false;
  }
  VisitLeaves(input, [&](vtkDataSet* leaf, int) {
    if (array)
    {
      return;
    }
    vtkDataSetAttributes* attributes = onPoints
      ? static_cast<vtkDataSetAttributes*>(leaf->GetPointData())
      : static_cast<vtkDataSetAttributes*>(leaf->GetCellData());
    vtkDataArray* found = name.empty() ? attributes->GetScalars() : attributes->GetArray(name.c_str());
    if (found)
    {
      array = found;
      name = found->GetName() ? found->GetName() : "";
    }
  });
  return true;
}

vtkIdType NumberOfPointsOf(vtkDataObject* input)
{
  vtkIdType points = 0;
  VisitLeaves(input, [&points](vtkDataSet* leaf, int) { points += leaf->GetNumberOfPoints(); });
  return points;
}

void RecordMarch(const MarchSettings& settings, const MarchNotes& notes, vtkFieldData* fieldData)
{
  vtkNew<vtkStringArray> method;
  method->SetName("MarchMethod");
  method->InsertNextValue(settings.exact ? "Exact" : "Fixed Step");
  fieldData->AddArray(method);
  if (settings.exact)
  {
    return;
  }
  vtkNew<vtkDoubleArray> step, cells;
  step->SetName("MarchStep");
  step->InsertNextValue(notes.step);
  cells->SetName("MarchStepInCells");
  cells->InsertNextValue(notes.stepInCells);
  fieldData->AddArray(step);
  fieldData->AddArray(cells);
}

vtkSmartPointer<vtkDataArray> LocalRangeArray(const FieldMarch& march)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  double range[2];
  march.LocalRange(range);
  if (range[0] <= range[1])
  {
    array->InsertNextValue(range[0]);
    array->InsertNextValue(range[1]);
  }
  return array;
}

FieldMarch::FieldMarch() = default;
FieldMarch::~FieldMarch() = default;

void FieldMarch::Setup(vtkDataObject* input, const std::string& name, bool onPoints, int component,
  vtkDataArray* datasetArray)
{
  this->Blocks.clear();
  std::map<vtkDataSet*, std::unique_ptr<CellRayTracer>> kept;
  const bool dataset = vtkDataSet::SafeDownCast(input) != nullptr;
  VisitLeaves(input, [&](vtkDataSet* data, int priority) {
    vtkDataSetAttributes* attributes = onPoints
      ? static_cast<vtkDataSetAttributes*>(data->GetPointData())
      : static_cast<vtkDataSetAttributes*>(data->GetCellData());
    vtkDataArray* array =
      dataset && datasetArray ? datasetArray : attributes->GetArray(name.c_str());
    if (!array || data->GetNumberOfPoints() == 0)
    {
      return;
    }
    std::unique_ptr<Block> block(new Block);
    block->data = data;
    block->array = array;
    block->onPoints = onPoints;
    block->component = array->GetNumberOfComponents() == 1 ? 0 : component;
    block->priority = priority;
    auto* image = vtkImageData::SafeDownCast(data);
    if (image && onPoints)
    {
      block->kind = Block::Kind::Image;
      block->grid = ImageField(image, array, block->component);
    }
    else if ((image || vtkRectilinearGrid::SafeDownCast(data)) &&
      AxesOf(data, array, onPoints, block->component, block->axes, block->toGrid))
    {
      block->kind = Block::Kind::Axis;
    }
    else
    {
      block->kind = Block::Kind::Cells;
      auto found = this->Tracers.find(data);
      std::unique_ptr<CellRayTracer> tracer;
      if (found != this->Tracers.end())
      {
        tracer = std::move(found->second);
        this->Tracers.erase(found);
      }
      else if (kept.count(data))
      {
        tracer = std::move(kept[data]);
      }
      else
      {
        tracer.reset(new CellRayTracer);
      }
      tracer->SetDataSet(data);
      block->tracer = tracer.get();
      kept[data] = std::move(tracer);
    }
    this->Blocks.push_back(std::move(block));
  });
  for (const auto& entry : this->Tracers)
  {
    this->RetiredBuilds += entry.second->NumberOfLocatorBuilds();
  }
  this->Tracers.swap(kept);
}

void FieldMarch::LocalRange(double range[2]) const
{
  range[0] = Infinity;
  range[1] = -Infinity;
  for (const auto& block : this->Blocks)
  {
    double r[2];
    if (FiniteRange(block->array, block->component, r))
    {
      range[0] = std::min(range[0], r[0]);
      range[1] = std::max(range[1], r[1]);
    }
  }
}

const GridField* FieldMarch::ImageGrid() const
{
  for (const auto& block : this->Blocks)
  {
    if (block->kind == Block::Kind::Image)
    {
      return &block->grid;
    }
  }
  return nullptr;
}

vtkDataArray* FieldMarch::FirstArray() const
{
  return this->Blocks.empty() ? nullptr : this->Blocks.front()->array;
}

int FieldMarch::NumberOfLocatorBuilds() const
{
  int builds = this->RetiredBuilds;
  for (const auto& entry : this->Tracers)
  {
    builds += entry.second->NumberOfLocatorBuilds();
  }
  return builds;
}

bool FieldMarch::MarchExactLocal(ScanRay& ray, const ScaleMapping& mapping,
  std::vector<CoveredAreas>& pieces, MarchNotes& notes, const ProgressCallback& progress)
{
  for (const auto& block : this->Blocks)
  {
    CoveredAreas piece;
    if (block->kind == Block::Kind::Image)
    {
      MarchReport report;
      piece.areas = MarchGridField(ray, block->grid, mapping, report, progress);
      notes.nonFinite += report.nonFiniteCells;
      if (report.aborted)
      {
        return false;
      }
    }
    else
    {
      block->TraceRay(ray, notes.fallback);
      TraceMarchReport report;
      piece = MarchTraces(block->traces, mapping, 0.0, ray.length, 1e-12 * ray.length, report, progress);
      notes.nonFinite += report.nonFiniteTraces;
      notes.undecided += block->traces.statistics.undecided;
      if (report.aborted)
      {
        return false;
      }
    }
    piece.priority = block->priority;
    if (!piece.areas.empty())
    {
      pieces.push_back(std::move(piece));
    }
  }
  return true;
}

namespace
{
// Gathers every rank's covered stretches on rank 0 (rows: start, end, degree, key, frequency,
// priority, piece tag) and combines them there; entry and exit on every rank.
void CombineOverRanks(vtkMultiProcessController* controller, std::vector<CoveredAreas>& pieces,
  const ScaleMapping& mapping, ScanRay& ray)
{
  const Note gap = mapping.Map(std::numeric_limits<double>::quiet_NaN());
  const double tolerance = 1e-12 * ray.length;
  double entry = Infinity, exit = -Infinity;
  ray.areas.clear();
  if (!controller)
  {
    CombineCoverage(pieces, gap, tolerance, ray.areas, entry, exit);
  }
  else
  {
    const int rank = controller->GetLocalProcessId();
    vtkNew<vtkDoubleArray> send, recv;
    send->SetNumberOfComponents(7);
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
      for (const ModalArea& a : pieces[p].areas)
      {
        const double row[7] = { a.start, a.end, double(a.degree), double(a.key), a.frequency,
          double(pieces[p].priority), double(rank) * 1e6 + double(p) };
        send->InsertNextTuple(row);
        entry = std::min(entry, a.start);
        exit = std::max(exit, a.end);
      }
    }
    controller->GatherV(send, recv, 0);
    if (rank == 0)
    {
      std::vector<CoveredAreas> all;
      double tag = -1.0;
      for (vtkIdType t = 0; t < recv->GetNumberOfTuples(); ++t)
      {
        if (all.empty() || recv->GetComponent(t, 6) != tag)
        {
          tag = recv->GetComponent(t, 6);
          all.emplace_back();
          all.back().priority = static_cast<int>(recv->GetComponent(t, 5));
        }
        ModalArea a;
        a.start = recv->GetComponent(t, 0);
        a.end = recv->GetComponent(t, 1);
        a.degree = static_cast<int>(recv->GetComponent(t, 2));
        a.key = static_cast<int>(recv->GetComponent(t, 3));
        a.frequency = recv->GetComponent(t, 4);
        all.back().areas.push_back(a);
      }
      double e0 = Infinity, e1 = -Infinity;
      CombineCoverage(all, gap, tolerance, ray.areas, e0, e1);
    }
    double span[2] = { entry, exit };
    ReduceIntervals(controller, span, 1);
    entry = span[0];
    exit = span[1];
  }
  ray.hit = entry < exit;
  ray.entry = ray.hit ? entry : 0.0;
  ray.exit = ray.hit ? exit : 0.0;
}
} // namespace

bool FieldMarch::March(ScanRay& ray, const ScaleMapping& mapping, const MarchSettings& settings,
  vtkMultiProcessController* controller, MarchNotes& notes, std::string& error,
  const ProgressCallback& progress)
{
  ray.areas.clear();
  ray.hit = false;
  ray.aborted = false;
  notes.fixedStep = !settings.exact;
  if (!settings.exact)
  {
    return this->MarchFixedStep(ray, mapping, settings, controller, notes, error, progress);
  }
  std::vector<CoveredAreas> pieces;
  if (!this->MarchExactLocal(ray, mapping, pieces, notes, progress))
  {
    ray.aborted = true; // the collectives still run, with what was marched
  }
  CombineOverRanks(controller, pieces, mapping, ray);
  return true;
}

bool FieldMarch::RangeAlong(const ScanRay& ray, double range[2])
{
  bool any = false;
  FallbackCells ignored;
  for (const auto& block : this->Blocks)
  {
    if (block->kind == Block::Kind::Image)
    {
      double q1[3], q2[3];
      std::copy(ray.p1, ray.p1 + 3, q1);
      std::copy(ray.p2, ray.p2 + 3, q2);
      if (block->grid.toGrid)
      {
        block->grid.toGrid(ray.p1, q1);
        block->grid.toGrid(ray.p2, q2);
      }
      any = NodeRangeAlongSegment(block->grid.grid, q1, q2, range) || any;
      continue;
    }
    block->TraceRay(ray, ignored);
    for (const CellTrace& trace : block->traces.traces)
    {
      if (trace.end > 0.0 && trace.start < ray.length && trace.low <= trace.high)
      {
        range[0] = std::min(range[0], trace.low);
        range[1] = std::max(range[1], trace.high);
        any = true;
      }
    }
  }
  return any;
}

} // namespace adapter
} // namespace sonicvolume
