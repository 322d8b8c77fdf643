// The closed form of the filtered backward difference's error on a sinusoid (sampled_io.hpp).
#include "rcbf/hybrid/sampled_io.hpp"

#include <complex>

namespace rcbf::hybrid {

double differenceFilterErrorGain(double w, double T, double T_f) {
  const double a = T_f > 0.0 ? -std::expm1(-T / T_f) : 1.0;
  const std::complex<double> zinv = std::polar(1.0, -w * T);
  const std::complex<double> H = a * (1.0 - zinv) / (T * (1.0 - (1.0 - a) * zinv));
  return std::abs(H - std::complex<double>(0.0, w));
}

}  // namespace rcbf::hybrid
