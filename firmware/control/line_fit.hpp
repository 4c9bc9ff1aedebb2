#pragma once
// Least-squares straight line y = slope*x + intercept (used to fit duty = m*v + b, report eq. 1).
#include <cstddef>

namespace botlab::firmware {

struct LineFit {
  double slope = 0.0;
  double intercept = 0.0;
  double rms_residual = 0.0;
  std::size_t points = 0;
  bool ok = false;  // false with fewer than 2 points or all x equal
};

LineFit fit_line(const double* x, const double* y, std::size_t n);

}  // namespace botlab::firmware
