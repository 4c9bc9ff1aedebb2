#include "firmware/control/line_fit.hpp"

#include <cmath>

namespace botlab::firmware {

LineFit fit_line(const double* x, const double* y, std::size_t n) {
  LineFit fit;
  fit.points = n;
  if (n < 2 || x == nullptr || y == nullptr) return fit;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0) || !std::isfinite(sxx) || !std::isfinite(sxy)) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - (fit.slope * x[i] + fit.intercept);
    ss += r * r;
  }
  fit.rms_residual = std::sqrt(ss / static_cast<double>(n));
  fit.ok = true;
  return fit;
}

}  // namespace botlab::firmware
