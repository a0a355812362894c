#include "oxfric/probe/quadratic_fit.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>

#include <cmath>
#include <memory>

#include "oxfric/common/errors.hpp"

namespace oxfric::probe {

double QuadraticFit::k_error() const { return 2 * std::sqrt(std::max(0.0, cov[2][2])); }
double QuadraticFit::c1_error() const { return std::sqrt(std::max(0.0, cov[1][1])); }

double QuadraticFit::vertex_error() const {
  // v = -c1/(2 c2): dv/dc1 = -1/(2 c2), dv/dc2 = c1/(2 c2^2)
  const double g1 = -1.0 / (2 * c2), g2 = c1 / (2 * c2 * c2);
  const double var = g1 * g1 * cov[1][1] + 2 * g1 * g2 * cov[1][2] + g2 * g2 * cov[2][2];
  return std::sqrt(std::max(0.0, var));
}

QuadraticFit fit_quadratic(const std::vector<double>& s, const std::vector<double>& e) {
  if (s.size() != e.size()) throw RunError("fit_quadratic: size mismatch");
  const std::size_t n = s.size();
  if (n < 4) throw RunError("fit_quadratic: need at least 4 points, got " + std::to_string(n));
  // Centre and scale the abscissa so the normal equations stay well conditioned;
  // the coefficients are transformed back below.
  double mean = 0, scale = 0;
  for (double x : s) mean += x;
  mean /= n;
  for (double x : s) scale = std::max(scale, std::abs(x - mean));
  if (!(scale > 0)) throw RunError("fit_quadratic: all abscissae are equal");

  auto del_m = [](gsl_matrix* m) { gsl_matrix_free(m); };
  auto del_v = [](gsl_vector* v) { gsl_vector_free(v); };
  std::unique_ptr<gsl_matrix, decltype(del_m)> X(gsl_matrix_alloc(n, 3), del_m),
      cov(gsl_matrix_alloc(3, 3), del_m);
  std::unique_ptr<gsl_vector, decltype(del_v)> y(gsl_vector_alloc(n), del_v),
      c(gsl_vector_alloc(3), del_v);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (s[i] - mean) / scale;
    gsl_matrix_set(X.get(), i, 0, 1.0);
    gsl_matrix_set(X.get(), i, 1, t);
    gsl_matrix_set(X.get(), i, 2, t * t);
    gsl_vector_set(y.get(), i, e[i]);
  }
  std::unique_ptr<gsl_multifit_linear_workspace, void (*)(gsl_multifit_linear_workspace*)> work(
      gsl_multifit_linear_alloc(n, 3), gsl_multifit_linear_free);
  double chisq = 0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  int status = gsl_multifit_linear(X.get(), y.get(), c.get(), cov.get(), &chisq, work.get());
  gsl_set_error_handler(old);
  if (status) throw RunError(std::string("gsl_multifit_linear failed: ") + gsl_strerror(status));

  // For the unweighted fit gsl already returns cov = sigma^2 (X^T X)^-1 with
  // sigma^2 = chi^2 / (n - 3), the residual variance.
  // E = a0 + a1 t + a2 t^2 with t = (s - m)/S  =>  c2 = a2/S^2, c1 = a1/S - 2 a2 m/S^2,
  // c0 = a0 - a1 m/S + a2 m^2/S^2.  J maps (a0, a1, a2) -> (c0, c1, c2).
  const double m = mean, S = scale;
  const double J[3][3] = {{1, -m / S, m * m / (S * S)}, {0, 1 / S, -2 * m / (S * S)},
                          {0, 0, 1 / (S * S)}};
  double a[3], A[3][3];
  for (int i = 0; i < 3; ++i) {
    a[i] = gsl_vector_get(c.get(), i);
    for (int j = 0; j < 3; ++j) A[i][j] = gsl_matrix_get(cov.get(), i, j);
  }
  QuadraticFit f;
  f.c0 = J[0][0] * a[0] + J[0][1] * a[1] + J[0][2] * a[2];
  f.c1 = J[1][1] * a[1] + J[1][2] * a[2];
  f.c2 = J[2][2] * a[2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) v += J[i][k] * A[k][l] * J[j][l];
      f.cov[i][j] = v;
    }
  f.chisq = chisq;
  f.n = static_cast<int>(n);
  double ymean = 0;
  for (double v : e) ymean += v;
  ymean /= n;
  double tss = 0;
  for (double v : e) tss += (v - ymean) * (v - ymean);
  f.r2 = tss > 0 ? 1.0 - chisq / tss : 1.0;
  return f;
}

QuadraticFit fit_quadratic_window(const std::vector<double>& s, const std::vector<double>& e,
                                  double centre, double half_width) {
  std::vector<double> ws, we;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::abs(s[i] - centre) <= half_width + 1e-9) {
      ws.push_back(s[i]);
      we.push_back(e[i]);
    }
  return fit_quadratic(ws, we);
}

}  // namespace oxfric::probe
