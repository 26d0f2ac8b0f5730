// VTK-level tests of the Vortex Lattice source and the Vortex Detection filter against the
// model's known answers: the Abrikosov ratios from the output arrays, the flux count, the
// lattice constant, detected positions within 0.05 xi of the true ones, Delaunay coordination
// and psi_6, the ROI mask, the suggested ray pairs, the TDGL option, and the bad inputs.
#include "vtkVortexDetection.h"
#include "vtkVortexLatticeSource.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
const double Pi = 3.14159265358979323846;

class Log : public vtkCommand
{
public:
  static Log* New() { return new Log; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(data ? static_cast<const char*>(data) : "");
  }
  bool Has(const std::vector<std::string>& all, const std::string& part) const
  {
    for (const auto& s : all)
      if (s.find(part) != std::string::npos)
        return true;
    return false;
  }
  std::vector<std::string> Errors, Warnings;
};

double FieldValue(vtkFieldData* fd, const char* name, int i = 0)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetComponent(0, i) : NAN;
}

// Periodic averages of psi2 over the grid without its closing row and column.
void Averages(vtkImageData* image, double& mean2, double& mean4, double& max2)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* psi2 = image->GetPointData()->GetArray("psi2");
  double s2 = 0, s4 = 0;
  max2 = 0;
  for (int j = 0; j + 1 < dims[1]; ++j)
    for (int i = 0; i + 1 < dims[0]; ++i)
    {
      const double f = psi2->GetTuple1(i + j * dims[0]);
      s2 += f;
      s4 += f * f;
      max2 = std::max(max2, f);
    }
  const double n = double(dims[0] - 1) * (dims[1] - 1);
  mean2 = s2 / n;
  mean4 = s4 / n;
}

// The largest distance from a true vortex (one cell or more inside the grid) to the nearest
// detected one; counts true vortices without a detection within 0.5 xi.
double WorstError(vtkPolyData* truth, vtkPolyData* found, vtkImageData* image, int& missing)
{
  double bounds[6], spacing[3];
  image->GetBounds(bounds);
  image->GetSpacing(spacing);
  double worst = 0;
  missing = 0;
  for (vtkIdType t = 0; t < truth->GetNumberOfPoints(); ++t)
  {
    double p[3];
    truth->GetPoint(t, p);
    if (p[0] < bounds[0] + spacing[0] || p[0] > bounds[1] - spacing[0] || p[1] < bounds[2] + spacing[1] ||
      p[1] > bounds[3] - spacing[1])
      continue;
    double best = 1e300;
    for (vtkIdType f = 0; f < found->GetNumberOfPoints(); ++f)
    {
      double q[3];
      found->GetPoint(f, q);
      best = std::min(best, std::hypot(p[0] - q[0], p[1] - q[1]));
    }
    if (best > 0.5)
      ++missing;
    else
      worst = std::max(worst, best);
  }
  return worst;
}
} // namespace

TEST(VortexLatticeSource, AbrikosovRatiosFromTheOutputArrays)
{
  // beta_A = <|psi|^4>/<|psi|^2>^2 and max/mean over whole unit cells, to 1e-4 (literature:
  // 1.159595 / 1.4610 triangular, 1.180341 / 1.6693 square).
  struct Case
  {
    int type;
    double beta, peak;
  } cases[] = { { vtkVortexLatticeSource::TRIANGULAR, 1.159595, 1.4610 },
    { vtkVortexLatticeSource::SQUARE, 1.180341, 1.6693 } };
  for (const Case& c : cases)
  {
    vtkNew<vtkVortexLatticeSource> source;
    source->SetLatticeType(c.type);
    source->SetMagneticField(0.6);
    source->SetUnitCells(3, 2);
    source->SetPointsPerCell(48, 48);
    source->Update();
    vtkImageData* image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
    ASSERT_NE(image, nullptr);
    double m2, m4, mx;
    Averages(image, m2, m4, mx);
    EXPECT_NEAR(m4 / (m2 * m2), c.beta, 1e-4);
    EXPECT_NEAR(mx / m2, c.peak, 1e-4);
    EXPECT_NEAR(m2, 0.4 / c.beta, 1e-6);
    EXPECT_NEAR(FieldValue(image->GetFieldData(), "BetaA"), c.beta, 2e-6);
    // The flux count: b x area / 2 pi = the 6 vortices of 3 x 2 cells, also listed as truth.
    EXPECT_NEAR(FieldValue(image->GetFieldData(), "FluxQuanta"), 6.0, 1e-9);
    vtkPolyData* truth = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
    EXPECT_EQ(truth->GetNumberOfPoints(), 6);
    // Arrays and their consistency: psi2 = |psi|^2, phase = arg psi, |J| = JMagnitude.
    vtkPointData* pd = image->GetPointData();
    for (const char* name : { "psi2", "phase", "psi", "J", "JMagnitude" })
      ASSERT_NE(pd->GetArray(name), nullptr) << name;
    for (vtkIdType k = 0; k < image->GetNumberOfPoints(); k += 97)
    {
      const double re = pd->GetArray("psi")->GetComponent(k, 0), im = pd->GetArray("psi")->GetComponent(k, 1);
      EXPECT_NEAR(pd->GetArray("psi2")->GetTuple1(k), re * re + im * im, 1e-14);
      if (re * re + im * im > 1e-6)
        EXPECT_NEAR(pd->GetArray("phase")->GetTuple1(k), std::atan2(im, re), 1e-12);
      const double* j = pd->GetArray("J")->GetTuple3(k);
      EXPECT_NEAR(pd->GetArray("JMagnitude")->GetTuple1(k), std::hypot(j[0], j[1]), 1e-12);
      EXPECT_EQ(j[2], 0.0);
    }
  }
}

