// SonicVolume core: what the ray marches (RayMarch.cxx, the cell traces of TraceMarch.cxx) and
// the cubic root finder (RayMarchCubic.cxx) share. Private to Filters/Core; callers include
// RayMarch.h.
#ifndef SonicVolume_RayMarchDetail_h
#define SonicVolume_RayMarchDetail_h

#include "RayMarch.h"

#include <vector>

namespace sonicvolume
{
namespace raymarch_detail
{

// k[0] + k[1] t + k[2] t^2 + k[3] t^3 (Horner).
inline double Evaluate(const double k[4], double t)
{
  return ((k[3] * t + k[2]) * t + k[1]) * t + k[0];
}

// The integral of the cubic k over [a, b].
inline double IntegrateCubic(const double k[4], double a, double b)
{
  auto primitive = [k](double x) {
    return (((0.25 * k[3] * x + k[2] / 3.0) * x + 0.5 * k[1]) * x + k[0]) * x;
  };
  return primitive(b) - primitive(a);
}

// The trilinear interpolant of the corner values c[di][dj][dk] of a unit cell along the
// straight segment u(s) = u0 + s du, s in [0, 1], of its local coordinates: a cubic
// p[0] + p[1] s + p[2] s^2 + p[3] s^3. Interpolated along x, then y, then z, so that the
// coefficients are of the size of the corner differences (full relative precision whatever
// the ray's length or the world coordinates).
inline void TrilinearAlongSegment(const double c[2][2][2], const double u0[3], const double du[3],
  double p[4])
{
  // Along x: e_jk(s) = A + B s.
  double ea[2][2];
  double eb[2][2];
  for (int dj = 0; dj < 2; ++dj)
  {
    for (int dk = 0; dk < 2; ++dk)
    {
      const double diff = c[1][dj][dk] - c[0][dj][dk];
      ea[dj][dk] = c[0][dj][dk] + u0[0] * diff;
      eb[dj][dk] = du[0] * diff;
    }
  }
  // Along y: q_k(s) = e_0k + v(s) (e_1k - e_0k), a quadratic.
  double q[2][3];
  for (int dk = 0; dk < 2; ++dk)
  {
    const double da = ea[1][dk] - ea[0][dk];
    const double db = eb[1][dk] - eb[0][dk];
    q[dk][0] = ea[0][dk] + u0[1] * da;
    q[dk][1] = eb[0][dk] + u0[1] * db + du[1] * da;
    q[dk][2] = du[1] * db;
  }
  // Along z: p(s) = q_0 + w(s) (q_1 - q_0), the cubic.
  const double r0 = q[1][0] - q[0][0];
  const double r1 = q[1][1] - q[0][1];
  const double r2 = q[1][2] - q[0][2];
  p[0] = q[0][0] + u0[2] * r0;
  p[1] = q[0][1] + u0[2] * r1 + du[2] * r0;
  p[2] = q[0][2] + u0[2] * r2 + du[2] * r1;
  p[3] = du[2] * r2;
}

inline bool SameNote(const ModalArea& area, const Note& note)
{
  return area.key == note.key && area.degree == note.degree;
}

// Collects runs into modal areas: merges a run into the previous area when the note is the
// same, and drops areas that would have zero length, so that starts strictly increase and
// each area's end is the next one's start.
class AreaBuilder
{
public:
  explicit AreaBuilder(std::vector<ModalArea>& areas)
    : Areas(areas)
  {
  }

  void Begin(double distance, const Note& note)
  {
    if (!this->Areas.empty())
    {
      ModalArea& last = this->Areas.back();
      if (SameNote(last, note))
      {
        return;
      }
      if (!(distance > last.start))
      {
        // The last area would be empty: replace it.
        this->Areas.pop_back();
        if (!this->Areas.empty())
        {
          ModalArea& previous = this->Areas.back();
          if (SameNote(previous, note))
          {
            return; // the previous area simply goes on
          }
          previous.end = distance;
        }
      }
      else
      {
        last.end = distance;
      }
    }
    this->Areas.push_back(ModalArea{ distance, distance, note.degree, note.key, note.frequency });
  }

  void Finish(double distance)
  {
    while (this->Areas.size() > 1 && !(distance > this->Areas.back().start))
    {
      this->Areas.pop_back();
    }
    if (!this->Areas.empty())
    {
      this->Areas.back().end = distance;
    }
  }

private:
  std::vector<ModalArea>& Areas;
};

// Continuous pitch (mapping.IsContinuous()): the pieces of the ray with the integral of the
// policy's effective value over each, then each area's frequency from its mean value.
struct ValuePiece
{
  double start;
  double end;
  double integral; // of the effective value over [start, end] (world units)
};


void AssignContinuousFrequencies(std::vector<ModalArea>& areas, const std::vector<ValuePiece>& pieces,
  const ScaleMapping& mapping);

} // namespace raymarch_detail
} // namespace sonicvolume

#endif
