#include "Hrtf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace sonicvolume
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
} // namespace

// A zero or non-finite direction counts as straight ahead (libmysofa returns NaN for (0,0,0)).
void SafeDirection(const double in[3], double out[3])
{
  const double n2 = in[0] * in[0] + in[1] * in[1] + in[2] * in[2];
  if (!(n2 > 1e-300) || !std::isfinite(n2))
  {
    out[0] = 1.0;
    out[1] = out[2] = 0.0;
    return;
  }
  const double n = std::sqrt(n2);
  for (int a = 0; a < 3; ++a)
  {
    out[a] = in[a] / n;
  }
}

namespace
{
// The ear's axis: +y for the left ear, -y for the right.
double CosToEar(const double dir[3], bool leftEar)
{
  double d[3];
  SafeDirection(dir, d);
  return leftEar ? d[1] : -d[1];
}

class SphericalHead final : public HrtfSource
{
public:
  SphericalHead(double rate, const SphericalHeadParameters& p)
    : Rate(rate)
    , P(p)
  {
    const double span = (p.radius / p.speedOfSound) * (1.0 + Pi / 2.0) * rate;
    this->Length = 2 * p.halfWidth + static_cast<int>(std::ceil(span)) + 1;
  }
  double SampleRate() const override { return this->Rate; }
  int FilterLength() const override { return this->Length; }
  double MeasurementDistance() const override { return std::numeric_limits<double>::infinity(); }
  std::string Description() const override
  {
    std::ostringstream s;
    s << "spherical head (a = " << this->P.radius << " m, " << this->Length << " taps at "
      << this->Rate << " Hz)";
    return s.str();
  }
  void GetFilter(const double dir[3], float* left, float* right) const override
  {
    this->Ear(dir, true, left);
    this->Ear(dir, false, right);
  }

private:
  void Ear(const double dir[3], bool leftEar, float* out) const
  {
    const double a_c = this->P.radius / this->P.speedOfSound;
    const double delay = this->P.halfWidth +
      (a_c + WoodworthEarDelay(dir, leftEar, this->P.radius, this->P.speedOfSound)) * this->Rate;
    const double gain = SphericalHeadEarGain(dir, leftEar, this->P.shadow);
    const double fc = this->P.cutoff;
    const double K = this->P.halfWidth;
    std::vector<double> h(static_cast<size_t>(this->Length), 0.0);
    double sum = 0.0;
    for (int n = 0; n < this->Length; ++n)
    {
      const double x = n - delay;
      if (std::abs(x) >= K)
      {
        continue;
      }
      const double w = 0.42 + 0.5 * std::cos(Pi * x / K) + 0.08 * std::cos(2.0 * Pi * x / K);
      const double s = std::abs(x) < 1e-12 ? 1.0 : std::sin(Pi * fc * x) / (Pi * fc * x);
      h[n] = w * fc * s;
      sum += h[n];
    }
    for (int n = 0; n < this->Length; ++n)
    {
      out[n] = static_cast<float>(h[n] * gain / sum); // DC gain exactly `gain`
    }
  }

  double Rate;
  SphericalHeadParameters P;
  int Length = 0;
};
} // namespace

double WoodworthEarDelay(const double dir[3], bool leftEar, double radius, double speedOfSound)
{
  const double gamma = std::acos(std::clamp(CosToEar(dir, leftEar), -1.0, 1.0));
  const double a_c = radius / speedOfSound;
  return gamma <= Pi / 2.0 ? -a_c * std::cos(gamma) : a_c * (gamma - Pi / 2.0);
}

double SphericalHeadEarGain(const double dir[3], bool leftEar, double shadow)
{
  return 1.0 + shadow * CosToEar(dir, leftEar);
}

std::shared_ptr<const HrtfSource> MakeSphericalHeadHrtf(
  double sampleRate, const SphericalHeadParameters& params, std::string& error)
{
  if (!(sampleRate >= 8000.0 && sampleRate <= 384000.0))
  {
    error = "spherical head: sample rate outside [8000, 384000] Hz";
    return nullptr;
  }
  if (!(params.radius > 0.0 && params.radius < 1.0) || !(params.speedOfSound > 1.0) ||
    !(params.shadow >= 0.0 && params.shadow < 1.0) || params.halfWidth < 2 ||
    params.halfWidth > 256 || !(params.cutoff > 0.0 && params.cutoff <= 1.0))
  {
    error = "spherical head: radius in (0, 1) m, speed of sound > 1 m/s, shadow in [0, 1), "
            "half width in [2, 256] and cutoff in (0, 1] are required";
    return nullptr;
  }
  return std::make_shared<SphericalHead>(sampleRate, params);
}

} // namespace sonicvolume