TEST(VortexLatticeSource, LatticeConstantAndExtrusion)
{
  vtkNew<vtkVortexLatticeSource> source;
  source->SetMagneticField(0.25);
  source->SetUnitCells(4, 4);
  source->SetPointsPerCell(8, 8);
  source->SetNumberOfLayers(5);
  source->SetLayerSpacing(0.5);
  source->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 33);
  EXPECT_EQ(dims[1], 33);
  EXPECT_EQ(dims[2], 5);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[2], 0.5);
  // Every layer is the same field.
  vtkDataArray* psi2 = image->GetPointData()->GetArray("psi2");
  const vtkIdType plane = 33 * 33;
  for (vtkIdType k = 0; k < plane; k += 31)
    EXPECT_EQ(psi2->GetTuple1(k), psi2->GetTuple1(k + 4 * plane));
  // Triangular: a = 1.0746 sqrt(2 pi / b) = 5.3871 xi at b = 0.25.
  const double a = FieldValue(image->GetFieldData(), "LatticeConstant");
  EXPECT_NEAR(a, 1.0746 * std::sqrt(2 * Pi / 0.25), 1e-4 * a);
  vtkPolyData* truth = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
  double nearest = 1e300;
  for (vtkIdType i = 0; i < truth->GetNumberOfPoints(); ++i)
    for (vtkIdType j = i + 1; j < truth->GetNumberOfPoints(); ++j)
    {
      double p[3], q[3];
      truth->GetPoint(i, p);
      truth->GetPoint(j, q);
      nearest = std::min(nearest, std::hypot(p[0] - q[0], p[1] - q[1]));
    }
  EXPECT_NEAR(nearest, a, 1e-9 * a);
}

TEST(VortexLatticeSource, BadParametersAreErrors)
{
  struct Case
  {
    const char* what;
    void (*set)(vtkVortexLatticeSource*);
  } cases[] = {
    { "b = 0", [](vtkVortexLatticeSource* s) { s->SetMagneticField(0.0); } },
    { "b = 1 (LLL)", [](vtkVortexLatticeSource* s) { s->SetMagneticField(1.0); } },
    { "custom L1 = 0",
      [](vtkVortexLatticeSource* s) {
        s->SetLatticeType(vtkVortexLatticeSource::CUSTOM);
        s->SetCustomL1(0.0);
      } },
    { "flat stretch", [](vtkVortexLatticeSource* s) { s->SetStretch(1e-9); } },
    { "no cells", [](vtkVortexLatticeSource* s) { s->SetUnitCells(0, 3); } },
    { "no layers", [](vtkVortexLatticeSource* s) { s->SetNumberOfLayers(0); } },
    { "type I kappa", [](vtkVortexLatticeSource* s) { s->SetKappa(0.5); } },
    { "huge grid", [](vtkVortexLatticeSource* s) { s->SetPointsPerCell(100000, 100000); } },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkVortexLatticeSource> source;
    vtkNew<Log> log;
    source->AddObserver(vtkCommand::ErrorEvent, log);
    source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, log);
    c.set(source);
    source->Update();
    EXPECT_FALSE(log.GetPointer()->Errors.empty()) << c.what;
  }
  // A coarse grid is only a warning.
  vtkNew<vtkVortexLatticeSource> coarse;
  vtkNew<Log> log;
  coarse->AddObserver(vtkCommand::WarningEvent, log);
  coarse->SetFitToUnitCells(false);
  coarse->SetDimensions(20, 20);
  coarse->SetSpacing(2.0, 2.0);
  coarse->Update();
  EXPECT_TRUE(log->Has(log->Warnings, "coarse"));
}

