#pragma once
// Least-squares fit E(s) = c0 + c1 s + c2 s^2 with GSL (gsl_multifit_linear).
// The spring constant is k = 2 c2; its standard error comes from the
// covariance matrix sigma^2 (X^T X)^-1, sigma^2 = chi^2 / (n - 3).
#include <vector>

namespace oxfric::probe {

struct QuadraticFit {
  double c0 = 0, c1 = 0, c2 = 0;
  double cov[3][3] = {{0}};
  double chisq = 0;   // sum of squared residuals
  double r2 = 0;      // coefficient of determination
  int n = 0;          // points used
  double k() const { return 2 * c2; }
  double k_error() const;
  double c1_error() const;
  // Vertex of the parabola (-c1 / 2 c2) and its error by error propagation.
  double vertex() const { return -c1 / (2 * c2); }
  double vertex_error() const;
};

// Fits all points; RunError if fewer than 4 points or the design matrix is singular.
QuadraticFit fit_quadratic(const std::vector<double>& s, const std::vector<double>& e);
// Fits the points with |s - centre| <= half_width (+ a tolerance of 1e-9).
QuadraticFit fit_quadratic_window(const std::vector<double>& s, const std::vector<double>& e,
                                  double centre, double half_width);

}  // namespace oxfric::probe