TEST(VortexLatticeSource, TDGLRelaxationClampsTheStepAndKeepsTheVortices)
{
  vtkNew<vtkVortexLatticeSource> source;
  vtkNew<Log> log;
  source->AddObserver(vtkCommand::WarningEvent, log);
  source->SetMagneticField(0.5);
  source->SetUnitCells(6, 6);
  source->SetPointsPerCell(16, 16);
  source->SetRelaxationSteps(300);
  source->SetTimeStep(1.0); // far above h^2/4
  source->Update();
  EXPECT_TRUE(log->Has(log->Warnings, "clamped"));
  vtkImageData* image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  vtkDataArray* psi2 = image->GetPointData()->GetArray("psi2");
  for (vtkIdType k = 0; k < image->GetNumberOfPoints(); ++k)
    ASSERT_TRUE(std::isfinite(psi2->GetTuple1(k)));
  vtkNew<vtkVortexDetection> detection;
  detection->SetInputConnection(source->GetOutputPort(0));
  detection->Update();
  vtkPolyData* found = vtkPolyData::SafeDownCast(detection->GetOutputDataObject(0));
  // 36 flux quanta in the box; the open grid's closing row/column hold none of them.
  EXPECT_EQ(found->GetNumberOfPoints(), 36);
  vtkPolyData* truth = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
  EXPECT_EQ(truth->GetPointData()->GetArray("Exact")->GetTuple1(0), 0.0);
  // Relaxation from the LLL seed at b = 0.5 keeps the triangular lattice in place (by symmetry).
  int missing = 0;
  EXPECT_LT(WorstError(truth, found, image, missing), 0.05);
  EXPECT_EQ(missing, 0);
}

TEST(VortexDetection, PositionsWindingsAndLatticeOrder)
{
  struct Case
  {
    const char* name;
    int model, type;
    double shear, sigma;
  } cases[] = { { "triangular LLL", 0, 0, 0.0, 0.0 }, { "square LLL", 0, 1, 0.0, 0.0 },
    { "sheared LLL", 0, 0, 0.3, 0.0 }, { "random LLL", 0, 0, 0.0, 0.25 }, { "low field", 1, 0, 0.0, 0.0 } };
  for (const Case& c : cases)
  {
    vtkNew<vtkVortexLatticeSource> source;
    source->SetModel(c.model);
    source->SetLatticeType(c.type);
    source->SetMagneticField(c.model == 1 ? 0.06 : 0.5);
    source->SetShear(c.shear);
    source->SetRandomDisplacement(c.sigma);
    source->SetUnitCells(8, 8);
    source->SetPointsPerCell(c.model == 1 ? 60 : 20, c.model == 1 ? 60 : 20);
    source->SetLatticeOffset(0.13, 0.07); // vortices off the grid points
    vtkNew<vtkVortexDetection> detection;
    detection->SetInputConnection(source->GetOutputPort(0));
    detection->Update();
    vtkImageData* image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
    vtkPolyData* truth = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
    vtkPolyData* found = vtkPolyData::SafeDownCast(detection->GetOutputDataObject(0));
    int missing = 0;
    const double worst = WorstError(truth, found, image, missing);
    EXPECT_LT(worst, 0.05) << c.name;
    EXPECT_EQ(missing, 0) << c.name;
    EXPECT_EQ(found->GetNumberOfPoints(), truth->GetNumberOfPoints()) << c.name;
    vtkDataArray* winding = found->GetPointData()->GetArray("Winding");
    for (vtkIdType k = 0; k < found->GetNumberOfPoints(); ++k)
      EXPECT_EQ(winding->GetTuple1(k), 1.0) << c.name;
    EXPECT_EQ(FieldValue(found->GetFieldData(), "TotalWinding"), truth->GetNumberOfPoints());
    std::printf("  %-16s %3lld vortices, worst error %.2e xi\n", c.name,
      static_cast<long long>(found->GetNumberOfPoints()), worst);
    if (c.shear == 0.0 && c.sigma == 0.0)
    {
      // Interior vortices of an undistorted lattice: psi_6 and coordination.
      vtkDataArray* boundary = found->GetPointData()->GetArray("Boundary");
      vtkDataArray* coordination = found->GetPointData()->GetArray("Coordination");
      vtkDataArray* nearest = found->GetPointData()->GetArray("NearestNeighbours");
      vtkDataArray* psi6 = found->GetPointData()->GetArray("Psi6Magnitude");
      int interior = 0;
      for (vtkIdType k = 0; k < found->GetNumberOfPoints(); ++k)
      {
        if (boundary->GetTuple1(k) != 0.0)
          continue;
        ++interior;
        if (c.type == 0)
        {
          EXPECT_EQ(coordination->GetTuple1(k), 6.0) << c.name;
          EXPECT_GT(psi6->GetTuple1(k), 0.999) << c.name;
        }
        else
        {
          EXPECT_EQ(nearest->GetTuple1(k), 4.0) << c.name; // Delaunay adds one diagonal per square
        }
      }
      EXPECT_GT(interior, 10);
      EXPECT_NEAR(FieldValue(found->GetFieldData(), "SymmetryAngle"), c.type == 0 ? 60.0 : 90.0, 1e-12);
      const double a = FieldValue(image->GetFieldData(), "LatticeConstant");
      EXPECT_NEAR(FieldValue(found->GetFieldData(), "MeanNearestNeighbourDistance"), a, 0.01 * a);
    }
  }
}

TEST(VortexDetection, ROIAndSuggestedRayPairs)
{
  vtkNew<vtkVortexLatticeSource> source;
  source->SetMagneticField(0.5);
  source->SetUnitCells(8, 8);
  source->SetPointsPerCell(20, 20);
  source->SetNumberOfLayers(3);
  vtkNew<vtkVortexDetection> detection;
  detection->SetInputConnection(source->GetOutputPort(0));
  detection->SetROIRadius(0.3);
  detection->SetRayExtension(0.0);
  detection->SetMaximumNumberOfPairs(12);
  detection->Update();
  vtkPolyData* found = vtkPolyData::SafeDownCast(detection->GetOutputDataObject(0));
  vtkImageData* roi = vtkImageData::SafeDownCast(detection->GetOutputDataObject(1));
  vtkPolyData* rays = vtkPolyData::SafeDownCast(detection->GetOutputDataObject(2));
  vtkPolyData* bonds = vtkPolyData::SafeDownCast(detection->GetOutputDataObject(3));
  ASSERT_NE(roi, nullptr);
  // The ROI layer is 2D, with the input's arrays, and the mask is exactly the points within
  // 0.3 nearest-neighbour distances of a detected vortex.
  int dims[3];
  roi->GetDimensions(dims);
  EXPECT_EQ(dims[2], 1);
  ASSERT_NE(roi->GetPointData()->GetArray("psi2"), nullptr);
  vtkDataArray* mask = roi->GetPointData()->GetArray("ROI");
  vtkDataArray* id = roi->GetPointData()->GetArray("VortexId");
  const double radius = 0.3 * FieldValue(found->GetFieldData(), "MeanNearestNeighbourDistance");
  int inside = 0;
  for (vtkIdType k = 0; k < roi->GetNumberOfPoints(); ++k)
  {
    double p[3];
    roi->GetPoint(k, p);
    double best = 1e300;
    vtkIdType nearest = -1;
    for (vtkIdType v = 0; v < found->GetNumberOfPoints(); ++v)
    {
      double q[3];
      found->GetPoint(v, q);
      const double r = std::hypot(p[0] - q[0], p[1] - q[1]);
      if (r < best)
      {
        best = r;
        nearest = v;
      }
    }
    if (std::fabs(best - radius) < 1e-9 * radius)
      continue; // on the circle itself (0.3 a is a whole number of steps): either is right
    const bool in = best <= radius;
    ASSERT_EQ(mask->GetTuple1(k) != 0.0, in) << k << " r " << best << " R " << radius << " at " << p[0] << " " << p[1];
    ASSERT_EQ(id->GetTuple1(k), in ? static_cast<double>(nearest) : -1.0);
    inside += in;
  }
  EXPECT_GT(inside, 64 * 10);
  // Pairs: ray B is ray A rotated by 60 degrees about the centre vortex, both one bond long,
  // and B ends on a detected vortex (the lattice is undistorted).
  ASSERT_EQ(rays->GetNumberOfCells(), 24);
  vtkDataArray* pairId = rays->GetCellData()->GetArray("PairId");
  vtkDataArray* member = rays->GetCellData()->GetArray("Member");
  vtkNew<vtkIdList> pa, pb;
  for (vtkIdType c = 0; c < rays->GetNumberOfCells(); c += 2)
  {
    EXPECT_EQ(pairId->GetTuple1(c), pairId->GetTuple1(c + 1));
    EXPECT_EQ(member->GetTuple1(c), 0.0);
    EXPECT_EQ(member->GetTuple1(c + 1), 1.0);
    rays->GetCellPoints(c, pa);
    rays->GetCellPoints(c + 1, pb);
    double a1[3], a2[3], b1[3], b2[3];
    rays->GetPoint(pa->GetId(0), a1);
    rays->GetPoint(pa->GetId(1), a2);
    rays->GetPoint(pb->GetId(0), b1);
    rays->GetPoint(pb->GetId(1), b2);
    EXPECT_NEAR(a1[0], b1[0], 1e-12);
    EXPECT_NEAR(a1[1], b1[1], 1e-12);
    const double ang = std::atan2(b2[1] - b1[1], b2[0] - b1[0]) - std::atan2(a2[1] - a1[1], a2[0] - a1[0]);
    EXPECT_NEAR(std::remainder(ang, 2 * Pi), Pi / 3, 1e-9);
    double best = 1e300;
    for (vtkIdType v = 0; v < found->GetNumberOfPoints(); ++v)
    {
      double q[3];
      found->GetPoint(v, q);
      best = std::min(best, std::hypot(b2[0] - q[0], b2[1] - q[1]));
    }
    EXPECT_LT(best, 0.05);
    EXPECT_DOUBLE_EQ(a1[2], roi->GetOrigin()[2] + roi->GetExtent()[4] * roi->GetSpacing()[2]);
  }
  EXPECT_GT(bonds->GetNumberOfCells(), 150);
}

TEST(VortexDetection, WithoutPhaseFallsBackToMinimaWithAWarning)
{
  vtkNew<vtkVortexLatticeSource> source;
  source->SetMagneticField(0.5);
  source->SetUnitCells(6, 6);
  source->SetPointsPerCell(20, 20);
  source->SetLatticeOffset(0.11, 0.05);
  source->Update();
  vtkNew<vtkImageData> densityOnly;
  densityOnly->ShallowCopy(source->GetOutputDataObject(0));
  densityOnly->GetPointData()->RemoveArray("psi");
  densityOnly->GetPointData()->RemoveArray("phase");
  vtkNew<vtkVortexDetection> detection;
  vtkNew<Log> log;
  detection->AddObserver(vtkCommand::WarningEvent, log);
  detection->SetInputData(densityOnly);
  detection->Update();
  EXPECT_TRUE(log->Has(log->Warnings, "no phase"));
  vtkPolyData* found = vtkPolyData::SafeDownCast(detection->GetOutputDataObject(0));
  vtkPolyData* truth = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
  int missing = 0;
  EXPECT_LT(WorstError(truth, found, densityOnly, missing), 0.05);
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(FieldValue(found->GetFieldData(), "TotalWinding"), 0.0);
  // Density and phase instead of (Re, Im): the same vortices with windings.
  vtkNew<vtkImageData> densityPhase;
  densityPhase->ShallowCopy(source->GetOutputDataObject(0));
  densityPhase->GetPointData()->RemoveArray("psi");
  vtkNew<vtkVortexDetection> withPhase;
  withPhase->SetInputData(densityPhase);
  withPhase->Update();
  EXPECT_EQ(FieldValue(vtkPolyData::SafeDownCast(withPhase->GetOutputDataObject(0))->GetFieldData(), "TotalWinding"),
    truth->GetNumberOfPoints());
  // No usable array at all: an error, not a crash.
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(4, 4, 1);
  vtkNew<vtkVortexDetection> none;
  vtkNew<Log> errors;
  none->AddObserver(vtkCommand::ErrorEvent, errors);
  none->SetInputData(empty);
  none->Update();
  EXPECT_FALSE(errors->Errors.empty());
}
